// A material as a composition of point models (SPEC §2): EOS, thermal model, strength model and
// optional Tarver chemistry, plus the layout of its variables in a state pack. All POD, passed
// to kernels by value.
//
// Variables of a material pack, in order:
//   cons::density, mom_x..z, energy                     (5)
//   rho S_b for each transported strength branch b,     n_branches x n_stress
//     n_stress = 4 in 2D (xx, yy, zz, xy: plane strain) or 6 in 3D (+ xz, yz)
//   rho Y_i for the 4 Tarver species                    (4, reactive materials only)
#pragma once
#include "chemistry/rkf45_cell.hpp"
#include "chemistry/tarver.hpp"
#include "core/var_layout.hpp"
#include "eos/eos.hpp"
#include "strength/strength_model.hpp"
#include "thermal/thermal_model.hpp"

namespace pbxshock {

struct MaterialModel {
  EosParams eos;
  ThermalParams thermal;
  StrengthParams strength;
  bool reactive = false;
  TarverParams tarver;
  ChemistryControl chemistry;
  bool conduction = false;  // k lap T in the energy equation
  VarLayout vars;
};

// Whether the model has a viscous stress somewhere (lumped Maxwell branches or a melt).
KOKKOS_INLINE_FUNCTION bool has_viscous_stress(const MaterialModel& m) {
  return m.strength.viscosity > 0 || m.strength.melt.enabled;
}

// Mass fractions of a cell; a non-reactive material is pure species 1 (HMX, or itself).
KOKKOS_INLINE_FUNCTION void cell_mass_fractions(const VarLayout& v, const Real* q, Real* Y) {
  if (!v.has_species()) {
    Y[0] = 1;
    Y[1] = Y[2] = Y[3] = 0;
    return;
  }
  const Real inv_rho = 1.0 / q[cons::density];
  for (int s = 0; s < tarver_species; ++s) Y[s] = q[v.species0 + s] * inv_rho;
}

// The thermodynamic state of a cell, from its conserved values q (material layout): density,
// specific internal energy (total minus kinetic) and mass fractions. The one recovery the
// source, constraint, chemistry and conduction kernels share.
struct CellThermo {
  Real rho, e, Y[tarver_species];
};

KOKKOS_INLINE_FUNCTION CellThermo cell_thermo(const VarLayout& v, const Real* q) {
  CellThermo c;
  c.rho = q[cons::density];
  Real kinetic = 0;
  for (int a = 0; a < 3; ++a) kinetic += 0.5 * q[cons::momentum(a)] * q[cons::momentum(a)] / c.rho;
  c.e = (q[cons::energy] - kinetic) / c.rho;
  cell_mass_fractions(v, q, c.Y);
  return c;
}

// The same read straight from a pack cell (only the variables it needs).
KOKKOS_INLINE_FUNCTION CellThermo pack_cell_thermo(const VarLayout& v, const Pack5& u, int p, int k, int j, int i) {
  Real q[cons::count + tarver_species];
  for (int n = 0; n < cons::count; ++n) q[n] = u(p, n, k, j, i);
  VarLayout compact = v;  // species copied right after the hydro variables
  if (v.has_species()) {
    for (int s = 0; s < tarver_species; ++s) q[cons::count + s] = u(p, v.species0 + s, k, j, i);
    compact.species0 = cons::count;
  }
  return cell_thermo(compact, q);
}

// Temperature of a cell from (rho, e, Y): the one formula every caller uses.
KOKKOS_INLINE_FUNCTION Real material_temperature(const MaterialModel& m, Real rho, Real e, const Real* Y) {
  return temperature_from_energy(m.thermal, Y, e - eos_cold_energy(m.eos, rho));
}

// Whether a cell is liquid: the melt switch is on and T > Tm(p) (SPEC §2.1).
KOKKOS_INLINE_FUNCTION bool is_melted(const MaterialModel& m, Real T, Real p) {
  return m.strength.melt.enabled && T > melt_temperature(m.strength.melt, p);
}

// The viscosity of a cell: the lumped fast Maxwell branches, plus mu(T, p) where it is liquid.
KOKKOS_INLINE_FUNCTION Real cell_viscosity(const MaterialModel& m, Real T, Real p) {
  return m.strength.viscosity + (is_melted(m, T, p) ? liquid_viscosity(m.strength.melt, T, p) : 0.0);
}

}  // namespace pbxshock
