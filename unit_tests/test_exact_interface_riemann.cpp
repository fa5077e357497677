// The exact two-material Riemann problem (gfm/exact_interface_riemann.hpp) against references
// computed independently: Toro's tabulated star states (Table 4.3) for ideal gases; for
// stiffened gases with different gamma and p_inf (gas against water), Toro's closed-form wave
// functions in pbar = p + p_inf (Ivings, Causon & Toro, IJNMF 28 (1998)), solved here by
// bisection; for two Us-Up solids in impact, the intersection of their linear Us-Up
// Hugoniots, p = rho0 (c0 + s du) du, solved here. The code under test integrates isentropes
// numerically and finds Hugoniot states of the general EOS, so none of these share its path.
#include <gtest/gtest.h>

#include <cmath>

#include "gfm/exact_interface_riemann.hpp"
#include "material_fixtures.hpp"

using namespace pbxshock;

namespace {

EosParams gas(double gamma, double p_inf = 0) {
  EosParams e;
  e.kind = p_inf > 0 ? EosKind::stiffened_gas : EosKind::ideal_gas;
  e.gamma = gamma;
  e.p_inf = p_inf;
  return e;
}

using testing_helpers::us_up_eos;

RiemannSide side(const EosParams& eos, double rho, double p, double u) {
  return {rho, eos_internal_energy(eos, rho, p), u};
}

// Toro's stiffened-gas wave function (eq. 4.6-4.7 in pbar = p + p_inf).
double stiffened_wave(double gamma, double p_inf, double rho, double p, double p_star) {
  const double pb = p + p_inf, ps = p_star + p_inf;
  if (ps > pb) {
    const double A = 2 / ((gamma + 1) * rho), B = (gamma - 1) / (gamma + 1) * pb;
    return (ps - pb) * std::sqrt(A / (ps + B));
  }
  const double c = std::sqrt(gamma * pb / rho);
  return 2 * c / (gamma - 1) * (std::pow(ps / pb, (gamma - 1) / (2 * gamma)) - 1);
}

}  // namespace

TEST(ExactInterfaceRiemann, IdealGasStarStatesMatchToro) {
  // Toro Table 4.3: test 1 (Sod) p* 0.30313, u* 0.92745; test 2 (123 problem) p* 0.00189, u* 0.
  // Tolerance: Toro's last printed digit.
  const EosParams g = gas(1.4);
  const RiemannStar sod = exact_interface_riemann(g, side(g, 1.0, 1.0, 0.0), g, side(g, 0.125, 0.1, 0.0));
  ASSERT_TRUE(sod.converged);
  EXPECT_FALSE(sod.vacuum);
  EXPECT_NEAR(sod.p, 0.30313, 1e-5);
  EXPECT_NEAR(sod.u, 0.92745, 1e-5);
  const RiemannStar r123 = exact_interface_riemann(g, side(g, 1.0, 0.4, -2.0), g, side(g, 1.0, 0.4, 2.0));
  ASSERT_TRUE(r123.converged);
  EXPECT_NEAR(r123.p, 0.00189, 1e-5);
  EXPECT_NEAR(r123.u, 0.0, 1e-9);
}

TEST(ExactInterfaceRiemann, EqualStatesGiveTheirOwnPressureAndVelocity) {
  const EosParams w = gas(4.4, 6e8);
  const RiemannStar s = exact_interface_riemann(w, side(w, 1000, 1e5, 30), w, side(w, 1000, 1e5, 30));
  ASSERT_TRUE(s.converged);
  EXPECT_NEAR(s.p, 1e5, 1e-6 * 6e8);
  EXPECT_NEAR(s.u, 30, 1e-9);
}

