// Which material a cell belongs to among several (issue 9): the one whose levelset is largest
// and non-negative there, the first such on a tie; void (-1) where every levelset is
// negative. Outputs, totals and the history all use this one rule.
#pragma once
#include "core/types.hpp"

namespace pbxshock {

// phi: (patch, material, k, j, i); count: how many materials.
KOKKOS_INLINE_FUNCTION int cell_material(const Pack5& phi, int count, int p, int k, int j, int i) {
  int owner = -1;
  Real best = 0;
  for (int m = 0; m < count; ++m) {
    const Real v = phi(p, m, k, j, i);
    if (v >= best && (owner < 0 || v > best)) { owner = m; best = v; }
  }
  return owner;
}

}  // namespace pbxshock
