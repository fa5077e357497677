// The ghost-fluid method on a refined mesh (Materials decks with Mesh/max_level > 0):
//  - the air-helium shock-bubble deck on 2 levels, its interface and shock on the finer one,
//    is closer to the uniform run at the finer spacing than the uniform base mesh is, keeps
//    every levelset's narrow band on the finest level, and gives the same bits whether or not
//    each material skips the patches far from it (flux correction on part of the patches);
//  - a disk of gas carried across the box stays on the finest level while the mesh regrids,
//    and stops the run with one message when regrids are too rare to follow it.
// The bit-for-bit checks across ranks, spaces and a restart are the cross.three_phase_refined_*
// ctests (unit_tests/decks/compare_three_phase_refined_2d.xml.in).
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <iostream>
#include <sstream>

#include "run/multi_material_run.hpp"
#include "run_helpers.hpp"
#include "sanitizer_skip.hpp"
#include "test_paths.hpp"

using namespace pbxshock;
using testing_helpers::test_output_path;

namespace {

// inputs/verification/shock_bubble.xml to 150 us (the shock is halfway through the bubble,
// the fine patches have followed it from the start) on cells_x x cells_x / 5 base cells in
// patches of 12 (the ghost-fluid method's 6 ghost layers need 12 cells per patch on a refined
// mesh).
testing_helpers::DeckBuilder bubble_deck(const std::string& name, int cells_x, int max_level) {
  testing_helpers::DeckBuilder d(testing_helpers::shipped_deck("inputs/verification/shock_bubble.xml"));
  d.set("Mesh/cells_x", cells_x).set("Mesh/cells_y", cells_x / 5);
  d.set("Mesh/patch_cells_x", 12).set("Mesh/patch_cells_y", 12);
  if (max_level > 0) d.set("Mesh/max_level", max_level);
  d.set("Time/end_time", 150e-6)
      .set("Output/plots", false)
      .set("Output/field_interval", 1.0)
      .set("Output/history_every", 1000000)
      .set("Output/progress_every", 1000000)
      .set("Output/checkpoint_every", 1000000)
      .set("Output/directory", test_output_path(name));
  return d;
}

// Output field `field` averaged (by area) over the cells of a bins_x x bins_y grid of the
// domain [0, width] x [0, height]: any run's leaves, whatever their level, onto one grid.
std::vector<double> binned_field(Simulation& sim, int field, int bins_x, int bins_y, double width, double height) {
  const testing_helpers::CellSamples c = testing_helpers::samples(sim, field);
  std::vector<double> sum(2 * bins_x * bins_y, 0.0), all(sum.size(), 0.0);
  for (size_t n = 0; n < c.x.size(); ++n) {
    const int bx = std::min(bins_x - 1, int(c.x[n] / width * bins_x));
    const int by = std::min(bins_y - 1, int(c.y[n] / height * bins_y));
    sum[2 * (by * bins_x + bx)] += c.value[n];
    sum[2 * (by * bins_x + bx) + 1] += 1.0;
  }
  MPI_Allreduce(sum.data(), all.data(), int(sum.size()), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  std::vector<double> mean(bins_x * bins_y);
  // The cells of one bin all have the same size (a bin is one base cell, and a leaf covers it
  // whole or in equal children), so the plain mean is the area mean.
  for (size_t b = 0; b < mean.size(); ++b) mean[b] = all[2 * b] / all[2 * b + 1];
  return mean;
}

std::vector<double> binned_density(Simulation& sim, int bins_x, int bins_y, double width, double height) {
  return binned_field(sim, sim.field_index("density"), bins_x, bins_y, width, height);
}

double l1_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double sum = 0;
  for (size_t n = 0; n < a.size(); ++n) sum += std::fabs(a[n] - b[n]);
  return sum / double(a.size());
}

// Cells of patches coarser than the finest level where some levelset is inside its narrow band
// (as the criterion sees it: half a finest cell inside the clamp, RefinementInputs).
long band_cells_off_the_finest_level(Simulation& sim) {
  auto& run = dynamic_cast<MultiMaterialRun&>(sim.model());
  const Mesh& mesh = sim.mesh();
  const Real band = sim.model().refinement_inputs().interface_band;
  auto phi = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), run.solver().levelsets().phi());
  const PatchShape& s = mesh.shape();
  long count = 0;
  for (int p = 0; p < mesh.num_local(); ++p) {
    if (mesh.tree().leaf(mesh.local_gids()[p]).level == mesh.tree().max_level()) continue;
    for (int m = 0; m < int(phi.extent(1)); ++m)
      for (int j = s.begin(1); j < s.end(1); ++j)
        for (int i = s.begin(0); i < s.end(0); ++i) {
          count += std::fabs(phi(p, m, 0, j, i)) < band;
        }
  }
  long total = 0;
  MPI_Allreduce(&count, &total, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
  return total;
}

