// HMX melting (issue 3, SPEC §2.1): Tm(p) at a few pressures by hand, the switch of a cell's
// strength above Tm (branch stress removed, liquid viscosity on), and the liquid's viscous
// stress through the solver's stress-rate kernel: in simple shear u_x = gdot y the viscous
// shear stress is mu gdot and its work heats the liquid at mu gdot^2 (Batchelor, "An
// Introduction to Fluid Dynamics", eq. 3.4.5), with no elastic stress built up.
#include <gtest/gtest.h>

#include <cmath>

#include "material_fixtures.hpp"
#include "stress/stress_rate.hpp"
#include "stress/stress_update.hpp"
#include "thermal/conduction.hpp"

using namespace pbxshock;

namespace {
MaterialModel melting_hmx(ViscosityLaw law) {
  MaterialModel m = testing_helpers::hmx_elastic_plastic();
  m.strength.melt.enabled = true;
  m.strength.melt.law = law;
  m.strength.melt.mu_ref = 0.5;
  return m;
}
// Conserved state of a still HMX cell at (rho, T) with deviatoric stress S (xx, yy, zz, xy).
void still_cell(const MaterialModel& m, double rho, double T, const double* S, Real* q) {
  const Real Y[4] = {1, 0, 0, 0};
  q[0] = rho;
  q[1] = q[2] = q[3] = 0;
  q[4] = rho * (eos_cold_energy(m.eos, rho) + thermal_energy(m.thermal, Y, T));
  for (int c = 0; c < 4; ++c) q[5 + c] = rho * S[c];
}
}  // namespace

TEST(Melting, MeltTemperatureHandValues) {
  // Tm = 551 (1 + p / 0.305 GPa)^(1/3.27): by hand (Python) 551, 681.0981513, 859.4348623,
  // 1319.697508 K at p = 0, 0.305, 1, 5 GPa.
  const MeltParams m;
  EXPECT_NEAR(melt_temperature(m, 0.0), 551.0, 1e-9);
  EXPECT_NEAR(melt_temperature(m, 0.305e9), 681.0981513307693, 1e-9);
  EXPECT_NEAR(melt_temperature(m, 1e9), 859.4348623323988, 1e-9);
  EXPECT_NEAR(melt_temperature(m, 5e9), 1319.6975081933222, 1e-9);
  // Arrhenius default law: mu = 0.5 exp(1e4 / 8.314462618 (1/1200 - 1/551)) = 0.153557695 Pa s.
  MeltParams a;
  a.mu_ref = 0.5;
  EXPECT_NEAR(liquid_viscosity(a, 1200.0, 0.0), 0.15355769534074046, 1e-12);
}

TEST(Melting, NoMeltingOfColdHmxInTension) {
  // Tension: Tm is held at Tm0 = 551 K below p_ref = 0 (docs/materials.md); the compression
  // law, followed there, would give 0 K below -0.305 GPa (and NaN from the power).
  const MeltParams mp;
  for (double p : {-1e-3, -0.1e9, -0.305e9, -1e9, -5e9}) EXPECT_EQ(melt_temperature(mp, p), 551.0) << p;
  EXPECT_NEAR(melt_temperature(mp, 1e-3), 551.0, 1e-6);  // continuous at p_ref
  // A cold crystal (300 K) stretched to about -1 GPa keeps its deviatoric stress and has no
  // liquid viscosity.
  const MaterialModel m = melting_hmx(ViscosityLaw::constant);
  const double S[4] = {50e6, -30e6, -20e6, 40e6};
  double rho = 1900;
  Real q[9];
  for (int it = 0; it < 200; ++it) {  // the density of -1 GPa at 300 K, by fixed-point steps
    still_cell(m, rho, 300.0, S, q);
    const double p = eos_pressure(m.eos, rho, q[4] / q[0]);
    rho *= 1 - (p + 1e9) / 1e11;  // relaxes p toward -1 GPa (dp/drho rho ~ 1.6e10 Pa: contracts)
  }
  still_cell(m, rho, 300.0, S, q);
  const double p = eos_pressure(m.eos, rho, q[4] / q[0]);
  ASSERT_NEAR(p, -1e9, 1e7);
  constrain_cell_stress(m, q);
  EXPECT_NE(q[5], 0.0);  // still solid: S kept (within yield, so unchanged)
  EXPECT_NEAR(q[5] / rho, S[0], 1e-6 * S[0]);
  EXPECT_EQ(cell_viscosity(m, 300.0, p), 0.0);
  // Hot enough to melt at zero pressure, it melts in tension too.
  EXPECT_GT(cell_viscosity(m, 600.0, p), 0.0);
}

