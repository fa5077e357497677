// Tarver 3-step verification (issue 3): constant-volume adiabatic explosion of HMX from
// T0 = 800 ... 1200 K. The time to thermal runaway (T first reaching 2000 K) from the code's
// RKF45 cell integrator must agree within 1 % with an independent integration written here:
// classical RK4 on (Y1..Y4, T) with the temperature equation
//   c_p,mix dT/dt = q - sum_i (dY_i/dt) h_i(T),   h_i(T) = integral_{T0}^{T} c_p,i
// (no energy inversion), h_i tabulated by the trapezoid rule on a 0.01 K grid from Table A2,
// and the step chosen so that T changes by at most 0.05 K per step; halving that bound must
// change the runaway time by less than 1e-4 (checked), so the reference is converged well
// beyond the 1 % tolerance. The species sum stays 1 and e + e_chem is conserved.
// A whole run of inputs/verification/adiabatic_explosion.xml through the solver's Strang
// splitting checks the same time from the run's history (max_temperature column).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <vector>

#include "chemistry/rkf45_cell.hpp"
#include "core/error.hpp"
#include "run_helpers.hpp"
#include "test_paths.hpp"
#include "solver/hmx_thermal_table.hpp"

using namespace pbxshock;

namespace {

constexpr double runaway_temperature = 2000.0;

// --- The independent reference ------------------------------------------------------------
struct Reference {
  std::vector<double> h[4];  // h_i on the grid
  double T_lo = 200, dT = 0.01;
  Reference() {
    const double Tn[6] = {293, 433, 533, 623, 773, 1273};
    const double cp[4][6] = {{0.24, 0.34, 0.40, 0.46, 0.55, 0.55},
                             {0.22, 0.31, 0.36, 0.42, 0.50, 0.50},
                             {0.24, 0.27, 0.29, 0.31, 0.35, 0.42},
                             {0.27, 0.28, 0.29, 0.30, 0.31, 0.35}};
    const int n = int((8000 - T_lo) / dT);
    for (int s = 0; s < 4; ++s) {
      h[s].resize(n + 1);
      h[s][0] = 0;
      for (int m = 1; m <= n; ++m) h[s][m] = h[s][m - 1] + 0.5 * dT * (cp_of(s, T_lo + (m - 1) * dT, Tn, cp) + cp_of(s, T_lo + m * dT, Tn, cp));
      const double shift = value(s, 298.15);
      for (auto& v : h[s]) v -= shift;
    }
  }
  static double cp_of(int s, double T, const double* Tn, const double (*cp)[6]) {
    if (T <= Tn[0]) return 4184 * cp[s][0];
    for (int m = 1; m < 6; ++m)
      if (T < Tn[m]) return 4184 * (cp[s][m - 1] + (cp[s][m] - cp[s][m - 1]) * (T - Tn[m - 1]) / (Tn[m] - Tn[m - 1]));
    return 4184 * cp[s][5];
  }
  double value(int s, double T) const {
    const double f = (T - T_lo) / dT;
    const int m = int(f);
    return h[s][m] + (f - m) * (h[s][m + 1] - h[s][m]);
  }
  double cp(int s, double T) const { return (value(s, T + 0.5 * dT) - value(s, T - 0.5 * dT)) / dT; }

  // d/dt of (Y1..Y4, T): SPEC §3 rates with its constants typed in again here.
  void rhs(const double* y, double* f) const {
    const double R = 1.98720, T = y[4];
    const double k1 = std::exp(48.7 - 52700 / (R * T)), k2 = std::exp(37.3 - 44100 / (R * T)), k3 = std::exp(28.1 - 34100 / (R * T));
    const double r1 = y[0] * k1, r2 = y[1] * k2, r3 = y[2] * y[2] * k3;
    const double dY[4] = {-r1, r1 - r2, r2 - r3, r3};
    const double q = -4184 * (100 * r1 - 300 * r2 - 1200 * r3);
    double cpm = 0, sink = 0;
    for (int s = 0; s < 4; ++s) {
      cpm += y[s] * cp(s, T);
      sink += dY[s] * value(s, T);
      f[s] = dY[s];
    }
    f[4] = (q - sink) / cpm;
  }

