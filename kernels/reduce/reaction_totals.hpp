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

// With a levelset pack phi (patch, material, k, j, i), only the cells that belong to
// `material` count (output/composite_fields.hpp, cell_material).
ReactionTotals reaction_totals(const MaterialModel& m, const PatchShape& shape, const Pack5& u, const RealView1& cell_volume,
                               const Pack5& phi = Pack5(), int material = -1);

}  // namespace pbxshock
