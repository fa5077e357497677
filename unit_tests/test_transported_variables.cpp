// The flux kernel leaves the plane-strain zz stress component out of its reconstruction
// (flux/transported_variables.hpp). These tests check the window's layout, and that this is
// safe: with every branch's zz replaced by unrelated values, the flux divergence and the stress
// rate of every other variable come out the same bit for bit, and the flux writes zero for zz.
#include <gtest/gtest.h>

#include <cmath>

#include "flux/split_flux_divergence.hpp"
#include "flux/transported_variables.hpp"
#include "material_fixtures.hpp"
#include "stress/stress_rate.hpp"

using namespace pbxshock;

TEST(TransportedVariables, PlaneStrainLeavesOutEachBranchesZz) {
  // HMX, one branch, reacting: 13 variables, zz (variable 7) left out.
  const TransportedVariables hmx = transported_variables(make_layout(2, 1, true));
  ASSERT_EQ(hmx.count, 12);
  const int hmx_vars[12] = {0, 1, 2, 3, 4, 5, 6, 8, 9, 10, 11, 12};
  for (int v = 0; v < 12; ++v) EXPECT_EQ(hmx.var[v], hmx_vars[v]) << v;
  // Estane as the corner deck lumps it, 7 Maxwell branches: 33 variables, 26 transported;
  // branch b's xy is 5 + 4 b + 3.
  const TransportedVariables estane = transported_variables(make_layout(2, 7, false));
  ASSERT_EQ(estane.count, 26);
  for (int b = 0; b < 7; ++b) {
    EXPECT_EQ(estane.var[5 + 3 * b], 5 + 4 * b);
    EXPECT_EQ(estane.var[5 + 3 * b + 1], 5 + 4 * b + 1);
    EXPECT_EQ(estane.var[5 + 3 * b + 2], 5 + 4 * b + 3);
  }
  // 1D has the same 4 components; 3D transports all 6 (its trace constraint modifies the
  // diagonal rather than overwriting one component).
  EXPECT_EQ(transported_variables(make_layout(1, 1, false)).count, 8);
  const TransportedVariables solid3d = transported_variables(make_layout(3, 1, true));
  EXPECT_FALSE(solid3d.skips_zz);
  ASSERT_EQ(solid3d.count, 15);
  for (int v = 0; v < 15; ++v) EXPECT_EQ(solid3d.var[v], v);
  EXPECT_EQ(transported_variables(make_layout(2, 0, false)).count, 5);  // a fluid
}

