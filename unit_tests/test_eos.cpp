// EOS point tests against hand-computed values and thermodynamic identities.
#include <gtest/gtest.h>

#include <cmath>

#include "eos/eos.hpp"

using namespace pbxshock;

TEST(Eos, IdealGasHandValues) {
  // Air at rest: rho = 1.2 kg/m3, e = 2.5e5 J/kg, gamma = 1.4: p = 0.4 * 1.2 * 2.5e5 = 1.2e5 Pa,
  // c = sqrt(1.4 * 1.2e5 / 1.2) = sqrt(1.4e5) = 374.1657... m/s, T = e / cv = 2.5e5 / 718.
  const EosParams air{EosKind::ideal_gas, 1.4, 0.0, 718.0};
  const double p = eos_pressure(air, 1.2, 2.5e5);
  EXPECT_DOUBLE_EQ(p, 1.2e5);
  EXPECT_NEAR(std::sqrt(eos_sound_speed_sq(air, 1.2, p)), 374.16573867739413, 1e-9);
  EXPECT_NEAR(eos_temperature(air, 1.2, p), 2.5e5 / 718.0, 1e-9);
}

TEST(Eos, StiffenedWaterHandValues) {
  // Water (SPEC §2.3): gamma 4.4, p_inf 6e8 Pa. At rho = 1000 and p = 1e5 Pa:
  // e = (p + gamma p_inf) / ((gamma - 1) rho) = (1e5 + 2.64e9) / 3400 = 776499.99... J/kg
  // c^2 = gamma (p + p_inf) / rho = 4.4 * 600100000 / 1000 = 2640440 m2/s2.
  const EosParams water{EosKind::stiffened_gas, 4.4, 6e8, 4186.0};
  const double e = eos_internal_energy(water, 1000.0, 1e5);
  EXPECT_NEAR(e, (1e5 + 4.4 * 6e8) / 3400.0, 1e-6);
  EXPECT_NEAR(eos_sound_speed_sq(water, 1000.0, 1e5), 2640440.0, 1e-6);
}

TEST(Eos, RoundTripsPressureEnergy) {
  for (const EosParams m : {EosParams{EosKind::ideal_gas, 1.4, 0, 718}, EosParams{EosKind::stiffened_gas, 4.4, 6e8, 4186}})
    for (double rho : {0.1, 1.0, 1000.0, 2500.0})
      for (double p : {1e3, 1e5, 1e9}) {
        const double e = eos_internal_energy(m, rho, p);
        EXPECT_NEAR(eos_pressure(m, rho, e), p, 1e-12 * (p + m.p_inf));
      }
}

TEST(Eos, SoundSpeedMatchesIsentropicDerivative) {
  // c^2 = (dp/drho)_s = (dp/drho)_e + (p / rho^2) (dp/de)_rho, checked by central differences.
  for (const EosParams m : {EosParams{EosKind::ideal_gas, 1.4, 0, 718}, EosParams{EosKind::stiffened_gas, 4.4, 6e8, 4186}}) {
    const double rho = 1000.0, e = eos_internal_energy(m, rho, 2e8);
    const double p = eos_pressure(m, rho, e);
    const double hr = 1e-4 * rho, he = 1e-4 * e;
    const double dp_drho = (eos_pressure(m, rho + hr, e) - eos_pressure(m, rho - hr, e)) / (2 * hr);
    const double dp_de = (eos_pressure(m, rho, e + he) - eos_pressure(m, rho, e - he)) / (2 * he);
    const double c2_fd = dp_drho + p / (rho * rho) * dp_de;
    EXPECT_NEAR(eos_sound_speed_sq(m, rho, p) / c2_fd, 1.0, 1e-8);
  }
}
