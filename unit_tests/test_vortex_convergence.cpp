// Observed order of accuracy on the 2D isentropic vortex (Yee, Sandham & Djomehri, JCP 150
// (1999)), periodic on [0,10]^2, advected with velocity (1,1). The exact solution at time t is
// the initial vortex translated by (t, t); we evaluate it with our own closed form here.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "run_helpers.hpp"

namespace {

double exact_density(double x, double y, double t) {
  // Yee et al. eq. (4.1)-(4.3), beta = 5, gamma = 1.4, ambient rho = p = T = 1; periodic images.
  const double pi = 3.14159265358979323846, g = 1.4, b = 5.0, L = 10.0;
  double dx = std::fmod(x - 5.0 - t, L), dy = std::fmod(y - 5.0 - t, L);
  if (dx < -L / 2) dx += L;
  if (dx > L / 2) dx -= L;
  if (dy < -L / 2) dy += L;
  if (dy > L / 2) dy -= L;
  const double T = 1 - (g - 1) * b * b / (8 * g * pi * pi) * std::exp(1 - dx * dx - dy * dy);
  return std::pow(T, 1 / (g - 1));
}

double vortex_l1(int cells, double end_time) {
  const auto deck = testing_helpers::small_deck("vortex_" + std::to_string(cells))
                        .set("Time/end_time", end_time)
                        .set("Mesh/cells_x", cells)
                        .set("Mesh/cells_y", cells)
                        .set("Mesh/patch_cells_x", cells / 4)
                        .set("Mesh/patch_cells_y", cells / 4)
                        .set("Mesh/x_max", 10.0)
                        .set("Mesh/y_max", 10.0)
                        .set("Boundary/x_low", "periodic")
                        .set("Boundary/x_high", "periodic")
                        .set("Boundary/y_low", "periodic")
                        .set("Boundary/y_high", "periodic")
                        .set("Initial Condition/type", "isentropic_vortex");
  std::ostringstream log;
  auto sim = testing_helpers::run_deck(deck, log);
  const auto s = testing_helpers::samples(*sim, 0);
  const double area = 100.0 / (double(cells) * cells);
  double l1 = 0;
  for (size_t k = 0; k < s.x.size(); ++k) l1 += std::fabs(s.value[k] - exact_density(s.x[k], s.y[k], end_time)) * area;
  return testing_helpers::global_sum(l1) / 100.0;
}

}  // namespace

TEST(IsentropicVortex, ThirdOrderDensityConvergence) {
  const double t = 2.0;
  const double e1 = vortex_l1(32, t), e2 = vortex_l1(64, t), e3 = vortex_l1(128, t);
  const double r1 = std::log2(e1 / e2), r2 = std::log2(e2 / e3);
  std::cout << "vortex L1(rho): 32: " << e1 << "  64: " << e2 << "  128: " << e3 << "  orders " << r1 << ", " << r2 << std::endl;
  EXPECT_GE(r2, 2.7);
  EXPECT_GE(r1, 2.0);  // the coarsest grid (3 cells per core radius) is not yet asymptotic
}
