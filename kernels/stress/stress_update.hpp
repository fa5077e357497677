// Constraints applied to the branch stresses after every Runge-Kutta stage (SPEC §1, §2.1):
//   plane strain: rho S_zz = -(rho S_xx + rho S_yy) (in 3D the trace is removed equally);
//   elastic_plastic: J2 radial return to sqrt(3/2 S:S) = sigma_Y; the total energy is left
//     unchanged, so the dissipated elastic energy stays in e as plastic heating;
//   melt switch: a liquid cell (T > Tm(p)) carries no branch stress.
#pragma once
#include "core/patch_set.hpp"
#include "material/material.hpp"

namespace pbxshock {

void apply_stress_constraints(const MaterialModel& m, const PatchShape& shape, const Pack5& u,
                              const PatchSet& patches = PatchSet());

// The same on one cell's conserved values (q in the material's layout); the kernel calls it.
// Without the melt switch it reads only the density and the branch stresses.
// NB, NS: the branch and stress-component counts when the caller fixes them at compile time
// (0: the layout's), so that a kernel over cells can vectorise. Melt = false: the caller knows
// the melt switch is off and passes only the density and the branch stresses.
template <int NB = 0, int NS = 0, bool Melt = true>
KOKKOS_FORCEINLINE_FUNCTION void constrain_cell_stress(const MaterialModel& m, Real* q) {
  const VarLayout& v = m.vars;
  const int n_branches = NB > 0 ? NB : v.n_branches, n_stress = NS > 0 ? NS : v.n_stress;
  for (int b = 0; b < n_branches; ++b) {
    Real* s = q + v.stress(b, 0);
    if (n_stress == 4) {
      s[stress_zz] = plane_strain_zz(s[0], s[1]);
    } else {
      const Real third = (s[0] + s[1] + s[2]) / 3.0;
      for (int c = 0; c < 3; ++c) s[c] -= third;
    }
  }
  if (m.strength.kind == StrengthKind::elastic_plastic) {
    Real* s = q + v.stress(0, 0);
    const Real inv_rho = 1.0 / q[cons::density];
    Real S[6];
    for (int c = 0; c < n_stress; ++c) S[c] = s[c] * inv_rho;
    const Real f = radial_return_factor(S, n_stress, m.strength.yield);
    for (int c = 0; c < n_stress; ++c) s[c] *= f;
  }
  if (Melt && m.strength.melt.enabled) {
    const CellThermo c = cell_thermo(v, q);
    if (is_melted(m, material_temperature(m, c.rho, c.e, c.Y), eos_pressure(m.eos, c.rho, c.e)))
      for (int b = 0; b < n_branches; ++b)
        for (int c = 0; c < n_stress; ++c) q[v.stress(b, c)] = 0;
  }
}

}  // namespace pbxshock
