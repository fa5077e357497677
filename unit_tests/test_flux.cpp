// Flux point tests: the Euler flux against hand values, consistency of the split ENO3 flux
// (identical cells give back the physical flux, Lax-Wendroff consistency), and a uniform flow
// across patch boundaries that must stay uniform to round-off.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "flux/material_flux.hpp"
#include "recon/eno3.hpp"
#include "material_fixtures.hpp"
#include "run_helpers.hpp"

using namespace pbxshock;

TEST(EulerFlux, HandValues) {
  // rho = 2, u = (3, -1, 0.5), p = 5, gamma = 1.4: E = p/(gamma-1) + rho|u|^2/2 = 12.5 + 10.25.
  MaterialModel eos;  // ideal gas, gamma 1.4
  const Real q[5] = {2.0, 6.0, -2.0, 1.0, 12.5 + 10.25};
  const Primitive w = primitive_from_conserved(flux_model(eos), q);
  EXPECT_NEAR(w.p, 5.0, 1e-12);
  Real f[5];
  material_flux<0>(w, q, 5, f);
  EXPECT_NEAR(f[0], 6.0, 1e-12);             // rho u
  EXPECT_NEAR(f[1], 2 * 9 + 5.0, 1e-12);      // rho u^2 + p
  EXPECT_NEAR(f[2], -6.0, 1e-12);            // rho u v
  EXPECT_NEAR(f[4], (22.75 + 5) * 3, 1e-12);  // (E + p) u
  material_flux<1>(w, q, 5, f);
  EXPECT_NEAR(f[0], -2.0, 1e-12);
  EXPECT_NEAR(f[2], 2 * 1 + 5.0, 1e-12);
  material_flux<2>(w, q, 5, f);
  EXPECT_NEAR(f[3], 2 * 0.25 + 5.0, 1e-12);
  EXPECT_NEAR(signal_speed<0>(w), 3 + std::sqrt(1.4 * 5 / 2), 1e-12);
}

TEST(EulerFlux, StressEntersMomentumAndEnergyFluxes) {
  // An HMX cell (plane strain, one elastic branch, G = 10 GPa): rho = 2000, u = (100, -50),
  // S = (xx, yy, zz, xy) = (2e8, -1e8, -1e8, 5e7) Pa, stored as rho S. SPEC §1:
  // F_x(rho u_i) = rho u_i u_x + p delta_ix - S_ix; F_x(rho E) = (rho E + p) u_x - S_ix u_i;
  // F_x(rho S) = rho S u_x; c_L^2 = c^2 + 4 G / (3 rho).
  const MaterialModel m = testing_helpers::hmx_elastic_plastic();
  ASSERT_EQ(m.vars.nvar, 9);
  const double rho = 2000, e = 1e6, S[4] = {2e8, -1e8, -1e8, 5e7};
  Real q[9] = {rho, rho * 100, rho * -50, 0, rho * (e + 0.5 * (100 * 100 + 50 * 50))};
  for (int c = 0; c < 4; ++c) q[5 + c] = rho * S[c];
  const Primitive w = primitive_from_conserved(flux_model(m), q);
  const double p = eos_pressure(m.eos, rho, e);
  EXPECT_NEAR(w.p, p, 1e-6);
  EXPECT_NEAR(w.c2, eos_sound_speed_sq(m.eos, rho, e) + 4.0 / 3.0 * 10e9 / rho, 1e-6);
  Real f[9];
  material_flux<0>(w, q, 9, f);
  EXPECT_NEAR(f[1], rho * 100 * 100 + p - 2e8, 1e-3);
  EXPECT_NEAR(f[2], rho * -50 * 100 - 5e7, 1e-3);
  EXPECT_NEAR(f[4], (q[4] + p) * 100 - (2e8 * 100 + 5e7 * -50), 1e-2);
  EXPECT_NEAR(f[5], rho * 2e8 * 100, 1e-2);
  material_flux<1>(w, q, 9, f);
  EXPECT_NEAR(f[1], rho * 100 * -50 - 5e7, 1e-3);
  EXPECT_NEAR(f[2], rho * 50 * 50 + p + 1e8, 1e-3);
  EXPECT_NEAR(f[4], (q[4] + p) * -50 - (5e7 * 100 + -1e8 * -50), 1e-2);
}

TEST(EulerFlux, SplitEno3IsConsistent) {
  // Five identical cells: f+ + f- = (F + a q)/2 + (F - a q)/2 = F for any alpha and bias.
  MaterialModel eos;
  eos.eos.kind = EosKind::stiffened_gas;
  eos.eos.gamma = 4.4;
  eos.eos.p_inf = 6e8;
  const Real q[5] = {1000.0, 500.0, 0.0, 0.0, 0.0};
  Real qq[5] = {q[0], q[1], q[2], q[3], eos_internal_energy(eos.eos, 1000.0, 1e8) * 1000.0 + 0.5 * 500.0 * 500.0 / 1000.0};
  const Primitive w = primitive_from_conserved(flux_model(eos), qq);
  Real f[5];
  material_flux<0>(w, qq, 5, f);
  const Real alpha = signal_speed<0>(w);
  for (Real bias : {1.0, 2.0})
    for (int v = 0; v < 5; ++v) {
      const Real plus = 0.5 * (f[v] + alpha * qq[v]), minus = 0.5 * (f[v] - alpha * qq[v]);
      const Real face = eno3_right_face(plus, plus, plus, plus, plus, bias) + eno3_right_face(minus, minus, minus, minus, minus, bias);
      EXPECT_NEAR(face, f[v], 1e-12 * (std::fabs(f[v]) + alpha * std::fabs(qq[v]))) << "var " << v;
    }
  (void)q;
}

TEST(EulerFlux, UniformFlowStaysUniformAcrossPatches) {
  // Periodic 2D uniform flow with velocity (0.7, -0.4): every face flux is the same, so the
  // state must not change anywhere, patch boundaries included.
  const auto deck = testing_helpers::small_deck("uniform_flow")
                        .set("Time/end_time", 0.2)
                        .set("Mesh/cells_x", 24)
                        .set("Mesh/cells_y", 16)
                        .set("Mesh/patch_cells_x", 8)
                        .set("Mesh/patch_cells_y", 8)
                        .set("Boundary/x_low", "periodic")
                        .set("Boundary/x_high", "periodic")
                        .set("Boundary/y_low", "periodic")
                        .set("Boundary/y_high", "periodic")
                        .set("Initial Condition/Uniform/density", 1.3)
                        .set("Initial Condition/Uniform/velocity_x", 0.7)
                        .set("Initial Condition/Uniform/velocity_y", -0.4)
                        .set("Initial Condition/Uniform/pressure", 2.0);
  std::ostringstream log;
  auto sim = testing_helpers::run_deck(deck, log);
  ASSERT_GT(sim->clock().step, 5);
  for (int field : {0, 1, 2, 4}) {
    const double expect[5] = {1.3, 0.7, -0.4, 0, 2.0};
    for (double v : testing_helpers::samples(*sim, field).value) EXPECT_NEAR(v, expect[field], 1e-13) << "field " << field;
  }
}
