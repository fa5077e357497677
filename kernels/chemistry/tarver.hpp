// Tarver's 3-step HMX chemistry (SPEC §3; Tarver & Tran, Combust. Flame 137 (2004)):
//   1. HMX -> fragments                 r1 = Y1   Z1 exp(-E1/RT)
//   2. fragments -> intermediate gases  r2 = Y2   Z2 exp(-E2/RT)
//   3. 2 intermediates -> final gases   r3 = Y3^2 Z3 exp(-E3/RT)
// dY/dt = (-r1, r1 - r2, r2 - r3, r3); heat per unit mass and time q = -(Q1 r1 + Q2 r2 + Q3 r3)
// (Q < 0 exothermic). The stored chemical energy, relative to final gases,
//   e_chem = -Y1 (Q1 + Q2 + Q3) - Y2 (Q2 + Q3) - Y3 Q3,
// satisfies d(e + e_chem)/dt = 0: the invariant the adiabatic-explosion test checks.
#pragma once
#include "core/types.hpp"
#include "core/var_layout.hpp"

namespace pbxshock {



struct TarverParams {
  Real lnZ[3] = {48.7, 37.3, 28.1};              // ln(1/s)
  Real E_over_R[3] = {52.7e3 / 1.98720, 44.1e3 / 1.98720, 34.1e3 / 1.98720};  // K
  Real Q[3] = {100 * 4184.0, -300 * 4184.0, -1200 * 4184.0};                  // J/kg
};

struct TarverRates {
  Real dY[tarver_species];
  Real heat;  // W/kg
};

KOKKOS_INLINE_FUNCTION TarverRates tarver_rates(const TarverParams& c, const Real* Y, Real T) {
  const Real inv_T = 1.0 / T;
  const Real r1 = Y[0] * math::exp(c.lnZ[0] - c.E_over_R[0] * inv_T);
  const Real r2 = Y[1] * math::exp(c.lnZ[1] - c.E_over_R[1] * inv_T);
  const Real r3 = Y[2] * Y[2] * math::exp(c.lnZ[2] - c.E_over_R[2] * inv_T);
  TarverRates r;
  r.dY[0] = -r1;
  r.dY[1] = r1 - r2;
  r.dY[2] = r2 - r3;
  r.dY[3] = r3;
  r.heat = -(c.Q[0] * r1 + c.Q[1] * r2 + c.Q[2] * r3);
  return r;
}

KOKKOS_INLINE_FUNCTION Real chemical_energy(const TarverParams& c, const Real* Y) {
  return -Y[0] * (c.Q[0] + c.Q[1] + c.Q[2]) - Y[1] * (c.Q[1] + c.Q[2]) - Y[2] * c.Q[2];
}

}  // namespace pbxshock
