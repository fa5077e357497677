// The velocity that moves a material's levelset: that material's own velocity, real cells and
// ghost band alike (the ghost band carries the interface velocity u*, so the contour moves with
// it), written as (patch, direction, k, j, i) for levelset_advection_rate.
#pragma once
#include "core/patch_shape.hpp"

namespace pbxshock {

// velocity(p, d, ...) = u(p, momentum d, ...) / u(p, density, ...) for d < dim, in every
// patch's interior cells (the advection reads a cell's own velocity only).
void material_velocity(const PatchShape& shape, const Pack5& u, const Pack5& velocity);

}  // namespace pbxshock
