// Deck interface of the geometry: the `Geometry` list of named shapes (primitives and their
// unions, intersections and differences) from which materials' initial levelsets are built.
#pragma once
#include <Teuchos_ParameterList.hpp>

#include "geometry/shape_set.hpp"
#include "input/param_spec.hpp"

namespace pbxshock {

ListSpec geometry_parameters();
// The validated `Geometry` list as a checked set of shapes (InputError naming the shape and
// parameter otherwise).
ShapeSet read_geometry(const Teuchos::ParameterList& geometry);

}  // namespace pbxshock
