// Volume integrals of the conserved variables over this rank's interior cells
// (mass, momentum, total energy), for the time-series output and conservation tests.
#pragma once
#include <array>
#include "core/patch_shape.hpp"
#include "core/variables.hpp"

namespace pbxshock {

using ConservedTotals = std::array<Real, cons::count>;

// cell_volume is (patch): the product of the used directions' dx. With a levelset pack phi
// (patch, material, k, j, i), only the cells that belong to `material` count
// (output/composite_fields.hpp, cell_material): one material's totals among several.
ConservedTotals conserved_totals(const PatchShape& shape, const Pack5& u, const RealView1& cell_volume,
                                 const Pack5& phi = Pack5(), int material = -1);

}  // namespace pbxshock
