// The traction-free boundary (ghost/free_surface.hpp): the released ghost state by hand, and an
// HMX piston shock at Up = 2500 m/s (about 36 GPa) released into void at a free surface, through
// the positivity limiter: the run finishes with c^2 > 0 everywhere and the release fan is
// transonic at the boundary, as a centred rarefaction must be at its origin.
#include <gtest/gtest.h>

#include <Teuchos_ParameterList.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "ghost/free_surface.hpp"
#include "deck_builder.hpp"
#include "run_helpers.hpp"

using namespace pbxshock;

TEST(FreeSurface, ReleasedGhostStateByHand) {
  // Water (stiffened gas 4.4, 6e8 Pa) at rho = 1000, u = (30, 10, 0), p = 1e8, released through
  // a high-x side: c^2 = 4.4 (1e8 + 6e8) / 1000 = 3.08e6, Z = rho c; u_x* = 30 + 1e8 / Z,
  // rho* = 1000 - 1e8 / c^2, p* = 0, so rho* e* = gamma p_inf / (gamma - 1).
  FluxModel m;
  m.eos.kind = EosKind::stiffened_gas;
  m.eos.gamma = 4.4;
  m.eos.p_inf = 6e8;
  const double rho = 1000, ux = 30, uy = 10, p = 1e8, e = (p + 4.4 * 6e8) / (3.4 * rho);
  const double c2 = 3.08e6, Z = rho * std::sqrt(c2), rho_star = rho - p / c2, ux_star = ux + p / Z;
  auto state = [&](Real* q) {
    const Real init[cons::count] = {rho, rho * ux, rho * uy, 0, rho * e + 0.5 * rho * (ux * ux + uy * uy)};
    for (int v = 0; v < cons::count; ++v) q[v] = init[v];
  };
  Real q[cons::count];
  state(q);
  release_to_free_surface(m, 0, 1.0, q);
  EXPECT_NEAR(q[cons::density], rho_star, 1e-10);
  EXPECT_NEAR(q[cons::mom_x] / q[cons::density], ux_star, 1e-10);
  EXPECT_NEAR(q[cons::mom_y] / q[cons::density], uy, 1e-12);  // tangential velocity kept
  EXPECT_NEAR(q[cons::energy], 4.4 * 6e8 / 3.4 + 0.5 * rho_star * (ux_star * ux_star + uy * uy), 1e-4);
  // Through a low side the release points the other way.
  state(q);
  release_to_free_surface(m, 0, -1.0, q);
  EXPECT_NEAR(q[cons::mom_x] / q[cons::density], ux - p / Z, 1e-10);
}

TEST(FreeSurface, StrongReleaseIsBoundedAtHalfTheDensity) {
  // A gas at rest has p / (rho c^2) = 1 / gamma: the linear estimate rho - p / c^2 = rho (1 -
  // 1/gamma) = 0.286 rho would be far off the true release (to vacuum); it is held at rho / 2.
  FluxModel m;
  const double rho = 2, p = 5;
  Real q[cons::count] = {rho, 0, 0, 0, p / 0.4};
  release_to_free_surface(m, 1, 1.0, q);
  EXPECT_DOUBLE_EQ(q[cons::density], 1.0);
  EXPECT_NEAR(q[cons::mom_y], 1.0 * 5 / (rho * std::sqrt(1.4 * p / rho)), 1e-14);
  EXPECT_NEAR(q[cons::energy], 0.5 * q[cons::mom_y] * q[cons::mom_y], 1e-14);  // p* = 0
}

