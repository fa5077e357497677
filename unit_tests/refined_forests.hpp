// Refined forests for the tests of a mesh on several levels (mesh/box_refinement.hpp): boxes
// are fractions of the domain, round r refining the leaves of level r whose lower corner lies
// in its box.
#pragma once
#include <array>
#include <vector>

#include "mesh/box_refinement.hpp"

namespace testing_helpers {

using pbxshock::RefineBox;

inline pbxshock::ReplicatedForest refined_forest(int dim, std::array<long, 3> roots, const std::vector<RefineBox>& rounds,
                                                 std::array<bool, 3> periodic = {false, false, false}, int max_level = 2) {
  return pbxshock::forest_refined_in_boxes(dim, roots, rounds, periodic, max_level);
}

// On root^dim root patches, two rounds of cubes: [lo, hi)^dim, then [lo2, hi2)^dim one level
// further.
inline pbxshock::ReplicatedForest refined_forest(int dim, long root, double lo, double hi, double lo2, double hi2,
                                                 std::array<bool, 3> periodic = {false, false, false}) {
  const RefineBox first{{lo, lo, lo}, {hi, hi, hi}}, second{{lo2, lo2, lo2}, {hi2, hi2, hi2}};
  return refined_forest(dim, {root, dim > 1 ? root : 1, dim > 2 ? root : 1}, {first, second}, periodic);
}

}  // namespace testing_helpers
