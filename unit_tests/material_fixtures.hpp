// Material models and a one-patch mesh built in code, for tests that call kernels directly.
#pragma once
#include <memory>

#include "material/material.hpp"
#include "mesh/mesh.hpp"
#include "solver/hmx_thermal_table.hpp"

namespace testing_helpers {

// HMX (SPEC §2.1): Birch-Murnaghan EOS, c_p table, elastic-plastic (G 10 GPa, sigma_Y 260 MPa).
inline pbxshock::MaterialModel hmx_elastic_plastic() {
  using namespace pbxshock;
  MaterialModel m;
  m.eos.kind = EosKind::birch_murnaghan;
  m.thermal = hmx_thermal_table();
  m.strength.kind = StrengthKind::elastic_plastic;
  m.strength.n_branches = 1;
  m.strength.G[0] = 10e9;
  m.strength.yield = 260e6;
  m.vars = make_layout(2, 1, false);
  return m;
}

// One 8 x 8 patch over 8 um x 8 um (2D, outflow), laid out for the material's variables.
inline std::unique_ptr<pbxshock::Mesh> single_patch_mesh(const pbxshock::MaterialModel& m) {
  using namespace pbxshock;
  MeshSpec spec;
  spec.dim = 2;
  spec.cells = {8, 8, 1};
  spec.patch_cells = {8, 8, 1};
  spec.hi = {8e-6, 8e-6, 1};
  BoundaryConditions bc;
  return std::make_unique<Mesh>(spec, bc, 0, 1, m.vars);
}

}  // namespace testing_helpers