TEST(FreeSurface, SolidKeepsItsDeviatorAndDropsShear) {
  // One 2D branch (xx, yy, zz, xy): sigma_nn = -p + S_xx -> 0 means p* = S_xx; the shear S_xy
  // is negated in the ghost (zero face traction), S and the velocity along y kept.
  FluxModel m;
  m.eos.kind = EosKind::stiffened_gas;
  m.eos.gamma = 4.4;
  m.eos.p_inf = 6e8;
  m.vars = make_layout(2, 1, false);
  m.shear_modulus = 1e9;
  const double rho = 1000, p = 2e8, S[4] = {-1e7, 6e6, 4e6, 3e6};
  const double e = (p + 4.4 * 6e8) / (3.4 * rho);
  Real q[9] = {rho, 0, 0, 0, rho * e, rho * S[0], rho * S[1], rho * S[2], rho * S[3]};
  release_to_free_surface(m, 0, 1.0, q);
  const Primitive w = primitive_from_conserved(m, q);
  EXPECT_NEAR(w.p, S[0], 1e-6);                   // sigma_nn = 0
  EXPECT_NEAR(w.S[0], S[0], 1e-6);
  EXPECT_NEAR(w.S[3], -S[3], 1e-6);
  const double cL2 = 4.4 * (p + 6e8) / rho + 4.0 / 3.0 * 1e9 / rho;
  EXPECT_NEAR(w.u[0], (p - S[0]) / (rho * std::sqrt(cL2)), 1e-9);
  EXPECT_NEAR(w.rho, rho + (-p + S[0]) / cL2, 1e-9);
}

TEST(FreeSurface, HmxShockReleasedIntoVoid) {
  testing_helpers::DeckBuilder deck(testing_helpers::shipped_deck("inputs/verification/hugoniot_hmx.xml"));
  const double up = 2500;
  // The shock (Us ~ 7630 m/s) reaches the surface at x = 1 mm after 131 ns; by 200 ns the
  // release has run back about 0.4 mm into the shocked HMX.
  deck.set("Boundary/piston_speed", up)
      .set("Boundary/x_high", "free_surface")
      .set("Mesh/cells_x", 500)
      .set("Time/end_time", 2.0e-7)
      .set("Output/directory", testing_helpers::test_output_path("free_surface_hmx"))
      .set("Output/progress_every", 100000);
  std::ostringstream log;
  auto sim = testing_helpers::run_deck_list(deck.list(), log);
  const auto rho = testing_helpers::samples(*sim, "density"), e = testing_helpers::samples(*sim, "specific_internal_energy");
  const auto p = testing_helpers::samples(*sim, "pressure"), u = testing_helpers::samples(*sim, "velocity_x");
  const auto c = testing_helpers::samples(*sim, "sound_speed");
  const EosParams& eos = sim->solver().material().eos;
  // The release is a centred rarefaction from (x = 1 mm, t = 131 ns). Its characteristics are
  // x - 1 mm = (u - c)(t - 131 ns), so at the fixed Eulerian boundary the exact state is the
  // sonic one, u = c: the free surface itself has moved on, out of the domain. The numerical
  // sonic point must lie within a few cells of the boundary, and the shocked state beyond the
  // fan's head must be untouched.
  double min_c2 = 1e300, x_sonic = 0;
  for (size_t n = 0; n < rho.x.size(); ++n) {
    min_c2 = std::min(min_c2, eos_sound_speed_sq(eos, rho.value[n], e.value[n]));
    if (u.value[n] < c.value[n]) x_sonic = std::max(x_sonic, rho.x[n]);
  }
  const double plateau = testing_helpers::mean_over(*sim, "pressure", 0.35e-3, 0.45e-3);
  const double dx = 1e-3 / 500;
  std::cout << "HMX released at a free surface: min c^2 " << min_c2 << " m2/s2, last subsonic cell at "
            << (1e-3 - x_sonic) / dx << " cells from the surface, shocked plateau p " << plateau << " Pa" << std::endl;
  EXPECT_GT(min_c2, 0);
  EXPECT_GT(x_sonic, 1e-3 - 10 * dx);
  // rho0 Us Up with the Rankine-Hugoniot Us = 7626.08 m/s of this EOS (test_hugoniot.cpp).
  EXPECT_NEAR(plateau / (1900 * 7626.08 * up), 1.0, 5e-3);
}
