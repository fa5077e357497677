// The mid-surface of two materials' levelsets a and b, psi = (phi_a - phi_b) / 2: zero halfway
// between their contours, positive toward a, and the signed distance to that surface where
// both are signed distances of (locally) parallel surfaces. Its unit normal n = grad psi /
// |grad psi| points into a. The gap between the surfaces at a cell is -(phi_a + phi_b).
// Contact closure (gfm/contact_closure.hpp) and the transport of the bond state
// (gfm/interface_state_transport.hpp) both work along it.
#pragma once
#include "core/types.hpp"

namespace pbxshock {

struct MidSurfacePoint {
  Real psi;       // m
  Real n[3];      // unit normal into a (zero where the gradient vanishes)
  bool oriented;  // false where the gradient vanishes
};

KOKKOS_INLINE_FUNCTION Real mid_surface_value(const Pack5& phi, int a, int b, int p, int k, int j, int i) {
  return 0.5 * (phi(p, a, k, j, i) - phi(p, b, k, j, i));
}

// Central differences; the neighbours must be valid cells (interior or filled ghosts).
KOKKOS_INLINE_FUNCTION MidSurfacePoint mid_surface(const Pack5& phi, int a, int b, int dim, const RealView2& dx, int p,
                                                   int k, int j, int i) {
  MidSurfacePoint s;
  s.psi = mid_surface_value(phi, a, b, p, k, j, i);
  Real norm2 = 0;
  for (int d = 0; d < 3; ++d) {
    s.n[d] = 0;
    if (d >= dim) continue;
    const int di = d == 0, dj = d == 1, dk = d == 2;
    s.n[d] = (mid_surface_value(phi, a, b, p, k + dk, j + dj, i + di) -
              mid_surface_value(phi, a, b, p, k - dk, j - dj, i - di)) / (2 * dx(p, d));
    norm2 += s.n[d] * s.n[d];
  }
  s.oriented = norm2 > 0;
  if (s.oriented) {
    const Real inv = 1.0 / math::sqrt(norm2);
    for (int d = 0; d < dim; ++d) s.n[d] *= inv;
  }
  return s;
}

}  // namespace pbxshock
