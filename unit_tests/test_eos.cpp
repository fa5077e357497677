// EOS point tests: hand or independently computed values, the thermodynamic identities
// (Gamma = V (dp/de)_V, c^2 = (dp/drho)_s) by finite differences, and p(e) / e(p) round trips,
// for the ideal and stiffened gases, the HMX Birch-Murnaghan Mie-Grueneisen EOS and the Us-Up
// Mie-Grueneisen EOS.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "eos/eos.hpp"
#include "eos/hugoniot.hpp"
#include "material_fixtures.hpp"

using namespace pbxshock;

namespace {
EosParams ideal(double gamma) {
  EosParams m;
  m.kind = EosKind::ideal_gas;
  m.gamma = gamma;
  return m;
}
EosParams water() {
  EosParams m;
  m.kind = EosKind::stiffened_gas;
  m.gamma = 4.4;
  m.p_inf = 6e8;
  return m;
}
EosParams hmx() {  // SPEC §2.1 (the EosParams defaults are these values; set explicitly here)
  EosParams m;
  m.kind = EosKind::birch_murnaghan;
  m.rho0 = 1900;
  m.K0 = 16.5e9;
  m.K0_prime = 8.7;
  m.gamma0 = 1.3;
  m.Z = 0.2;
  m.e0 = 0;
  return m;
}
EosParams us_up(double rho0, double c0, double s, double gamma0) { return testing_helpers::us_up_eos(rho0, c0, s, gamma0); }
EosParams estane() { return us_up(1190, 1750, 2.2, 1.0); }
}  // namespace

TEST(Eos, IdealGasHandValues) {
  // Air at rest: rho = 1.2 kg/m3, e = 2.5e5 J/kg, gamma = 1.4: p = 0.4 * 1.2 * 2.5e5 = 1.2e5 Pa,
  // c = sqrt(1.4 * 1.2e5 / 1.2) = sqrt(1.4e5) = 374.1657... m/s.
  const EosParams air = ideal(1.4);
  const double p = eos_pressure(air, 1.2, 2.5e5);
  EXPECT_DOUBLE_EQ(p, 1.2e5);
  EXPECT_NEAR(std::sqrt(eos_sound_speed_sq(air, 1.2, 2.5e5)), 374.16573867739413, 1e-9);
  EXPECT_EQ(eos_cold_energy(air, 1.2), 0.0);
}

TEST(Eos, StiffenedWaterHandValues) {
  // Water (SPEC §2.3): gamma 4.4, p_inf 6e8 Pa. At rho = 1000 and p = 1e5 Pa:
  // e = (p + gamma p_inf) / ((gamma - 1) rho) = (1e5 + 2.64e9) / 3400 = 776499.99... J/kg
  // c^2 = gamma (p + p_inf) / rho = 4.4 * 600100000 / 1000 = 2640440 m2/s2.
  const double e = eos_internal_energy(water(), 1000.0, 1e5);
  EXPECT_NEAR(e, (1e5 + 4.4 * 6e8) / 3400.0, 1e-6);
  EXPECT_NEAR(eos_sound_speed_sq(water(), 1000.0, e), 2640440.0, 1e-6);
}

