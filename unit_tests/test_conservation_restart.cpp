// Conservation and restart:
//  - a periodic 2D run conserves mass, momentum and energy to round-off, because each face
//    flux is computed once from identical ghost copies on both sides of a patch boundary;
//  - a run restarted from a mid-run checkpoint ends bit for bit where the uninterrupted run does.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/variables.hpp"
#include "run_helpers.hpp"

using testing_helpers::param;

namespace {

std::string periodic_blast_deck(const std::string& dir, const std::string& extra_output) {
  // Quadrants with an off-centre high-pressure corner make a flow with shocks in x and y.
  std::ostringstream d;
  d << "<ParameterList name=\"pbxshock\">"
    << "<ParameterList name=\"Time\">" << param("end_time", "double", "0.15") << "</ParameterList>"
    << "<ParameterList name=\"Mesh\">" << param("cells_x", "int", "48") << param("cells_y", "int", "32")
    << param("patch_cells_x", "int", "16") << param("patch_cells_y", "int", "16") << "</ParameterList>"
    << "<ParameterList name=\"Boundary\">" << param("x_low", "string", "periodic") << param("x_high", "string", "periodic")
    << param("y_low", "string", "periodic") << param("y_high", "string", "periodic") << "</ParameterList>"
    << "<ParameterList name=\"Initial Condition\">" << param("type", "string", "quadrants")
    << "<ParameterList name=\"Quadrants\">" << param("x_split", "double", "0.37") << param("y_split", "double", "0.61")
    << param("NE_density", "double", "1.5") << param("NE_pressure", "double", "1.5") << param("NE_velocity_x", "double", "0.3")
    << param("NW_density", "double", "0.5") << param("NW_pressure", "double", "0.3") << param("NW_velocity_y", "double", "-0.2")
    << param("SW_density", "double", "0.2") << param("SW_pressure", "double", "0.1")
    << param("SE_density", "double", "1.0") << param("SE_pressure", "double", "2.0") << "</ParameterList></ParameterList>"
    << "<ParameterList name=\"Output\">" << param("directory", "string", dir) << param("progress_every", "int", "100000")
    << extra_output << "</ParameterList></ParameterList>";
  return d.str();
}

}  // namespace

TEST(Conservation, PeriodicRunConservesToRoundOff) {
  std::ostringstream log;
  testing_helpers::run_deck(periodic_blast_deck("conservation", ""), log);
  const auto rows = testing_helpers::csv_rows("conservation/history.csv");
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
  auto full = testing_helpers::run_deck(periodic_blast_deck("restart_full", param("checkpoint_every", "int", "20")), log);
  const auto reference = testing_helpers::conserved_interior(*full);
  const long steps = full->clock().step;
  ASSERT_GT(steps, 25);
  auto resumed = testing_helpers::run_deck(
      periodic_blast_deck("restart_full", param("restart_from", "string", "restart_full/checkpoint_000020.h5")), log);
  EXPECT_EQ(resumed->clock().step, steps);
  EXPECT_EQ(resumed->clock().time, full->clock().time);
  const auto again = testing_helpers::conserved_interior(*resumed);
  ASSERT_EQ(again.size(), reference.size());
  long differ = 0;
  for (size_t n = 0; n < again.size(); ++n) differ += again[n] != reference[n];
  EXPECT_EQ(differ, 0) << "cells differing after restart";
  // The history was cut back to step 20 and continued: one row per step, no duplicates.
  const auto rows = testing_helpers::csv_rows("restart_full/history.csv");
  ASSERT_EQ(long(rows.size()), steps + 1);
  for (long n = 0; n <= steps; ++n) EXPECT_EQ(long(rows[n][0]), n);
}
