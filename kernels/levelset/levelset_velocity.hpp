// The velocity that moves a material's levelset: that material's own velocity, real cells and
// ghost band alike (the ghost band carries the interface velocity u*, so the contour moves with
// it), written as (patch, direction, k, j, i) for levelset_advection_rate; and the largest
// speed among the cells it moves, which bounds how far the zero contour travels.
#pragma once
#include "core/patch_shape.hpp"

namespace pbxshock {

// velocity(p, d, ...) = u(p, momentum d, ...) / u(p, density, ...) for d < dim, in every
// patch's interior cells (the advection reads a cell's own velocity only).
void material_velocity(const PatchShape& shape, const Pack5& u, const Pack5& velocity);

// The largest |velocity| over this rank's interior cells with |phi(component)| <= band (the
// cells levelset_advection_rate moves); 0 where there are none. The contour moves at most this
// fast: its normal speed is a component of a nearby cell's velocity.
Real max_band_speed(const PatchShape& shape, const Pack5& phi, int component, const Pack5& velocity, Real band);

}  // namespace pbxshock
