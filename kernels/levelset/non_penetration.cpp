// Kernel of the levelset non-penetration step.
#include "levelset/non_penetration.hpp"

namespace pbxshock {

void clip_overlapping_levelsets(const PatchShape& shape, const Pack5& phi) {
  const int count = int(phi.extent(1));
  if (count < 2) return;
  par_for("clip_overlapping_levelsets", interior_box(int(phi.extent(0)), shape), KOKKOS_LAMBDA(int p, int k, int j, int i) {
    int winner = 0;
    for (int c = 1; c < count; ++c)
      if (phi(p, c, k, j, i) > phi(p, winner, k, j, i)) winner = c;  // ties: the lowest index wins
    const Real top = phi(p, winner, k, j, i);
    if (!(top > 0)) return;
    for (int c = 0; c < count; ++c)
      if (c != winner && phi(p, c, k, j, i) > 0) phi(p, c, k, j, i) = -top;
  });
}

void subtract_earlier_levelsets(const PatchShape& shape, const Pack5& phi) {
  const int count = int(phi.extent(1));
  par_for("subtract_earlier_levelsets", interior_box(int(phi.extent(0)), shape), KOKKOS_LAMBDA(int p, int k, int j, int i) {
    // Top-down, so each component is cut by the earlier ones' levelsets as the deck gave them.
    for (int c = count - 1; c > 0; --c)
      for (int e = 0; e < c; ++e) phi(p, c, k, j, i) = math::fmin(phi(p, c, k, j, i), -phi(p, e, k, j, i));
  });
}

}  // namespace pbxshock
