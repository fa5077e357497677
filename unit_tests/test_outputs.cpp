// Outputs a user relies on:
//  - a run stopped by Time/max_wall_seconds leaves a checkpoint, and resuming from it ends
//    where an uninterrupted run ends (no lost results);
//  - a line probe samples exactly the cell values that the field output holds.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/variables.hpp"
#include "run_helpers.hpp"
#include "test_paths.hpp"

using testing_helpers::test_output_path;

namespace {

testing_helpers::DeckBuilder quadrants_deck(const std::string& dir) {
  return testing_helpers::small_deck(dir)
      .set("Time/end_time", 0.1)
      .set("Mesh/patch_cells_x", 16)
      .set("Mesh/patch_cells_y", 16)
      .set("Initial Condition/type", "quadrants")
      .set("Initial Condition/Quadrants/NE_density", 1.5)
      .set("Initial Condition/Quadrants/NE_pressure", 1.5)
      .set("Initial Condition/Quadrants/SW_density", 0.3)
      .set("Initial Condition/Quadrants/SW_pressure", 0.2);
}

}  // namespace

TEST(Outputs, WallClockStopLeavesACheckpointThatResumes) {
  std::ostringstream log;
  auto full = testing_helpers::run_deck(quadrants_deck("wall_full"), log);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0) std::filesystem::remove_all(test_output_path("wall_cut"));  // one rank: the others would race it
  MPI_Barrier(MPI_COMM_WORLD);
  // A wall-clock budget far below one step: the run stops at its first check, at step 0.
  auto cut = testing_helpers::run_deck(quadrants_deck("wall_cut").set("Time/max_wall_seconds", 1e-9), log);
  EXPECT_LT(cut->clock().step, full->clock().step);
  EXPECT_LT(cut->clock().time, 0.1);
  char file[48];
  std::snprintf(file, sizeof(file), "checkpoint_%06ld.h5", cut->clock().step);
  const std::string name = test_output_path("wall_cut/" + std::string(file));
  ASSERT_TRUE(std::filesystem::exists(name)) << name;
  auto resumed = testing_helpers::run_deck(quadrants_deck("wall_cut").set("Output/restart_from", name), log);
  EXPECT_EQ(resumed->clock().step, full->clock().step);
  EXPECT_EQ(testing_helpers::conserved_interior(*resumed), testing_helpers::conserved_interior(*full));
}

TEST(Outputs, ProbeSamplesEqualTheFieldValues) {
  // A probe along y = 0.7 from x = 0 to 1 with 32 points: point n lies in cell (n, 22).
  const auto deck = quadrants_deck("probe_check")
                        .set("Probes/row/start_y", 0.71)
                        .set("Probes/row/end_x", 0.984375)
                        .set("Probes/row/end_y", 0.71)
                        .set("Probes/row/points", 32)
                        .set("Probes/row/every", 5);
  std::ostringstream log;
  auto sim = testing_helpers::run_deck(deck, log);
  const long steps = sim->clock().step;
  const std::string csv = test_output_path("probe_check/probe_row.csv");
  {
    std::ifstream in(csv);
    std::string header;
    std::getline(in, header);
    EXPECT_EQ(header.rfind("step,time,s,x,y,z,density,", 0), 0u) << header;
  }
  const auto rows = testing_helpers::csv_rows(csv);
  const long samples = steps / 5 + 1;  // step 0 and every 5th step
  ASSERT_EQ(long(rows.size()), samples * 32);
  if (steps % 5 != 0) GTEST_SKIP() << "the last step is not a sampling step";
  // The last sample against the final fields (rank 0 holds the file; each rank checks its cells).
  const auto density = testing_helpers::samples(*sim, 0);
  long matched = 0;
  for (size_t n = rows.size() - 32; n < rows.size(); ++n)
    for (size_t c = 0; c < density.x.size(); ++c)
      if (std::fabs(density.x[c] - (rows[n][3] + 0.5 / 32 - std::fmod(rows[n][3], 1.0 / 32))) < 1e-9 &&
          std::fabs(density.y[c] - (22 + 0.5) / 32) < 1e-9) {
        EXPECT_DOUBLE_EQ(rows[n][6], density.value[c]);
        ++matched;
      }
  EXPECT_EQ(testing_helpers::global_sum(double(matched)), 32.0);
}
