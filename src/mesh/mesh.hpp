// The mesh of one rank: the replicated forest of patches (on the root level unless given), its
// partition over ranks, the patch shape, this rank's patches with their geometry (mirrored to
// small device views), and the halo plan that fills ghosts.
#pragma once
#include <array>
#include <vector>

#include "core/patch_shape.hpp"
#include "core/var_layout.hpp"
#include "amr/flux_correction.hpp"
#include "ghost/ghost_map.hpp"
#include "mesh/boundary.hpp"
#include "mesh/replicated_forest.hpp"

namespace pbxshock {

struct MeshSpec {
  int dim = 2;
  std::array<long, 3> cells{64, 64, 1};      // base-level cells per direction
  std::array<int, 3> patch_cells{16, 16, 1};
  std::array<double, 3> lo{0, 0, 0}, hi{1, 1, 1};  // m
  // Ghost layers per patch side; 0 gives ENO3's 3. The ghost-fluid method needs more: its
  // probes read up to 6 cells from the ghost cell they fill (gfm/ghost_fluid_extension.hpp).
  int ghost_layers = 0;
  // The deepest level a patch may be refined to (0: a uniform mesh); Mesh/max_level.
  int max_level = 0;
  // Coarse-fine ghost cells keep their central (unlimited) children where a variable's coarse
  // stencil spans at most this fraction of its magnitude; Mesh/prolongation_smooth_range
  // (amr/coarse_fine_ops.hpp).
  double prolongation_smooth_range = 0.05;
};

// Messages to and from one other rank.
struct HaloPeer {
  int rank;
  long offset;  // first entry in the send (or receive) list
  long count;   // entries
};

struct HaloPlan {
  GhostMap map;
  IntView2 send_entries;  // (n, 3): local patch, flat cell, restrict (pack_halo_sends)
  RealView1 send_buffer;
  std::vector<HaloPeer> sends, recvs;
};

// Where this rank's coarse patches meet finer ones, and what it owes other ranks' coarse
// patches (mesh/flux_correction_plan.hpp). Empty on a uniform mesh.
struct FluxCorrectionPlan {
  FluxCorrectionMap map;
  IntView2 send_entries;  // (n, flux_send_col::count), in the order the peers receive them
  RealView1 send_buffer;  // sized by the exchange, for the material at hand
  std::vector<HaloPeer> sends, recvs;
  long recv_slots = 0;
  // Whether this rank takes part: it corrects a coarse patch, or sends fine faces to one.
  // The flux sweeps must then store its patches' boundary faces.
  bool has_work() const { return map.size() > 0 || send_entries.extent(0) > 0; }
};

// The lengths of a rank's halo and flux-correction tables, which on a refined mesh depend on
// the tree's shape, not only on the patch count: ghost-map entries (copied ghost cells and
// coarse-buffer cells), prolonged ghost cells and their groups (ghost_map.hpp), coarse-buffer
// cells, flux-correction entries and sends. The memory estimate sizes a refined mesh's views by
// them (run/memory_estimate.hpp).
struct MeshTableSizes {
  long ghost_entries = 0, prolongations = 0, prolongation_groups = 0, coarse_cells = 0;
  long flux_entries = 0, flux_sends = 0;
  bool flux_work() const { return flux_entries > 0 || flux_sends > 0; }
};

// The forest of spec's root patches, all of them leaves, that may refine to spec.max_level,
// with the boundaries' periodic directions.
ReplicatedForest root_forest(const MeshSpec& spec, const BoundaryConditions& bc);

class Mesh {
 public:
  // vars: the layout of the state the halo exchange moves (its size and its stress components).
  // Every patch on the root level, in root_forest(spec, bc).
  Mesh(const MeshSpec& spec, const BoundaryConditions& bc, int rank, int nranks, const VarLayout& vars = VarLayout());
  // On a given forest, whose root grid must be the spec's (spec.cells / spec.patch_cells) and
  // whose periodic directions the boundaries'; its leaves may lie on several levels, each
  // finer one with half the cell size (the ghost map then restricts and prolongs).
  // partition, when given (nranks + 1 offsets over the gids, the same on every rank): the
  // owners of the patches; a rank may own none. Else the block partition.
  Mesh(const MeshSpec& spec, const BoundaryConditions& bc, int rank, int nranks, const VarLayout& vars,
       ReplicatedForest tree, const std::vector<int>& partition = {});

  // Hands the patches out anew (nranks + 1 offsets over the gids, mesh/weighted_partition.hpp,
  // the same on every rank): this rank's patch list, geometry and halo plan are rebuilt. The
  // patch data must move with it (mesh/pack_redistribution.hpp does both).
  void repartition(const std::vector<int>& partition);

  const MeshSpec& spec() const { return spec_; }
  const PatchShape& shape() const { return shape_; }
  const Forest& tree() const { return tree_; }
  // The tree itself, to build a mesh on an adapted copy of it (mesh/regrid.hpp).
  const ReplicatedForest& replicated_tree() const { return tree_; }
  // The layout of the state the halo plan was built for.
  const VarLayout& vars() const { return vars_; }
  // nranks + 1 offsets: rank r owns gids [partition()[r], partition()[r + 1]).
  const std::vector<int>& partition() const { return partition_; }
  // The lengths of this rank's tables as built.
  MeshTableSizes table_sizes() const;
  int rank() const { return rank_; }
  int num_local() const { return int(local_gids_.size()); }
  const std::vector<int>& local_gids() const { return local_gids_; }
  long global_cells() const;
  // The smallest cell size the tree allows (its max_level), over the directions in use: the
  // spacing of a uniform mesh; on a refined one, that of the finest level, where the
  // interfaces lie (solver/ghost_fluid_solver.hpp).
  double finest_spacing() const;
  // The finest level's cell size along direction d (a piston face may be refined to it).
  double finest_spacing(int d) const;
  // Host-side geometry of local patch lp.
  const PatchGeometry& geometry(int lp) const { return geometry_[lp]; }
  RealView2 dx() const { return dx_; }              // (local patch, dir) on the device
  RealView1 cell_volume() const { return volume_; } // (local patch)
  HaloPlan& halo() { return halo_; }
  FluxCorrectionPlan& flux_correction() { return flux_correction_; }
  const BoundaryConditions& boundaries() const { return bc_; }

 private:
  MeshSpec spec_;
  BoundaryConditions bc_;
  PatchShape shape_;
  ReplicatedForest tree_;
  std::vector<int> partition_;
  int rank_;
  std::vector<int> local_gids_;
  std::vector<PatchGeometry> geometry_;
  RealView2 dx_;
  RealView1 volume_;
  VarLayout vars_;
  HaloPlan halo_;
  FluxCorrectionPlan flux_correction_;

  // This rank's patch list, geometry and halo plan, from tree_ and partition_.
  void build_local_patches();
};

}  // namespace pbxshock
