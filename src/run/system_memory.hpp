// How much memory this node can give the run: the kernel's MemAvailable, lowered to what a
// memory cgroup (a container's or a batch job's limit) has left, or the environment variable
// PBX_MEMORY_LIMIT (bytes) where that is lower. Read by the preflight check and before every
// regrid that grows the mesh.
#pragma once
#include <string>

namespace pbxshock {

struct AvailableMemory {
  double bytes = 0;
  std::string source;  // where the figure comes from, for the message ("MemAvailable in /proc/meminfo")
};

AvailableMemory available_memory();
// PBX_MEMORY_LIMIT: the most memory a run may use on a node, in bytes (-1 when unset or not a
// positive number).
double memory_cap();

}  // namespace pbxshock
