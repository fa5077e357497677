// Launcher for the conservative finite-difference flux divergence in one direction:
// ENO3 reconstruction of local Lax-Friedrichs split fluxes (Shu & Osher, JCP 83 (1989)),
// applied component-wise.
#pragma once
#include "core/patch_shape.hpp"
#include "material/material.hpp"

namespace pbxshock {

// Scheme constants chosen in the deck (Numerics).
struct SchemeParams {
  Real eno3_bias = 1.0;  // see recon/eno3.hpp
};

// du = -(F_{i+1/2} - F_{i-1/2}) / dx_DIR over the interior, added to du when `accumulate`,
// else assigned. u must have its ghosts filled. dx is (patch, dir).
template <int DIR>
void add_flux_divergence(const MaterialModel& mat, const SchemeParams& scheme, const PatchShape& shape, const Pack5& u,
                         const RealView2& dx, const Pack5& du, bool accumulate);

}  // namespace pbxshock
