// What the ghost-fluid kernels need of every material at once (DESIGN.md, "Several
// materials"): a small by-value array, indexed by material, of each one's flux model, its
// conserved pack and its far state (the admissible state held in its cells far outside it).
// One kernel can then evaluate both sides of an interface. Captured by value; small on purpose.
#pragma once
#include "flux/material_flux.hpp"

namespace pbxshock {

constexpr int max_materials = 4;
// The levelset pack has one component per material; below cons::count components the ghost
// fill treats it as scalar fields (no momentum flips at walls, no piston velocity).
static_assert(max_materials < cons::count, "a levelset pack must stay narrower than a material state");

struct GhostFluidMaterials {
  int count = 0;
  FluxModel model[max_materials];
  Pack5 u[max_materials];   // (patch, var, k, j, i), each in its own layout
  RealView2 far_state;      // (material, var)
};

}  // namespace pbxshock
