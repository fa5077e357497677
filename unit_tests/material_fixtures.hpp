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

// A linear Us-Up Mie-Grueneisen EOS (SPEC §2.2): Estane is us_up_eos(1190, 1750, 2.2, 1.0).
inline pbxshock::EosParams us_up_eos(double rho0, double c0, double s, double gamma0) {
  pbxshock::EosParams m;
  m.kind = pbxshock::EosKind::us_up;
  m.rho0 = rho0;
  m.c0 = c0;
  m.s = s;
  m.gamma0 = gamma0;
  return m;
}

// One 8 x 8 patch over 8 um x 8 um (2D, outflow), laid out for the material's variables.
// One patch of 1 um cells: 8 x 8 in 2D, 4 x 4 x 4 in 3D.
inline std::unique_ptr<pbxshock::Mesh> single_patch_mesh(const pbxshock::MaterialModel& m, int dim = 2) {
  using namespace pbxshock;
  MeshSpec spec;
  spec.dim = dim;
  const long n = dim == 3 ? 4 : 8;
  spec.cells = {n, n, dim == 3 ? n : 1};
  spec.patch_cells = {int(n), int(n), dim == 3 ? int(n) : 1};
  spec.hi = {n * 1e-6, n * 1e-6, dim == 3 ? n * 1e-6 : 1.0};
  BoundaryConditions bc;
  return std::make_unique<Mesh>(spec, bc, 0, 1, m.vars);
}

}  // namespace testing_helpers