TEST(Eos, HmxBirchMurnaghanIndependentValues) {
  // Reference values from scipy.integrate.quad of p_c = (3/2) K0 (x^-7/3 - x^-5/3)
  // [1 + 3/4 (K0'-4)(x^-2/3 - 1)] (e_c = -integral p_c dV, rel. tol 1e-13), then
  // p = p_c + (Gamma0 + Z - Z x)/V (e - e_c): an evaluation that shares no code with ours.
  struct Case { double rho, e, p_c, e_c, p; };
  const Case cases[] = {{2200.0, 1e5, 4418649807.582169, 127834.91027518292, 4337371869.578634},
                        {1700.0, 5e4, -1099320448.2274475, 41519.82735610266, -1080918473.5901902},
                        {2600.0, 3e5, 17668503116.43677, 817279.9977215657, 15847677524.45686}};
  for (const auto& c : cases) {
    const ColdCurve cold = birch_murnaghan_cold(1900, 16.5e9, 8.7, 0, c.rho);
    EXPECT_NEAR(cold.p / c.p_c, 1.0, 1e-12) << c.rho;
    EXPECT_NEAR(cold.e / c.e_c, 1.0, 1e-10) << c.rho;
    EXPECT_NEAR(eos_pressure(hmx(), c.rho, c.e) / c.p, 1.0, 1e-10) << c.rho;
    EXPECT_NEAR(eos_cold_energy(hmx(), c.rho) / c.e_c, 1.0, 1e-10) << c.rho;
  }
  // At V0: p_c = 0, e_c = e0, and Gamma(V0) = Gamma0 (SPEC's a = Gamma0 + Z choice):
  // p(rho0, e) = Gamma0 rho0 e.
  EXPECT_NEAR(birch_murnaghan_cold(1900, 16.5e9, 8.7, 0, 1900).p, 0.0, 1e-3);
  EXPECT_NEAR(eos_pressure(hmx(), 1900, 1e5), 1.3 * 1900 * 1e5, 1e-3);
  // The bulk sound speed at rest at V0: c^2 = K0 / rho0 + p Gamma / rho = K0 / rho0 (p = 0, e = 0).
  EXPECT_NEAR(eos_sound_speed_sq(hmx(), 1900, 0.0), 16.5e9 / 1900, 1e-3);
}

TEST(Eos, UsUpIndependentValues) {
  // Estane (SPEC §2.2), evaluated independently in Python from
  // p = Gamma e / V + K0 eta / (1 - s eta)^2 [1 - Gamma/(2V) (V0 - V)] (compression) and
  // p = Gamma0 rho0 e + K0 (V0/V - 1) (tension).
  EXPECT_NEAR(eos_pressure(estane(), 1500.0, 2e5) / 2508912650.345826, 1.0, 1e-12);
  EXPECT_NEAR(eos_pressure(estane(), 1000.0, 1e4) / -569975000.0, 1.0, 1e-12);
  // The ExactPack ep_piston plateau (shared/data, SPEC §2.3 metal): rho 2839.22682 kg/m3,
  // e 5386.09054 J/kg, p 1.44555496e9 Pa. The standard form reproduces it to 6.2e-5; the sign
  // SPEC prints in the bracket would give 1.4957e9 (+3.5 %).
  EXPECT_NEAR(eos_pressure(us_up(2790, 5330, 1.34, 2.0), 2839.22682, 5386.09054) / 1.44555496e9, 1.0, 1e-4);
  // Bulk sound speed at rest at rho0 is c0.
  EXPECT_NEAR(std::sqrt(eos_sound_speed_sq(estane(), 1190, 0.0)), 1750.0, 1e-9);
}

TEST(Eos, GrueneisenAndSoundSpeedByFiniteDifferences) {
  // Gamma = V (dp/de)_V and c^2 = (dp/drho)_e + (p / rho^2) (dp/de)_rho, by central differences.
  struct Case { EosParams m; double rho, e, gamma_expected; };
  const std::vector<Case> cases = {
      {ideal(1.4), 1.2, 2.5e5, 0.4},
      {water(), 1000.0, 1e6, 3.4},
      {hmx(), 2200.0, 1e5, 1.3 + 0.2 - 0.2 * 1900.0 / 2200.0},
      {hmx(), 1800.0, 2e4, 1.3 + 0.2 - 0.2 * 1900.0 / 1800.0},
      {estane(), 1500.0, 2e5, 1.0 * 1190.0 / 1500.0},
      {estane(), 1100.0, 1e4, 1.0 * 1190.0 / 1100.0},
  };
  for (const auto& c : cases) {
    const double hr = 1e-5 * c.rho, he = 1e-4 * c.e;
    const double p = eos_pressure(c.m, c.rho, c.e);
    const double dp_drho = (eos_pressure(c.m, c.rho + hr, c.e) - eos_pressure(c.m, c.rho - hr, c.e)) / (2 * hr);
    const double dp_de = (eos_pressure(c.m, c.rho, c.e + he) - eos_pressure(c.m, c.rho, c.e - he)) / (2 * he);
    EXPECT_NEAR(dp_de / c.rho, c.gamma_expected, 1e-8 * c.gamma_expected) << int(c.m.kind) << " rho " << c.rho;
    const double c2_fd = dp_drho + p / (c.rho * c.rho) * dp_de;
    EXPECT_NEAR(eos_sound_speed_sq(c.m, c.rho, c.e) / c2_fd, 1.0, 1e-7) << int(c.m.kind) << " rho " << c.rho;
  }
}

