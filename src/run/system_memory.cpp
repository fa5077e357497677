// /proc/meminfo and the cgroup files (v2: memory.max - memory.current; v1: limit_in_bytes -
// usage_in_bytes), each consulted only when present; sysconf when /proc is not mounted; and
// the environment's PBX_MEMORY_LIMIT (bytes) when it is lower.
#include "run/system_memory.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>

namespace pbxshock {

namespace {

// The first number in a file ("max" and absent files give -1).
double number_in(const std::string& path) {
  std::ifstream in(path);
  double v = -1;
  if (!(in >> v)) return -1;
  return v;
}

double meminfo_available() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  double kb;
  std::string unit;
  while (in >> key >> kb) {
    std::getline(in, unit);
    if (key == "MemAvailable:") return kb * 1024;
  }
  return -1;
}

// This process's cgroup path for a controller ("" for v2's unified line), from /proc/self/cgroup.
std::string cgroup_path(const std::string& controller) {
  std::ifstream in("/proc/self/cgroup");
  std::string line;
  while (std::getline(in, line)) {
    const auto a = line.find(':'), b = line.find(':', a + 1);
    if (a == std::string::npos || b == std::string::npos) continue;
    const std::string list = line.substr(a + 1, b - a - 1);
    if (list == controller || (controller == "memory" && ("," + list + ",").find(",memory,") != std::string::npos))
      return line.substr(b + 1);
  }
  return "/";
}

// A key's value in a cgroup's memory.stat, 0 if absent.
double stat_value(const std::string& path, const std::string& key) {
  std::ifstream in(path);
  std::string k;
  double v;
  while (in >> k >> v)
    if (k == key) return v;
  return 0;
}

// What a cgroup's limit leaves, or -1 without a limit. The usage counts the page cache, whose
// inactive part the kernel reclaims before failing an allocation, so that part counts as free
// (as docker stats does). Inside a container the cgroup's own directory is the mount's root,
// so the root is tried when the path does not exist there.
double cgroup_left(const std::string& mount, const std::string& path, const char* limit_file, const char* usage_file,
                   const char* inactive_key) {
  for (const std::string& dir : {mount + path, mount}) {
    const double limit = number_in(dir + "/" + limit_file), usage = number_in(dir + "/" + usage_file);
    if (limit < 0 || usage < 0) continue;
    if (limit >= 1e18) return -1;  // v1 writes "no limit" as a huge number
    const double used = std::max(0.0, usage - stat_value(dir + "/memory.stat", inactive_key));
    return limit > used ? limit - used : 0;
  }
  return -1;
}

}  // namespace

AvailableMemory available_memory() {
  AvailableMemory a;
  a.bytes = meminfo_available();
  a.source = "MemAvailable in /proc/meminfo";
  if (a.bytes < 0) {
    a.bytes = double(sysconf(_SC_AVPHYS_PAGES)) * double(sysconf(_SC_PAGESIZE));
    a.source = "free physical memory";
  }
  const double v2 = cgroup_left("/sys/fs/cgroup", cgroup_path(""), "memory.max", "memory.current", "inactive_file");
  const double v1 = cgroup_left("/sys/fs/cgroup/memory", cgroup_path("memory"), "memory.limit_in_bytes", "memory.usage_in_bytes",
                                "total_inactive_file");
  for (double left : {v2, v1})
    if (left >= 0 && left < a.bytes) {
      a.bytes = left;
      a.source = "what this job's memory cgroup has left";
    }
  const double cap = memory_cap();
  if (cap > 0 && cap < a.bytes) {
    a.bytes = cap;
    a.source = "PBX_MEMORY_LIMIT";
  }
  return a;
}

double memory_cap() {
  // Set by the user to leave room for other work on a shared node; the tests use it to reach
  // the memory checks on a small machine. Ignored unless a positive number.
  const char* text = std::getenv("PBX_MEMORY_LIMIT");
  if (!text) return -1;
  char* end = nullptr;
  const double bytes = std::strtod(text, &end);
  return end != text && bytes > 0 ? bytes : -1;
}

}  // namespace pbxshock
