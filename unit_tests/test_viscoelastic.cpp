// Generalized Maxwell (Prony) verification (issue 3, SPEC §2.2):
//  - a shear-strain ramp through the solver's own stress-rate kernel reproduces the exact
//    response of the series, S_xy(t) = sum_i G_i gdot tau_i (1 - exp(-t_r/tau_i)) exp(-(t - t_r)/tau_i)
//    (the step response G(t) gamma convolved with the ramp), branch by branch;
//  - the lumped model matches the full one on a shock run (inputs/verification/maxwell_shock.xml):
//    mean difference below 1e-3 and max below 1e-2 of the jump across the shock;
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

TEST(Maxwell, LumpedMatchesFullOnAShock) {
  PBX_SKIP_UNDER_ASAN("two shock runs with 23 and 7 branches: 10 s with OpenMP, 165 s under ASan");
  std::unique_ptr<Simulation> run[2];
  std::ostringstream log;
  for (int lumped = 0; lumped < 2; ++lumped) {
    auto deck = testing_helpers::shipped_deck("inputs/verification/maxwell_shock.xml");
    deck.sublist("Material").sublist("Maxwell").set("lumping", lumped == 1);
    deck.sublist("Output").set("directory", testing_helpers::test_output_path(std::string("maxwell_shock_") + (lumped ? "lumped" : "full")));
    run[lumped] = testing_helpers::run_deck_list(deck, log);
  }
  EXPECT_EQ(run[0]->solver().material().strength.n_branches, 23);
  EXPECT_EQ(run[1]->solver().material().strength.n_branches, 7);
  for (const char* f : {"pressure", "velocity_x", "stress_dev_xx", "density"}) {
    const auto a = testing_helpers::samples(*run[0], f), b = testing_helpers::samples(*run[1], f);
    // Max and mean differences, relative to the jump across the shock. The max sits at the
    // shock front, where a tiny shift of the front shows up in full.
    double diff = 0, l1 = 0, scale = 0;
    for (size_t n = 0; n < a.value.size(); ++n) {
      diff = std::max(diff, std::fabs(a.value[n] - b.value[n]));
      l1 += std::fabs(a.value[n] - b.value[n]) / a.value.size();
      scale = std::max(scale, std::fabs(a.value[n] - a.value.back()));
    }
    std::cout << f << ": |full - lumped| max " << diff / scale << ", mean " << l1 / scale << " of the jump " << scale << std::endl;
    EXPECT_LT(diff, 1e-2 * scale) << f;
    EXPECT_LT(l1, 1e-3 * scale) << f;
  }
  // The shock carries a deviatoric stress (the glassy response): the test is not vacuous.
  EXPECT_LT(testing_helpers::mean_over(*run[0], "stress_dev_xx", 2e-5, 6e-5), -1e6);
}
