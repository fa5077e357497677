// The third-order Birch-Murnaghan cold curve of HMX (SPEC §2.1) in closed form, as a function
// of density. With y = (V0/V)^(2/3) = (rho/rho0)^(2/3) and f = y - 1:
//   p_c = (3/2) K0 (x^-7/3 - x^-5/3) [1 + (3/4)(K0' - 4)(x^-2/3 - 1)]      (x = V/V0)
//       = (3/2) K0 y^(5/2) f [1 + (3/4)(K0' - 4) f]
//   e_c = e0 + (9/16) K0 V0 [K0' f^3 + f^2 (6 - 4 y)]
// (Birch, Phys. Rev. 71 (1947); the energy form as in Poirier, "Introduction to the Physics of
// the Earth's Interior", eq. 4.57). de_c/dV = -p_c, so de_c/drho = p_c / rho^2; the unit test
// checks both against quadrature and finite differences.
#pragma once
#include "core/fast_cbrt.hpp"
#include "core/types.hpp"

namespace pbxshock {

struct ColdCurve {
  Real p, dp_drho;  // Pa, Pa m^3/kg
  Real e, de_drho;  // J/kg, J m^3/kg^2
};

KOKKOS_FORCEINLINE_FUNCTION ColdCurve birch_murnaghan_cold(Real rho0, Real K0, Real K0_prime, Real e0, Real rho) {
  const Real r = rho / rho0;
  // r^(1/3) by the vectorisable cube root (3x cheaper than pow as a scalar call, and it lets
  // the flux kernel's cell loads vectorise: perf/RESULTS.md); sqrt(y) is c itself.
  const Real c = math::fast_cbrt(r), y = c * c;
  const Real f = y - 1.0;
  const Real a = 0.75 * (K0_prime - 4.0);
  const Real y32 = y * c, y52 = y32 * y;
  ColdCurve cc;
  cc.p = 1.5 * K0 * y52 * f * (1.0 + a * f);
  const Real dp_dy = 1.5 * K0 * ((2.5 * y32 * f + y52) * (1.0 + a * f) + y52 * f * a);
  cc.dp_drho = dp_dy * (2.0 / 3.0) * y / rho;
  cc.e = e0 + 9.0 / 16.0 * K0 / rho0 * (K0_prime * f * f * f + f * f * (6.0 - 4.0 * y));
  cc.de_drho = cc.p / (rho * rho);
  return cc;
}

}  // namespace pbxshock
