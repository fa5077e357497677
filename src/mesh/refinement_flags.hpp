// From refinement scores to regrid flags: which patches refine, stay or coarsen, decided the
// same way on every rank from the replicated tree. A patch that scores above 1 (its cells
// exceed a threshold: amr/refinement_indicator.hpp) or touches the static box is "hot"; a hot
// patch and every patch that touches it (faces, edges, corners: a buffer of one patch, so that
// a front cannot leave the fine region between two regrids; or, with Refinement/buffer_cells,
// only the touching patches its hot cells come within that many cells of) refine one level
// unless already on the deepest. A patch that no hot one touches coarsens when it scores below
// coarsen_fraction; the forest coarsens a family only when all its children agree, and keeps
// 2:1 balance.
#pragma once
#include <vector>

#include "mesh/mesh.hpp"
#include "mesh/refinement_parameters.hpp"

namespace pbxshock {

// Collective. scores: one per local patch of `mesh`. Returns the flag of every patch, by gid
// (+1 refine, 0 keep, -1 coarsen), the same on every rank; regrid() (mesh/regrid.hpp) takes
// each rank's own. With spec.buffer_cells > 0 the buffer is measured in cells instead of whole
// patches: a patch touching a hot one refines only if the hot cells come within buffer_cells
// (of the hot patch's level) of it. hot_cells then holds, per local patch, the 6 bounds of
// refinement_scores_and_hot_cells (amr/refinement_indicator.hpp); it is not read otherwise.
std::vector<int> refinement_flags(const Mesh& mesh, const std::vector<double>& scores, const RefinementSpec& spec,
                                  const std::vector<int>& hot_cells = {});

// Collective: per_patch values per local patch of every rank, as one list by gid, on every rank.
std::vector<double> gather_by_gid(const Mesh& mesh, const std::vector<double>& local, int per_patch = 1);

}  // namespace pbxshock
