// Extreme states through the positivity-preserving flux limiter (flux/positivity_limiter.hpp):
//  - the five Riemann problems of Toro, "Riemann Solvers and Numerical Methods for Fluid
//    Dynamics", 3rd ed., Table 4.1 (ideal gas, gamma 1.4, 400 cells), against the exact
//    solution (exact_riemann.hpp);
//  - the LeBlanc shock tube (density ratio 1e3, energy ratio 1e6; e.g. Loubère & Shashkov,
//    JCP 204 (2005));
//  - Woodward & Colella's interacting blast waves (JCP 54 (1984) 115);
//  - a 2D Sedov blast, whose centre empties to near-vacuum;
//  - stiffened-gas water (SPEC §2.3): 1 GPa against 1 bar, and 1 bar water torn apart at
//    1800 m/s (two rarefactions to p + p_inf near zero);
//  - and that the limiter leaves Sod and the isentropic vortex unchanged bit for bit.
// The L1 bounds on the Toro tests are regression bounds: 1.3 x the figures measured when the
// limiter was written (docs/verification.md lists them), so a change that degrades the scheme
// on these problems fails.
#include <gtest/gtest.h>

#include <Teuchos_ParameterList.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "deck_builder.hpp"
#include "exact_riemann.hpp"
#include "run_helpers.hpp"
#include "sanitizer_skip.hpp"

