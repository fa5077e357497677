// Third-order ENO one-sided derivatives of a levelset (Osher & Shu, SIAM J. Numer. Anal. 28
// (1991) 907; Osher & Fedkiw, "Level Set Methods and Dynamic Implicit Surfaces", §3.3). The
// left-biased derivative at node i is the ENO3 value at the "face" of the five backward
// differences D-phi_{i-2..i+2}, which is exactly the finite-volume ENO3 face reconstruction
// (recon/eno3.hpp) applied to them: the same three candidate stencils and coefficients. The
// right-biased one mirrors it on the forward differences.
#pragma once
#include "recon/eno3.hpp"

namespace pbxshock {

// v[0..6] = phi_{i-3..i+3} along one direction, inv_dx = 1 / dx.
KOKKOS_INLINE_FUNCTION Real hj_eno3_minus(const Real* v, Real inv_dx) {
  const Real d1 = v[1] - v[0], d2 = v[2] - v[1], d3 = v[3] - v[2], d4 = v[4] - v[3], d5 = v[5] - v[4];
  return eno3_right_face(d1, d2, d3, d4, d5) * inv_dx;
}

KOKKOS_INLINE_FUNCTION Real hj_eno3_plus(const Real* v, Real inv_dx) {
  const Real d2 = v[2] - v[1], d3 = v[3] - v[2], d4 = v[4] - v[3], d5 = v[5] - v[4], d6 = v[6] - v[5];
  return eno3_right_face(d6, d5, d4, d3, d2) * inv_dx;
}

}  // namespace pbxshock
