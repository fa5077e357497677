// Thermal-model tests: the HMX c_p table (SPEC §2.1, Table A2) against an independent
// midpoint-rule integration of the tabulated c_p, its exact inverse, and the constant-c_v model.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/hmx_thermal_table.hpp"

using namespace pbxshock;

namespace {
// c_p of pure species s by linear interpolation of Table A2 (cal/(g K) -> J/(kg K)), written
// out again here rather than read from the code's table struct.
double table_cp(int s, double T) {
  const double Tn[6] = {293, 433, 533, 623, 773, 1273};
  const double cp[4][6] = {{0.24, 0.34, 0.40, 0.46, 0.55, 0.55},
                           {0.22, 0.31, 0.36, 0.42, 0.50, 0.50},
                           {0.24, 0.27, 0.29, 0.31, 0.35, 0.42},
                           {0.27, 0.28, 0.29, 0.30, 0.31, 0.35}};
  if (T <= Tn[0]) return cp[s][0] * 4184;
  for (int n = 1; n < 6; ++n)
    if (T < Tn[n]) return 4184 * (cp[s][n - 1] + (cp[s][n] - cp[s][n - 1]) * (T - Tn[n - 1]) / (Tn[n] - Tn[n - 1]));
  return cp[s][5] * 4184;
}
double midpoint_energy(const double* Y, double T) {
  const int n = 200000;
  const double T0 = 298.15, h = (T - T0) / n;
  double sum = 0;
  for (int m = 0; m < n; ++m) {
    const double t = T0 + (m + 0.5) * h;
    for (int s = 0; s < 4; ++s) sum += Y[s] * table_cp(s, t);
  }
  return sum * h;
}
}  // namespace

TEST(Thermal, HmxTableEnergyMatchesQuadrature) {
  const ThermalParams th = hmx_thermal_table();
  const double mixes[3][4] = {{1, 0, 0, 0}, {0, 0, 0, 1}, {0.3, 0.2, 0.4, 0.1}};
  for (const auto& Y : mixes)
    for (double T : {250.0, 298.15, 400.0, 700.0, 1000.0, 2000.0, 4000.0}) {
      const double ref = midpoint_energy(Y, T);
      EXPECT_NEAR(thermal_energy(th, Y, T), ref, 1e-6 * std::fabs(ref) + 1e-6) << "T " << T;
    }
  // Hand check, pure HMX 298.15 -> 433 K: c_p rises linearly from 0.24 + 0.1 * 5.15/140 cal/(g K)
  // to 0.34, so e_th = 134.85 K x mean c_p (0.2936786 cal/(g K)) x 4184.
  const double Y[4] = {1, 0, 0, 0};
  const double cp_lo = 0.24 + 0.10 * 5.15 / 140;
  EXPECT_NEAR(thermal_energy(th, Y, 433.0), 134.85 * 0.5 * (cp_lo + 0.34) * 4184, 1e-6);
  EXPECT_NEAR(mixture_heat_capacity(th, Y, 433.0), 0.34 * 4184, 1e-9);
  // Conductivity: pure HMX at 293 K is 1.23e-3 cal/(cm s K) = 0.514632 W/(m K); constant above 623 K.
  EXPECT_NEAR(mixture_conductivity(th, Y, 293.0), 1.23e-3 * 418.4, 1e-12);
  EXPECT_NEAR(mixture_conductivity(th, Y, 2000.0), 7.0e-4 * 418.4, 1e-12);
}

TEST(Thermal, TemperatureInverseRoundTrips) {
  const ThermalParams th = hmx_thermal_table();
  const double mixes[3][4] = {{1, 0, 0, 0}, {0, 0.5, 0.5, 0}, {0.05, 0.05, 0.1, 0.8}};
  for (const auto& Y : mixes)
    for (double T = 200; T < 6000; T *= 1.13) {
      const double e = thermal_energy(th, Y, T);
      EXPECT_NEAR(temperature_from_energy(th, Y, e), T, 1e-9 * T) << "T " << T;
    }
  ThermalParams cv;
  cv.kind = ThermalKind::constant_cv;
  cv.cv = 2076;
  cv.T0 = 298.14;
  const double Y[4] = {1, 0, 0, 0};
  // Estane (SPEC §2.2): T = T0 + e / c_v.
  EXPECT_NEAR(temperature_from_energy(cv, Y, 2076 * 100.0), 398.14, 1e-9);
  EXPECT_NEAR(thermal_energy(cv, Y, 398.14), 207600.0, 1e-6);
}

TEST(Thermal, SegmentHintGivesTheSameTemperatureAndBracketsIt) {
  // The hint only skips the search: for every hint, right or wrong, the temperature must be
  // bit for bit the unhinted one, the segment returned must bracket it, and c_p with that
  // segment must equal c_p found by search.
  const ThermalParams th = hmx_thermal_table();
  const Real compositions[3][4] = {{1, 0, 0, 0}, {0.2, 0.3, 0.4, 0.1}, {0, 0, 0, 1}};
  for (const auto& Y : compositions)
    for (double T = 250; T < 2500; T += 7.3) {
      const Real e = thermal_energy(th, Y, T);
      const Real reference = temperature_from_energy(th, Y, e);
      for (int hint = 0; hint <= th.n_cp; ++hint) {
        int segment = hint;
        const Real hinted = temperature_from_energy(th, Y, e, &segment);
        ASSERT_EQ(hinted, reference) << "T " << T << " hint " << hint;
        if (segment >= 1 && segment < th.n_cp) {
          EXPECT_LE(th.cp_T[segment - 1], hinted * (1 + 1e-15));
          EXPECT_GE(th.cp_T[segment] * (1 + 1e-15), hinted);
        } else {
          EXPECT_TRUE(segment == 0 ? hinted <= th.cp_T[0] : hinted >= th.cp_T[th.n_cp - 1]);
        }
        ASSERT_EQ(mixture_heat_capacity(th, Y, hinted, segment), mixture_heat_capacity(th, Y, hinted));
      }
    }
}