  double runaway_time(double T0, double max_dT) const {
    double y[5] = {1, 0, 0, 0, T0}, t = 0, h = 1e-15;
    for (long n = 0; n < 200000000; ++n) {
      double k1[5], k2[5], k3[5], k4[5], z[5];
      rhs(y, k1);
      // Step so that T moves by at most max_dT (and Y1 by at most 1e-3), growing gently.
      double rate = std::fabs(k1[4]) / max_dT;
      rate = std::max(rate, std::fabs(k1[0]) / 1e-3);
      h = std::min(2 * h, 1.0 / rate);
      for (int m = 0; m < 5; ++m) z[m] = y[m] + 0.5 * h * k1[m];
      rhs(z, k2);
      for (int m = 0; m < 5; ++m) z[m] = y[m] + 0.5 * h * k2[m];
      rhs(z, k3);
      for (int m = 0; m < 5; ++m) z[m] = y[m] + h * k3[m];
      rhs(z, k4);
      const double T_old = y[4];
      for (int m = 0; m < 5; ++m) y[m] += h / 6 * (k1[m] + 2 * k2[m] + 2 * k3[m] + k4[m]);
      t += h;
      if (y[4] >= runaway_temperature) return t - h * (y[4] - runaway_temperature) / (y[4] - T_old);
    }
    return -1;
  }
};

// --- The code under test: integrate_chemistry over output intervals ------------------------
struct CodeRun {
  double t_runaway = -1, max_species_error = 0, max_energy_error = 0;
};

CodeRun code_runaway(double T0, double t_ref) {
  const ThermalParams th = hmx_thermal_table();
  const TarverParams c;
  ChemistryControl ctl;
  ctl.max_substeps = 100000000;
  Real Y[4] = {1, 0, 0, 0};
  Real e_th = thermal_energy(th, Y, T0);
  const double invariant = e_th + chemical_energy(c, Y);
  CodeRun out;
  const int intervals = 4000;
  const double dt = 2 * t_ref / intervals;
  double T_old = T0;
  for (int n = 0; n < intervals; ++n) {
    const ChemistryResult r = integrate_chemistry(c, th, ctl, Y, e_th, dt, frozen_temperature(c, dt));  // as the solver
    EXPECT_TRUE(r.ok);
    const double T = temperature_from_energy(th, Y, e_th);
    out.max_species_error = std::max(out.max_species_error, std::fabs(Y[0] + Y[1] + Y[2] + Y[3] - 1));
    out.max_energy_error = std::max(out.max_energy_error, std::fabs(e_th + chemical_energy(c, Y) - invariant) / std::fabs(invariant));
    if (out.t_runaway < 0 && T >= runaway_temperature) out.t_runaway = (n + (runaway_temperature - T_old) / (T - T_old)) * dt;
    T_old = T;
  }
  return out;
}

}  // namespace

TEST(Tarver, RatesAndHeatHandValues) {
  // At T = 1000 K, Y = (0.5, 0.3, 0.2, 0): r1 = 0.5 exp(48.7 - 52700/(1.9872*1000)), etc.
  const TarverParams c;
  const Real Y[4] = {0.5, 0.3, 0.2, 0};
  const TarverRates r = tarver_rates(c, Y, 1000.0);
  const double r1 = 0.5 * std::exp(48.7 - 52700 / 1987.20), r2 = 0.3 * std::exp(37.3 - 44100 / 1987.20),
               r3 = 0.04 * std::exp(28.1 - 34100 / 1987.20);
  EXPECT_NEAR(r.dY[0] / -r1, 1.0, 1e-12);
  EXPECT_NEAR(r.dY[1] / (r1 - r2), 1.0, 1e-12);
  EXPECT_NEAR(r.dY[3] / r3, 1.0, 1e-12);
  EXPECT_NEAR(r.heat / (-4184 * (100 * r1 - 300 * r2 - 1200 * r3)), 1.0, 1e-12);
  EXPECT_NEAR(r.dY[0] + r.dY[1] + r.dY[2] + r.dY[3], 0.0, 1e-12 * r1);
}

TEST(Tarver, FrozenCellsAreBelowTheRateThreshold) {
  // The defining property of frozen_temperature, checked on the rate constants themselves:
  // k_i(T_f) dt <= 1e-18 for all three reactions, with equality for the limiting one.
  const TarverParams c;
  const ThermalParams th = hmx_thermal_table();
  auto k = [&](int i, double T) { return std::exp(c.lnZ[i] - c.E_over_R[i] / T); };
  for (double dt : {6.5e-11, 1e-9, 1e-6}) {
    const double T_f = frozen_temperature(c, dt);
    double largest = 0;
    for (int i = 0; i < 3; ++i) {
      EXPECT_LE(k(i, T_f) * dt, 1e-18 * (1 + 1e-12)) << "reaction " << i + 1 << " dt " << dt;
      largest = std::max(largest, k(i, T_f) * dt);
    }
    EXPECT_NEAR(largest / 1e-18, 1.0, 1e-9) << dt;
    // Just below T_f the cell is left bitwise as it was; the Euler step it skips would have
    // changed no mass fraction by more than 2e-18. Just above, it is integrated.
    for (double T : {T_f - 1.0, T_f + 1.0}) {
      const Real Y0[4] = {0.9, 0.06, 0.03, 0.01};
      Real Y[4] = {Y0[0], Y0[1], Y0[2], Y0[3]}, Y_euler[4] = {Y0[0], Y0[1], Y0[2], Y0[3]};
      const Real e0 = thermal_energy(th, Y0, T);
      Real e = e0, e_euler = e0;
      ChemistryControl ctl;
      const ChemistryResult r = integrate_chemistry(c, th, ctl, Y, e, dt, T_f);
      integrate_chemistry(c, th, ctl, Y_euler, e_euler, dt, 0.0);
      if (T < T_f) {
        EXPECT_EQ(r.substeps, 0);
        for (int s = 0; s < 4; ++s) {
          EXPECT_EQ(Y[s], Y0[s]);
          EXPECT_LE(std::fabs(Y_euler[s] - Y0[s]), 2e-18);
        }
        EXPECT_EQ(e, e0);
      } else {
        EXPECT_GE(r.substeps, 1);
      }
    }
  }
  // A step so short that Z_i dt < 1e-18 for every reaction: frozen at any temperature.
  EXPECT_GT(frozen_temperature(c, 1e-40), 1e299);
}