long patches_on_level(const Mesh& mesh, int level) {
  long n = 0;
  for (int g = 0; g < mesh.tree().size(); ++g) n += mesh.tree().leaf(g).level == level;
  return n;
}

}  // namespace

TEST(RefinedGhostFluid, ShockBubbleOnTwoLevelsIsCloserToTheFineRunThanTheBaseMesh) {
  PBX_SKIP_UNDER_ASAN("three runs of the bubble (16 s here); the carried-disk tests and cross.three_phase_refined_* run "
                      "the refined ghost-fluid path there");
  std::ostringstream log;
  auto fine = testing_helpers::run_deck(bubble_deck("refined_bubble_fine", 240, 0), log);
  auto coarse = testing_helpers::run_deck(bubble_deck("refined_bubble_coarse", 120, 0), log);
  auto refined = testing_helpers::run_deck(bubble_deck("refined_bubble_refined", 120, 1), log);
  // The mesh did adapt: the bubble, its band and the shock on level 1, the rest not.
  const long level1 = patches_on_level(refined->mesh(), 1), level0 = patches_on_level(refined->mesh(), 0);
  EXPECT_GT(level1, 0);
  EXPECT_GT(level0, 0);
  EXPECT_EQ(band_cells_off_the_finest_level(*refined), 0);
  const std::vector<double> f = binned_density(*fine, 120, 24, 0.225, 0.045);
  const double e_coarse = l1_difference(binned_density(*coarse, 120, 24, 0.225, 0.045), f);
  const double e_refined = l1_difference(binned_density(*refined, 120, 24, 0.225, 0.045), f);
  std::cout << "shock-bubble at 150 us, L1(rho) against the uniform 240 x 48 run on the 120 x 24 grid: uniform 120 x 24 "
            << e_coarse << ", 2 levels (" << level0 << " base patches, " << level1 << " fine) " << e_refined
            << " kg/m3" << std::endl;
  // The refined run computes the interface and the shock on the fine run's cells, where the
  // base mesh makes most of its error: it must be much closer to the fine run. Half the base
  // mesh's difference is a bound a refinement that coupled the materials wrongly (or lost the
  // interface to a coarse level) would not meet. Measured 0.23 of it; later the ratio grows
  // (0.50 at 225 and at 300 us) as the weak waves behind the shock, below the density
  // criterion, run on the base mesh (docs/refinement.md).
  EXPECT_LT(e_refined, 0.5 * e_coarse);
}

TEST(RefinedGhostFluid, RefinedEverywhereGivesTheUniformFineRunBitForBit) {
  // A static box over the whole domain puts every patch on level 1 before the first step:
  // the run must be the uniform run of level 1's cells, bit for bit.
  PBX_SKIP_UNDER_ASAN("two bubble runs take 97 s under ASan; the carried-disk tests and cross.three_phase_refined_* run "
                      "the refined ghost-fluid path there");
  std::ostringstream log;
  auto refined = testing_helpers::run_deck(bubble_deck("refined_bubble_everywhere", 120, 1)
                                               .set("Time/end_time", 100e-6)
                                               .set("Refinement/box_x_min", 0.0)
                                               .set("Refinement/box_x_max", 0.225)
                                               .set("Refinement/box_y_min", 0.0)
                                               .set("Refinement/box_y_max", 0.045),
                                           log);
  auto uniform = testing_helpers::run_deck(bubble_deck("refined_bubble_uniform", 240, 0).set("Time/end_time", 100e-6), log);
  EXPECT_EQ(patches_on_level(refined->mesh(), 0), 0);
  EXPECT_EQ(refined->clock().step, uniform->clock().step);
  const std::vector<double> a = binned_density(*refined, 240, 48, 0.225, 0.045);
  const std::vector<double> b = binned_density(*uniform, 240, 48, 0.225, 0.045);
  long differ = 0;
  double worst = 0;
  for (size_t n = 0; n < a.size(); ++n) {
    differ += a[n] != b[n];
    worst = std::max(worst, std::fabs(a[n] - b[n]));
  }
  EXPECT_EQ(differ, 0) << "largest difference " << worst << " kg/m3";
}

