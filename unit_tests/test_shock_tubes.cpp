// Shock tubes against the exact Riemann solution (exact_riemann.hpp, Toro ch. 4):
//  - Sod (Sod, JCP 27 (1978)): ideal gas, gamma 1.4, t = 0.2 on [0, 1];
//  - water (stiffened gas, gamma 4.4, p_inf 6e8 Pa; SPEC §2.3): 1 GPa against 1 bar.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "exact_riemann.hpp"
#include "run_helpers.hpp"

using testing_helpers::param;

namespace {

struct TubeCase {
  std::string eos;
  double gamma, p_inf, length, end_time;
  exact::State left, right;
};

std::string tube_deck(const TubeCase& c, int cells, const std::string& dir) {
  std::ostringstream d;
  d.precision(17);
  d << "<ParameterList name=\"pbxshock\">"
    << "<ParameterList name=\"Time\">" << param("end_time", "double", std::to_string(c.end_time)) << "</ParameterList>"
    << "<ParameterList name=\"Mesh\">" << param("dimensions", "int", "1") << param("cells_x", "int", std::to_string(cells))
    << param("patch_cells_x", "int", "20") << param("x_max", "double", std::to_string(c.length)) << "</ParameterList>"
    << "<ParameterList name=\"Material\">" << param("eos", "string", c.eos) << param("gamma", "double", std::to_string(c.gamma))
    << param("p_inf", "double", std::to_string(c.p_inf)) << "</ParameterList>"
    << "<ParameterList name=\"Initial Condition\">" << param("type", "string", "shock_tube")
    << "<ParameterList name=\"Shock Tube\">" << param("position", "double", std::to_string(0.5 * c.length))
    << param("low_density", "double", std::to_string(c.left.rho)) << param("low_pressure", "double", std::to_string(c.left.p))
    << param("high_density", "double", std::to_string(c.right.rho)) << param("high_pressure", "double", std::to_string(c.right.p))
    << "</ParameterList></ParameterList>"
    << "<ParameterList name=\"Output\">" << param("directory", "string", dir) << param("progress_every", "int", "100000")
    << "</ParameterList></ParameterList>";
  return d.str();
}

// L1 norm of the density error, normalised by the domain length.
double density_l1(const TubeCase& c, int cells) {
  std::ostringstream log;
  auto sim = testing_helpers::run_deck(tube_deck(c, cells, "tube_" + c.eos + "_" + std::to_string(cells)), log);
  const exact::RiemannSolution exact(c.left, c.right, c.gamma, c.p_inf);
  const auto s = testing_helpers::samples(*sim, 0);
  double l1 = 0;
  for (size_t n = 0; n < s.x.size(); ++n)
    l1 += std::fabs(s.value[n] - exact.sample((s.x[n] - 0.5 * c.length) / c.end_time).rho) * (c.length / cells);
  return testing_helpers::global_sum(l1) / c.length;
}

const TubeCase sod{"ideal_gas", 1.4, 0.0, 1.0, 0.2, {1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}};
const TubeCase water{"stiffened_gas", 4.4, 6e8, 1.0, 1.5e-4, {1000.0, 0.0, 1e9}, {1000.0, 0.0, 1e5}};

}  // namespace

TEST(ExactRiemann, SodStarStateMatchesToro) {
  // Toro, Table 4.3, test 1: p* = 0.30313, u* = 0.92745.
  const exact::RiemannSolution r(sod.left, sod.right, 1.4, 0.0);
  EXPECT_NEAR(r.star_pressure(), 0.30313, 1e-5);
  EXPECT_NEAR(r.star_velocity(), 0.92745, 1e-5);
}

TEST(ShockTube, SodDensityL1At400Cells) {
  // Threshold 4e-3: first-order schemes give ~1e-2 at 400 cells on Sod and third-order ENO
  // ~2-3e-3 (the error is dominated by the smeared contact and shock, which every
  // shock-capturing scheme spreads over a few cells). 4e-3 fails anything worse than ENO-class.
  const double e200 = density_l1(sod, 200), e400 = density_l1(sod, 400), e800 = density_l1(sod, 800);
  std::cout << "Sod L1(rho): 200 cells " << e200 << ", 400 cells " << e400 << ", 800 cells " << e800 << std::endl;
  EXPECT_LT(e400, 4e-3);
  EXPECT_LT(e400, e200);
  EXPECT_LT(e800, e400);
}

TEST(ShockTube, StiffenedWaterAgainstExact) {
  // The same exact solver in pbar = p + p_inf. Threshold: 0.5 % of the density range (1000
  // kg/m3 ... the star states differ by ~20 %) at 400 cells, and falling with resolution.
  const double e200 = density_l1(water, 200), e400 = density_l1(water, 400);
  std::cout << "water L1(rho): 200 cells " << e200 << ", 400 cells " << e400 << " kg/m3" << std::endl;
  EXPECT_LT(e400, 0.005 * 1000.0);
  EXPECT_LT(e400, e200);
}