namespace {

// A smooth, non-uniform solid state on every cell of the patch (ghosts included), with each
// branch's zz either -(xx + yy) or `zz_garbage` times an unrelated pattern.
void fill_solid_state(const MaterialModel& m, const Mesh& mesh, const Pack5& u, double zz_garbage) {
  const auto& s = mesh.shape();
  auto h = Kokkos::create_mirror_view(u);
  for (int j = 0; j < s.total(1); ++j)
    for (int i = 0; i < s.total(0); ++i) {
      const double x = 0.37 * i, y = 0.23 * j;
      const double rho = m.eos.rho0 * (1.0 + 0.05 * std::sin(x + 2 * y)), ux = 300 * std::cos(x - y), uy = -150 * std::sin(2 * x);
      const double e = 2e5 * (1.2 + std::cos(x * y));
      h(0, cons::density, 0, j, i) = rho;
      h(0, cons::mom_x, 0, j, i) = rho * ux;
      h(0, cons::mom_y, 0, j, i) = rho * uy;
      h(0, cons::mom_z, 0, j, i) = 0;
      h(0, cons::energy, 0, j, i) = rho * (e + 0.5 * (ux * ux + uy * uy));
      for (int b = 0; b < m.vars.n_branches; ++b) {
        const double xx = 4e7 * std::sin(x + b), yy = -3e7 * std::cos(y - b), xy = 2e7 * std::sin(x * y + b);
        h(0, m.vars.stress(b, 0), 0, j, i) = rho * xx;
        h(0, m.vars.stress(b, 1), 0, j, i) = rho * yy;
        h(0, m.vars.stress(b, 2), 0, j, i) = zz_garbage != 0 ? zz_garbage * std::cos(7 * x - 3 * y + b) : -rho * (xx + yy);
        h(0, m.vars.stress(b, 3), 0, j, i) = rho * xy;
      }
      if (m.vars.has_species())
        for (int sp = 0; sp < tarver_species; ++sp) h(0, m.vars.species0 + sp, 0, j, i) = rho * (sp == 0 ? 0.7 : 0.1);
    }
  Kokkos::deep_copy(u, h);
}

// du of the flux divergence in x and y, and (when `with_stress_rate`) the stress rate.
Pack5 rates(const MaterialModel& m, const Mesh& mesh, const SchemeParams& scheme, double zz_garbage, bool with_stress_rate) {
  const auto& s = mesh.shape();
  Pack5 u("u", 1, m.vars.nvar, s.total(2), s.total(1), s.total(0));
  Pack5 du("du", 1, m.vars.nvar, s.total(2), s.total(1), s.total(0));
  Kokkos::deep_copy(du, 12345.0);  // the flux must overwrite zz's rate, not leave it
  fill_solid_state(m, mesh, u, zz_garbage);
  add_flux_divergence<0>(m, scheme, s, u, mesh.dx(), du, false, 1e-12);
  add_flux_divergence<1>(m, scheme, s, u, mesh.dx(), du, true, 1e-12);
  if (with_stress_rate) add_stress_rate(m, s, u, Pack4(), Pack4(), mesh.dx(), du);
  return du;
}

void expect_zz_changes_nothing_else(const MaterialModel& m, bool characteristic) {
  const auto mesh = testing_helpers::single_patch_mesh(m);
  const auto& s = mesh->shape();
  SchemeParams scheme;
  scheme.characteristic = characteristic;
  for (bool with_stress_rate : {false, true}) {
    const auto a = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), rates(m, *mesh, scheme, 0.0, with_stress_rate));
    const auto b = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), rates(m, *mesh, scheme, 3e9, with_stress_rate));
    long compared = 0, differ = 0;
    for (int v = 0; v < m.vars.nvar; ++v) {
      bool is_zz = false;
      for (int br = 0; br < m.vars.n_branches; ++br) is_zz = is_zz || v == m.vars.stress(br, 2);
      for (int j = s.begin(1); j < s.end(1); ++j)
        for (int i = s.begin(0); i < s.end(0); ++i) {
          if (is_zz) {
            if (!with_stress_rate) EXPECT_EQ(a(0, v, 0, j, i), 0.0) << "zz rate of variable " << v;
            continue;
          }
          ++compared;
          if (a(0, v, 0, j, i) != b(0, v, 0, j, i)) ++differ;
          EXPECT_TRUE(std::isfinite(a(0, v, 0, j, i)));
        }
    }
    EXPECT_GT(compared, 0);
    EXPECT_EQ(differ, 0) << "rates that depend on zz (stress rate " << with_stress_rate << ")";
  }
}

MaterialModel estane_like() {
  MaterialModel m;
  m.eos = testing_helpers::us_up_eos(1190, 1750, 2.2, 1.0);
  m.strength.kind = StrengthKind::maxwell;
  m.strength.n_branches = 7;
  for (int b = 0; b < 7; ++b) {
    m.strength.G[b] = 1e8 * (b + 1);
    m.strength.inv_tau[b] = 1e9 / (b + 1);
  }
  m.vars = make_layout(2, 7, false);
  return m;
}

}  // namespace

TEST(TransportedVariables, ZzChangesNoOtherRateOfAReactingHmx) {
  MaterialModel m = testing_helpers::hmx_elastic_plastic();
  m.vars = make_layout(2, 1, true);  // the 13-variable layout, exact-count window 12
  m.eos.rho0 = 1900;
  expect_zz_changes_nothing_else(m, false);
  expect_zz_changes_nothing_else(m, true);
}

TEST(TransportedVariables, ZzChangesNoOtherRateOfAnEstaneWithSevenBranches) {
  const MaterialModel m = estane_like();  // 33 variables, exact-count window 26 (Us-Up)
  expect_zz_changes_nothing_else(m, false);
  expect_zz_changes_nothing_else(m, true);  // the characteristic variant's generic window
}
