// Deck interface of the mesh: dimensions, extent, base-level cells and patch size.
#include "mesh/mesh_parameters.hpp"

#include "core/error.hpp"

namespace pbxshock {

ListSpec mesh_parameters() {
  ListSpec s;
  s.name = "Mesh";
  s.doc = "The base-level Cartesian mesh, tiled by patches of equal size.";
  s.integer("dimensions", 2, "Number of space dimensions (1, 2 or 3; 2D runs are the default).", 1, 3);
  const char* axes[3] = {"x", "y", "z"};
  for (int d = 0; d < 3; ++d) {
    const std::string a = axes[d];
    s.integer("cells_" + a, d < 2 ? 64 : 1, "Base-level cells along " + a + " (ignored beyond `dimensions`).", 1, 1 << 20);
    s.integer("patch_cells_" + a, d < 2 ? 16 : 1, "Interior cells of a patch along " + a + "; must divide cells_" + a + ".", 1, 4096);
    s.real(a + "_min", 0, "m", "Lower domain bound along " + a + ".");
    s.real(a + "_max", 1, "m", "Upper domain bound along " + a + ".");
  }
  s.integer("max_level", 0, "Deepest refinement level (0: a uniform mesh; up to 3, four levels in all). Each level "
            "halves the cell size; where patches refine is set by the Refinement sublist (docs/refinement.md). "
            "Needs patch_cells even and at least 6 along each used axis.", 0, 3)
      .real("prolongation_smooth_range", 0.05, "", "Refined meshes: the coarse-fine ghost cells are prolonged from "
            "their coarse neighbours with limited slopes (no new extrema), except where a variable varies over the "
            "coarse stencil by at most this fraction of its magnitude: there the children are the central, "
            "unlimited ones, which keep smooth extrema second-order accurate (docs/refinement.md). A jump below "
            "the fraction (a weak shock) is then not limited either. 0: limited everywhere. A regrid's new cells "
            "are always limited.", 0, 0.5);
  return s;
}

MeshSpec read_mesh(const Teuchos::ParameterList& p) {
  MeshSpec m;
  m.dim = p.get<int>("dimensions");
  m.max_level = p.get<int>("max_level");
  m.prolongation_smooth_range = p.get<double>("prolongation_smooth_range");
  const char* axes[3] = {"x", "y", "z"};
  for (int d = 0; d < 3; ++d) {
    const std::string a = axes[d];
    m.lo[d] = p.get<double>(a + "_min");
    m.hi[d] = p.get<double>(a + "_max");
    if (d >= m.dim) {
      m.cells[d] = 1;
      m.patch_cells[d] = 1;
      continue;
    }
    m.cells[d] = p.get<int>("cells_" + a);
    m.patch_cells[d] = p.get<int>("patch_cells_" + a);
    if (!(m.hi[d] > m.lo[d]))
      throw InputError("Mesh/" + a + "_max: must exceed Mesh/" + a + "_min (given " + number_text(m.hi[d]) +
                       " <= " + number_text(m.lo[d]) + ")");
    if (m.cells[d] % m.patch_cells[d] != 0)
      throw InputError("Mesh/patch_cells_" + a + ": " + std::to_string(m.patch_cells[d]) + " does not divide Mesh/cells_" +
                       a + " = " + std::to_string(m.cells[d]));
    if (m.max_level > 0 && (m.patch_cells[d] % 2 != 0 || m.patch_cells[d] < 6))
      throw InputError("Mesh/patch_cells_" + a + ": " + std::to_string(m.patch_cells[d]) + " with Mesh/max_level " +
                       std::to_string(m.max_level) + "; a refined mesh needs an even number of cells per patch, at "
                       "least 6 (twice the ghost layers), so that a coarse patch's ghosts lie in one finer neighbour");
    if (m.patch_cells[d] < 3)
      throw InputError("Mesh/patch_cells_" + a + ": " + std::to_string(m.patch_cells[d]) +
                       " is too small; ENO3 needs patches of at least 3 cells in each used direction");
  }
  return m;
}

}  // namespace pbxshock
