// A forest refined in static boxes: round r refines, one level further, the leaves of level r
// whose lower corner lies in box r (2:1 balance refines around them). Boxes are given as
// fractions of the domain along each axis. The static-region criterion of a regrid and the
// tests and benchmarks of refined meshes build their trees with it.
#pragma once
#include <array>
#include <vector>

#include "mesh/replicated_forest.hpp"

namespace pbxshock {

struct RefineBox {
  std::array<double, 3> lo{0, 0, 0}, hi{1, 1, 1};  // [lo, hi) per axis, fractions of the domain
};

// roots: root patches per axis (1 beyond dim).
ReplicatedForest forest_refined_in_boxes(int dim, std::array<long, 3> roots, const std::vector<RefineBox>& rounds,
                                         std::array<bool, 3> periodic, int max_level);

}  // namespace pbxshock
