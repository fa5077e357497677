// Refinement in static boxes, one round per level (mesh/box_refinement.hpp).
#include "mesh/box_refinement.hpp"

namespace pbxshock {

ReplicatedForest forest_refined_in_boxes(int dim, std::array<long, 3> roots, const std::vector<RefineBox>& rounds,
                                         std::array<bool, 3> periodic, int max_level) {
  ReplicatedForest tree(dim, roots, periodic, max_level);
  for (int round = 0; round < int(rounds.size()) && round < max_level; ++round) {
    std::vector<int> flags(tree.size(), 0);
    for (int g = 0; g < tree.size(); ++g) {
      const LogicalLocation& loc = tree.leaf(g);
      bool inside = loc.level == round;
      for (int d = 0; d < dim; ++d) {
        const double corner = double(loc.lx[d]) / double(roots[d] << loc.level);
        inside = inside && corner >= rounds[round].lo[d] && corner < rounds[round].hi[d];
      }
      flags[g] = inside ? 1 : 0;
    }
    tree.adapt(flags);
  }
  return tree;
}

}  // namespace pbxshock
