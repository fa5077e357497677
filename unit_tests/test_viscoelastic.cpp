// Generalized Maxwell (Prony) verification (issue 3, SPEC §2.2):
//  - a shear-strain ramp through the solver's own stress-rate kernel reproduces the exact
//    response of the series, S_xy(t) = sum_i G_i gdot tau_i (1 - exp(-t_r/tau_i)) exp(-(t - t_r)/tau_i)
//    (the step response G(t) gamma convolved with the ramp), branch by branch;
//  - the lumped model matches the full one on a shock run (inputs/verification/maxwell_shock.xml):
//    mean difference below 1e-3 and max below 1e-2 of the jump across the shock; so does the
//    rule that makes the fastest branch a viscosity, on the corner deck's binder shock;
//  - the box spectrum and the lumping rule by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "material_fixtures.hpp"
#include "run_helpers.hpp"
#include "test_paths.hpp"
#include "solver/maxwell_spectrum.hpp"
#include "stress/stress_rate.hpp"
#include "sanitizer_skip.hpp"

using namespace pbxshock;

TEST(Maxwell, BoxSpectrumAndLumpingByHand) {
  const auto b = box_spectrum(22, 1e9, 2e6, 1e-11, 1e10);
  ASSERT_EQ(b.size(), 23u);
  EXPECT_TRUE(std::isinf(b[0].tau));
  EXPECT_DOUBLE_EQ(b[0].G, 2e6);
  EXPECT_NEAR(b[1].tau, 1e-11, 1e-24);
  EXPECT_NEAR(b[12].tau / 1.0, 1.0, 1e-12);  // tau_i = 10^(i-12)
  EXPECT_NEAR(b[22].tau / 1e10, 1.0, 1e-12);
  double G = 0;
  for (const auto& x : b) G += x.G;
  EXPECT_NEAR(G, 1e9, 1e-3);  // G(0) = G_glassy
  // End time 5e-8 s, factor 100: tau > 5e-6 s joins the elastic branch (1e-5 ... 1e10: 16 of
  // them, plus G_0); nothing is viscous.
  LumpingRule rule;
  rule.elastic_above = 5e-6;
  const StrengthParams s = lump_spectrum(b, rule, nullptr);
  EXPECT_EQ(s.n_branches, 1 + 6);
  EXPECT_NEAR(s.G[0], 2e6 + 16 * (1e9 - 2e6) / 22, 1e-3);
  EXPECT_EQ(s.inv_tau[0], 0.0);
  EXPECT_NEAR(s.inv_tau[1], 1e11, 1e-3);
  EXPECT_NEAR(shear_modulus(s), 1e9, 1e-3);  // lumping keeps the glassy modulus
  rule.viscous_below = 5e-11;                // now the 1e-11 branch is a viscosity G tau
  const StrengthParams v = lump_spectrum(b, rule, nullptr);
  EXPECT_EQ(v.n_branches, 6);
  EXPECT_NEAR(v.viscosity, (1e9 - 2e6) / 22 * 1e-11, 1e-18);
}