TEST(ExactInterfaceRiemann, WaterAgainstAirMatchesTheStiffenedGasSolution) {
  // Issue 9's gas-water tube: water (1000 kg/m3, 1 GPa, gamma 4.4, p_inf 6e8) left of air
  // (50 kg/m3, 1 bar, gamma 1.4), at rest. Reference: bisection on Toro's closed forms.
  const EosParams water = gas(4.4, 6e8), air = gas(1.4);
  auto mismatch = [&](double p) {
    return stiffened_wave(4.4, 6e8, 1000, 1e9, p) + stiffened_wave(1.4, 0, 50, 1e5, p);
  };
  double lo = 1e3, hi = 1e9;
  for (int it = 0; it < 200; ++it) (mismatch(0.5 * (lo + hi)) > 0 ? hi : lo) = 0.5 * (lo + hi);
  const double p_ref = 0.5 * (lo + hi);
  const double u_ref = 0.5 * (stiffened_wave(1.4, 0, 50, 1e5, p_ref) - stiffened_wave(4.4, 6e8, 1000, 1e9, p_ref));
  const RiemannStar s = exact_interface_riemann(water, side(water, 1000, 1e9, 0), air, side(air, 50, 1e5, 0));
  ASSERT_TRUE(s.converged);
  std::cout << "water | air: p* " << s.p << " Pa (reference " << p_ref << "), u* " << s.u << " m/s (" << u_ref << ")"
            << std::endl;
  // Tolerance 1e-6: the graded RK4 isentrope of the water's rarefaction and the two root
  // finders' stopping rules.
  EXPECT_NEAR(s.p / p_ref, 1.0, 1e-6);
  EXPECT_NEAR(s.u / u_ref, 1.0, 1e-6);
  // Mirrored (air behind the normal, water ahead): the same star pressure, velocity reversed.
  const RiemannStar m = exact_interface_riemann(air, side(air, 50, 1e5, 0), water, side(water, 1000, 1e9, 0));
  ASSERT_TRUE(m.converged);
  EXPECT_NEAR(m.p / p_ref, 1.0, 1e-6);
  EXPECT_NEAR(m.u / -u_ref, 1.0, 1e-6);
  // The air is shocked: its star density from the stiffened-gas Hugoniot (Toro eq. 4.50).
  const double ratio = p_ref / 1e5, gm = 0.4 / 2.4;
  EXPECT_NEAR(s.rho_b / (50 * (ratio + gm) / (gm * ratio + 1)), 1.0, 1e-6);
}

TEST(ExactInterfaceRiemann, ImpactOfTwoUsUpSolidsMatchesTheirHugoniots) {
  // Estane (SPEC §2.2) at 1000 m/s strikes SPEC's default test metal at rest: two shocks whose
  // pressures match, rho0a (c0a + sa da) da = rho0b (c0b + sb db) db with da + db = 1000 m/s.
  const EosParams estane = us_up_eos(1190, 1750, 2.2, 1.0), metal = us_up_eos(2790, 5330, 1.34, 2.0);
  const double impact = 1000;
  auto pa = [](double d) { return 1190 * (1750 + 2.2 * d) * d; };
  auto pb = [](double d) { return 2790 * (5330 + 1.34 * d) * d; };
  double lo = 0, hi = impact;
  for (int it = 0; it < 200; ++it) {
    const double db = 0.5 * (lo + hi);
    (pb(db) > pa(impact - db) ? hi : lo) = db;
  }
  const double db = 0.5 * (lo + hi), p_ref = pb(db);
  const RiemannStar s = exact_interface_riemann(estane, side(estane, 1190, 0, impact), metal, side(metal, 2790, 0, 0));
  ASSERT_TRUE(s.converged);
  std::cout << "Estane -> metal at 1000 m/s: p* " << s.p << " Pa (Hugoniots " << p_ref << "), u* " << s.u << " (" << db
            << ")" << std::endl;
  EXPECT_NEAR(s.p / p_ref, 1.0, 1e-9);
  EXPECT_NEAR(s.u / db, 1.0, 1e-9);
}

TEST(ExactInterfaceRiemann, SidesMovingApartFastEnoughLeaveAVacuum) {
  // Ideal gases separate when u_b - u_a >= 4 c / (gamma - 1) for equal states (Toro §4.6):
  // 7.48 here. Below it, two rarefactions: (p*/p)^((gamma-1)/(2 gamma)) = 1 - (u_b - u_a)(gamma-1)/(4c)
  // (Toro eq. 4.46 with f_L = f_R).
  const EosParams g = gas(1.4);
  EXPECT_TRUE(exact_interface_riemann(g, side(g, 1.0, 0.4, -4.0), g, side(g, 1.0, 0.4, 4.0)).vacuum);
  const RiemannStar near = exact_interface_riemann(g, side(g, 1.0, 0.4, -2.5), g, side(g, 1.0, 0.4, 2.5));
  EXPECT_FALSE(near.vacuum);
  ASSERT_TRUE(near.converged);
  const double c = std::sqrt(1.4 * 0.4), p_ref = 0.4 * std::pow(1 - 5.0 * 0.4 / (4 * c), 7.0);
  std::cout << "u = -2.5 | +2.5: p* " << near.p << " (closed form " << p_ref << ")" << std::endl;
  // 1e-3: the graded RK4 isentrope 3.4 decades below the initial pressure, where p* is 7
  // times as sensitive as f (measured 1e-5 in f at 4 decades, 4e-4 at 5).
  EXPECT_NEAR(near.p / p_ref, 1.0, 1e-3);
}
