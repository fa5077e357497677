// Constraints applied to the branch stresses after every Runge-Kutta stage (SPEC §1, §2.1):
//   plane strain: rho S_zz = -(rho S_xx + rho S_yy) (in 3D the trace is removed equally);
//   elastic_plastic: J2 radial return to sqrt(3/2 S:S) = sigma_Y; the total energy is left
//     unchanged, so the dissipated elastic energy stays in e as plastic heating;
//   melt switch: a liquid cell (T > Tm(p)) carries no branch stress.
#pragma once
#include "core/patch_shape.hpp"
#include "material/material.hpp"

namespace pbxshock {

void apply_stress_constraints(const MaterialModel& m, const PatchShape& shape, const Pack5& u);

// The same on one cell's conserved values (q in the material's layout); the kernel calls it.
KOKKOS_INLINE_FUNCTION void constrain_cell_stress(const MaterialModel& m, Real* q) {
  const VarLayout& v = m.vars;
  for (int b = 0; b < v.n_branches; ++b) {
    Real* s = q + v.stress(b, 0);
    if (v.n_stress == 4) {
      s[2] = -(s[0] + s[1]);
    } else {
      const Real third = (s[0] + s[1] + s[2]) / 3.0;
      for (int c = 0; c < 3; ++c) s[c] -= third;
    }
  }
  if (m.strength.kind == StrengthKind::elastic_plastic) {
    Real* s = q + v.stress(0, 0);
    const Real rho = q[cons::density];
    Real S[6];
    for (int c = 0; c < v.n_stress; ++c) S[c] = s[c] / rho;
    const Real f = radial_return_factor(S, v.n_stress, m.strength.yield);
    for (int c = 0; c < v.n_stress; ++c) s[c] *= f;
  }
  if (m.strength.melt.enabled) {
    const CellThermo c = cell_thermo(v, q);
    if (is_melted(m, material_temperature(m, c.rho, c.e, c.Y), eos_pressure(m.eos, c.rho, c.e)))
      for (int b = 0; b < v.n_branches; ++b)
        for (int c = 0; c < v.n_stress; ++c) q[v.stress(b, c)] = 0;
  }
}

}  // namespace pbxshock
