// The elastic-plastic piston (inputs/verification/ep_piston.xml) in 1D along x, in 2D along x
// (three periodic cells across) and in 3D along z (three by three periodic cells across), at one
// fixed time step: each against LANL ExactPack's ep_piston solution within the 1D tolerances
// (fronts 0.5 %, plateau and precursor states 1 %), and against each other. The 2D run does
// the 1D run's arithmetic exactly (its y fluxes cancel to zero, its stress has the same four
// components), so it must match it bit for bit. The 3D run is not the same arithmetic: the
// stress constraint removes the trace that component-wise ENO transport leaves equally from
// the three normal components (stress/stress_update.hpp), where plane strain puts it all in
// S_zz. Where the ENO stencils of the components differ, at the fronts, that differs at
// truncation level; its fronts and plateaus must agree with the 1D run's to 1e-4.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "run_helpers.hpp"
#include "test_paths.hpp"
#include "sanitizer_skip.hpp"

using namespace pbxshock;

namespace {
// Field `name` of every interior cell against its coordinate along `axis`.
std::multimap<double, double> along(pbxshock::Simulation& sim, const std::string& name, int axis) {
  const int f = sim.field_index(name);
  auto h = sim.host_output_fields();
  const auto& s = sim.mesh().shape();
  std::multimap<double, double> out;
  for (int p = 0; p < sim.mesh().num_local(); ++p) {
    const auto& g = sim.mesh().geometry(p);
    for (int k = s.begin(2); k < s.end(2); ++k)
      for (int j = s.begin(1); j < s.end(1); ++j)
        for (int i = s.begin(0); i < s.end(0); ++i) {
          const int idx[3] = {i - s.ng[0], j - s.ng[1], k - s.ng[2]};
          out.emplace(g.x0[axis] + (idx[axis] + 0.5) * g.dx[axis], h(p, f, k, j, i));
        }
  }
  return out;
}

struct PistonRun {
  std::unique_ptr<pbxshock::Simulation> sim;
  int axis;
};

// 1000 cells along the piston's axis over 10 mm (half the shipped deck's; at 500 the plateau
// S_nn is 1.6 % off ExactPack); across, 3 cells (the fewest ENO3 allows) 100 times wider, so the
// time step's transverse terms stay small, and periodic. dt fixed at 6e-10 s, below every CFL
// limit (about 7.3e-10 s).
PistonRun run_piston(int dim, int axis) {
  auto deck = testing_helpers::shipped_deck("inputs/verification/ep_piston.xml");
  const std::string tag = "ep_piston_" + std::to_string(dim) + "d_axis" + std::to_string(axis);
  deck.sublist("Output").set("directory", testing_helpers::test_output_path(tag));
  deck.sublist("Probes").remove("axis");
  deck.sublist("Time").set("max_dt", 6e-10);
  auto& mesh = deck.sublist("Mesh");
  auto& bc = deck.sublist("Boundary");
  const char* names[3] = {"x", "y", "z"};
  mesh.set("dimensions", dim);
  bc.remove("x_low");
  for (int d = 0; d < dim; ++d) {
    const std::string n = names[d];
    if (d == axis) {
      mesh.set("cells_" + n, 1000);
      mesh.set("patch_cells_" + n, 100);
      mesh.set(n + "_max", 0.01);
      bc.set(n + "_low", std::string("piston"));
    } else {
      mesh.set("cells_" + n, 3);  // the smallest patch ENO3 allows
      mesh.set("patch_cells_" + n, 3);
      mesh.set(n + "_max", 3e-3);
      bc.set(n + "_low", std::string("periodic"));
      bc.set(n + "_high", std::string("periodic"));
    }
  }
  std::ostringstream log;
  return {testing_helpers::run_deck_list(deck, log), axis};
}

double mean_between(const std::multimap<double, double>& f, double a, double b) {
  double sum = 0;
  int n = 0;
  for (auto it = f.lower_bound(a); it != f.end() && it->first <= b; ++it, ++n) sum += it->second;
  return sum / n;
}

// The last position where f crosses `level` going down along the axis.
double front(const std::multimap<double, double>& f, double level) {
  double x = -1, prev_x = 0, prev_v = 0;
  bool first = true;
  for (const auto& [xi, v] : f) {
    if (!first && prev_v >= level && v < level) x = prev_x + (xi - prev_x) * (prev_v - level) / (prev_v - v);
    prev_x = xi;
    prev_v = v;
    first = false;
  }
  return x;
}
}  // namespace