TEST(Eos, ColdEnergyIsTheIntegralOfColdPressure) {
  // de_c/drho = p_c / rho^2, by central differences of the closed form.
  for (double rho : {1500.0, 1900.0, 2300.0, 2800.0}) {
    const double h = 1e-5 * rho;
    const double de = (birch_murnaghan_cold(1900, 16.5e9, 8.7, 0, rho + h).e - birch_murnaghan_cold(1900, 16.5e9, 8.7, 0, rho - h).e) / (2 * h);
    const ColdCurve c = birch_murnaghan_cold(1900, 16.5e9, 8.7, 0, rho);
    EXPECT_NEAR(de, c.p / (rho * rho), 1e-6 * std::fabs(c.p / (rho * rho)) + 1e-5) << rho;  // ~1e-7 round-off at V0
    const double dp = (birch_murnaghan_cold(1900, 16.5e9, 8.7, 0, rho + h).p - birch_murnaghan_cold(1900, 16.5e9, 8.7, 0, rho - h).p) / (2 * h);
    EXPECT_NEAR(c.dp_drho / dp, 1.0, 1e-7) << rho;
  }
}

TEST(Eos, RoundTripsPressureEnergy) {
  for (const EosParams m : {ideal(1.4), water(), hmx(), estane()})
    for (double rho : {0.8, 1.0, 1.2}) {
      const double r = (m.kind == EosKind::ideal_gas ? 1.0 : (m.kind == EosKind::stiffened_gas ? 1000.0 : m.rho0)) * rho;
      for (double p : {1e5, 1e8, 1e9}) {
        const double e = eos_internal_energy(m, r, p);
        EXPECT_NEAR(eos_pressure(m, r, e), p, 1e-12 * (std::fabs(p) + 1e10)) << int(m.kind);
      }
    }
}

// The Hugoniot point function (eos/hugoniot.hpp) against the closed form for a stiffened gas,
// which is the ideal gas's with p -> p + p_inf (Zel'dovich & Raizer, ch. I §15):
//   Us = (gamma+1)/4 up + sqrt(((gamma+1)/4 up)^2 + c0^2),  c0^2 = gamma (p0 + p_inf) / rho0,
//   rho1 = rho0 Us / (Us - up),  p1 = p0 + rho0 Us up.
TEST(Eos, HugoniotStateMatchesTheGasClosedForm) {
  for (double p_inf : {0.0, 6e8}) {
    EosParams m;
    m.kind = p_inf > 0 ? EosKind::stiffened_gas : EosKind::ideal_gas;
    m.gamma = p_inf > 0 ? 4.4 : 1.4;
    m.p_inf = p_inf;
    const double rho0 = p_inf > 0 ? 1000 : 1.2, p0 = 1e5;
    for (double up : {10.0, 300.0, 2500.0}) {
      const double c0 = std::sqrt(m.gamma * (p0 + p_inf) / rho0), a = (m.gamma + 1) / 4 * up;
      const double us = a + std::sqrt(a * a + c0 * c0);
      const HugoniotState h = hugoniot_state(m, rho0, eos_internal_energy(m, rho0, p0), up);
      ASSERT_TRUE(h.found);
      EXPECT_NEAR(h.us / us, 1.0, 1e-12) << p_inf << " " << up;
      EXPECT_NEAR(h.rho / (rho0 * us / (us - up)), 1.0, 1e-12);
      EXPECT_NEAR(h.p / (p0 + rho0 * us * up), 1.0, 1e-12);
      EXPECT_NEAR(eos_pressure(m, h.rho, h.e) / h.p, 1.0, 1e-12);
    }
  }
  EosParams gas;
  EXPECT_FALSE(hugoniot_state(gas, 1.0, 2.5, 0.0).found);  // no piston speed, no shock
}
