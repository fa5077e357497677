// A Kokkos Tools library that times every parallel_for / parallel_reduce by its label and
// prints the totals, largest first, when Kokkos finalizes: where a step's time goes, per
// kernel, without a profiler (perf record cannot attribute OpenMP idle time to a kernel).
//   KOKKOS_PROFILE_LIBRARY=build/openmp/perf/libpbx_kernel_timer.so build/openmp/perf/pbxshock_bench ...
// Kernels are fenced by the caller's own Kokkos::fence (the OpenMP backend is synchronous), so
// the wall time between begin and end is the kernel's. Not thread-safe across host threads.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace {
using Clock = std::chrono::steady_clock;
struct Total {
  double seconds = 0;
  long calls = 0;
};
std::map<std::string, Total> totals;
std::map<std::uint64_t, std::pair<std::string, Clock::time_point>> running;
std::uint64_t next_id = 0;

void begin(const char* name, std::uint64_t* id) {
  *id = next_id++;
  running[*id] = {name, Clock::now()};
}
void end(std::uint64_t id) {
  const auto now = Clock::now();
  const auto it = running.find(id);
  if (it == running.end()) return;
  Total& t = totals[it->second.first];
  t.seconds += std::chrono::duration<double>(now - it->second.second).count();
  ++t.calls;
  running.erase(it);
}
}  // namespace

extern "C" {
void kokkosp_init_library(int, std::uint64_t, std::uint32_t, void*) {}
void kokkosp_begin_parallel_for(const char* name, std::uint32_t, std::uint64_t* id) { begin(name, id); }
void kokkosp_end_parallel_for(std::uint64_t id) { end(id); }
void kokkosp_begin_parallel_reduce(const char* name, std::uint32_t, std::uint64_t* id) { begin(name, id); }
void kokkosp_end_parallel_reduce(std::uint64_t id) { end(id); }
void kokkosp_finalize_library() {
  std::vector<std::pair<double, std::string>> rows;
  double sum = 0;
  for (const auto& [name, t] : totals) {
    rows.push_back({t.seconds, name + " (" + std::to_string(t.calls) + " calls)"});
    sum += t.seconds;
  }
  std::sort(rows.rbegin(), rows.rend());
  std::fprintf(stderr, "kernel timer: %.3f s in kernels\n", sum);
  for (const auto& [seconds, label] : rows)
    std::fprintf(stderr, "%9.3f s %5.1f %%  %s\n", seconds, sum > 0 ? 100 * seconds / sum : 0.0, label.c_str());
}
}
