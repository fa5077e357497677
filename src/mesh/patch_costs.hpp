// The measured cost of each patch, the weight of the load balance after a regrid (issue 10):
// a patch costs its cells' steps plus its chemistry substeps (Strang-split RKF45, which can
// make a reacting patch many times dearer than a cold one), in units of one cell-step. The
// new leaves of a regrid inherit their costs from the old leaves they come from.
#pragma once
#include <vector>

#include "mesh/forest.hpp"

namespace pbxshock {

// One RKF45 substep of a cell, in cell-steps of the HMX solver: BM_HmxStep/0 runs 1.05e6
// cell-steps/s and a reacting BM_TarverRkf45/1000/1 half step (one substep per cell) 2.39e6
// cells/s, on 1 OpenMP thread (perf/RESULTS.md, "Materials"): 1.05 / 2.39 = 0.44.
constexpr double chemistry_substep_cost = 0.44;

// Cost per step of a patch of `cells` cells that took `substeps` chemistry substeps over
// `steps` steps (steps = 0: the cells alone).
double patch_cost(long cells, long substeps, long steps);

// The costs of the new leaves of an adapt() (forest.hpp), from the old leaves' costs by old
// gid: a kept leaf keeps its cost; a refined leaf's children each take their parent's (a
// child has as many cells as its parent, each standing for a quarter, in 2D, of a parent's
// cell, so it takes about the same substeps per cell); a coarsened leaf takes the mean of its
// 2^dim children's.
std::vector<double> adapted_costs(const std::vector<LeafSource>& sources, const std::vector<double>& old_costs, int dim);

}  // namespace pbxshock
