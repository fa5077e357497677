// Third-order ENO reconstruction (Harten, Engquist, Osher & Chakravarthy, JCP 71 (1987);
// Shu & Osher, JCP 83 (1989) §2 for its use on split fluxes in conservative finite differences).
// Given the five values v(-2..2) around cell 0, it returns the value at the face between
// cell 0 and cell 1, from the smoothest of the three 3-cell stencils that contain cell 0.
//
// Biased selection (Shu, J. Sci. Comput. 5 (1990) 127, "Numerical experiments on the accuracy
// of ENO and modified ENO schemes"): plain ENO switches stencils at smooth inflection points
// and loses accuracy there (Rogerson & Meiburg, J. Sci. Comput. 5 (1990) 151); we measured
// order 1.1 on the isentropic vortex at 64-128 cells. The last step therefore moves away from
// the upwind-biased centred stencil {-1,0,1} only when the other candidate's second difference
// is smaller by the factor `bias` (bias = 1 is classical ENO). At a discontinuity the second
// differences differ by O(1/h^2), so any moderate bias keeps the non-oscillatory choice.
#pragma once
#include "core/types.hpp"

namespace pbxshock {

// The same reconstruction from cell 0's value and the four one-sided differences around it,
//   a = v0 - v(-1),  b = v(1) - v0,  c = v(-1) - v(-2),  d = v(2) - v(1),
// written as v0 plus a correction. The flux kernel keeps the differences of q and f between
// neighbouring cells, so each face's split-flux differences cost one multiply-add each, and
// the selection and the three candidates share them (1.6x fewer operations per face than from
// five values; perf/RESULTS.md).
KOKKOS_FORCEINLINE_FUNCTION Real eno3_face_from_differences(Real v0, Real a, Real b, Real c, Real d, Real bias = 1.0) {
  // Grow the stencil one cell at a time toward the side with the smaller divided difference.
  // Written without branches (all three candidates are computed, then selected): in smooth
  // flow the choice is data-dependent and branches mispredict (perf/RESULTS.md).
  const bool go_left = math::fabs(a) < math::fabs(b);
  // Second differences of the two 3-cell extensions of the chosen 2-cell stencil: "outer" is
  // the one away from the centred stencil {-1,0,1}, "centred" is {-1,0,1} itself.
  const Real dd_centred = math::fabs(b - a);
  const Real dd_outer = math::fabs(go_left ? a - c : d - b);
  const bool outer = bias * dd_outer < dd_centred;
  // Lagrange coefficients for the face value from cell averages (Shu's lecture notes, Table
  // 2.1), minus v0: {-2,-1,0}: (2 v-2 - 7 v-1 + 11 v0) / 6 - v0 = (5a - 2c) / 6;
  // {-1,0,1}: (-v-1 + 5 v0 + 2 v1) / 6 - v0 = (a + 2b) / 6; {0,1,2}: (4b - d) / 6.
  const Real left = 5.0 * a - 2.0 * c;
  const Real centred = a + 2.0 * b;
  const Real right = 4.0 * b - d;
  return v0 + (outer ? (go_left ? left : right) : centred) * (1.0 / 6.0);
}

KOKKOS_INLINE_FUNCTION Real eno3_right_face(Real vm2, Real vm1, Real v0, Real vp1, Real vp2, Real bias = 1.0) {
  return eno3_face_from_differences(v0, v0 - vm1, vp1 - v0, vm1 - vm2, vp2 - vp1, bias);
}

}  // namespace pbxshock