namespace {
// A shear-strain ramp in the plane (a, b): the velocity u_a = gdot x_b is set in every cell of
// one patch, ghosts included, so the central-difference gradient is exact. The branch
// stresses are advanced with RK4 (step h) on the kernel's rate; density and velocity are held
// (the kernel adds no rate to them here). S_ab is checked against the series, and the
// components with the third axis against 0.
void shear_ramp_matches_series(int dim, int a, int b, double h) {
  MaterialModel m;
  m.eos.kind = EosKind::us_up;
  m.eos.rho0 = 1190;
  LumpingRule none;
  none.enabled = false;
  m.strength = lump_spectrum(box_spectrum(22, 1e9, 2e6, 1e-11, 1e10), none, nullptr);
  m.vars = make_layout(dim, m.strength.n_branches, false);
  const auto mesh_ptr = testing_helpers::single_patch_mesh(m, dim);
  const Mesh& mesh = *mesh_ptr;
  const auto& s = mesh.shape();
  const int nv = m.vars.nvar;
  auto pack = [&](const char* label) { return Pack5(std::string(label), 1, nv, s.total(2), s.total(1), s.total(0)); };
  Pack5 u = pack("u"), k[4], w = pack("w");
  for (auto& kk : k) kk = pack("k");
  const double rho = 1190, gdot = 1e7, t_ramp = 1e-13;
  auto set_velocity = [&](Pack5& v, double rate) {
    auto hv = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
    for (int kk = 0; kk < s.total(2); ++kk)
      for (int j = 0; j < s.total(1); ++j)
        for (int i = 0; i < s.total(0); ++i) {
          const int idx[3] = {i - s.ng[0], j - s.ng[1], kk - s.ng[2]};
          const double xb = (idx[b] + 0.5) * 1e-6, ua = rate * xb;
          hv(0, cons::density, kk, j, i) = rho;
          for (int d = 0; d < 3; ++d) hv(0, cons::momentum(d), kk, j, i) = d == a ? rho * ua : 0.0;
          hv(0, cons::energy, kk, j, i) = rho * 1e4 + 0.5 * rho * ua * ua;
        }
    Kokkos::deep_copy(v, hv);
  };
  set_velocity(u, gdot);
  Pack4 no_temperature;
  auto rate = [&](const Pack5& state, const Pack5& out) {
    Kokkos::deep_copy(out, 0.0);
    add_stress_rate(m, s, state, no_temperature, Pack4(), mesh.dx(), out);
  };
  auto for_stress_cells = [&](auto&& f) {
    for (int v = cons::count; v < nv; ++v)
      for (int kk = 0; kk < s.total(2); ++kk)
        for (int j = 0; j < s.total(1); ++j)
          for (int i = 0; i < s.total(0); ++i) f(v, kk, j, i);
  };
  auto rk4_step = [&]() {
    // Only the stress variables change: w = u + c h k_prev on them, hydro copied.
    const double c[4] = {0, 0.5, 0.5, 1};
    for (int st = 0; st < 4; ++st) {
      Kokkos::deep_copy(w, u);
      if (st > 0) {
        auto hw = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), w);
        auto hk = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), k[st - 1]);
        for_stress_cells([&](int v, int kk, int j, int i) { hw(0, v, kk, j, i) += c[st] * h * hk(0, v, kk, j, i); });
        Kokkos::deep_copy(w, hw);
      }
      rate(w, k[st]);
    }
    auto hu = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), u);
    Kokkos::View<Real*****, Layout, Kokkos::HostSpace> hk[4];
    for (int st = 0; st < 4; ++st) hk[st] = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), k[st]);
    for_stress_cells([&](int v, int kk, int j, int i) {
      hu(0, v, kk, j, i) += h / 6 * (hk[0](0, v, kk, j, i) + 2 * hk[1](0, v, kk, j, i) + 2 * hk[2](0, v, kk, j, i) + hk[3](0, v, kk, j, i));
    });
    Kokkos::deep_copy(u, hu);
  };
  double t = 0;
  const int ramp_steps = int(std::lround(t_ramp / h));
  for (int n = 0; n < ramp_steps; ++n, t += h) rk4_step();
  set_velocity(u, 0.0);  // hold the strain: gamma = gdot t_ramp = 1e-6
  const double checks[] = {1e-13, 1e-12, 1e-11, 3e-11, 1e-10};
  int next = 0;
  const int ab = stress_component(a, b);
  const int ci = s.ng[0] + 2, cj = s.ng[1] + 2, ck = dim == 3 ? s.ng[2] + 2 : 0;
  while (next < 5) {
    if (t >= checks[next] - 0.5 * h) {
      auto hu = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), u);
      double S = 0, exact = 0, other = 0;
      for (int br = 0; br < m.strength.n_branches; ++br) {
        S += hu(0, m.vars.stress(br, ab), ck, cj, ci) / rho;
        // The components with the third axis c: the shear's rotation mixes a and b only (the
        // Jaumann terms give S_aa and S_bb at second order in gamma), so these stay exactly 0.
        const int c = 3 - a - b;
        for (int d : {a, b, c})
          if (dim == 3 || d == c) other = std::max(other, std::fabs(hu(0, m.vars.stress(br, stress_component(d, c)), ck, cj, ci)) / rho);
        const double r = m.strength.inv_tau[br];
        exact += r == 0 ? m.strength.G[br] * gdot * t_ramp
                        : -m.strength.G[br] * gdot / r * std::expm1(-t_ramp * r) * std::exp(-(t - t_ramp) * r);
      }
      std::cout << dim << "D, plane " << a << b << ", t " << t << " s: S / gamma = " << S / (gdot * t_ramp)
                << " Pa (series " << exact / (gdot * t_ramp) << ")" << std::endl;
      EXPECT_NEAR(S / exact, 1.0, 1e-6) << "t " << t;
      EXPECT_EQ(other, 0.0);
      ++next;
    }
    rk4_step();
    t += h;
  }
}
}  // namespace

