// Patch costs for the load balance after a regrid.
#include "mesh/patch_costs.hpp"

namespace pbxshock {

double patch_cost(long cells, long substeps, long steps) {
  return double(cells) + (steps > 0 ? chemistry_substep_cost * double(substeps) / double(steps) : 0.0);
}

std::vector<double> adapted_costs(const std::vector<LeafSource>& sources, const std::vector<double>& old_costs, int dim) {
  const int children = 1 << dim;
  std::vector<double> costs;
  costs.reserve(sources.size());
  for (const LeafSource& s : sources) {
    if (s.origin != LeafOrigin::coarsened) {
      costs.push_back(old_costs[s.old_gid]);
      continue;
    }
    double sum = 0;
    for (int c = 0; c < children; ++c) sum += old_costs[s.old_gid + c];
    costs.push_back(sum / children);
  }
  return costs;
}

}  // namespace pbxshock
