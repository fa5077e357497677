// Builds the halo plan (ghost map plus MPI send/receive lists) and runs the exchange.
#pragma once
#include "mesh/mesh.hpp"

namespace pbxshock {

// partition: nranks + 1 offsets over the gids (mesh/weighted_partition.hpp).
HaloPlan build_halo_plan(const Forest& tree, const std::vector<int>& partition, const PatchShape& shape,
                         const BoundaryConditions& bc, int rank, const VarLayout& vars);

// The ghost-map lengths build_halo_plan would give `rank` (MeshTableSizes' first three), without
// building it: a regrid's memory check sizes the new mesh by them.
void count_halo_tables(const Forest& tree, const std::vector<int>& partition, const PatchShape& shape,
                       const BoundaryConditions& bc, int rank, MeshTableSizes& sizes);

// Fills all ghost cells of `u`: packs and exchanges off-rank cells over MPI, then runs the
// one ghost-fill kernel for on-rank copies, received cells and physical boundaries.
void exchange_halos(HaloPlan& plan, const Pack5& u, GhostLayers layers = GhostLayers::all);
// The same for a pack in its own layout `vars` (one material among several): its stress
// components are the ones a wall flips. The plan's buffers must hold vars.nvar values per cell.
// only_patches, when given (per local patch, nonzero to fill): the ghost cells of the other
// patches are left as they are (a material's far patches, which no update reads); every rank
// still sends all it owes. layers: GhostLayers::stencil fills only the layers a stage's
// kernels read (the messages still carry every layer). deep_patches, when given: the layers
// beyond those only on its patches (fill_ghosts, ghost/ghost_map.hpp).
void exchange_halos(HaloPlan& plan, const Pack5& u, const VarLayout& vars, const IntView1& only_patches = IntView1(),
                    GhostLayers layers = GhostLayers::all, const IntView1& deep_patches = IntView1());
// The same for a pack of bit flags (fewer variables than a state: the ghost-fluid bond state):
// copied at walls and pistons, and across a coarse-fine face restricted by OR and prolonged by
// copying the parent, so that every ghost holds whole bits.
void exchange_bit_flags(HaloPlan& plan, const Pack5& u);

}  // namespace pbxshock
