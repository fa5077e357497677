// Builds and runs the flux correction plan of one rank (FluxCorrectionPlan in mesh/mesh.hpp,
// kernels in amr/flux_correction.hpp): which of its coarse patches' face cells meet finer
// patches, where the fine fluxes come from (this rank's patches, or a message), and which of
// its fine faces other ranks' coarse patches need; and the exchange that runs it in every RK
// stage. Empty on a uniform mesh.
#pragma once
#include <vector>

#include "mesh/forest.hpp"
#include "mesh/mesh.hpp"

namespace pbxshock {

// partition: nranks + 1 offsets over the gids (mesh/weighted_partition.hpp). Every rank walks
// the same coarse patches in the same order, so senders and receivers agree on the layout of
// every message without talking.
FluxCorrectionPlan build_flux_correction_plan(const Forest& tree, const std::vector<int>& partition,
                                              const PatchShape& shape, int rank);

// The flux-correction lengths build_flux_correction_plan would give `rank` (MeshTableSizes'
// last two), without building it.
void count_flux_correction_tables(const Forest& tree, const std::vector<int>& partition, const PatchShape& shape, int rank,
                                  MeshTableSizes& sizes);

// Ships the fine face means this rank owes, then corrects its coarse cells' rates du
// (patch, var, k, j, i) at coarse-fine faces. faces: this rank's boundary face fluxes of the
// material, stored by the flux sweeps of the same stage. Collective over the ranks the plan
// names (point to point).
void correct_coarse_fine_fluxes(FluxCorrectionPlan& plan, const BoundaryFaces& faces, const TransportedVariables& tv,
                                const PatchShape& shape, const RealView2& dx, const Pack5& du);

}  // namespace pbxshock
