// The reference curve of the linear Us-Up Mie-Grueneisen EOS (SPEC §2.2, §2.3), with
// eta = 1 - rho0/rho, K0 = rho0 c0^2 and rho Gamma = Gamma0 rho0 held constant:
//   compression (rho >= rho0): p = K0 eta (1 - Gamma0 eta / 2) / (1 - s eta)^2 + Gamma0 rho0 e
//   tension     (rho <  rho0): p = K0 (rho/rho0 - 1) + Gamma0 rho0 e
// The compression branch is the Hugoniot-referenced form p = p_H + (Gamma/V)(e - e_H) with
// e_H = p_H (V0 - V) / 2 (Meyers, "Dynamic Behavior of Materials", eq. 5.26). SPEC §2.2 prints
// (V - V0) in the bracket; that sign would make e_H negative, and the ExactPack ep_piston
// reference in shared/data (1.4456 GPa at 2839.2 kg/m3, 5386 J/kg) fits the standard form
// only. docs/materials.md records the choice.
#pragma once
#include "core/types.hpp"

namespace pbxshock {

struct ReferenceCurve {
  Real a, da_drho;  // p = a(rho) + b(rho) e
  Real b, db_drho;
};

KOKKOS_FORCEINLINE_FUNCTION ReferenceCurve us_up_reference(Real rho0, Real c0, Real s, Real gamma0, Real rho) {
  const Real K0 = rho0 * c0 * c0;
  ReferenceCurve c;
  c.b = gamma0 * rho0;
  c.db_drho = 0;
  if (rho >= rho0) {
    const Real eta = 1.0 - rho0 / rho, deta = rho0 / (rho * rho);
    const Real w = 1.0 / (1.0 - s * eta);
    c.a = K0 * eta * (1.0 - 0.5 * gamma0 * eta) * w * w;
    const Real da_deta = K0 * w * w * ((1.0 - gamma0 * eta) + 2.0 * s * eta * (1.0 - 0.5 * gamma0 * eta) * w);
    c.da_drho = da_deta * deta;
  } else {
    c.a = K0 * (rho / rho0 - 1.0);
    c.da_drho = K0 / rho0;
  }
  return c;
}

}  // namespace pbxshock
