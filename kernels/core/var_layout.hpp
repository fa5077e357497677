// The layout of one material's variables in its state pack (see material/material.hpp for
// their meaning): the conserved hydro variables, then rho S_b per strength branch, then rho Y_i.
#pragma once
#include "core/types.hpp"
#include "core/variables.hpp"

namespace pbxshock {

constexpr int tarver_species = 4;
// The most variables a material may have (the flux kernel's register window): 5 + 23 Maxwell
// branches x 6 components + 4 species fits.
constexpr int max_flux_variables = 144;

struct VarLayout {
  int nvar = cons::count;
  int n_stress = 0;    // components per branch
  int n_branches = 0;
  int species0 = -1;   // first rho Y variable, -1 without chemistry
  KOKKOS_INLINE_FUNCTION int stress(int branch, int component) const {
    return cons::count + branch * n_stress + component;
  }
  KOKKOS_INLINE_FUNCTION bool has_species() const { return species0 >= 0; }
};

inline VarLayout make_layout(int dim, int n_branches, bool reactive) {
  VarLayout v;
  v.n_branches = n_branches;
  v.n_stress = n_branches > 0 ? (dim == 3 ? 6 : 4) : 0;
  v.nvar = cons::count + n_branches * v.n_stress;
  if (reactive) {
    v.species0 = v.nvar;
    v.nvar += tarver_species;
  }
  return v;
}

}  // namespace pbxshock
