// How much memory this node can give the run: the kernel's MemAvailable, lowered to what a
// memory cgroup (a container's or a batch job's limit) has left. Read by the preflight check.
#pragma once
#include <string>

namespace pbxshock {

struct AvailableMemory {
  double bytes = 0;
  std::string source;  // where the figure comes from, for the message ("MemAvailable in /proc/meminfo")
};

AvailableMemory available_memory();

}  // namespace pbxshock
