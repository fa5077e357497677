// Issue 9's interface laws through the ghost-fluid solver (gfm/interface_laws.hpp,
// gfm/contact_closure.hpp, gfm/interface_state_transport.hpp), on the 1D tube of
// ghost_fluid_tube.hpp: elastic HMX (rho c_L impedance) against Estane without strength.
//   Debonding threshold: two bonded bars pulled apart at relative speed du carry the tension
//     sigma* = Z_a Z_b du / (Z_a + Z_b) (linear acoustics, the characteristic relations
//     sigma - Z_a u and sigma + Z_b u meeting at the interface); they must separate if and
//     only if sigma* exceeds the cohesive strength.
//   Closure and contact: two bars with a gap between them, one moving onto the other, impact;
//     afterwards the contact velocity is (Z_a u_a + Z_b u_b) / (Z_a + Z_b) (the same relations
//     at zero gap), with no void left between them and no overlap.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "ghost_fluid_tube.hpp"
#include "sanitizer_skip.hpp"

using namespace pbxshock;
using namespace testing_helpers;

namespace {
// HMX on the left, Estane (Us-Up 1190, 1750, 2.2, Gamma 1; SPEC §2.2) on the right, each
// moving uniformly: its Z from its state at rest (Z_b = rho0 c0: no strength).
struct HmxEstanePair {
  ElasticHmx hmx;
  EosParams estane_eos = us_up_eos(1190, 1750, 2.2, 1.0);
  MaterialModel estane = fluid_model(estane_eos);
  std::vector<Real> estane_rest = at_rest(estane, estane_eos.rho0, 0);
  double z_b = estane_eos.rho0 *
               std::sqrt(eos_sound_speed_sq(estane_eos, estane_eos.rho0, estane_rest[cons::energy] / estane_eos.rho0));

  // The state at rest with velocity u added (its kinetic energy with it).
  static std::vector<Real> moving(std::vector<Real> q, double u) {
    q[cons::mom_x] = q[cons::density] * u;
    q[cons::energy] += 0.5 * q[cons::density] * u * u;
    return q;
  }
  // A tube of 5 um cells, HMX at u_a, Estane at u_b, split in the middle with `gap` between.
  Tube tube(double length, double u_a, double u_b, double gap, InterfaceLaw law) const {
    Tube t;
    t.length = length;
    t.split = 0.5 * length;
    t.cells = int(std::lround(length / 5e-6));
    t.gap = gap;
    t.materials = {{hmx.model, hmx.at_rest()}, {estane, estane_rest}};
    t.initial = {moving(hmx.at_rest(), u_a), moving(estane_rest, u_b)};
    t.settings.interfaces = {law};
    return t;
  }
  double tension(double du) const { return hmx.Z * z_b * du / (hmx.Z + z_b); }
};

// Means of the normal stress and velocity over material m's cells from `from` to `to` cells
// beside the interface (on m's side), and the number of void cells between the two surfaces.
struct Beside {
  double sigma = 0, u = 0;
  int n = 0;
};
Beside beside(const TubeResult& r, int m, double dx, double from, double to) {
  Beside b;
  const double x0 = r.surface_x[m];
  for (const auto& c : r.line) {
    const double d = m == 0 ? x0 - c.x : c.x - x0;
    if (c.material == m && d > from * dx && d < to * dx) {
      b.sigma += c.sigma_xx;
      b.u += c.u;
      ++b.n;
    }
  }
  if (b.n) {
    b.sigma /= b.n;
    b.u /= b.n;
  }
  return b;
}

int void_cells(const TubeResult& r) {
  int n = 0;
  for (const auto& c : r.line) n += c.material < 0;
  return n;
}
}  // namespace

