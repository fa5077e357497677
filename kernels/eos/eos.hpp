// Equations of state as point functions on a by-value POD parameter struct. The host turns the
// deck's choice into an EosKind; kernels switch on it (no virtual calls).
//
// Every EOS here is of Mie-Grueneisen form, linear in the specific internal energy:
//   p(rho, e) = a(rho) + b(rho) e,        b = rho Gamma(rho)
// so one set of formulas gives the pressure, its inverse e(rho, p) and the sound speed
//   c^2 = (dp/drho)_s = (dp/drho)_e + (p / rho^2) (dp/de)_rho = a' + b' e + p b / rho^2
// (Menikoff & Plohr, Rev. Mod. Phys. 61 (1989), eq. 2.5). Each kind supplies a and b:
//   ideal gas      a = 0,                     b = (gamma - 1) rho
//   stiffened gas  a = -gamma p_inf,          b = (gamma - 1) rho
//   HMX (SPEC 2.1) a = p_c - b e_c,           b = rho (Gamma0 + Z) - Z rho0, Gamma(V) = Gamma0 + Z (1 - V/V0)
//   Us-Up (2.2)    us_up.hpp
// The HMX Grueneisen parameter uses a = Gamma0 + Z (not the source's Gamma0 + b) so that
// Gamma(V0) = Gamma0, as SPEC §2.1 directs.
// The cold energy e_cold(rho) is what the thermal model subtracts before turning energy into
// temperature: p_inf / rho for the stiffened gas (so T = (p + p_inf) / ((gamma-1) rho c_v)),
// e_c for HMX, zero otherwise.
#pragma once
#include "core/types.hpp"
#include "eos/birch_murnaghan.hpp"
#include "eos/us_up.hpp"

namespace pbxshock {

enum class EosKind : int { ideal_gas = 0, stiffened_gas = 1, birch_murnaghan = 2, us_up = 3 };

struct EosParams {
  EosKind kind = EosKind::ideal_gas;
  Real gamma = 1.4;       // ideal and stiffened gases
  Real p_inf = 0.0;       // Pa, stiffened gas
  Real rho0 = 1900.0;     // kg/m^3, reference density (Birch-Murnaghan, Us-Up)
  Real K0 = 16.5e9;       // Pa, Birch-Murnaghan bulk modulus
  Real K0_prime = 8.7;    // Birch-Murnaghan dK/dp
  Real gamma0 = 1.3;      // Grueneisen parameter at rho0 (Birch-Murnaghan, Us-Up)
  Real Z = 0.2;           // Birch-Murnaghan: Gamma(V) = Gamma0 + Z (1 - V/V0)
  Real e0 = 0.0;          // J/kg, Birch-Murnaghan cold energy at V0
  Real c0 = 1750.0;       // m/s, Us-Up bulk sound speed
  Real s = 2.2;           // Us-Up slope
};

struct EosForm {
  ReferenceCurve curve;  // p = a + b e
  Real e_cold;           // J/kg
};

// Kernels can fix the EOS at compile time (EosFamily, chosen on the host from the deck's
// kind): with no switch in a lane loop the loop vectorises. With the switch the ideal-gas flux
// and CFL kernels ran 1.3x and 4x slower, and the HMX flux kernel's cell loads stayed scalar
// (perf/RESULTS.md). `any` switches on the kind at run time.
enum class EosFamily : int { any, gas, birch_murnaghan, us_up };

inline bool is_gas(EosKind k) { return k == EosKind::ideal_gas || k == EosKind::stiffened_gas; }
inline EosFamily eos_family(EosKind k) {
  if (is_gas(k)) return EosFamily::gas;
  return k == EosKind::birch_murnaghan ? EosFamily::birch_murnaghan : EosFamily::us_up;
}

// Ideal and stiffened gas.
KOKKOS_FORCEINLINE_FUNCTION EosForm gas_form(const EosParams& m, Real rho) {
  EosForm f;
  f.curve.a = -m.gamma * m.p_inf;
  f.curve.da_drho = 0;
  f.curve.b = (m.gamma - 1.0) * rho;
  f.curve.db_drho = m.gamma - 1.0;
  f.e_cold = m.p_inf / rho;
  return f;
}

KOKKOS_FORCEINLINE_FUNCTION EosForm birch_murnaghan_form(const EosParams& m, Real rho) {
  const ColdCurve c = birch_murnaghan_cold(m.rho0, m.K0, m.K0_prime, m.e0, rho);
  EosForm f;
  f.curve.b = rho * (m.gamma0 + m.Z) - m.Z * m.rho0;
  f.curve.db_drho = m.gamma0 + m.Z;
  f.curve.a = c.p - f.curve.b * c.e;
  f.curve.da_drho = c.dp_drho - f.curve.db_drho * c.e - f.curve.b * c.de_drho;
  f.e_cold = c.e;
  return f;
}

KOKKOS_FORCEINLINE_FUNCTION EosForm us_up_form(const EosParams& m, Real rho) {
  EosForm f;
  f.curve = us_up_reference(m.rho0, m.c0, m.s, m.gamma0, rho);
  f.e_cold = 0;
  return f;
}

template <EosFamily F = EosFamily::any>
KOKKOS_FORCEINLINE_FUNCTION EosForm eos_form(const EosParams& m, Real rho) {
  if constexpr (F == EosFamily::gas) {
    return gas_form(m, rho);
  } else if constexpr (F == EosFamily::birch_murnaghan) {
    return birch_murnaghan_form(m, rho);
  } else if constexpr (F == EosFamily::us_up) {
    return us_up_form(m, rho);
  } else {
    switch (m.kind) {
      case EosKind::ideal_gas:
      case EosKind::stiffened_gas:
        return gas_form(m, rho);
      case EosKind::birch_murnaghan:
        return birch_murnaghan_form(m, rho);
      case EosKind::us_up:
        break;
    }
    return us_up_form(m, rho);
  }
}

KOKKOS_FORCEINLINE_FUNCTION Real eos_pressure(const EosParams& m, Real rho, Real e) {
  const EosForm f = eos_form(m, rho);
  return f.curve.a + f.curve.b * e;
}

KOKKOS_FORCEINLINE_FUNCTION Real eos_internal_energy(const EosParams& m, Real rho, Real p) {
  const EosForm f = eos_form(m, rho);
  return (p - f.curve.a) / f.curve.b;
}

// Returns c^2; a non-positive value flags a state outside the EOS's domain.
KOKKOS_FORCEINLINE_FUNCTION Real eos_sound_speed_sq(const EosForm& f, Real rho, Real e, Real p) {
  return f.curve.da_drho + f.curve.db_drho * e + p * f.curve.b / (rho * rho);
}

KOKKOS_FORCEINLINE_FUNCTION Real eos_sound_speed_sq(const EosParams& m, Real rho, Real e) {
  const EosForm f = eos_form(m, rho);
  return eos_sound_speed_sq(f, rho, e, f.curve.a + f.curve.b * e);
}

KOKKOS_FORCEINLINE_FUNCTION Real eos_cold_energy(const EosParams& m, Real rho) { return eos_form(m, rho).e_cold; }

}  // namespace pbxshock