TEST(RefinedGhostFluid, SkippingFarPatchesGivesTheSameBitsOnARefinedMesh) {
  // Each material is updated only on the patches near it, and the flux correction then reads
  // the fine faces of those patches only (solver/hydro_solver.cpp says why that is exact).
  PBX_SKIP_UNDER_ASAN("two bubble runs take 92 s under ASan; the carried-disk tests and cross.three_phase_refined_* run "
                      "the refined ghost-fluid path there");
  std::ostringstream log;
  auto skip = testing_helpers::run_deck(bubble_deck("refined_bubble_skip", 120, 1).set("Time/end_time", 100e-6), log);
  auto every = testing_helpers::run_deck(
      bubble_deck("refined_bubble_every", 120, 1).set("Time/end_time", 100e-6).set("Levelsets/skip_far_patches", false), log);
  auto& run = dynamic_cast<MultiMaterialRun&>(skip->model());
  long partial = 0;
  for (int m = 0; m < run.solver().count(); ++m) partial += run.solver().active_patch_count(m) < skip->mesh().num_local();
  long any_partial = 0;
  MPI_Allreduce(&partial, &any_partial, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
  EXPECT_GT(any_partial, 0) << "every material was updated everywhere: the test checks nothing";
  // The same tree; the partitions may differ (the measured costs do), so every field is
  // compared on the base grid, each bin the mean of its leaf cells, over all ranks.
  ASSERT_EQ(skip->mesh().tree().size(), every->mesh().tree().size());
  long differ = 0;
  for (int g = 0; g < skip->mesh().tree().size(); ++g) differ += !(skip->mesh().tree().leaf(g) == every->mesh().tree().leaf(g));
  EXPECT_EQ(differ, 0) << "the trees differ";
  for (int f = 0; f < int(skip->output_field_list().size()); ++f) {
    const std::vector<double> a = binned_field(*skip, f, 120, 24, 0.225, 0.045);
    const std::vector<double> b = binned_field(*every, f, 120, 24, 0.225, 0.045);
    for (size_t n = 0; n < a.size(); ++n) differ += a[n] != b[n];
  }
  EXPECT_EQ(differ, 0);
}

namespace {

// A disk of one gas in another, both moving at 1000 m/s along x through a box periodic in x,
// on 2 levels (base cells of 1 mm in patches of 12; 0.5 mm at the finest): the disk moves
// about 0.12 mm a step, and its band and buffer leave four of the eight columns of base
// patches coarse at the start.
testing_helpers::DeckBuilder carried_disk_deck(const std::string& name, int regrid_every) {
  testing_helpers::DeckBuilder d = testing_helpers::small_deck(name);
  d.set("Mesh/cells_x", 96).set("Mesh/cells_y", 24).set("Mesh/patch_cells_x", 12).set("Mesh/patch_cells_y", 12);
  d.set("Mesh/x_max", 0.096).set("Mesh/y_max", 0.024).set("Mesh/max_level", 1);
  d.set("Refinement/regrid_every", regrid_every).set("Refinement/density_jump", 0.0);
  d.set("Boundary/x_low", "periodic").set("Boundary/x_high", "periodic");
  d.set("Boundary/y_low", "reflecting").set("Boundary/y_high", "reflecting");
  d.set("Geometry/disk/type", "circle").set("Geometry/disk/x", 0.015).set("Geometry/disk/y", 0.012);
  d.set("Geometry/disk/radius", 0.004);
  d.set("Geometry/box/type", "rectangle").set("Geometry/box/x_low", -1.0).set("Geometry/box/y_low", -1.0);
  d.set("Geometry/box/x_high", 1.0).set("Geometry/box/y_high", 1.0);
  for (const char* m : {"inner", "outer"}) {
    const std::string base = std::string("Materials/") + m;
    d.set(base + "/region", std::string(m) == "inner" ? "disk" : "box").set(base + "/eos", "ideal_gas");
    d.set(base + "/gamma", std::string(m) == "inner" ? 1.67 : 1.4);
    d.set(base + "/Initial Condition/Uniform/density", std::string(m) == "inner" ? 0.5 : 1.0);
    d.set(base + "/Initial Condition/Uniform/pressure", 1e5);
    d.set(base + "/Initial Condition/Uniform/velocity_x", 1000.0);
  }
  d.set("Time/end_time", 1.0).set("Time/max_steps", 200);
  return d;
}

}  // namespace

TEST(RefinedGhostFluid, ACarriedDiskStaysOnTheFinestLevelWhileTheMeshRegrids) {
  std::ostringstream log;
  auto sim = testing_helpers::run_deck(carried_disk_deck("refined_carried_disk", 4), log);
  EXPECT_EQ(sim->clock().step, 200);
  // The disk moved about three base patches: the fine patches followed it.
  EXPECT_EQ(band_cells_off_the_finest_level(*sim), 0);
  EXPECT_GT(patches_on_level(sim->mesh(), 0), 0);
  EXPECT_GT(patches_on_level(sim->mesh(), 1), 0);
}

TEST(RefinedGhostFluid, AnInterfaceThatOutrunsTheFinePatchesStopsTheRun) {
  // No regrid after the initial one: the disk's front reaches the ghost band of the first
  // coarse column (x = 36 mm) after about 14 mm, some 120 steps.
  std::ostringstream log;
  try {
    testing_helpers::run_deck(carried_disk_deck("refined_outrun_disk", 1000000).set("Time/max_steps", 300), log);
    FAIL() << "the run went on with an interface on a coarse patch";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("an interface came within the ghost band of patch"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("Refinement/regrid_every"), std::string::npos) << e.what();
  }
}
