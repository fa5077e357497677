// Launcher that fills a conserved-state pack from an InitialCondition at cell centres: the
// material starts unstressed and, when reactive, as pure HMX (Y = 1, 0, 0, 0).
#pragma once
#include "core/patch_shape.hpp"
#include "core/variables.hpp"
#include "ic/initial_states.hpp"
#include "material/material.hpp"

namespace pbxshock {

// The specific internal energy of an initial state: from (rho, T) through the cold curve and
// the thermal model of unreacted material when T is given, else from (rho, p) by the EOS.
KOKKOS_INLINE_FUNCTION Real initial_specific_energy(const MaterialModel& m, const FlowState& s) {
  const Real pure[tarver_species] = {1, 0, 0, 0};
  return s.T > 0 ? eos_cold_energy(m.eos, s.rho) + thermal_energy(m.thermal, pure, s.T)
                 : eos_internal_energy(m.eos, s.rho, s.p);
}

// The conserved variables of an initial state: unstressed, pure HMX when reactive. q holds
// m.vars.nvar values.
KOKKOS_INLINE_FUNCTION void initial_conserved(const MaterialModel& m, const FlowState& s, Real* q) {
  const Real e = initial_specific_energy(m, s);
  q[cons::density] = s.rho;
  Real kinetic = 0;
  for (int d = 0; d < 3; ++d) {
    q[cons::momentum(d)] = s.rho * s.u[d];
    kinetic += 0.5 * s.rho * s.u[d] * s.u[d];
  }
  q[cons::energy] = s.rho * e + kinetic;
  for (int n = cons::count; n < m.vars.nvar; ++n) q[n] = 0;
  if (m.vars.has_species()) q[m.vars.species0] = s.rho;
}

void set_initial_state(const InitialCondition& ic, const MaterialModel& m, const PatchShape& shape,
                       const CellCentres& centres, const Pack5& u);

}  // namespace pbxshock
