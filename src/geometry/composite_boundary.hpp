// The boundary of a composite shape as a list of segment and arc pieces: every primitive's
// boundary curve is cut where it meets another's, and a part is kept where the composite's
// inside test differs on its two sides. The distance to these pieces is then the exact
// distance to the composite's boundary, concave and convex corners alike.
#pragma once
#include <string>
#include <vector>

#include "geometry/shape_set.hpp"

namespace pbxshock {

// The parameters t in [0, 1] at which curve `a` meets curve `b` (crossing, touching, or the
// ends of an overlap), unsorted.
std::vector<Real> meeting_parameters(const Curve& a, const Curve& b);

// `scale` is a length of the problem (the domain's diagonal): the side test steps 1e-9 scale
// off each part, and parts shorter than 1e-12 scale are dropped.
std::vector<BoundaryPiece> composite_boundary(const ShapeProgram& shape, const std::vector<Curve>& curves, Real scale);

// Both for the shape `name` of `set`, for points in the box [lo, hi] (x, y).
struct ShapeLevelset {
  ShapeProgram program;
  std::vector<BoundaryPiece> pieces;
  Real signed_distance(Real x, Real y) const;  // > 0 inside
};
ShapeLevelset shape_levelset(const ShapeSet& set, const std::string& name, const Real lo[2], const Real hi[2]);

}  // namespace pbxshock