TEST(Maxwell, ShearRampReproducesTheSeries) { shear_ramp_matches_series(2, 0, 1, 1e-14); }

// The same in 3D in each of the three shear planes (issue 11): the stress components xy, xz
// and yz through the 3D stress-rate kernel. RK4 at 1e-13 s (tau_min / 100) keeps it short.
TEST(Maxwell, ShearRampReproducesTheSeriesInEveryPlaneIn3D) {
  shear_ramp_matches_series(3, 0, 1, 1e-13);
  shear_ramp_matches_series(3, 0, 2, 1e-13);
  shear_ramp_matches_series(3, 1, 2, 1e-13);
}

namespace {
// Max and mean differences of field f between two runs, relative to the jump across the
// shock in the first.
struct FieldDifference {
  double max = 0, mean = 0;
};
FieldDifference relative_difference(Simulation& reference, Simulation& other, const char* f) {
  const auto a = testing_helpers::samples(reference, f), b = testing_helpers::samples(other, f);
  double diff = 0, l1 = 0, scale = 0;
  for (size_t n = 0; n < a.value.size(); ++n) {
    diff = std::max(diff, std::fabs(a.value[n] - b.value[n]));
    l1 += std::fabs(a.value[n] - b.value[n]) / a.value.size();
    scale = std::max(scale, std::fabs(a.value[n] - a.value.back()));
  }
  return {diff / scale, l1 / scale};
}

// inputs/verification/maxwell_shock.xml as `edit` leaves it, with the lumping rule on or off,
// written under test_output/maxwell_<name>.
std::unique_ptr<Simulation> run_maxwell_shock(Teuchos::ParameterList deck, bool lumped, const std::string& name,
                                              std::ostream& log) {
  deck.sublist("Material").sublist("Maxwell").set("lumping", lumped);
  deck.sublist("Output").set("directory", testing_helpers::test_output_path("maxwell_" + name));
  return testing_helpers::run_deck_list(deck, log);
}
}  // namespace

TEST(Maxwell, LumpedMatchesFullOnAShock) {
  PBX_SKIP_UNDER_ASAN("two shock runs with 23 and 7 branches: 10 s with OpenMP, 165 s under ASan");
  std::unique_ptr<Simulation> run[2];
  std::ostringstream log;
  for (int lumped = 0; lumped < 2; ++lumped)
    run[lumped] = run_maxwell_shock(testing_helpers::shipped_deck("inputs/verification/maxwell_shock.xml"), lumped == 1,
                                    lumped ? "shock_lumped" : "shock_full", log);
  EXPECT_EQ(run[0]->solver().material().strength.n_branches, 23);
  EXPECT_EQ(run[1]->solver().material().strength.n_branches, 7);
  for (const char* f : {"pressure", "velocity_x", "stress_dev_xx", "density"}) {
    // The max sits at the shock front, where a tiny shift of the front shows up in full.
    const FieldDifference d = relative_difference(*run[0], *run[1], f);
    std::cout << f << ": |full - lumped| max " << d.max << ", mean " << d.mean << " of the jump" << std::endl;
    EXPECT_LT(d.max, 1e-2) << f;
    EXPECT_LT(d.mean, 1e-3) << f;
  }
  // The shock carries a deviatoric stress (the glassy response): the test is not vacuous.
  EXPECT_LT(testing_helpers::mean_over(*run[0], "stress_dev_xx", 2e-5, 6e-5), -1e6);
}