// One rank only (the comparisons read rank-local cells); not in mpi2.physics_tests.
TEST(ElasticPlastic, PistonAlongXInOneAndTwoDimensionsAndAlongZInThree) {
  PBX_SKIP_UNDER_ASAN("three runs of 1000 to 9000 cells for 2000 steps: 51 s with OpenMP");
  // ExactPack's states (unit_tests/data/ep_piston_up100_t1.2us.csv, test_elastic_plastic.cpp):
  // precursor u 29.57 m/s; plateau p 1.44555 GPa, u 100 m/s, S_nn -173.33 MPa.
  const double t = 1.2e-6, c_elastic = 6520.660, c_plastic = 5505.528;
  const double u_pre = 29.5703, p_plateau = 1.44555e9, s_plateau = -173.33e6;
  PistonRun runs[3] = {run_piston(1, 0), run_piston(2, 0), run_piston(3, 2)};
  const char* velocity[3] = {"velocity_x", "velocity_y", "velocity_z"};
  const char* normal_stress[3] = {"stress_dev_xx", "stress_dev_yy", "stress_dev_zz"};
  std::multimap<double, double> u[3], p[3], s[3];
  double fronts[3][2], plateau[3][3];
  for (int r = 0; r < 3; ++r) {
    ASSERT_NEAR(runs[r].sim->clock().time, t, 1e-15);
    const int a = runs[r].axis;
    u[r] = along(*runs[r].sim, velocity[a], a);
    p[r] = along(*runs[r].sim, "pressure", a);
    s[r] = along(*runs[r].sim, normal_stress[a], a);
    fronts[r][0] = front(u[r], 0.5 * u_pre) / t;
    fronts[r][1] = front(u[r], 0.5 * (u_pre + 100)) / t;
    const double b = 0.9 * fronts[r][1] * t;
    plateau[r][0] = mean_between(p[r], 1e-3, b);
    plateau[r][1] = mean_between(u[r], 1e-3, b);
    plateau[r][2] = mean_between(s[r], 1e-3, b);
    std::cout << "ep_piston run " << r << " (dim " << r + 1 << ", axis " << a << "): fronts " << fronts[r][0] << ", "
              << fronts[r][1] << " m/s; plateau p " << plateau[r][0] << ", u " << plateau[r][1] << ", S_nn "
              << plateau[r][2] << std::endl;
    EXPECT_NEAR(fronts[r][0] / c_elastic, 1.0, 5e-3);
    EXPECT_NEAR(fronts[r][1] / c_plastic, 1.0, 5e-3);
    EXPECT_NEAR(plateau[r][0] / p_plateau, 1.0, 1e-2);
    EXPECT_NEAR(plateau[r][1] / 100.0, 1.0, 1e-2);
    EXPECT_NEAR(plateau[r][2] / s_plateau, 1.0, 1e-2);
  }
  for (int n = 0; n < 2; ++n) EXPECT_NEAR(fronts[2][n] / fronts[0][n], 1.0, 1e-4);
  for (int n = 0; n < 3; ++n) EXPECT_NEAR(plateau[2][n] / plateau[0][n], 1.0, 1e-4);
  // Cell by cell along the axis against the 1D run (2D and 3D have 3 and 9 cells per position).
  double worst[3] = {0, 0, 0};
  for (int r = 1; r < 3; ++r)
    for (const auto* f : {&u, &p, &s}) {
      const auto& ref = (*f)[0];
      const auto& run = (*f)[r];
      ASSERT_EQ(run.size(), ref.size() * (r == 1 ? 3 : 9));
      double scale = 0;
      for (const auto& [x, v] : ref) scale = std::max(scale, std::fabs(v));
      for (const auto& [x, v] : run) {
        const auto it = ref.find(x);
        ASSERT_NE(it, ref.end()) << "no 1D cell at " << x;
        worst[r] = std::max(worst[r], std::fabs(v - it->second) / scale);
      }
    }
  std::cout << "largest cell difference from the 1D run, relative to each field's largest value: 2D " << worst[1]
            << ", 3D " << worst[2] << " (at the fronts)" << std::endl;
  EXPECT_EQ(worst[1], 0.0);  // the same arithmetic: bit for bit
}
