// Launcher of the free-surface pass over the ghost map (free_surface.hpp): after the ghost
// fill has copied the boundary cells, the ghosts of every `free_surface` side are released
// to zero traction. A separate pass because it needs the material's EOS, which the ghost fill
// (one kernel for every material's pack) does not know.
#pragma once
#include "flux/material_flux.hpp"
#include "ghost/ghost_map.hpp"

namespace pbxshock {

// layers: the layers the fill before it reached (a release is applied once to a fresh copy).
void apply_free_surface_ghosts(const GhostMap& map, const FluxModel& material, const Pack5& u,
                               GhostLayers layers = GhostLayers::all);

}  // namespace pbxshock
