// The axes along which a face's two indices (a, b) count, for faces normal to dir: j, k for x;
// i, k for y; i, j for z. The convention of the flux kernel's stored boundary faces
// (flux/split_flux_divergence.hpp: boundary_face_fluxes), which the flux correction's plan
// (src/mesh/flux_correction_plan.cpp) and kernels (amr/flux_correction.cpp) index by.
#pragma once
#include <Kokkos_Core.hpp>

namespace pbxshock {

KOKKOS_INLINE_FUNCTION constexpr int face_axis_a(int dir) { return dir == 0 ? 1 : 0; }
KOKKOS_INLINE_FUNCTION constexpr int face_axis_b(int dir) { return dir == 2 ? 1 : 2; }

}  // namespace pbxshock