// The corner deck's shock in the binder (inputs/paper/corner.xml: Up = 2500 m/s, dx = 0.4 um,
// 15 ns) with viscous lumping, the rule docs/materials.md suggests for coarse runs of that
// deck: the 1e-11 s branch, which caps the time step at its tau, becomes a viscosity G tau
// (lump_viscous_below 2e-11 s). As a viscosity (4.5e-4 Pa s) it carries at most 2 G tau D
// ~ 2 MPa in the front, against ~20 GPa of shock pressure, and the viscous limit is off by
// ~tau / (front rise time ~ 1.7e-10 s). Three runs:
//  - all 23 branches (the reference; its time step is capped at the 1e-11 s tau);
//  - the rule at the same time step (Time/max_dt 1e-11): the model's own difference, held to
//    the bounds of the elastic lumping above;
//  - the rule at its CFL step (1.4e-11 s in 1D): fewer steps, and a front whose profile
//    differs by the CFL number's effect (measured 1.5 % of the jump at the front in p, not
//    asserted), held to the mean bound. In 2D at 0.4 um the CFL step is below 1e-11 s
//    (perf/RESULTS.md), so there the rule saves a branch, not steps.
TEST(Maxwell, ViscousLumpingMatchesFullOnTheCornerShock) {
  PBX_SKIP_UNDER_ASAN("three 1D shock runs with 23, 6 and 6 branches");
  std::ostringstream log;
  auto run = [&](bool lumped, double max_dt, const std::string& name) {
    auto deck = testing_helpers::shipped_deck("inputs/verification/maxwell_shock.xml");
    deck.sublist("Time").set("end_time", 15e-9).set("max_dt", max_dt);
    deck.sublist("Mesh").set("cells_x", 500);
    deck.sublist("Boundary").set("piston_speed", 2500.0);
    if (lumped) deck.sublist("Material").sublist("Maxwell").set("lump_viscous_below", 2e-11);
    return run_maxwell_shock(deck, lumped, "corner_shock_" + name, log);
  };
  auto full = run(false, 0, "full");
  auto same_dt = run(true, 1e-11, "lumped_same_dt");
  auto cfl_dt = run(true, 0, "lumped");
  EXPECT_EQ(full->solver().material().strength.n_branches, 23);
  // 15 ns x 100: tau > 1.5e-6 s is elastic (1e-5 ... 1e10 and G_0: one branch); 1e-11 is
  // viscous; 1e-10 ... 1e-6 stay (5).
  const auto& lumped = cfl_dt->solver().material().strength;
  EXPECT_EQ(lumped.n_branches, 6);
  EXPECT_NEAR(lumped.viscosity, (1e9 - 2e6) / 22 * 1e-11, 1e-9 * lumped.viscosity);
  std::cout << "steps: full " << full->clock().step << ", lumped at the same dt " << same_dt->clock().step
            << ", lumped at its CFL dt " << cfl_dt->clock().step << std::endl;
  EXPECT_GE(full->clock().step, 1500);  // dt <= 1e-11 s over 15 ns
  EXPECT_LT(cfl_dt->clock().step, 0.8 * full->clock().step);
  for (const char* f : {"pressure", "velocity_x", "stress_dev_xx", "density"}) {
    const FieldDifference model = relative_difference(*full, *same_dt, f), both = relative_difference(*full, *cfl_dt, f);
    std::cout << f << ": |full - lumped| at the same dt max " << model.max << ", mean " << model.mean
              << "; at the CFL dt max " << both.max << ", mean " << both.mean << " (of the jump)" << std::endl;
    EXPECT_LT(model.max, 1e-2) << f;
    EXPECT_LT(model.mean, 1e-3) << f;
    EXPECT_LT(both.mean, 1e-3) << f;
  }
  EXPECT_LT(testing_helpers::mean_over(*full, "stress_dev_xx", 2e-5, 6e-5), -1e6);
}
