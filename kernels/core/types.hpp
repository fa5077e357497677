// Core type aliases shared by every kernel and host module: the real type, the execution and
// memory spaces chosen at build time, the 5D state pack layout, and a device-safe assert.
#pragma once
#include <Kokkos_Core.hpp>

#include "core/math.hpp"

namespace pbxshock {

using Real = double;

// The execution space is fixed at build time. PBX_FORCE_SERIAL builds a Serial-space copy of
// the library inside an OpenMP build, so that one build can compare the two spaces bit for bit.
#if defined(PBX_FORCE_SERIAL)
using ExecSpace = Kokkos::Serial;
#else
using ExecSpace = Kokkos::DefaultExecutionSpace;
#endif
using MemSpace = ExecSpace::memory_space;
using Layout = Kokkos::LayoutRight;

// State pack: (patch, var, k, j, i), ghosts included; nk = 1 in 2D (AthenaK's convention).
using Pack5 = Kokkos::View<Real*****, Layout, MemSpace>;
// Scalar field pack: (patch, k, j, i).
using Pack4 = Kokkos::View<Real****, Layout, MemSpace>;
using IntView1 = Kokkos::View<int*, Layout, MemSpace>;
using IntView2 = Kokkos::View<int**, Layout, MemSpace>;
using RealView1 = Kokkos::View<Real*, Layout, MemSpace>;
using RealView2 = Kokkos::View<Real**, Layout, MemSpace>;

}  // namespace pbxshock

// This Kokkos build has no bounds checking, so device code guards its own invariants.
// Enabled in Debug builds (PBX_DEBUG); compiled out otherwise so hot loops stay lean.
#if defined(PBX_DEBUG)
#define PBX_DEVICE_ASSERT(cond, msg)                        \
  do {                                                      \
    if (!(cond)) Kokkos::abort("pbxshock assert: " msg);    \
  } while (0)
#else
#define PBX_DEVICE_ASSERT(cond, msg) ((void)0)
#endif
