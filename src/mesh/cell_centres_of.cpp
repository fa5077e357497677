// Cell centres from the mesh's host geometry.
#include "mesh/cell_centres_of.hpp"

namespace pbxshock {

CellCentres cell_centres_of(const Mesh& mesh) {
  CellCentres c;
  for (int d = 0; d < 3; ++d) c.lo[d] = Real(mesh.spec().lo[d]);
  c.first_cell = RealView2("patch_first_cell", mesh.num_local(), 3);
  auto h = Kokkos::create_mirror_view(c.first_cell);
  for (int lp = 0; lp < mesh.num_local(); ++lp)
    for (int d = 0; d < 3; ++d) h(lp, d) = mesh.geometry(lp).first_cell[d];
  Kokkos::deep_copy(c.first_cell, h);
  c.dx = mesh.dx();
  return c;
}

}  // namespace pbxshock
