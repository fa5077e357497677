// Which of a material's variables the flux kernel reconstructs, in its window's order.
//
// In one and two dimensions (4 stress components per branch: xx, yy, zz, xy) the zz
// component of every branch is not transported: the stress constraints after every RK3 stage
// (stress/stress_update.hpp) overwrite it with -(xx + yy), and no flux, rate or constraint
// reads it before that (the 2D momentum and energy fluxes use xx, yy, xy; the Jaumann rotation
// of xx, yy, xy does not involve zz). Reconstructing it would cost 1 of HMX's 13 variables and
// 7 of the corner deck's Estane's 33 (7 branches), and change nothing. The flux kernel writes zero for it.
#pragma once
#include "core/var_layout.hpp"

namespace pbxshock {

struct TransportedVariables {
  int count = cons::count;     // variables reconstructed
  int stress_per_branch = 0;   // components per branch in the window
  int component[6] = {0, 1, 2, 3, 4, 5};  // window component c of a branch -> storage component
  bool skips_zz = false;       // whether the zz component (storage component 2) is left out
  int var[max_flux_variables] = {};  // window index -> pack variable
};

inline TransportedVariables transported_variables(const VarLayout& v) {
  TransportedVariables t;
  t.skips_zz = v.n_stress == 4;
  t.stress_per_branch = t.skips_zz ? 3 : v.n_stress;
  if (t.skips_zz) {
    t.component[0] = 0;
    t.component[1] = 1;
    t.component[2] = 3;
  }
  int n = 0;
  for (; n < cons::count; ++n) t.var[n] = n;
  for (int b = 0; b < v.n_branches; ++b)
    for (int c = 0; c < t.stress_per_branch; ++c) t.var[n++] = v.stress(b, t.component[c]);
  if (v.has_species())
    for (int s = 0; s < tarver_species; ++s) t.var[n++] = v.species0 + s;
  t.count = n;
  return t;
}

}  // namespace pbxshock
