// Launcher that fills a conserved-state pack from an InitialCondition at cell centres: the
// material starts unstressed and, when reactive, as pure HMX (Y = 1, 0, 0, 0).
#pragma once
#include "core/patch_shape.hpp"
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

// x0 is (patch, dir): lower corner of each patch's interior; dx is (patch, dir).
void set_initial_state(const InitialCondition& ic, const MaterialModel& m, const PatchShape& shape,
                       const RealView2& x0, const RealView2& dx, const Pack5& u);

}  // namespace pbxshock
