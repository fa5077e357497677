// Equations of state as point functions on a by-value POD parameter struct.
// The host turns the deck's choice into an EosKind; kernels switch on it (no virtual calls).
//
// Stiffened gas (Harlow & Amsden; Menikoff & Plohr, Rev. Mod. Phys. 61 (1989) §2):
//   p = (gamma - 1) rho e - gamma p_inf
//   c^2 = gamma (p + p_inf) / rho
//   T = (p + p_inf) / ((gamma - 1) rho c_v)
// The ideal gas is the special case p_inf = 0 and shares the same formulas.
#pragma once
#include "core/types.hpp"

namespace pbxshock {

enum class EosKind : int { ideal_gas = 0, stiffened_gas = 1 };

struct EosParams {
  EosKind kind = EosKind::ideal_gas;
  Real gamma = 1.4;
  Real p_inf = 0.0;  // Pa, zero for the ideal gas
  Real cv = 718.0;   // J/(kg K)
};

KOKKOS_INLINE_FUNCTION Real eos_pressure(const EosParams& m, Real rho, Real e) {
  return (m.gamma - 1.0) * rho * e - m.gamma * m.p_inf;
}

KOKKOS_INLINE_FUNCTION Real eos_internal_energy(const EosParams& m, Real rho, Real p) {
  return (p + m.gamma * m.p_inf) / ((m.gamma - 1.0) * rho);
}

// Returns c^2; a non-positive value flags a state outside the EOS's domain.
KOKKOS_INLINE_FUNCTION Real eos_sound_speed_sq(const EosParams& m, Real rho, Real p) {
  return m.gamma * (p + m.p_inf) / rho;
}

KOKKOS_INLINE_FUNCTION Real eos_temperature(const EosParams& m, Real rho, Real p) {
  return (p + m.p_inf) / ((m.gamma - 1.0) * rho * m.cv);
}

}  // namespace pbxshock
