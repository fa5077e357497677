// Multilinear interpolation of a pack at a point a given offset (in cells) from a cell of one
// patch: the probe states of the ghost-fluid method. The stencil is clamped to the pack's
// cells, so a probe can never read outside it. Only the corners inside one material (its
// levelset >= 0) take part, their weights renormalised: a probe never reads a ghost value, so
// the extension of one material neither races with its own writes nor depends on the order in
// which materials are extended.
#pragma once
#include "core/patch_shape.hpp"

namespace pbxshock {

// The multilinear stencil of the point offset[0..2] cells (i, j, k) away from cell[0..2]: the
// lower corner `base` and the weights w along each direction, clamped to a pack of the given
// extent (i, j, k) so it can never reach outside; directions at or beyond dim have w = 0. The
// weights come from the offset alone, never from the cell's index within its patch, so the
// result is the same however the mesh is cut into patches.
KOKKOS_INLINE_FUNCTION void multilinear_stencil(const int* extent, int dim, const int* cell, const Real* offset,
                                                int* base, Real* w) {
  for (int d = 0; d < 3; ++d) {
    base[d] = cell[d];
    w[d] = 0;
    if (d >= dim) continue;
    const Real whole = math::floor(offset[d]);
    base[d] += int(whole);
    w[d] = offset[d] - whole;
    // Clamped to the pack (the caller's ghost layers make this a guard, not a case).
    if (base[d] < 0) {
      base[d] = 0;
      w[d] = 0;
    }
    if (base[d] > extent[d] - 2) {
      base[d] = extent[d] - 2;
      w[d] = 1;
    }
  }
}

// Corner c (0 to 2^dim - 1) of that stencil: its cell idx[0..2] and its weight.
KOKKOS_INLINE_FUNCTION Real stencil_corner(int c, int dim, const int* base, const Real* w, int* idx) {
  Real weight = 1;
  for (int d = 0; d < 3; ++d) idx[d] = base[d];
  for (int d = 0; d < dim; ++d) {
    const int up = (c >> d) & 1;
    idx[d] += up;
    weight *= up ? w[d] : 1 - w[d];
  }
  return weight;
}

// out[v - v0] for v in [v0, v0 + count) at the point offset[0..2] cells (i, j, k) away from
// cell[0..2] of patch p, from the corners where phi(p, inside, ...) >= 0 (every corner when
// inside < 0). Returns false (out zero) when no corner is inside.
KOKKOS_INLINE_FUNCTION bool interpolate_inside(const Pack5& u, const Pack5& phi, int inside, int p, int dim,
                                               const int* cell, const Real* offset, int v0, int count, Real* out) {
  int base[3], idx[3];
  Real w[3];
  const int extent[3] = {int(u.extent(4)), int(u.extent(3)), int(u.extent(2))};
  multilinear_stencil(extent, dim, cell, offset, base, w);
  for (int v = 0; v < count; ++v) out[v] = 0;
  Real total = 0;
  for (int c = 0; c < (1 << dim); ++c) {
    const Real weight = stencil_corner(c, dim, base, w, idx);
    if (weight == 0 || (inside >= 0 && !(phi(p, inside, idx[2], idx[1], idx[0]) >= 0))) continue;
    total += weight;
    for (int v = 0; v < count; ++v) out[v] += weight * u(p, v0 + v, idx[2], idx[1], idx[0]);
  }
  if (!(total > 0)) return false;
  for (int v = 0; v < count; ++v) out[v] /= total;
  return true;
}

}  // namespace pbxshock
