// Whole runs on an adaptive mesh (Mesh/max_level, Refinement):
//  - Sod in 1D on 3 levels follows its shock and contact with the finest cells, matches the
//    uniform run at the finest spacing in L1(rho) within 10 % for fewer cell-updates, keeps
//    its mass through every regrid, and its probe samples every point whatever the level;
//  - a 2D periodic blast on 3 levels keeps mass and energy to round-off through the regrids,
//    and a restart from a checkpoint taken at a regrid step ends bit for bit where the
//    uninterrupted run does, on the same tree; with heat conduction or a viscous stress it
//    keeps mass, momentum and energy too (their boundary faces join the flux correction);
//  - a Sedov blast on 3 levels keeps its mirror and diagonal symmetry to round-off (tree
//    included) and its energy.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <sstream>
#include <tuple>
#include <utility>

#include "exact_riemann.hpp"
#include "io/hdf5_patch_file.hpp"
#include "mesh/weighted_partition.hpp"
#include "gas_box.hpp"
#include "run_helpers.hpp"
#include "test_paths.hpp"

using testing_helpers::test_output_path;

namespace {

const exact::State sod_left{1.0, 0.0, 1.0}, sod_right{0.125, 0.0, 0.1};

testing_helpers::DeckBuilder sod_deck(const std::string& dir, int cells, int patch_cells, int max_level) {
  auto d = testing_helpers::small_deck(dir)
               .set("Time/end_time", 0.2)
               .set("Mesh/dimensions", 1)
               .set("Mesh/cells_x", cells)
               .erase("Mesh/cells_y")
               .set("Mesh/patch_cells_x", patch_cells)
               .set("Initial Condition/type", "shock_tube")
               .set("Initial Condition/Shock Tube/position", 0.5)
               .set("Initial Condition/Shock Tube/low_density", sod_left.rho)
               .set("Initial Condition/Shock Tube/low_pressure", sod_left.p)
               .set("Initial Condition/Shock Tube/high_density", sod_right.rho)
               .set("Initial Condition/Shock Tube/high_pressure", sod_right.p)
               .set("Probes/tube/start_x", 0.0005)
               .set("Probes/tube/end_x", 0.9995)
               .set("Probes/tube/points", 200)
               .set("Probes/tube/every", 1);
  if (max_level > 0) d.set("Mesh/max_level", max_level);
  return d;
}

// L1 of the density error over the tube, each cell weighted by its own width.
double sod_l1(pbxshock::Simulation& sim) {
  const exact::RiemannSolution exact(sod_left, sod_right, 1.4, 0.0);
  auto h = sim.host_output_fields();
  const auto& s = sim.mesh().shape();
  double l1 = 0;
  for (int p = 0; p < sim.mesh().num_local(); ++p) {
    const auto& g = sim.mesh().geometry(p);
    for (int i = s.begin(0); i < s.end(0); ++i) {
      const double x = g.centre(0, i - s.ng[0]);
      l1 += std::fabs(h(p, 0, 0, 0, i) - exact.sample((x - 0.5) / 0.2).rho) * g.dx[0];
    }
  }
  return testing_helpers::global_sum(l1);
}

// The density of the leaf cell that holds x (1D), over all ranks.
double density_at(pbxshock::Simulation& sim, double x) {
  auto h = sim.host_output_fields();
  const auto& s = sim.mesh().shape();
  double value = -1;
  for (int p = 0; p < sim.mesh().num_local(); ++p) {
    const auto& g = sim.mesh().geometry(p);
    const long c = long(std::floor((x - g.x0[0]) / g.dx[0]));
    if (c >= 0 && c < s.n[0]) value = h(p, 0, 0, 0, int(c) + s.ng[0]);
  }
  double all = -1;
  MPI_Allreduce(&value, &all, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return all;
}

// The level of the leaf that holds x (1D).
int level_at(pbxshock::Simulation& sim, double x) {
  int level = -1;
  for (int p = 0; p < sim.mesh().num_local(); ++p) {
    const auto& g = sim.mesh().geometry(p);
    if (x >= g.x0[0] && x < g.x0[0] + sim.mesh().shape().n[0] * g.dx[0])
      level = sim.mesh().tree().leaf(sim.mesh().local_gids()[p]).level;
  }
  int all = -1;
  MPI_Allreduce(&level, &all, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return all;
}

}  // namespace

TEST(AdaptiveRun, SodFollowsItsWavesOnTheFinestLevel) {
  std::ostringstream log;
  // 100 base cells in patches of 10, refined twice: 400 cells at the finest, as the uniform run.
  auto adaptive = testing_helpers::run_deck(sod_deck("adaptive_sod", 100, 10, 2), log);
  const long adaptive_steps = adaptive->clock().step;
  auto uniform = testing_helpers::run_deck(sod_deck("adaptive_sod_uniform", 400, 10, 0), log);
  const double e_adaptive = sod_l1(*adaptive), e_uniform = sod_l1(*uniform);
  // Exact solution (Toro, Table 4.2): shock at x = 0.5 + 1.7522 t, contact at 0.5 + 0.9275 t.
  const double shock = 0.5 + 1.75216 * 0.2, contact = 0.5 + 0.92745 * 0.2;
  EXPECT_EQ(level_at(*adaptive, shock), 2);
  EXPECT_EQ(level_at(*adaptive, contact), 2);
  // Far from every wave the mesh has coarsened back: the left state (x < 0.26 - buffer).
  EXPECT_EQ(level_at(*adaptive, 0.05), 0);
  std::cout << "Sod L1(rho) at t = 0.2: adaptive (3 levels, finest 400 cells) " << e_adaptive << ", uniform 400 cells "
            << e_uniform << "; steps " << adaptive_steps << " and " << uniform->clock().step << std::endl;
  // The bound: within 10 % of the uniform run at the finest spacing.
  EXPECT_LT(e_adaptive, 1.10 * e_uniform);

  // Mass through every regrid: no wave reaches the ends by t = 0.2, so the tube's mass is
  // unchanged but for round-off (a regrid that lost or made mass would show at 1e-4 or more).
  const auto rows = testing_helpers::csv_rows(test_output_path("adaptive_sod/history.csv"));
  ASSERT_GT(rows.size(), 10u);
  EXPECT_NEAR(rows.back()[3], rows.front()[3], 1e-13 * rows.front()[3]);

  // The probe's points on every level, at the last step: each holds the density of the leaf
  // cell that contains it (a point no leaf claimed would read 0; one found in a stale cell,
  // another value).
  const auto probe = testing_helpers::csv_rows(test_output_path("adaptive_sod/probe_tube.csv"));
  ASSERT_GE(probe.size(), 200u);
  ASSERT_EQ(long(probe.back()[0]), adaptive_steps);
  const double at_probe = density_at(*adaptive, probe.back()[3]);
  long wrong = 0;
  for (size_t r = probe.size() - 200; r < probe.size(); ++r) wrong += probe[r][6] != density_at(*adaptive, probe[r][3]);
  EXPECT_EQ(wrong, 0);
  EXPECT_GT(at_probe, 0.1);
}

TEST(AdaptiveRun, CellUpdatesCountRealCellsOnEveryLevel) {
  std::ostringstream log;
  auto deck = sod_deck("adaptive_sod_updates", 100, 10, 2).set("Output/progress_every", 50);
  Teuchos::ParameterList defaulted;
  const auto config = pbxshock::read_run_config(deck.list(), &defaulted);
  pbxshock::Simulation sim(config, defaulted, log);
  const auto summary = sim.run();
  // The summary counts each step's real cells; with 400 cells on the finest level the uniform
  // run would update 400 per step. Fewer here: much of the tube stays coarse.
  const double uniform_updates = 400.0 * double(summary.steps);
  std::cout << "Sod on 3 levels: " << summary.cell_updates << " cell-updates, " << uniform_updates / summary.cell_updates
            << "x fewer than the uniform mesh of the finest spacing" << std::endl;
  EXPECT_LT(summary.cell_updates, 0.75 * uniform_updates);
  EXPECT_GT(summary.cell_updates, 100.0 * double(summary.steps));  // at least the base level every step
  if (testing_helpers::world_rank() == 0) {  // the log is rank 0's
    EXPECT_NE(log.str().find("patches per level"), std::string::npos) << log.str();
    EXPECT_NE(log.str().find("regrid checks took"), std::string::npos) << log.str();
  }
}

namespace {

testing_helpers::DeckBuilder adaptive_blast_deck(const std::string& dir) {
  return testing_helpers::periodic_blast_deck(dir)
      .set("Time/end_time", 0.08)
      .set("Mesh/patch_cells_x", 8)
      .set("Mesh/patch_cells_y", 8)
      .set("Mesh/max_level", 2)
      .set("Refinement/regrid_every", 4)
      .set("Refinement/density_jump", 0.15);
}

std::vector<pbxshock::LogicalLocation> leaves(pbxshock::Simulation& sim) {
  std::vector<pbxshock::LogicalLocation> l;
  for (int g = 0; g < sim.mesh().tree().size(); ++g) l.push_back(sim.mesh().tree().leaf(g));
  return l;
}

}  // namespace

TEST(AdaptiveRun, PeriodicBlastConservesThroughRegridsAndRestartsBitForBit) {
  std::ostringstream log;
  auto full = testing_helpers::run_deck(adaptive_blast_deck("adaptive_blast").set("Output/checkpoint_every", 12), log);
  const long steps = full->clock().step;
  ASSERT_GT(steps, 24);
  // The mesh did adapt: the finest level is in use, and not everywhere.
  int finest = 0;
  for (const auto& l : leaves(*full)) finest = std::max(finest, l.level);
  EXPECT_EQ(finest, 2);
  EXPECT_LT(full->mesh().tree().size(), 6 * 4 * 16);
  // Periodic: mass and energy are those of the initial state, to round-off, through every
  // regrid (flux correction at coarse-fine faces, conservative prolongation and restriction).
  const auto rows = testing_helpers::csv_rows(test_output_path("adaptive_blast/history.csv"));
  for (int c : {3, 7})
    for (const auto& r : rows)
      EXPECT_NEAR(r[c], rows.front()[c], 1e-12 * std::fabs(rows.front()[c])) << "column " << c << " step " << r[0];

  // Step 12 is a regrid step (every 4): the checkpoint holds the regridded tree.
  auto resumed = testing_helpers::run_deck(
      adaptive_blast_deck("adaptive_blast").set("Output/restart_from", test_output_path("adaptive_blast/checkpoint_000012.h5")),
      log);
  EXPECT_EQ(resumed->clock().step, steps);
  EXPECT_EQ(resumed->clock().time, full->clock().time);
  EXPECT_EQ(leaves(*resumed), leaves(*full));
  const auto a = testing_helpers::checkpoint_state(*full), b = testing_helpers::checkpoint_state(*resumed);
  ASSERT_EQ(a.size(), b.size());
  long differ = 0;
  for (size_t n = 0; n < a.size(); ++n) differ += a[n] != b[n];
  EXPECT_EQ(differ, 0);
}

TEST(AdaptiveRun, RestartRefusesACheckpointOfAnotherTree) {
  std::ostringstream log;
  testing_helpers::run_deck(adaptive_blast_deck("adaptive_blast_other").set("Time/max_steps", 8), log);
  // The same deck without refinement: its root grid matches, its levels do not.
  auto uniform = adaptive_blast_deck("adaptive_blast_other")
                     .set("Mesh/max_level", 0)
                     .set("Output/restart_from", test_output_path("adaptive_blast_other/checkpoint_000008.h5"));
  try {
    testing_helpers::run_deck(uniform, log);
    FAIL() << "restart accepted";
  } catch (const pbxshock::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("do not form a tree of this deck's mesh"), std::string::npos) << e.what();
  }
}

namespace {

// The blast of PeriodicBlastConserves... with heat conduction, or with a viscous stress (two
// Maxwell branches of tau 1e-3 and 2e-3 lumped into eta = 1.5e-3): both are added after the
// flux divergence as differences of face fluxes, and their boundary faces join the flux
// correction, so mass, momentum and energy stay those of the initial state through every
// regrid. Without the correction of those faces the energy (conduction) and the momentum and
// energy (viscosity) drift at the coarse-fine faces.
void expect_conserved_through_regrids(const testing_helpers::DeckBuilder& deck, const std::string& dir) {
  std::ostringstream log;
  auto sim = testing_helpers::run_deck(deck, log);
  int finest = 0;
  for (const auto& l : leaves(*sim)) finest = std::max(finest, l.level);
  EXPECT_EQ(finest, 2);
  EXPECT_GT(sim->regrids(), 2);
  const auto rows = testing_helpers::csv_rows(test_output_path(dir + "/history.csv"));
  ASSERT_GT(rows.size(), 10u);
  // mass, momentum_x (about 0.1: NE moves at 0.3, NW at -0.2 along y), momentum_y, energy
  for (int c : {3, 4, 5, 7})
    for (const auto& r : rows)
      EXPECT_NEAR(r[c], rows.front()[c], 1e-12 * std::max(1.0, std::fabs(rows.front()[c])))
          << "column " << c << " step " << r[0];
}

}  // namespace

TEST(AdaptiveRun, ConductingGasConservesThroughRegrids) {
  // k = 0.5 with cv 718: a diffusivity of about 7e-4, a few cells of the finest level over the run.
  expect_conserved_through_regrids(adaptive_blast_deck("adaptive_conducting").set("Material/conductivity", 0.5)
                                       .set("Output/history_every", 1),
                                   "adaptive_conducting");
}

TEST(AdaptiveRun, ViscousGasConservesThroughRegrids) {
  expect_conserved_through_regrids(adaptive_blast_deck("adaptive_viscous")
                                       .set("Material/strength", "maxwell")
                                       .set("Material/Maxwell/branches", 2)
                                       .set("Material/Maxwell/glassy_modulus", 1.0)
                                       .set("Material/Maxwell/rubbery_modulus", 0.0)
                                       .set("Material/Maxwell/tau_min", 1e-3)
                                       .set("Material/Maxwell/tau_max", 2e-3)
                                       .set("Material/Maxwell/lump_viscous_below", 1.0)
                                       .set("Output/history_every", 1),
                                   "adaptive_viscous");
}

TEST(AdaptiveRun, ShippedRiemannDeckRefinesItsInitialState) {
  // inputs/verification/riemann2d_adaptive.xml, 20 steps: the initial refinement puts the
  // four quadrant boundaries on level 2 before the first step.
  testing_helpers::DeckBuilder deck(testing_helpers::shipped_deck("inputs/verification/riemann2d_adaptive.xml"));
  deck.set("Time/max_steps", 20)
      .set("Output/plots", false)
      .set("Output/directory", test_output_path("adaptive_shipped_riemann"))
      .set("Output/progress_every", 10);
  std::ostringstream log;
  auto sim = testing_helpers::run_deck(deck, log);
  if (testing_helpers::world_rank() == 0)  // the log is rank 0's
    EXPECT_NE(log.str().find("(per level 16/80/448, regrid every 5 steps)"), std::string::npos) << log.str();
  EXPECT_EQ(sim->clock().step, 20);
}

namespace {

// The cells of a run (one rank), by their position on the grid of the finest spacing h: the
// density of the cell whose lower corner is (i, j) * h and whose width is w * h.
struct GridCell {
  long i, j, w;
  bool operator<(const GridCell& o) const { return std::tie(i, j, w) < std::tie(o.i, o.j, o.w); }
};

std::map<GridCell, double> cells_by_position(pbxshock::Simulation& sim, double h) {
  auto f = sim.host_output_fields();
  const auto& s = sim.mesh().shape();
  std::map<GridCell, double> out;
  for (int p = 0; p < sim.mesh().num_local(); ++p) {
    const auto& g = sim.mesh().geometry(p);
    const long w = std::lround(g.dx[0] / h);
    for (int j = s.begin(1); j < s.end(1); ++j)
      for (int i = s.begin(0); i < s.end(0); ++i) {
        const long ci = std::lround((g.x0[0] + (i - s.ng[0]) * g.dx[0]) / h);
        const long cj = std::lround((g.x0[1] + (j - s.ng[1]) * g.dx[1]) / h);
        out[{ci, cj, w}] = f(p, 0, 0, j, i);
      }
  }
  return out;
}

}  // namespace

TEST(AdaptiveRun, SedovBlastKeepsItsMirrorAndDiagonalSymmetryAndItsEnergy) {
  // A cylindrical blast (E = 1 per unit length as pressure in r < 0.05, ambient rho = 1,
  // p = 1e-5, gamma 1.4) in the middle of [0, 1]^2, on 3 levels (32^2 base cells in patches of
  // 8, 128^2 at the finest), to t = 0.1: the shock is near r = 0.3, inside the box.
  const double radius = 0.05, gamma = 1.4;
  auto deck = testing_helpers::small_deck("adaptive_sedov")
                  .set("Time/end_time", 0.1)
                  .set("Mesh/patch_cells_x", 8)
                  .set("Mesh/patch_cells_y", 8)
                  .set("Mesh/max_level", 2)
                  .set("Initial Condition/type", "blast")
                  .set("Initial Condition/Blast/x_center", 0.5)
                  .set("Initial Condition/Blast/y_center", 0.5)
                  .set("Initial Condition/Blast/radius", radius)
                  .set("Initial Condition/Blast/ambient_pressure", 1e-5)
                  .set("Initial Condition/Blast/inner_pressure", (gamma - 1) / (3.14159265358979 * radius * radius));
  std::ostringstream log;
  auto sim = testing_helpers::run_deck(deck, log);
  if (testing_helpers::world_size() > 1) GTEST_SKIP() << "compares cells across the whole mesh: one rank";
  const double h = 1.0 / 128;
  const auto cells = cells_by_position(*sim, h);
  double largest = 0, mirror_x = 0, mirror_y = 0, diagonal = 0;
  long missing = 0, fine = 0;
  for (const auto& [c, rho] : cells) {
    largest = std::max(largest, rho);
    fine += c.w == 1;
    const long n = 128;
    const GridCell mx{n - c.i - c.w, c.j, c.w}, my{c.i, n - c.j - c.w, c.w}, d{c.j, c.i, c.w};
    for (auto [other, worst] : {std::pair{mx, &mirror_x}, std::pair{my, &mirror_y}, std::pair{d, &diagonal}}) {
      const auto it = cells.find(other);
      if (it == cells.end()) { ++missing; continue; }  // the tree itself is not symmetric
      *worst = std::max(*worst, std::fabs(it->second - rho));
    }
  }
  std::cout << "Sedov on 3 levels at t = 0.1: " << cells.size() << " cells (" << fine << " on level 2), largest density "
            << largest << "; asymmetry x " << mirror_x << ", y " << mirror_y << ", diagonal " << diagonal << std::endl;
  EXPECT_EQ(missing, 0);
  EXPECT_GT(fine, 0);
  EXPECT_GT(largest, 2.0);  // the shell has formed (about 4 for gamma 1.4 when resolved)
  // Round-off: mirrored faces add their fluxes in another order; 1e-12 of the peak density.
  EXPECT_LT(mirror_x, 1e-12 * largest);
  EXPECT_LT(mirror_y, 1e-12 * largest);
  EXPECT_LT(diagonal, 1e-12 * largest);
  // Energy: nothing has reached the outflow boundaries yet.
  const auto rows = testing_helpers::csv_rows(test_output_path("adaptive_sedov/history.csv"));
  EXPECT_NEAR(rows.back()[7], rows.front()[7], 1e-12 * rows.front()[7]);
}

TEST(AdaptiveRun, ReactingPatchesWeighMoreInThePartition) {
  // HMX (the adiabatic explosion deck's material) at 1900 kg/m^3: the lower half at 3.5 GPa,
  // hot enough to react, the upper half at 1 bar, cold (frozen chemistry). 4 x 4 root patches
  // of 8^2 cells, refined by temperature (everything, with the buffer); a regrid every 2
  // steps: the tree stays, and the first regrid that has measured the costs moves patches.
  testing_helpers::DeckBuilder deck(testing_helpers::shipped_deck("inputs/verification/adiabatic_explosion.xml"));
  deck.set("Time/max_steps", 8)
      .set("Mesh/cells_x", 32)
      .set("Mesh/cells_y", 32)
      .set("Mesh/patch_cells_x", 8)
      .set("Mesh/patch_cells_y", 8)
      .set("Mesh/max_level", 1)
      .set("Material/conduction", false)  // not flux-corrected on refined meshes: refused
      .set("Refinement/regrid_every", 2)
      .set("Refinement/density_jump", 0.0)
      .set("Refinement/temperature", 900.0)
      .erase("Initial Condition/Uniform")
      .set("Initial Condition/type", "shock_tube")
      .set("Initial Condition/Shock Tube/direction", "y")
      .set("Initial Condition/Shock Tube/position", 0.5e-3)
      .set("Initial Condition/Shock Tube/low_density", 1900.0)
      .set("Initial Condition/Shock Tube/low_pressure", 3.5e9)
      .set("Initial Condition/Shock Tube/high_density", 1900.0)
      .set("Initial Condition/Shock Tube/high_pressure", 1e5)
      .set("Output/directory", test_output_path("adaptive_reacting"));
  std::ostringstream log;
  auto sim = testing_helpers::run_deck(deck, log);
  // One rank: the loop never moves a patch, so the model's costs are over all 8 steps. Two:
  // the patches must have moved, and the partition in use was built from last_patch_costs().
  const int nranks = testing_helpers::world_size();
  if (nranks == 1) EXPECT_EQ(sim->regrids(), 0);
  else EXPECT_GT(sim->regrids(), 0);
  const std::vector<double> local = sim->model().patch_costs(sim->clock().step);
  const std::vector<double>& costs = nranks == 1 ? local : sim->last_patch_costs();
  ASSERT_EQ(int(costs.size()), sim->mesh().tree().size());
  double cheapest = costs.front(), dearest = costs.front(), total = 0;
  for (double c : costs) cheapest = std::min(cheapest, c), dearest = std::max(dearest, c), total += c;
  std::cout << "patch costs per step: " << cheapest << " to " << dearest << " cell-steps, " << costs.size()
            << " patches" << std::endl;
  EXPECT_EQ(cheapest, 64.0);           // a cold patch: its cells alone
  EXPECT_GT(dearest, 1.5 * cheapest);  // a reacting one: its substeps on top
  // Every rank's load within one patch's cost of its share (weighted_partition.hpp).
  const auto& part = sim->mesh().partition();
  for (int r = 0; r < nranks; ++r) {
    double load = 0;
    for (int g = part[r]; g < part[r + 1]; ++g) load += costs[g];
    EXPECT_LE(std::fabs(load - total / nranks), dearest) << "rank " << r;
  }
  if (nranks > 1) {
    // Not the block partition: the reacting half's patches are dearer.
    const int n = sim->mesh().tree().size();
    EXPECT_NE(part[1], n / 2) << "rank 1 starts at gid " << part[1] << " of " << n;
  }

  // The final checkpoint stores every patch's cost, and a restart partitions by it (before
  // 2026-12-25 it took the block partition until its first regrid had measured the costs).
  const std::string checkpoint = test_output_path("adaptive_reacting/checkpoint_000008.h5");
  const std::vector<double> stored = pbxshock::read_patch_costs(checkpoint);
  ASSERT_EQ(stored.size(), costs.size());
  // One rank never rebuilt its model: the stored costs are those measured over the 8 steps.
  if (nranks == 1) EXPECT_EQ(stored, local);
  EXPECT_EQ(*std::min_element(stored.begin(), stored.end()), 64.0);
  EXPECT_GT(*std::max_element(stored.begin(), stored.end()), 1.5 * 64.0);
  auto resumed = testing_helpers::run_deck(deck.set("Time/max_steps", 9)
                                               .set("Output/restart_from", checkpoint)
                                               .set("Output/directory", test_output_path("adaptive_reacting_resumed")),
                                           log);
  EXPECT_EQ(resumed->regrids(), 0);  // step 9: no regrid has repartitioned it
  EXPECT_EQ(resumed->mesh().partition(), pbxshock::partition_by_weight(stored, nranks));
  if (nranks > 1) EXPECT_NE(resumed->mesh().partition()[1], resumed->mesh().tree().size() / 2);
}
