// Boundary conditions against the Rankine-Hugoniot solution (an independent closed form):
// a piston driving into gas at rest and gas driven into a reflecting wall make the same
// shocked state. For an ideal gas, the shock ahead of a piston of speed up moves at
//   Us = (gamma+1)/4 up + sqrt(((gamma+1)/4 up)^2 + c0^2)    (Zel'dovich & Raizer, ch. I §15)
// with p1 = p0 + rho0 Us up and rho1 = rho0 Us / (Us - up).
// The piston pushes gas in at the Rankine-Hugoniot state (Boundary/piston_inflow), so the gas
// that entered is at rho1 too. A 3D run of the same shock tube along z checks the
// direction-generic kernels in z.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "sanitizer_skip.hpp"
#include "exact_riemann.hpp"
#include "run_helpers.hpp"

namespace {

testing_helpers::DeckBuilder piston_deck(const std::string& dir, const std::string& x_low, double piston_speed,
                                         double gas_velocity, const std::string& inflow = "rankine_hugoniot") {
  return testing_helpers::small_deck(dir)
      .set("Boundary/piston_inflow", inflow)
      .set("Time/end_time", 0.3)
      .set("Mesh/dimensions", 1)
      .set("Mesh/cells_x", 400)
      .erase("Mesh/cells_y")
      .set("Mesh/patch_cells_x", 25)
      .set("Boundary/x_low", x_low)
      .set("Boundary/piston_speed", piston_speed)
      .set("Initial Condition/Uniform/density", 1.0)
      .set("Initial Condition/Uniform/velocity_x", gas_velocity)
      .set("Initial Condition/Uniform/pressure", 1.0);
}

// Mean of field over cells with x in [a, b] (this rank's cells, summed over ranks).
double plateau(pbxshock::Simulation& sim, int field, double a, double b) {
  const auto s = testing_helpers::samples(sim, field);
  double sum = 0, n = 0;
  for (size_t k = 0; k < s.x.size(); ++k)
    if (s.x[k] >= a && s.x[k] <= b) { sum += s.value[k]; n += 1; }
  return testing_helpers::global_sum(sum) / testing_helpers::global_sum(n);
}

}  // namespace

TEST(Boundaries, PistonAndReflectingWallMatchRankineHugoniot) {
  const double g = 1.4, up = 1.0, c0 = std::sqrt(1.4), t = 0.3;
  const double a = (g + 1) / 4 * up, us = a + std::sqrt(a * a + c0 * c0);
  const double p1 = 1 + us * up, rho1 = us / (us - up);
  std::ostringstream log;
  // Piston: gas at rest, pushed in through x = 0 at speed up; the shock is at Us t.
  auto piston = testing_helpers::run_deck(piston_deck("piston_bc", "piston", up, 0.0), log);
  const double front = us * t, inflow = up * t;
  EXPECT_NEAR(plateau(*piston, 4, 0.05, front - 0.05) / p1, 1.0, 5e-3);
  EXPECT_NEAR(plateau(*piston, 1, 0.05, front - 0.05) / up, 1.0, 5e-3);
  // Density in the gas that was in the domain at t = 0, x in [up t, Us t], and in the gas that
  // entered through the boundary (x < up t) in its Rankine-Hugoniot state: within 0.2 % (the
  // issue's bound). The zero-gradient inflow state carries a start-up entropy error there:
  // measured +2.0 % in density at this Up/c0 (docs/numerics.md).
  EXPECT_NEAR(plateau(*piston, 0, inflow + 0.05, front - 0.05) / rho1, 1.0, 5e-3);
  const double entered = plateau(*piston, 0, 0.02, inflow - 0.02) / rho1 - 1.0;
  auto copied = testing_helpers::run_deck(piston_deck("piston_bc_zero_gradient", "piston", up, 0.0, "zero_gradient"), log);
  const double entered_copied = plateau(*copied, 0, 0.02, inflow - 0.02) / rho1 - 1.0;
  std::cout << "density of the gas that entered through the piston, against Rankine-Hugoniot: " << entered
            << " (zero-gradient inflow: " << entered_copied << ")" << std::endl;
  EXPECT_LT(std::fabs(entered), 2e-3);
  EXPECT_GT(entered_copied, 1e-2);  // the error the Hugoniot inflow removes is there without it
  EXPECT_NEAR(plateau(*piston, 4, front + 0.05, 1.0), 1.0, 1e-6);  // undisturbed ahead
  // Wall: gas moving at -up into a wall at x = 0: the reflected shock moves at Us - up.
  auto wall = testing_helpers::run_deck(piston_deck("wall_bc", "reflecting", 0.0, -up), log);
  const double wall_front = (us - up) * t;
  EXPECT_NEAR(plateau(*wall, 4, 0.02, wall_front - 0.04) / p1, 1.0, 5e-3);
  EXPECT_NEAR(plateau(*wall, 0, 0.02, wall_front - 0.04) / rho1, 1.0, 5e-3);
  EXPECT_NEAR(plateau(*wall, 1, 0.02, wall_front - 0.04), 0.0, 5e-3);
}

TEST(Boundaries, SodAlongZIn3D) {
  PBX_SKIP_UNDER_ASAN("4 x 4 x 400 cells to t = 0.2 in 3D, 109 s under ASan; 3D kernels run there in Maxwell.ShearRampReproducesTheSeriesInEveryPlaneIn3D");
  // 4 x 4 x 400 cells, outflow on the sides: every column is a Sod tube along z.
  const auto deck = testing_helpers::small_deck("sod_3d")
                        .set("Time/end_time", 0.2)
                        .set("Mesh/dimensions", 3)
                        .set("Mesh/cells_x", 4)
                        .set("Mesh/cells_y", 4)
                        .set("Mesh/cells_z", 400)
                        .set("Mesh/patch_cells_x", 4)
                        .set("Mesh/patch_cells_y", 4)
                        .set("Mesh/patch_cells_z", 40)
                        .set("Mesh/x_max", 0.01)
                        .set("Mesh/y_max", 0.01)
                        .set("Initial Condition/type", "shock_tube")
                        .set("Initial Condition/Shock Tube/direction", "z");
  std::ostringstream log;
  auto sim = testing_helpers::run_deck(deck, log);
  const exact::RiemannSolution exact({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 1.4, 0.0);
  auto h = sim->host_output_fields();
  const auto& s = sim->mesh().shape();
  double l1 = 0, spread = 0;
  long n = 0;
  for (int p = 0; p < sim->mesh().num_local(); ++p) {
    const auto& g = sim->mesh().geometry(p);
    for (int k = s.begin(2); k < s.end(2); ++k)
      for (int j = s.begin(1); j < s.end(1); ++j)
        for (int i = s.begin(0); i < s.end(0); ++i) {
          const double z = g.centre(2, k - s.ng[2]);
          l1 += std::fabs(h(p, 0, k, j, i) - exact.sample((z - 0.5) / 0.2).rho);
          spread = std::fmax(spread, std::fabs(h(p, 0, k, j, i) - h(p, 0, k, s.begin(1), s.begin(0))));
          ++n;
        }
  }
  l1 = testing_helpers::global_sum(l1) / testing_helpers::global_sum(double(n));
  EXPECT_LT(l1, 4e-3);  // the 1D threshold of ShockTube.SodDensityL1At400Cells
  EXPECT_LT(spread, 1e-12);  // columns stay identical: no transverse disturbance
  EXPECT_NEAR(testing_helpers::samples(*sim, 2).value[0], 0.0, 1e-12);  // no y velocity
}
