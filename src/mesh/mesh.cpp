// Mesh construction: checks the patch tiling, builds the forest, its block partition and this
// rank's patch geometry and halo plan; rebuilds the last two for a new partition.
#include "mesh/mesh.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "core/error.hpp"
#include "core/variables.hpp"
#include "mesh/flux_correction_plan.hpp"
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

ReplicatedForest root_forest(const MeshSpec& spec, const BoundaryConditions& bc) {
  return ReplicatedForest(spec.dim, root_patches(spec), {bc.periodic(0), bc.periodic(1), bc.periodic(2)}, spec.max_level);
}

double Mesh::finest_spacing(int d) const {
  return (spec_.hi[d] - spec_.lo[d]) / (double(spec_.cells[d]) * double(1L << tree_.max_level()));
}

double Mesh::finest_spacing() const {
  double h = 1e300;
  for (int d = 0; d < spec_.dim; ++d) h = std::min(h, finest_spacing(d));
  return h;
}

Mesh::Mesh(const MeshSpec& spec, const BoundaryConditions& bc, int rank, int nranks, const VarLayout& vars)
    : Mesh(spec, bc, rank, nranks, vars, root_forest(spec, bc)) {}

Mesh::Mesh(const MeshSpec& spec, const BoundaryConditions& bc, int rank, int nranks, const VarLayout& vars,
           ReplicatedForest tree, const std::vector<int>& partition)
    : spec_(spec),
      bc_(bc),
      shape_(make_shape(spec)),
      tree_(std::move(tree)),
      // Equal weights: the block partition floor(gid * nranks / patches) in Morton order.
      partition_(partition.empty() ? partition_by_weight(std::vector<double>(tree_.size(), 1.0), nranks) : partition),
      rank_(rank),
      vars_(vars) {
  if (int(partition_.size()) != nranks + 1 || partition_.front() != 0 || partition_.back() != tree_.size() ||
      !std::is_sorted(partition_.begin(), partition_.end()))
    throw std::logic_error("Mesh: not a partition of the forest's patches over its ranks");
  if (tree_.dim() != spec.dim || tree_.patches_at_level(0) != root_patches(spec))
    throw std::logic_error("Mesh: the forest's root grid is not the spec's");
  // A ghost band reaches ng cells of its own level; across a coarse-fine face those must lie
  // in the finer neighbour itself (n/2 cells of the coarse level), or the ghost map would
  // need leaves two levels apart.
  if (tree_.max_level() > 0)
    for (int d = 0; d < spec.dim; ++d)
      if (shape_.n[d] % 2 != 0 || shape_.n[d] < 2 * shape_.ng[d])
        throw InputError("Mesh: refinement needs an even number of cells per patch along each axis, at least twice its " +
                         std::to_string(shape_.ng[d]) + " ghost layers; the patches have " + std::to_string(shape_.n[d]) +
                         " along axis " + std::to_string(d));
  // Decided from the replicated tree, so every rank throws together (an input error is
  // collective: a rank-local one would leave the others waiting at the next barrier).
  if (partition.empty() && tree_.size() < nranks)
    throw InputError("Mesh: " + std::to_string(tree_.size()) + " patches for " + std::to_string(nranks) +
                     " ranks leave a rank without a patch; use fewer ranks or smaller patches");
  build_local_patches();
}

void Mesh::repartition(const std::vector<int>& partition) {
  if (partition.size() != partition_.size() || partition.front() != 0 || partition.back() != tree_.size())
    throw std::logic_error("Mesh::repartition: not a partition of this mesh's patches over its ranks");
  partition_ = partition;
  build_local_patches();
}

MeshTableSizes Mesh::table_sizes() const {
  MeshTableSizes t;
  t.ghost_entries = long(halo_.map.entries.extent(0));
  t.prolongations = long(halo_.map.prolongations.extent(0));
  t.prolongation_groups = long(halo_.map.prolongation_groups.extent(0));
  t.coarse_cells = vars_.nvar > 0 ? long(halo_.map.coarse_buffer.extent(0)) / vars_.nvar : 0;
  t.flux_entries = long(flux_correction_.map.entries.extent(0));
  t.flux_sends = long(flux_correction_.send_entries.extent(0));
  return t;
}

void Mesh::build_local_patches() {
  local_gids_.clear();
  geometry_.clear();
  for (int g = partition_[rank_]; g < partition_[rank_ + 1]; ++g) local_gids_.push_back(g);
  // A weighted partition may leave a rank empty (one patch dearer than a rank's share):
  // its views then have no patches, and its kernels no work.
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
      g.dx[d] = (spec_.hi[d] - spec_.lo[d]) / double(level_cells);
      g.lo[d] = spec_.lo[d];
      g.first_cell[d] = double(long(loc.lx[d]) * shape_.n[d]);
      g.x0[d] = g.lo[d] + g.first_cell[d] * g.dx[d];  // for outputs; centres: PatchGeometry::centre
      hdx(lp, d) = g.dx[d];
      if (d < spec_.dim) vol *= g.dx[d];
    }
    hvol(lp) = vol;
    geometry_.push_back(g);
  }
  Kokkos::deep_copy(dx_, hdx);
  Kokkos::deep_copy(volume_, hvol);
  halo_ = build_halo_plan(tree_, partition_, shape_, bc_, rank_, vars_);
  halo_.map.prolongation_smooth_range = Real(spec_.prolongation_smooth_range);
  flux_correction_ = build_flux_correction_plan(tree_, partition_, shape_, rank_);
}

long Mesh::global_cells() const { return long(tree_.size()) * shape_.interior_cells(); }

}  // namespace pbxshock
