// Deck interface of the physical boundary conditions (the Boundary sublist).
#pragma once
#include <Teuchos_ParameterList.hpp>

#include "input/param_spec.hpp"
#include "mesh/boundary.hpp"

namespace pbxshock {

ListSpec boundary_parameters();
// `dim` is the mesh's: unused directions get outflow, periodicity is checked per used one.
BoundaryConditions read_boundaries(const Teuchos::ParameterList& p, int dim);

}  // namespace pbxshock
