// Patch corners from the mesh's host geometry.
#include "mesh/patch_corners.hpp"

namespace pbxshock {

RealView2 patch_corners(const Mesh& mesh) {
  RealView2 x0("patch_x0", mesh.num_local(), 3);
  auto h = Kokkos::create_mirror(x0);
  for (int lp = 0; lp < mesh.num_local(); ++lp)
    for (int d = 0; d < 3; ++d) h(lp, d) = mesh.geometry(lp).x0[d];
  Kokkos::deep_copy(x0, h);
  return x0;
}

}  // namespace pbxshock
