// Conservation and restart:
//  - a periodic 2D run conserves mass, momentum and energy to round-off, because each face
//    flux is computed once from identical ghost copies on both sides of a patch boundary;
//  - a run restarted from a mid-run checkpoint ends bit for bit where the uninterrupted run does.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "core/variables.hpp"
#include "run_helpers.hpp"
#include "test_paths.hpp"

using testing_helpers::test_output_path;

TEST(Conservation, PeriodicRunConservesToRoundOff) {
  std::ostringstream log;
  testing_helpers::run_deck(testing_helpers::periodic_blast_deck("conservation"), log);
  const auto rows = testing_helpers::csv_rows(test_output_path("conservation/history.csv"));
  ASSERT_GT(rows.size(), 20u);
  // Columns: step, time, dt, mass, mom_x, mom_y, mom_z, energy. Sums of ~1500 cells of O(1)
  // values: round-off is ~1e-13 relative per step; allow 1e-12 over the run.
  for (int c : {3, 7}) {
    const double first = rows.front()[c];
    for (const auto& r : rows) EXPECT_NEAR(r[c], first, 1e-12 * std::fabs(first)) << "column " << c << " step " << r[0];
  }
  for (int c : {4, 5}) {
    const double first = rows.front()[c];
    for (const auto& r : rows) EXPECT_NEAR(r[c], first, 1e-12) << "column " << c << " step " << r[0];
  }
  // The flow must actually have moved, or the test proves nothing.
  EXPECT_GT(rows.size(), 30u);
}

TEST(Restart, BitForBitWithUninterruptedRun) {
  std::ostringstream log;
  auto full = testing_helpers::run_deck(testing_helpers::periodic_blast_deck("restart_full").set("Output/checkpoint_every", 20), log);
  const auto reference = testing_helpers::conserved_interior(*full);
  const long steps = full->clock().step;
  ASSERT_GT(steps, 25);
  auto resumed = testing_helpers::run_deck(
      testing_helpers::periodic_blast_deck("restart_full").set("Output/restart_from", test_output_path("restart_full/checkpoint_000020.h5")),
      log);
  EXPECT_EQ(resumed->clock().step, steps);
  EXPECT_EQ(resumed->clock().time, full->clock().time);
  const auto again = testing_helpers::conserved_interior(*resumed);
  ASSERT_EQ(again.size(), reference.size());
  long differ = 0;
  for (size_t n = 0; n < again.size(); ++n) differ += again[n] != reference[n];
  EXPECT_EQ(differ, 0) << "cells differing after restart";
  // The history was cut back to step 20 and continued: one row per step, no duplicates.
  const auto rows = testing_helpers::csv_rows(test_output_path("restart_full/history.csv"));
  ASSERT_EQ(long(rows.size()), steps + 1);
  for (long n = 0; n <= steps; ++n) EXPECT_EQ(long(rows[n][0]), n);
}

TEST(Restart, RefusesACheckpointWhosePatchesLieElsewhere) {
  // 3 x 2 patches written, 2 x 3 patches of the same size read: the same row count and row
  // shape, but each row is another patch. This is also what a checkpoint from before gids
  // followed Morton order looks like to a 2D mesh.
  std::ostringstream log;
  testing_helpers::run_deck(
      testing_helpers::periodic_blast_deck("restart_layout").set("Output/checkpoint_every", 5), log);
  const std::string checkpoint = test_output_path("restart_layout/checkpoint_000005.h5");
  try {
    testing_helpers::run_deck(testing_helpers::periodic_blast_deck("restart_layout_other")
                                  .set("Mesh/cells_x", 32)
                                  .set("Mesh/cells_y", 48)
                                  .set("Output/restart_from", checkpoint),
                              log);
    FAIL() << "the restart went ahead";
  } catch (const pbxshock::InputError& e) {
    // The tree is rebuilt from the checkpoint's leaves first (a refined run's restart needs
    // it): leaf (2, 0) lies outside a 2 x 3 grid. The row-order check behind it still catches
    // a checkpoint whose leaves fit but whose rows are in another order.
    EXPECT_NE(std::string(e.what()).find("do not form a tree of this deck's mesh"), std::string::npos) << e.what();
  }
}
