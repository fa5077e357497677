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

KOKKOS_INLINE_FUNCTION Real eno3_right_face(Real vm2, Real vm1, Real v0, Real vp1, Real vp2, Real bias = 1.0) {
  // Grow the stencil one cell at a time toward the side with the smaller divided difference.
  // Written without branches (all three candidates are computed, then selected): in smooth
  // flow the choice is data-dependent and branches mispredict (perf/RESULTS.md).
  const bool go_left = math::fabs(vm1 - v0) < math::fabs(vp1 - v0);
  // Second differences of the two 3-cell extensions of the chosen 2-cell stencil: "outer" is
  // the one away from the centred stencil {-1,0,1}, "centred" is {-1,0,1} itself.
  const Real dd_centred = math::fabs(vm1 - 2.0 * v0 + vp1);
  const Real dd_outer = math::fabs(go_left ? vm2 - 2.0 * vm1 + v0 : v0 - 2.0 * vp1 + vp2);
  const bool outer = bias * dd_outer < dd_centred;
  // Lagrange coefficients for the face value from cell averages (Shu's lecture notes, Table 2.1).
  const Real left = (2.0 * vm2 - 7.0 * vm1 + 11.0 * v0) * (1.0 / 6.0);   // {-2,-1,0}
  const Real centred = (-vm1 + 5.0 * v0 + 2.0 * vp1) * (1.0 / 6.0);     // {-1,0,1}
  const Real right = (2.0 * v0 + 5.0 * vp1 - vp2) * (1.0 / 6.0);        // {0,1,2}
  return outer ? (go_left ? left : right) : centred;
}

}  // namespace pbxshock