// Pulled apart at du = 10 m/s (sigma* 16 MPa, a strain of 0.5 % in Estane, well below HMX's
// yield) in a 2 mm tube, for 0.25 us, before the waves that leave the interface come back from
// the tube's ends: separated bars are free surfaces moving at their own velocities, so the gap
// is du t = 2.5 um (half a cell). Cohesive strength 2 % above sigma*: the bond holds, the gap stays
// under 0.05 cell, the interface carries sigma* (within 1 %) and no cell is debonded.
// Strength 2 % below sigma*: the bars separate, with a gap within 5 % of du t and debonded
// cells marked. 2 % is "just" above and below: the stress the solver carries at the bond
// matches sigma* to 0.3 % (measured: 1.6267e7 against 1.6313e7 Pa), and the first Riemann
// problem, between uniform states, is sigma* exactly. An unbonded pair separates under any
// tension, and a bond without cohesion at rest (du = 0) never debonds: round-off tension is
// below the floor. Skipped under ASan (four runs, 17 s here); the three-phase cross-check
// deck runs the same kernels there.
TEST(InterfaceLaws, BondedBarsSeparateOnlyAboveTheirCohesiveStrength) {
  PBX_SKIP_UNDER_ASAN("four tube runs");
  const HmxEstanePair pair;
  const double du = 10, t_end = 0.25e-6, dx = 5e-6;
  const double sigma_star = pair.tension(du);
  auto pull = [&](InterfaceLaw law, double relative_speed) {
    Tube t = pair.tube(2e-3, -0.5 * relative_speed, 0.5 * relative_speed, 0, law);
    t.t_end = t_end;
    return run_tube(t);
  };
  const TubeResult holds = pull({0, 1, true, 1.02 * sigma_star}, du);
  const TubeResult breaks = pull({0, 1, true, 0.98 * sigma_star}, du);
  const TubeResult unbonded = pull({0, 1, false, 0}, du);
  const TubeResult quiet = pull({0, 1, true, 0}, 0);
  const Beside a = beside(holds, 0, dx, 3, 15), b = beside(holds, 1, dx, 3, 15);
  const double gap_holds = holds.surface_x[1] - holds.surface_x[0];
  const double gap_breaks = breaks.surface_x[1] - breaks.surface_x[0];
  const double gap_unbonded = unbonded.surface_x[1] - unbonded.surface_x[0];
  std::printf("pull apart at %.0f m/s: sigma* %.4e Pa (Z_a %.4e, Z_b %.4e)\n", du, sigma_star, pair.hmx.Z, pair.z_b);
  std::printf("  strength +2 %%: gap %.4f cells, sigma beside %.4e / %.4e Pa, %ld debonded cells\n", gap_holds / dx,
              a.sigma, b.sigma, holds.debonded_cells);
  std::printf("  strength -2 %%: gap %.4f cells (du t = %.4f), %ld debonded cells; unbonded: gap %.4f cells; "
              "at rest: %ld debonded\n",
              gap_breaks / dx, du * t_end / dx, breaks.debonded_cells, gap_unbonded / dx, quiet.debonded_cells);
  ASSERT_GT(a.n, 5);
  ASSERT_GT(b.n, 5);
  EXPECT_LT(std::fabs(gap_holds), 0.05 * dx);
  EXPECT_LT(std::fabs(a.sigma / sigma_star - 1), 0.01);
  EXPECT_LT(std::fabs(b.sigma / sigma_star - 1), 0.01);
  EXPECT_EQ(holds.debonded_cells, 0);
  EXPECT_LT(std::fabs(gap_breaks / (du * t_end) - 1), 0.05);
  EXPECT_GT(breaks.debonded_cells, 0);
  EXPECT_LT(std::fabs(gap_unbonded / (du * t_end) - 1), 0.05);
  EXPECT_EQ(quiet.debonded_cells, 0);
  EXPECT_LT(std::fabs(quiet.surface_x[1] - quiet.surface_x[0]), 1e-6 * dx);
}

// HMX at 40 m/s closes a 3-cell gap onto Estane at rest (impact after 0.375 us) and runs on to
// 0.55 us. Asserted: the surfaces meet (gap under 0.05 cell, either sign: no overlap beyond
// it), no void cell is left on the line, and the velocity beside the contact on both sides,
// behind the two waves it sends out, is (Z_a u_a + Z_b u_b) / (Z_a + Z_b) within 1 % (the
// issue's bound; the acoustic relation's own error is of the order of the strain, 0.5 %).
// The pair is unbonded, so the contact is made by closure alone.
TEST(InterfaceLaws, ClosingGapBecomesAContact) {
  const HmxEstanePair pair;
  const double u_a = 40, dx = 5e-6, gap = 3 * dx;
  Tube t = pair.tube(1e-3, u_a, 0, gap, {0, 1, false, 0});
  t.t_end = 0.55e-6;
  const TubeResult r = run_tube(t);
  const double u_star = pair.hmx.Z * u_a / (pair.hmx.Z + pair.z_b);
  const Beside a = beside(r, 0, dx, 3, 25), b = beside(r, 1, dx, 3, 25);
  const double closed = r.surface_x[1] - r.surface_x[0];
  std::printf("closure: gap %.4f cells after impact, %d void cells; velocity beside the contact %.4f / %.4f m/s "
              "(acoustic %.4f), stress %.4e / %.4e Pa\n",
              closed / dx, void_cells(r), a.u, b.u, u_star, a.sigma, b.sigma);
  ASSERT_GT(a.n, 5);
  ASSERT_GT(b.n, 5);
  EXPECT_LT(std::fabs(closed), 0.05 * dx);
  EXPECT_EQ(void_cells(r), 0);
  EXPECT_LT(std::fabs(a.u / u_star - 1), 0.01);
  EXPECT_LT(std::fabs(b.u / u_star - 1), 0.01);
}
