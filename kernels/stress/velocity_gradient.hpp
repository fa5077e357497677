// The velocity gradient L_ab = du_a/dx_b at a cell centre by second-order central differences,
// in the directions the mesh uses (zero in the others). Read from the conserved state, so the
// neighbours must be filled (ghosts included).
#pragma once
#include "core/types.hpp"
#include "core/variables.hpp"

namespace pbxshock {

KOKKOS_INLINE_FUNCTION Real cell_velocity(const Pack5& u, int p, int a, int k, int j, int i) {
  return u(p, cons::momentum(a), k, j, i) / u(p, cons::density, k, j, i);
}

KOKKOS_INLINE_FUNCTION void velocity_gradient(const Pack5& u, int p, int k, int j, int i, int dim, const Real* dx,
                                              Real L[3][3]) {
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) L[a][b] = 0;
  for (int b = 0; b < dim; ++b) {
    const int di = b == 0, dj = b == 1, dk = b == 2;
    const Real inv = 0.5 / dx[b];
    // One division per neighbour, not per component (divisions were most of this kernel).
    const Real inv_rho_plus = 1.0 / u(p, cons::density, k + dk, j + dj, i + di);
    const Real inv_rho_minus = 1.0 / u(p, cons::density, k - dk, j - dj, i - di);
    for (int a = 0; a < dim; ++a)
      L[a][b] = (u(p, cons::momentum(a), k + dk, j + dj, i + di) * inv_rho_plus -
                 u(p, cons::momentum(a), k - dk, j - dj, i - di) * inv_rho_minus) * inv;
  }
}

}  // namespace pbxshock
