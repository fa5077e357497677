// The two operators between a coarse cell and its 2^dim children, for the coarse-fine ghost
// cells of a refined mesh (docs/refinement.md):
// - restriction: a coarse value is the mean of its children (their volumes are equal, so this
//   is the volume-weighted average, and it conserves mass, momentum and energy);
// - prolongation: a child's value is the coarse value plus the slope along each axis times
//   the child's offset (+-1/4 of a coarse cell). Its children average back to the coarse value
//   exactly in exact arithmetic, so prolongation is conservative by construction. The slope is
//   minmod-limited (no new extrema) or central (exact for linear fields; levelsets, which must
//   stay smooth, use it).
// Both read their inputs through an accessor `at(ox, oy, oz)`, the value of the coarse (or
// fine) cell at that offset, so the same code serves any view layout, on host and device.
#pragma once
#include "core/math.hpp"
#include "core/types.hpp"

namespace pbxshock {

KOKKOS_INLINE_FUNCTION Real minmod(Real a, Real b) {
  if (a * b <= 0) return 0;
  return math::fabs(a) < math::fabs(b) ? a : b;
}

enum class ProlongationSlope { minmod, central };

// The value of child (cx, cy, cz) (each 0 or 1; 0 on axes beyond dim) of the coarse cell
// at(0, 0, 0), from that cell and its face neighbours at(+-1, 0, 0), ...
template <class CoarseAt>
KOKKOS_INLINE_FUNCTION Real prolonged_value(const CoarseAt& at, int dim, int cx, int cy, int cz,
                                            ProlongationSlope slope) {
  const Real centre = at(0, 0, 0);
  const int child[3] = {cx, cy, cz};
  Real value = centre;
  for (int d = 0; d < dim; ++d) {
    const int e[3] = {d == 0, d == 1, d == 2};
    const Real below = centre - at(-e[0], -e[1], -e[2]);
    const Real above = at(e[0], e[1], e[2]) - centre;
    const Real s = slope == ProlongationSlope::minmod ? minmod(below, above) : Real(0.5) * (below + above);
    value += (child[d] ? Real(0.25) : Real(-0.25)) * s;
  }
  return value;
}

// The mean of the 2^dim fine cells at(i, j, k), i, j, k in {0, 1} (0 beyond dim).
template <class FineAt>
KOKKOS_INLINE_FUNCTION Real restricted_value(const FineAt& at, int dim) {
  Real sum = 0;
  const int nk = dim >= 3 ? 2 : 1, nj = dim >= 2 ? 2 : 1;
  for (int k = 0; k < nk; ++k)
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i < 2; ++i) sum += at(i, j, k);
  return sum / Real(2 * nj * nk);
}

}  // namespace pbxshock
