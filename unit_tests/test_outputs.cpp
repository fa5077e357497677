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

using testing_helpers::param;

namespace {

std::string small_deck(const std::string& dir, const std::string& time_extra, const std::string& output_extra,
                       const std::string& probes = "") {
  std::ostringstream d;
  d << "<ParameterList name=\"pbxshock\">"
    << "<ParameterList name=\"Time\">" << param("end_time", "double", "0.1") << time_extra << "</ParameterList>"
    << "<ParameterList name=\"Mesh\">" << param("cells_x", "int", "32") << param("cells_y", "int", "32")
    << param("patch_cells_x", "int", "16") << param("patch_cells_y", "int", "16") << "</ParameterList>"
    << "<ParameterList name=\"Initial Condition\">" << param("type", "string", "quadrants")
    << "<ParameterList name=\"Quadrants\">" << param("NE_density", "double", "1.5") << param("NE_pressure", "double", "1.5")
    << param("SW_density", "double", "0.3") << param("SW_pressure", "double", "0.2") << "</ParameterList></ParameterList>"
    << "<ParameterList name=\"Output\">" << param("directory", "string", dir) << param("progress_every", "int", "100000")
    << output_extra << "</ParameterList>" << probes << "</ParameterList>";
  return d.str();
}

}  // namespace

TEST(Outputs, WallClockStopLeavesACheckpointThatResumes) {
  std::ostringstream log;
  auto full = testing_helpers::run_deck(small_deck("wall_full", "", ""), log);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0) std::filesystem::remove_all("wall_cut");  // one rank: the others would race it
  MPI_Barrier(MPI_COMM_WORLD);
  // A wall-clock budget far below one step: the run stops at its first check, at step 0.
  auto cut = testing_helpers::run_deck(small_deck("wall_cut", param("max_wall_seconds", "double", "1e-9"), ""), log);
  EXPECT_LT(cut->clock().step, full->clock().step);
  EXPECT_LT(cut->clock().time, 0.1);
  char name[64];
  std::snprintf(name, sizeof(name), "wall_cut/checkpoint_%06ld.h5", cut->clock().step);
  ASSERT_TRUE(std::filesystem::exists(name)) << name;
  auto resumed = testing_helpers::run_deck(small_deck("wall_cut", "", param("restart_from", "string", name)), log);
  EXPECT_EQ(resumed->clock().step, full->clock().step);
  EXPECT_EQ(testing_helpers::conserved_interior(*resumed), testing_helpers::conserved_interior(*full));
}

TEST(Outputs, ProbeSamplesEqualTheFieldValues) {
  // A probe along y = 0.7 from x = 0 to 1 with 32 points: point n lies in cell (n, 22).
  const std::string probes = "<ParameterList name=\"Probes\"><ParameterList name=\"row\">" + param("start_y", "double", "0.71") +
                             param("end_x", "double", "0.984375") + param("end_y", "double", "0.71") +
                             param("points", "int", "32") + param("every", "int", "5") + "</ParameterList></ParameterList>";
  std::ostringstream log;
  auto sim = testing_helpers::run_deck(small_deck("probe_check", "", "", probes), log);
  const long steps = sim->clock().step;
  {
    std::ifstream in("probe_check/probe_row.csv");
    std::string header;
    std::getline(in, header);
    EXPECT_EQ(header.rfind("step,time,s,x,y,z,density,", 0), 0u) << header;
  }
  const auto rows = testing_helpers::csv_rows("probe_check/probe_row.csv");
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
