// Volume integrals of the conserved variables over this rank's interior cells
// (mass, momentum, total energy), for the time-series output and conservation tests.
#pragma once
#include <array>
#include "core/patch_shape.hpp"
#include "core/variables.hpp"

namespace pbxshock {

using ConservedTotals = std::array<Real, cons::count>;

// cell_volume is (patch): the product of the used directions' dx.
ConservedTotals conserved_totals(const PatchShape& shape, const Pack5& u, const RealView1& cell_volume);

}  // namespace pbxshock
