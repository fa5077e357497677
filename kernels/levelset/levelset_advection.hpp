// The levelset transport rate d(phi)/dt = -u . grad(phi) with upwind HJ-ENO3 derivatives, in a
// narrow band: cells with |phi| <= band (m) get the rate, the others 0, and their phi is held
// at +-band (clamp_outside_band). The cells held at +-band count as in the band (<=), so the
// band follows the contour: a held cell that the contour approaches takes the rate from its
// neighbours, and a cell far from it never brings a stale value.
#pragma once
#include "core/patch_shape.hpp"

namespace pbxshock {

// phi, dphi: (patch, component, k, j, i); velocity: (patch, direction, k, j, i), at least
// shape.dim directions. phi needs 3 filled ghost layers. Interior cells only.
void levelset_advection_rate(const PatchShape& shape, const RealView2& dx, const Pack5& phi, int component,
                             const Pack5& velocity, Real band, const Pack5& dphi);

// phi <- sign(phi) band where |phi| > band, interior cells only.
void clamp_outside_band(const PatchShape& shape, const Pack5& phi, int component, Real band);

}  // namespace pbxshock
