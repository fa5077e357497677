// What the ghost-fluid kernels need of every material at once (DESIGN.md, "Several
// materials"): a small by-value array, indexed by material, of each one's flux model, its
// conserved pack and its far state (the admissible state held in its cells far outside it).
// One kernel can then evaluate both sides of an interface. Captured by value; small on purpose.
#pragma once
#include "flux/material_flux.hpp"

namespace pbxshock {

constexpr int max_materials = 4;

struct GhostFluidMaterials {
  int count = 0;
  FluxModel model[max_materials];
  Pack5 u[max_materials];   // (patch, var, k, j, i), each in its own layout
  RealView2 far_state;      // (material, var)
};

}  // namespace pbxshock
