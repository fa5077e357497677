// Launcher of the free-surface pass over the ghost map (free_surface.hpp): after the ghost
// fill has copied the boundary cells, the ghosts of every `free_surface` side are released
// to zero traction. A separate pass because it needs the material's EOS, which the ghost fill
// (one kernel for every material's pack) does not know.
#pragma once
#include "flux/material_flux.hpp"
#include "ghost/ghost_map.hpp"

namespace pbxshock {

void apply_free_surface_ghosts(const GhostMap& map, const FluxModel& material, const Pack5& u);

}  // namespace pbxshock
