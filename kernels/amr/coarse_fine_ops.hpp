// The two operators between a coarse cell and its 2^dim children, for the coarse-fine ghost
// cells of a refined mesh (docs/refinement.md):
// - restriction: a coarse value is the mean of its children (their volumes are equal, so this
//   is the volume-weighted average, and it conserves mass, momentum and energy);
// - prolongation: a child's value is the coarse value plus the slope along each axis times
//   the child's offset (+-1/4 of a coarse cell), plus, unlimited, the cross term of each
//   plane of two axes times the product of the offsets (+-1/16). Its children average back to
//   the coarse value exactly in exact arithmetic, so prolongation is conservative by
//   construction. Central (slopes the mean of the one-sided differences, cross terms from the
//   diagonal neighbours) is exact for quadratic fields; levelsets, which must stay smooth,
//   use it. Limited (states) scales the central children's departures from the coarse value
//   by the largest factor in [0, 1] that keeps every child within the range of the coarse
//   cell and its face neighbours (Barth & Jespersen): no new extrema, and the central
//   accuracy wherever the field is monotone. The minmod slopes used before (no cross terms)
//   left each child second-order accurate, with an error alternating in sign from child to
//   child, and the isentropic vortex crossing into a finer region converged at order 1.2
//   (docs/refinement.md).
// Both read their inputs through an accessor `at(ox, oy, oz)`, the value of the coarse (or
// fine) cell at that offset, so the same code serves any view layout, on host and device.
// Prolongation asks for the cell, its face neighbours and its diagonal neighbours in each
// plane of two axes (offsets with two nonzero components), never for more.
#pragma once
#include "core/math.hpp"
#include "core/types.hpp"

namespace pbxshock {

// bit_flags: a pack of bits stored as reals (the ghost-fluid bond state): a child copies its
// parent, and a regrid's restriction ORs the children's bits (mesh/regrid.cpp), which a mean
// would turn into fractions.
enum class ProlongationSlope { limited, central, bit_flags };

// The value of child (cx, cy, cz) (each 0 or 1; 0 on axes beyond dim) of the coarse cell
// at(0, 0, 0), from that cell, its face neighbours at(+-1, 0, 0), ... and, for the cross
// terms, its diagonal neighbours at(+-1, +-1, 0), ...
// DIM a template parameter, so that the loops over axes, planes and children unroll (a
// runtime dim made the ghost prolongation pass 1.6 times dearer): prolonged_value dispatches.
template <int DIM, class CoarseAt>
KOKKOS_INLINE_FUNCTION Real prolonged_value_in(const CoarseAt& at, int cx, int cy, int cz, ProlongationSlope slope) {
  constexpr int dim = DIM;
  const Real centre = at(0, 0, 0);
  if (slope == ProlongationSlope::bit_flags) return centre;
  Real below[3] = {0, 0, 0}, above[3] = {0, 0, 0}, cross[3] = {0, 0, 0};
  Real lo = centre, hi = centre;  // the range of the cell and its face neighbours
  for (int d = 0; d < dim; ++d) {
    const int e[3] = {d == 0, d == 1, d == 2};
    const Real down = at(-e[0], -e[1], -e[2]), up = at(e[0], e[1], e[2]);
    below[d] = centre - down;
    above[d] = up - centre;
    lo = down < lo ? down : lo;
    lo = up < lo ? up : lo;
    hi = down > hi ? down : hi;
    hi = up > hi ? up : hi;
  }
  // Cross term of the plane of axes d1 < d2 (index d1 + d2 - 1): the mixed central
  // difference (u(+,+) - u(+,-) - u(-,+) + u(-,-)) / 4.
  for (int d1 = 0; d1 < dim; ++d1)
    for (int d2 = d1 + 1; d2 < dim; ++d2) {
      int pp[3] = {0, 0, 0}, pm[3] = {0, 0, 0};
      pp[d1] = pp[d2] = pm[d1] = 1;
      pm[d2] = -1;
      cross[d1 + d2 - 1] = Real(0.25) * (at(pp[0], pp[1], pp[2]) - at(pm[0], pm[1], pm[2]) -
                                         at(-pm[0], -pm[1], -pm[2]) + at(-pp[0], -pp[1], -pp[2]));
    }
  auto central_child = [&](int bx, int by, int bz) {
    const int b[3] = {bx, by, bz};
    Real value = centre;
    for (int d = 0; d < dim; ++d) value += (b[d] ? Real(0.125) : Real(-0.125)) * (below[d] + above[d]);
    for (int d1 = 0; d1 < dim; ++d1)
      for (int d2 = d1 + 1; d2 < dim; ++d2) value += (b[d1] == b[d2] ? Real(0.0625) : Real(-0.0625)) * cross[d1 + d2 - 1];
    return value;
  };
  if (slope == ProlongationSlope::central) return central_child(cx, cy, cz);
  // Limited: the central children's departures from the cell scaled by one factor, the
  // largest that keeps every child within [lo, hi] (Barth & Jespersen, AIAA 89-0366): the
  // same for every child, so they still average back to the cell.
  Real theta = 1;
  for (int c = 0; c < (1 << dim); ++c) {
    const Real departure = central_child(c & 1, (c >> 1) & 1, (c >> 2) & 1) - centre;
    // Plain comparisons, not math::fmin/fmax: their NaN handling made the pass 1.7 times dearer.
    const Real bound = departure > 0 && centre + departure > hi   ? (hi - centre) / departure
                       : departure < 0 && centre + departure < lo ? (lo - centre) / departure
                                                                  : Real(1);
    theta = bound < theta ? bound : theta;
  }
  return centre + theta * (central_child(cx, cy, cz) - centre);
}

template <class CoarseAt>
KOKKOS_INLINE_FUNCTION Real prolonged_value(const CoarseAt& at, int dim, int cx, int cy, int cz,
                                            ProlongationSlope slope) {
  if (dim == 1) return prolonged_value_in<1>(at, cx, cy, cz, slope);
  if (dim == 2) return prolonged_value_in<2>(at, cx, cy, cz, slope);
  return prolonged_value_in<3>(at, cx, cy, cz, slope);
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
