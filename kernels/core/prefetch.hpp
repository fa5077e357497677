// A software prefetch hint for CPU kernels that walk many strided streams at once (the flux
// kernel's pencils read 13 variable planes in step): the hardware prefetchers do not follow
// that many, and the loads stalled on memory (perf/RESULTS.md). A no-op on GPUs. Prefetch
// instructions never fault, but callers keep the address inside the array anyway.
#pragma once
#include "core/types.hpp"

namespace pbxshock {

KOKKOS_FORCEINLINE_FUNCTION void prefetch_for_read(const void* address) {
#if defined(__GNUC__) && !defined(__CUDA_ARCH__) && !defined(__HIP_DEVICE_COMPILE__)
  __builtin_prefetch(address, 0, 3);
#else
  (void)address;
#endif
}

}  // namespace pbxshock