TEST(Tarver, AdiabaticExplosionRunawayTimes) {
  const Reference ref;
  for (double T0 : {800.0, 900.0, 1000.0, 1100.0, 1200.0}) {
    const double t_ref = ref.runaway_time(T0, 0.05);
    const double t_half = ref.runaway_time(T0, 0.025);
    ASSERT_GT(t_ref, 0);
    EXPECT_NEAR(t_half / t_ref, 1.0, 1e-4) << "reference not converged at T0 " << T0;
    const CodeRun run = code_runaway(T0, t_ref);
    std::cout << "T0 " << T0 << " K: runaway at " << run.t_runaway << " s (reference " << t_ref << " s, "
              << (run.t_runaway / t_ref - 1) * 100 << " %), species-sum error " << run.max_species_error
              << ", energy error " << run.max_energy_error << std::endl;
    EXPECT_NEAR(run.t_runaway / t_ref, 1.0, 1e-2) << "T0 " << T0;
    EXPECT_LT(run.max_species_error, 1e-12);
    EXPECT_LT(run.max_energy_error, 1e-12);
  }
}

TEST(Tarver, AdiabaticExplosionThroughTheSolver) {
  // The shipped deck: Strang-split chemistry in the time loop, T from the history file.
  const Reference ref;
  const double t_ref = ref.runaway_time(1000.0, 0.05);
  auto deck = testing_helpers::shipped_deck("inputs/verification/adiabatic_explosion.xml");
  deck.sublist("Output").set("directory", testing_helpers::test_output_path("adiabatic_explosion_test"));
  std::ostringstream log;
  auto sim = testing_helpers::run_deck_list(deck, log);
  const auto rows = testing_helpers::csv_rows(testing_helpers::test_output_path("adiabatic_explosion_test/history.csv"));
  ASSERT_GT(rows.size(), 1000u);
  // Columns: step,time,dt,mass,momentum_x,momentum_y,momentum_z,energy,final_gas_mass,max_temperature
  double t_run = -1, F_prev = 0;
  const double area = 1e-6, F_max = 1900 * area;
  for (size_t n = 1; n < rows.size(); ++n) {
    const double T0 = rows[n - 1][9], T1 = rows[n][9];
    if (t_run < 0 && T1 >= 2000 && T0 < 2000) t_run = rows[n - 1][1] + (rows[n][1] - rows[n - 1][1]) * (2000 - T0) / (T1 - T0);
    EXPECT_GE(rows[n][8], F_prev - 1e-15 * F_max);  // F(t) never decreases in a closed system
    EXPECT_LE(rows[n][8], F_max * (1 + 1e-12));     // nor exceeds the HMX mass
    F_prev = rows[n][8];
  }
  std::cout << "solver runaway at " << t_run << " s (reference " << t_ref << " s); F(end) = " << F_prev << " kg/m of "
            << F_max << std::endl;
  EXPECT_NEAR(t_run / t_ref, 1.0, 1e-2);
  EXPECT_GT(F_prev, 0.5 * F_max);  // after runaway most of the mass is final gas
}

TEST(Tarver, NonConvergingCellIsReportedNotHidden) {
  // One substep allowed: a 1500 K cell cannot finish its half step. The run must stop with the
  // cell, its state and the substep count, and leave the failing state in a field dump.
  auto deck = testing_helpers::shipped_deck("inputs/verification/adiabatic_explosion.xml");
  deck.sublist("Material").sublist("Tarver").set("max_substeps", 1);
  deck.sublist("Initial Condition").sublist("Uniform").set("temperature", 1500.0);
  deck.sublist("Output").set("directory", testing_helpers::test_output_path("chemistry_failure_test"));
  std::ostringstream log;
  try {
    testing_helpers::run_deck_list(deck, log);
    FAIL() << "the run did not stop";
  } catch (const CollectiveRunError& e) {
    const std::string m = e.what();
    std::cout << m << std::endl;
    EXPECT_NE(m.find("chemistry did not converge in patch 0 cell (0,0,0)"), std::string::npos) << m;
    EXPECT_NE(m.find("RKF45 substeps (limit 1)"), std::string::npos) << m;
    EXPECT_NE(m.find("T 1500 K"), std::string::npos) << m;
    EXPECT_NE(m.find("at step 0"), std::string::npos) << m;
    EXPECT_TRUE(std::filesystem::exists(testing_helpers::test_output_path("chemistry_failure_test/fields_000001.h5")));
  }
}
