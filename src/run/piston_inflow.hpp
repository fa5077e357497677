// The state a piston side pushes into the domain: the Rankine-Hugoniot state of the shock the
// piston drives into the initial state next to that side (Boundary/piston_inflow).
#pragma once
#include <array>
#include <vector>

#include "geometry/shape_set.hpp"
#include "ic/initial_states.hpp"
#include "material/material.hpp"
#include "mesh/boundary.hpp"
#include "mesh/mesh.hpp"

namespace pbxshock {

// Sets bc.inflow_density and inflow_energy of every piston side from the initial state at
// the middle of that side. A piston no faster than the material there drives no shock: that
// side keeps the zero-gradient inflow. Throws InputError when the EOS has no such shocked state.
// only_side >= 0: that side alone.
void set_piston_inflow_states(BoundaryConditions& bc, const MaterialModel& m, const InitialCondition& ic,
                              const MeshSpec& mesh, int only_side = -1);

struct MaterialSetup;
// Several materials: each piston side takes the inflow state of the material whose region
// holds the middle of that side (the first listed where regions overlap); returns that
// material's index per side (-1: not a piston side). The other materials' packs take zero
// gradient there (MultiMaterialRun). A piston side in void is refused (InputError).
std::array<int, 6> set_piston_inflow_states(BoundaryConditions& bc, const std::vector<MaterialSetup>& materials,
                                            const ShapeSet& geometry, const MeshSpec& mesh);

}  // namespace pbxshock