TEST(Melting, CellSwitchesToLiquidAboveTm) {
  const MaterialModel m = melting_hmx(ViscosityLaw::constant);
  // At 1780 kg/m3 (expanded HMX) the pressure stays low enough for Tm to be crossed.
  const double S[4] = {50e6, -30e6, -20e6, 40e6}, rho = 1780;
  int solids = 0, liquids = 0;
  for (double T : {500.0, 800.0, 1100.0, 1400.0, 1700.0}) {
    Real q[9];
    still_cell(m, rho, T, S, q);
    const double e = q[4] / q[0], p = eos_pressure(m.eos, rho, e);
    const double Tm = p > 0 ? 551.0 * std::pow(1 + p / 0.305e9, 1 / 3.27) : 551.0;  // held at Tm0 in tension
    constrain_cell_stress(m, q);
    const bool liquid = T > Tm;
    std::cout << "T " << T << " K, p " << p << " Pa, Tm " << Tm << " K: " << (liquid ? "liquid" : "solid") << std::endl;
    EXPECT_EQ(q[5] == 0 && q[8] == 0, liquid) << "T " << T;
    EXPECT_NEAR(cell_viscosity(m, T, p), liquid ? 0.5 : 0.0, 1e-15);
    (liquid ? liquids : solids) += 1;
  }
  EXPECT_GT(solids, 0);
  EXPECT_GT(liquids, 0);
}

TEST(Melting, LiquidShearStressAndViscousHeating) {
  const MaterialModel m = melting_hmx(ViscosityLaw::constant);
  const auto mesh_ptr = testing_helpers::single_patch_mesh(m);
  const Mesh& mesh = *mesh_ptr;
  const auto& s = mesh.shape();
  Pack5 u("u", 1, 9, s.total(2), s.total(1), s.total(0)), du("du", 1, 9, s.total(2), s.total(1), s.total(0));
  Pack4 T("T", 1, s.total(2), s.total(1), s.total(0)), eta("eta", 1, s.total(2), s.total(1), s.total(0));
  const double rho = 1780, gdot = 1e8, T_cell = 1700, mu = 0.5;  // liquid (see the test above)
  auto h = Kokkos::create_mirror_view(u);
  const double S0[4] = {0, 0, 0, 0};
  for (int j = 0; j < s.total(1); ++j)
    for (int i = 0; i < s.total(0); ++i) {
      Real q[9];
      still_cell(m, rho, T_cell, S0, q);
      const double y = (j - s.ng[1] + 0.5) * 1e-6, ux = gdot * y;
      q[1] = rho * ux;
      q[4] += 0.5 * rho * ux * ux;
      for (int v = 0; v < 9; ++v) h(0, v, 0, j, i) = q[v];
    }
  Kokkos::deep_copy(u, h);
  compute_temperature(m, s, u, T, Pack4());
  compute_cell_viscosity(m, s, u, T, eta);
  add_stress_rate(m, s, u, T, eta, mesh.dx(), du);
  auto hd = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), du);
  for (int j = s.begin(1); j < s.end(1); ++j)
    for (int i = s.begin(0); i < s.end(0); ++i) {
      EXPECT_NEAR(hd(0, cons::energy, 0, j, i) / (mu * gdot * gdot), 1.0, 1e-9);  // heating mu gdot^2
      EXPECT_NEAR(hd(0, cons::mom_x, 0, j, i), 0.0, 1e-6 * mu * gdot / 1e-6);   // uniform stress: no force
      for (int c = 0; c < 4; ++c) EXPECT_EQ(hd(0, 5 + c, 0, j, i), 0.0);         // no elastic stress in a liquid
    }
}
