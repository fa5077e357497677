// Observed order of accuracy on the 2D isentropic vortex (Yee, Sandham & Djomehri, JCP 150
// (1999)), periodic on [0,10]^2, advected with velocity (1,1). The exact solution at time t is
// the initial vortex translated by (t, t); we evaluate it with our own closed form here.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "run_helpers.hpp"
#include "sanitizer_skip.hpp"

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

// refined_box: max_level 1 with a static box; the vortex starts on the coarse-fine faces and
// moves into the finer region (the box alone refines: the density criterion is off).
double vortex_l1(int cells, double end_time, bool refined_box = false) {
  auto deck = testing_helpers::small_deck("vortex_" + std::to_string(cells) + (refined_box ? "_box" : ""))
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
  if (refined_box)
    // The box touches root patch (3, 3) only, [7.5, 10)^2. With its one-patch buffer, which
    // wraps round the periodic box, the fine region is [5, 10) u [0, 2.5) along each axis:
    // the vortex starts at the corner (5, 5) of the coarse patch [2.5, 5)^2, on the
    // coarse-fine faces x = 5 and y = 5, and ends at (7, 7), inside the fine region.
    // Periodic rather than outflow sides: zero-gradient outflow adds an error of its own that
    // converges slower (uniform base mesh, outflow: L1 1.254e-5 at 256 against 6.616e-6
    // periodic), which hid the coarse-fine faces' order at base 256 (docs/refinement.md).
    deck.set("Mesh/max_level", 1)
        .set("Refinement/density_jump", 0.0)
        .set("Refinement/box_x_min", 7.6)
        .set("Refinement/box_x_max", 8.7)
        .set("Refinement/box_y_min", 7.6)
        .set("Refinement/box_y_max", 8.7);
  std::ostringstream log;
  auto sim = testing_helpers::run_deck(deck, log);
  // Each cell weighted by its own area (the refined run's cells differ).
  auto h = sim->host_output_fields();
  const auto& s = sim->mesh().shape();
  double l1 = 0;
  for (int p = 0; p < sim->mesh().num_local(); ++p) {
    const auto& g = sim->mesh().geometry(p);
    for (int j = s.begin(1); j < s.end(1); ++j)
      for (int i = s.begin(0); i < s.end(0); ++i) {
        const double x = g.centre(0, i - s.ng[0]), y = g.centre(1, j - s.ng[1]);
        l1 += std::fabs(h(p, 0, 0, j, i) - exact_density(x, y, end_time)) * g.dx[0] * g.dx[1];
      }
  }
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

TEST(IsentropicVortex, CrossingIntoAStaticRefinedBoxConvergesAtSecondOrder) {
  // Issue 10: the vortex moves from (5, 5) to (7, 7), from the coarse-fine faces at x = 5 and
  // y = 5 into a region one level finer. The coarse-fine faces (prolonged ghost cells, flux
  // correction) are locally of lower order than ENO3; the issue asks for order >= 2.
  // Measured (2026-12-24, Mesh/prolongation_smooth_range 0.05, the default): L1(rho)
  // 1.462e-3, 2.158e-4, 3.227e-5 for base 32, 64, 128, orders 2.76 and 2.74; base 256 (by
  // hand) 5.983e-6, order 2.43 from 128. With the strict limiter everywhere (0) the orders
  // are 2.71 and 1.86 (6.137e-5 at 128): the bound flattens the ghost children near the
  // core's smooth extrema. Smooth ranges 0.01 to 0.1 all give 3.22e-5 to 3.24e-5 at 128.
  // The refined run must also beat its uniform base mesh (4.773e-5 at 128), as refinement
  // should where the vortex is.
  PBX_SKIP_UNDER_ASAN("four runs up to 44k cells; CoarseFineGhosts.* and RefinedSod.* cross the same prolongation there");
  const double t = 2.0;
  const double e1 = vortex_l1(32, t, true), e2 = vortex_l1(64, t, true), e3 = vortex_l1(128, t, true);
  const double r1 = std::log2(e1 / e2), r2 = std::log2(e2 / e3);
  const double uniform = vortex_l1(128, t);
  std::cout << "vortex into a refined box, L1(rho): base 32: " << e1 << "  64: " << e2 << "  128: " << e3 << "  orders "
            << r1 << ", " << r2 << "; uniform base 128: " << uniform << std::endl;
  EXPECT_GE(r1, 2.0);
  EXPECT_GE(r2, 2.0);
  EXPECT_LT(e3, uniform);
}
