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

}  // namespace pbxshock
