// Boundary conditions against the Rankine-Hugoniot solution (an independent closed form):
// a piston driving into gas at rest and gas driven into a reflecting wall make the same
// shocked state. For an ideal gas, the shock ahead of a piston of speed up moves at
//   Us = (gamma+1)/4 up + sqrt(((gamma+1)/4 up)^2 + c0^2)    (Zel'dovich & Raizer, ch. I §15)
// with p1 = p0 + rho0 Us up and rho1 = rho0 Us / (Us - up).
// A 3D run of the same shock tube along z checks the direction-generic kernels in z.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "exact_riemann.hpp"
#include "run_helpers.hpp"

using testing_helpers::param;

namespace {

std::string piston_deck(const std::string& dir, const std::string& x_low, double piston_speed, double gas_velocity) {
  std::ostringstream d;
  d << "<ParameterList name=\"pbxshock\">"
    << "<ParameterList name=\"Time\">" << param("end_time", "double", "0.3") << "</ParameterList>"
    << "<ParameterList name=\"Mesh\">" << param("dimensions", "int", "1") << param("cells_x", "int", "400")
    << param("patch_cells_x", "int", "25") << "</ParameterList>"
    << "<ParameterList name=\"Boundary\">" << param("x_low", "string", x_low)
    << param("piston_speed", "double", std::to_string(piston_speed)) << "</ParameterList>"
    << "<ParameterList name=\"Initial Condition\"><ParameterList name=\"Uniform\">" << param("density", "double", "1")
    << param("velocity_x", "double", std::to_string(gas_velocity)) << param("pressure", "double", "1")
    << "</ParameterList></ParameterList>"
    << "<ParameterList name=\"Output\">" << param("directory", "string", dir) << param("progress_every", "int", "100000")
    << "</ParameterList></ParameterList>";
  return d.str();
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
  // Density is checked in the gas that was in the domain at t = 0, x in [up t, Us t]. The gas
  // that entered through the boundary (x < up t) carries the start-up entropy error of the
  // zero-gradient inflow state: measured +2.0 % in density at this Up/c0 (docs/numerics.md).
  EXPECT_NEAR(plateau(*piston, 0, inflow + 0.05, front - 0.05) / rho1, 1.0, 5e-3);
  std::cout << "piston inflow layer density error: " << plateau(*piston, 0, 0.05, inflow - 0.05) / rho1 - 1.0 << std::endl;
  EXPECT_NEAR(plateau(*piston, 4, front + 0.05, 1.0), 1.0, 1e-6);  // undisturbed ahead
  // Wall: gas moving at -up into a wall at x = 0: the reflected shock moves at Us - up.
  auto wall = testing_helpers::run_deck(piston_deck("wall_bc", "reflecting", 0.0, -up), log);
  const double wall_front = (us - up) * t;
  EXPECT_NEAR(plateau(*wall, 4, 0.02, wall_front - 0.04) / p1, 1.0, 5e-3);
  EXPECT_NEAR(plateau(*wall, 0, 0.02, wall_front - 0.04) / rho1, 1.0, 5e-3);
  EXPECT_NEAR(plateau(*wall, 1, 0.02, wall_front - 0.04), 0.0, 5e-3);
}

TEST(Boundaries, SodAlongZIn3D) {
  // 4 x 4 x 400 cells, outflow on the sides: every column is a Sod tube along z.
  std::ostringstream d;
  d << "<ParameterList name=\"pbxshock\">"
    << "<ParameterList name=\"Time\">" << param("end_time", "double", "0.2") << "</ParameterList>"
    << "<ParameterList name=\"Mesh\">" << param("dimensions", "int", "3") << param("cells_x", "int", "4")
    << param("cells_y", "int", "4") << param("cells_z", "int", "400") << param("patch_cells_x", "int", "4")
    << param("patch_cells_y", "int", "4") << param("patch_cells_z", "int", "40") << param("x_max", "double", "0.01")
    << param("y_max", "double", "0.01") << "</ParameterList>"
    << "<ParameterList name=\"Initial Condition\">" << param("type", "string", "shock_tube")
    << "<ParameterList name=\"Shock Tube\">" << param("direction", "string", "z") << "</ParameterList></ParameterList>"
    << "<ParameterList name=\"Output\">" << param("directory", "string", "sod_3d") << param("progress_every", "int", "100000")
    << "</ParameterList></ParameterList>";
  std::ostringstream log;
  auto sim = testing_helpers::run_deck(d.str(), log);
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
          const double z = g.x0[2] + (k - s.ng[2] + 0.5) * g.dx[2];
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
