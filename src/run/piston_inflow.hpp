// The state a piston side pushes into the domain: the Rankine-Hugoniot state of the shock the
// piston drives into the initial state next to that side (Boundary/piston_inflow).
#pragma once
#include "ic/initial_states.hpp"
#include "material/material.hpp"
#include "mesh/boundary.hpp"
#include "mesh/mesh.hpp"

namespace pbxshock {

// Sets bc.inflow_density and inflow_energy of every piston side from the initial state at
// the middle of that side. A piston no faster than the material there drives no shock: that
// side keeps the zero-gradient inflow. Throws InputError when the EOS has no such shocked state.
void set_piston_inflow_states(BoundaryConditions& bc, const MaterialModel& m, const InitialCondition& ic,
                              const MeshSpec& mesh);

}  // namespace pbxshock