namespace {

struct RiemannCase {
  std::string name;
  double x0, end_time;
  exact::State left, right;
  double gamma = 1.4, p_inf = 0, length = 1;
  std::string eos = "ideal_gas";
};

using testing_helpers::DeckBuilder;

DeckBuilder base_deck(const std::string& dir, double end_time, bool limiter) {
  DeckBuilder d = testing_helpers::small_deck(dir);
  d.set("Time/end_time", end_time).set("Numerics/positivity_limiter", limiter);
  return d;
}

// A 1D or 2D mesh of cells^dim cells in patches of `patch` on [0, length]^dim.
DeckBuilder& mesh(DeckBuilder& d, int dim, int cells, int patch, double length) {
  d.set("Mesh/dimensions", dim).set("Mesh/cells_x", cells).set("Mesh/patch_cells_x", patch).set("Mesh/x_max", length);
  if (dim > 1) d.set("Mesh/cells_y", cells).set("Mesh/patch_cells_y", patch).set("Mesh/y_max", length);
  return d;
}

Teuchos::ParameterList tube_deck(const RiemannCase& c, int cells, bool limiter) {
  DeckBuilder d = base_deck("positivity_" + c.name + "_" + std::to_string(cells), c.end_time, limiter);
  mesh(d, 1, cells, 20, c.length);
  d.set("Material/eos", c.eos).set("Material/gamma", c.gamma).set("Material/p_inf", c.p_inf);
  d.set("Initial Condition/type", "shock_tube");
  const std::string t = "Initial Condition/Shock Tube/";
  d.set(t + "position", c.x0).set(t + "low_density", c.left.rho).set(t + "low_velocity", c.left.u);
  d.set(t + "low_pressure", c.left.p).set(t + "high_density", c.right.rho).set(t + "high_velocity", c.right.u);
  d.set(t + "high_pressure", c.right.p);
  return d.list();
}

struct Extremes {
  double min_density, min_pressure;
};

Extremes extremes(pbxshock::Simulation& sim) {
  const auto rho = testing_helpers::samples(sim, "density"), p = testing_helpers::samples(sim, "pressure");
  double lo[2] = {*std::min_element(rho.value.begin(), rho.value.end()), *std::min_element(p.value.begin(), p.value.end())};
  double all[2];
  MPI_Allreduce(lo, all, 2, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
  return {all[0], all[1]};
}

// L1(rho) against the exact solution, normalised by the domain length.
double density_l1(pbxshock::Simulation& sim, const RiemannCase& c, int cells) {
  const exact::RiemannSolution exact(c.left, c.right, c.gamma, c.p_inf);
  const auto s = testing_helpers::samples(sim, 0);
  double l1 = 0;
  for (size_t n = 0; n < s.x.size(); ++n)
    l1 += std::fabs(s.value[n] - exact.sample((s.x[n] - c.x0) / c.end_time).rho) * (c.length / cells);
  return testing_helpers::global_sum(l1) / c.length;
}

// Toro's Table 4.1, with the bound on L1(rho) at 400 cells (1.3 x measured).
struct ToroCase {
  RiemannCase c;
  double l1_bound;
};
const ToroCase toro[5] = {
    {{"toro1", 0.3, 0.2, {1.0, 0.75, 1.0}, {0.125, 0.0, 0.1}}, 3.3e-3},
    {{"toro2", 0.5, 0.15, {1.0, -2.0, 0.4}, {1.0, 2.0, 0.4}}, 4.5e-3},
    {{"toro3", 0.5, 0.012, {1.0, 0.0, 1000.0}, {1.0, 0.0, 0.01}}, 6.1e-2},
    {{"toro4", 0.4, 0.035, {5.99924, 19.5975, 460.894}, {5.99242, -6.19633, 46.0950}}, 0.204},
    {{"toro5", 0.8, 0.012, {1.0, -19.59745, 1000.0}, {1.0, -19.59745, 0.01}}, 4.9e-2},
};

}  // namespace

TEST(Positivity, ToroTestFiveStopsWithoutTheLimiter) {
  // The case a new user met: without the limiter the run leaves the EOS's domain (negative
  // pressure), although the exact solution is physical everywhere. This keeps the other tests
  // honest: the limiter is what makes them finish.
  std::ostringstream log;
  EXPECT_THROW(testing_helpers::run_deck_list(tube_deck(toro[4].c, 400, false), log), pbxshock::RunError);
}

TEST(Positivity, ToroRiemannProblemsFinishAndConverge) {
  for (const auto& t : toro) {
    std::ostringstream log;
    auto sim = testing_helpers::run_deck_list(tube_deck(t.c, 400, true), log);
    const Extremes e = extremes(*sim);
    const double l1 = density_l1(*sim, t.c, 400);
    std::cout << t.c.name << ": L1(rho) at 400 cells " << l1 << ", min density " << e.min_density << ", min pressure "
              << e.min_pressure << std::endl;
    EXPECT_GT(e.min_density, 0) << t.c.name;
    EXPECT_GT(e.min_pressure, 0) << t.c.name;
    if (t.l1_bound > 0) EXPECT_LT(l1, t.l1_bound) << t.c.name;
  }
}

TEST(Positivity, LeBlancShockTube) {
  // gamma 5/3 on [0, 9], x0 = 3, t = 6: (rho, e) = (1, 0.1) against (1e-3, 1e-7), p = (gamma-1) rho e.
  const double g = 5.0 / 3.0;
  RiemannCase c{"leblanc", 3.0, 6.0, {1.0, 0.0, (g - 1) * 1.0 * 0.1}, {1e-3, 0.0, (g - 1) * 1e-3 * 1e-7}, g, 0, 9.0};
  std::ostringstream log;
  auto sim = testing_helpers::run_deck_list(tube_deck(c, 400, true), log);
  const Extremes e = extremes(*sim);
  const double l1 = density_l1(*sim, c, 400);
  std::cout << "LeBlanc: L1(rho) at 400 cells " << l1 << ", min density " << e.min_density << ", min pressure "
            << e.min_pressure << std::endl;
  EXPECT_GT(e.min_density, 0);
  EXPECT_GT(e.min_pressure, 0);
}

TEST(Positivity, StiffenedGasWater) {
  // 1 GPa against 1 bar (the shock tube of test_shock_tubes.cpp, here through the limiter), and
  // 1 bar water pulled apart at 2 x 900 m/s: close to the cavitation limit p = -p_inf, where the
  // two rarefactions would open a vacuum (at 2 (c_L + c_R) / (gamma - 1) = 1912 m/s).
  const RiemannCase cases[2] = {
      {"water_1e9", 0.5, 1.5e-4, {1000.0, 0.0, 1e9}, {1000.0, 0.0, 1e5}, 4.4, 6e8, 1.0, "stiffened_gas"},
      {"water_1e5_torn", 0.5, 1.5e-4, {1000.0, -900.0, 1e5}, {1000.0, 900.0, 1e5}, 4.4, 6e8, 1.0, "stiffened_gas"}};
  for (const auto& c : cases) {
    std::ostringstream log;
    auto sim = testing_helpers::run_deck_list(tube_deck(c, 400, true), log);
    const Extremes e = extremes(*sim);
    const double l1 = density_l1(*sim, c, 400);
    const exact::RiemannSolution exact(c.left, c.right, c.gamma, c.p_inf);
    std::cout << c.name << ": L1(rho) at 400 cells " << l1 << " kg/m3, min density " << e.min_density
              << ", min p + p_inf " << e.min_pressure + c.p_inf << " Pa (exact star p + p_inf "
              << exact.star_pressure() + c.p_inf << " Pa)" << std::endl;
    EXPECT_GT(e.min_density, 0) << c.name;
    EXPECT_GT(e.min_pressure + c.p_inf, 0) << c.name;
    EXPECT_LT(l1, 0.005 * 1000.0) << c.name;  // the bound of test_shock_tubes.cpp
  }
}

TEST(Positivity, WoodwardColellaBlastWaves) {
  // rho = 1, u = 0 on [0, 1], p = 1000 | 0.01 | 100 with bounds 0.1 and 0.9, reflecting walls,
  // to t = 0.038. No exact solution: against a 1600-cell run of the same scheme.
  auto deck = [](int cells) {
    DeckBuilder d = base_deck("positivity_wc_" + std::to_string(cells), 0.038, true);
    mesh(d, 1, cells, 40, 1.0);
    d.set("Boundary/x_low", "reflecting").set("Boundary/x_high", "reflecting");
    d.set("Initial Condition/type", "layers");
    const std::string l = "Initial Condition/Layers/";
    d.set(l + "count", 3).set(l + "bound_1", 0.1).set(l + "bound_2", 0.9);
    d.set(l + "layer1_pressure", 1000.0).set(l + "layer2_pressure", 0.01).set(l + "layer3_pressure", 100.0);
    return d.list();
  };
  std::ostringstream log;
  auto fine = testing_helpers::run_deck_list(deck(1600), log);
  auto sim = testing_helpers::run_deck_list(deck(400), log);
  const Extremes e = extremes(*sim);
  const auto f = testing_helpers::samples(*fine, "density"), s = testing_helpers::samples(*sim, "density");
  // Mean of the fine run over each coarse cell (4 fine cells each).
  double l1 = 0, peak = 0, peak_x = 0;
  std::vector<std::pair<double, double>> fine_cells;
  for (size_t n = 0; n < f.x.size(); ++n) fine_cells.push_back({f.x[n], f.value[n]});
  std::sort(fine_cells.begin(), fine_cells.end());
  for (size_t n = 0; n < s.x.size(); ++n) {
    const size_t first = size_t(std::lround(s.x[n] * 1600 - 2));
    double mean = 0;
    for (size_t k = first; k < first + 4 && k < fine_cells.size(); ++k) mean += fine_cells[k].second / 4;
    l1 += std::fabs(s.value[n] - mean) / 400;
    if (s.value[n] > peak) { peak = s.value[n]; peak_x = s.x[n]; }
  }
  int nranks;
  MPI_Comm_size(MPI_COMM_WORLD, &nranks);
  std::cout << "Woodward-Colella: min density " << e.min_density << ", min pressure " << e.min_pressure
            << ", peak density " << peak << " at x = " << peak_x << ", L1(rho) against 1600 cells " << l1 << std::endl;
  EXPECT_GT(e.min_density, 0);
  EXPECT_GT(e.min_pressure, 0);
  if (nranks == 1) {
    // Woodward & Colella's fig. 2: the density peak of about 6 near x = 0.78-0.80 at t = 0.038
    // (an ENO3 run at 400 cells clips it).
    EXPECT_GT(peak_x, 0.74);
    EXPECT_LT(peak_x, 0.82);
    EXPECT_GT(peak, 3.5);
  }
}

TEST(Positivity, SedovBlastWithNearVacuumCentre) {
  PBX_SKIP_UNDER_ASAN("a 96^2 blast to t = 0.6: 81 s under ASan");
  // A quarter of the cylindrical blast: E = 1 per unit length (E/4 here) deposited as pressure
  // in the cells whose centre lies within 2.5 cells of the corner, rho = 1, ambient p = 1e-6,
  // reflecting walls on the symmetry axes, gamma 1.4, to t = 0.6 (shock radius ~0.8). The
  // centre's density falls toward zero (the Sedov solution has rho ~ r^(2/(gamma-1)+...)).
  const int cells = 96;
  const double L = 1.2, dx = L / cells, radius = 2.5 * dx, gamma = 1.4;
  int inside = 0;
  for (int j = 0; j < cells; ++j)
    for (int i = 0; i < cells; ++i) inside += std::hypot((i + 0.5) * dx, (j + 0.5) * dx) <= radius;
  const double p_blast = (gamma - 1) * 0.25 / (inside * dx * dx);
  DeckBuilder d = base_deck("positivity_sedov", 0.6, true);
  mesh(d, 2, cells, 24, L);
  d.set("Boundary/x_low", "reflecting").set("Boundary/y_low", "reflecting");
  d.set("Initial Condition/type", "blast");
  const std::string b = "Initial Condition/Blast/";
  d.set(b + "radius", radius).set(b + "ambient_pressure", 1e-6).set(b + "inner_pressure", p_blast);
  std::ostringstream log;
  auto sim = testing_helpers::run_deck_list(d.list(), log);
  const Extremes e = extremes(*sim);
  const auto rho = testing_helpers::samples(*sim, "density");
  double peak = 0, peak_r = 0, centre = 1e300;
  for (size_t n = 0; n < rho.x.size(); ++n) {
    const double r = std::hypot(rho.x[n], rho.y[n]);
    if (rho.value[n] > peak) { peak = rho.value[n]; peak_r = r; }
    if (r < 2 * dx) centre = std::min(centre, rho.value[n]);
  }
  std::cout << "Sedov: min density " << e.min_density << ", min pressure " << e.min_pressure << ", centre density "
            << centre << ", density peak " << peak << " at r = " << peak_r << std::endl;
  EXPECT_GT(e.min_density, 0);
  EXPECT_GT(e.min_pressure, 0);
}

TEST(Positivity, LimiterLeavesSodAndVortexUnchanged) {
  // Where no half state leaves the admissible set the limiter changes no flux: the results are
  // the same bit for bit with it and without it.
  const RiemannCase sod{"sod", 0.5, 0.2, {1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}};
  std::ostringstream log;
  auto with = testing_helpers::run_deck_list(tube_deck(sod, 400, true), log);
  auto without = testing_helpers::run_deck_list(tube_deck(sod, 400, false), log);
  EXPECT_EQ(testing_helpers::samples(*with, 0).value, testing_helpers::samples(*without, 0).value);
  auto vortex = [](bool limiter) {
    DeckBuilder d = base_deck(std::string("positivity_vortex_") + (limiter ? "on" : "off"), 2.0, limiter);
    mesh(d, 2, 64, 16, 10.0);
    for (const char* side : {"x_low", "x_high", "y_low", "y_high"}) d.set(std::string("Boundary/") + side, "periodic");
    d.set("Initial Condition/type", "isentropic_vortex");
    return d.list();
  };
  auto vortex_on = testing_helpers::run_deck_list(vortex(true), log);
  auto vortex_off = testing_helpers::run_deck_list(vortex(false), log);
  EXPECT_EQ(testing_helpers::conserved_interior(*vortex_on), testing_helpers::conserved_interior(*vortex_off));
}
