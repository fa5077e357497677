// Consistent species fluxes (Larrouturou, J. Comput. Phys. 95 (1991) 59-84): each species'
// face flux is the face's mass flux times a mass fraction taken upwind of it, and the face's
// mass fractions are scaled to sum to 1. Then the species fluxes add up to the mass flux, a
// uniform mass fraction stays uniform, and the fractions stay within [0, 1] and sum to 1.
// Reconstructing each rho Y_i by ENO3 on its own, as the other variables are, did not: the
// stencils chosen for rho and for each rho Y_i differ at a shock, and the reacting HMX
// cross-check deck ended its 40 steps with sum Y_i from 0.74 to 1.46 (docs/numerics.md).
// The upwind fraction is limited linear (minmod) in the upwind cell: second order where Y is
// smooth, no new extrema.
#pragma once
#include "core/types.hpp"

namespace pbxshock {

KOKKOS_FORCEINLINE_FUNCTION Real species_minmod(Real a, Real b) {
  if (a * b <= 0) return 0;
  return a > 0 ? (a < b ? a : b) : (a > b ? a : b);
}

// The mass fraction at face n-1/2 from cells n-2, n-1, n, n+1 (ym2, ym1, y0, yp1): from cell
// n-1 when the mass flows from the low side (from_low), else from cell n.
KOKKOS_FORCEINLINE_FUNCTION Real upwind_face_fraction(Real ym2, Real ym1, Real y0, Real yp1, bool from_low) {
  return from_low ? ym1 + Real(0.5) * species_minmod(ym1 - ym2, y0 - ym1)
                  : y0 - Real(0.5) * species_minmod(y0 - ym1, yp1 - y0);
}

}  // namespace pbxshock
