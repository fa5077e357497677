// The reaction diagnostics of the time series (SPEC §3): F = integral of rho Y4 over the
// domain (kg/m per unit depth in 2D: the mass of final gaseous products) and the largest
// cell temperature.
#pragma once
#include "core/patch_shape.hpp"
#include "material/material.hpp"

namespace pbxshock {

struct ReactionTotals {
  Real final_gas_mass = 0;  // integral of rho Y4 dV (zero for an inert material)
  Real max_temperature = 0; // K
};

ReactionTotals reaction_totals(const MaterialModel& m, const PatchShape& shape, const Pack5& u, const RealView1& cell_volume);

}  // namespace pbxshock
