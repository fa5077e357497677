// Mesh construction: checks the patch tiling, builds the forest, its block partition and this
// rank's patch geometry.
#include "mesh/mesh.hpp"

#include "core/error.hpp"
#include "core/variables.hpp"
#include "mesh/halo_plan.hpp"
#include "mesh/weighted_partition.hpp"

namespace pbxshock {

namespace {
PatchShape make_shape(const MeshSpec& m) {
  PatchShape s;
  s.dim = m.dim;
  for (int d = 0; d < 3; ++d) {
    s.n[d] = d < m.dim ? m.patch_cells[d] : 1;
    s.ng[d] = d < m.dim ? (m.ghost_layers > 0 ? m.ghost_layers : eno3_ghosts) : 0;
  }
  return s;
}

std::array<long, 3> root_patches(const MeshSpec& m) {
  std::array<long, 3> r{1, 1, 1};
  for (int d = 0; d < m.dim; ++d) r[d] = m.cells[d] / m.patch_cells[d];
  return r;
}
}  // namespace

Mesh::Mesh(const MeshSpec& spec, const BoundaryConditions& bc, int rank, int nranks, const VarLayout& vars)
    : spec_(spec),
      bc_(bc),
      shape_(make_shape(spec)),
      tree_(spec.dim, root_patches(spec), {bc.periodic(0), bc.periodic(1), bc.periodic(2)}, 0),
      // Equal weights: the block partition floor(gid * nranks / patches) in Morton order.
      partition_(partition_by_weight(std::vector<double>(tree_.size(), 1.0), nranks)),
      rank_(rank) {
  for (int g = partition_[rank]; g < partition_[rank + 1]; ++g) local_gids_.push_back(g);
  // Decided from the replicated tree, so every rank throws together (an input error is
  // collective: a rank-local one would leave the others waiting at the next barrier).
  if (tree_.size() < nranks)
    throw InputError("Mesh: " + std::to_string(tree_.size()) + " patches for " + std::to_string(nranks) +
                     " ranks leave a rank without a patch; use fewer ranks or smaller patches");
  if (local_gids_.empty()) throw RunError("Mesh: the partition left rank " + std::to_string(rank) + " without a patch");
  dx_ = RealView2("patch_dx", local_gids_.size(), 3);
  volume_ = RealView1("patch_cell_volume", local_gids_.size());
  auto hdx = Kokkos::create_mirror_view(dx_);
  auto hvol = Kokkos::create_mirror_view(volume_);
  for (size_t lp = 0; lp < local_gids_.size(); ++lp) {
    const auto& loc = tree_.leaf(local_gids_[lp]);
    PatchGeometry g;
    double vol = 1;
    for (int d = 0; d < 3; ++d) {
      const long level_cells = tree_.patches_at_level(loc.level)[d] * shape_.n[d];
      g.dx[d] = (spec.hi[d] - spec.lo[d]) / double(level_cells);
      g.x0[d] = spec.lo[d] + loc.lx[d] * shape_.n[d] * g.dx[d];
      hdx(lp, d) = g.dx[d];
      if (d < spec.dim) vol *= g.dx[d];
    }
    hvol(lp) = vol;
    geometry_.push_back(g);
  }
  Kokkos::deep_copy(dx_, hdx);
  Kokkos::deep_copy(volume_, hvol);
  halo_ = build_halo_plan(tree_, partition_, shape_, bc, rank, vars);
}

long Mesh::global_cells() const { return long(tree_.size()) * shape_.interior_cells(); }

}  // namespace pbxshock
