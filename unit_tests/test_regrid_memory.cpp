// The memory check before each regrid of a refined run (run/preflight.hpp,
// regrid_memory_problem; Simulation::regrid_memory_text): the message by hand, and through
// the executable a run whose first regrid would not fit under PBX_MEMORY_LIMIT stops with
// exit code 3 and that message, keeps the state of the step in a checkpoint, and a restart
// from the checkpoint without the limit goes on to the end.
#include <gtest/gtest.h>
#include <mpi.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "deck_builder.hpp"
#include "run/memory_estimate.hpp"
#include "run/preflight.hpp"
#include "run/run_config.hpp"
#include "run_command.hpp"

using namespace pbxshock;
using testing_helpers::small_deck;
using testing_helpers::test_output_path;
namespace fs = std::filesystem;

TEST(RegridMemory, TheMessageNamesTheStepThePatchesAndTheMemory) {
  const AvailableMemory have{2e9, "MemAvailable in /proc/meminfo"};
  EXPECT_EQ(regrid_memory_problem(40, 64, 256, 1.5e9, 1, have), "");
  EXPECT_EQ(regrid_memory_problem(40, 64, 256, 2e9, 1, have), "");  // exactly what is left still fits
  EXPECT_EQ(regrid_memory_problem(40, 64, 256, 3.5e9, 2, have),
            "Refinement: the regrid at step 40 would take the mesh from 64 to 256 patches and need 3.50 GB more "
            "memory on this node for its 2 ranks but it has 2.00 GB available (MemAvailable in /proc/meminfo); raise "
            "the Refinement thresholds, lower Mesh/max_level, or run on more nodes");
}

TEST(RegridMemory, ARegridThatWouldNotFitStopsWithACheckpointToRestartFrom) {
  int nranks = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &nranks);
  if (nranks > 1) GTEST_SKIP() << "runs the executable";
  // A pressure step of 10 with no density step, on 64 patches of 8 x 8, up to level 2:
  // nothing refines at t = 0 (the density criterion sees no jump); by the first regrid (step
  // 5) the shock and the contact have formed, and their column of patches refines.
  const std::string out = test_output_path("regrid_memory");
  const auto deck = small_deck("regrid_memory")
                        .set("Mesh/cells_x", 64)
                        .set("Mesh/cells_y", 64)
                        .set("Mesh/patch_cells_x", 8)
                        .set("Mesh/patch_cells_y", 8)
                        .set("Mesh/max_level", 2)
                        .set("Initial Condition/type", "shock_tube")
                        .set("Initial Condition/Shock Tube/high_density", 1.0)
                        .set("Time/end_time", 10.0)
                        .set("Time/max_steps", 12);
  const std::string path = test_output_path("regrid_memory.xml");
  std::ofstream(path) << deck.xml();
  // The limit: 5 % above the whole run's start, which passes the preflight check and leaves
  // the first regrid 5 % of it (refining a column of 8 patches into 32 adds about a third).
  const double base = estimate_total_run_memory(read_run_config(deck.list()), 1);
  std::ostringstream limit;
  limit.precision(17);
  limit << 1.05 * base;
  fs::remove_all(out);
  const auto o = testing_helpers::run_command("PBX_MEMORY_LIMIT=" + limit.str() + " " + PBX_EXECUTABLE + " " + path);
  EXPECT_EQ(o.exit_code, 3) << o.output;
  EXPECT_NE(o.output.find("Refinement: the regrid at step 5 would take the mesh from 64 to "), std::string::npos)
      << o.output;
  EXPECT_NE(o.output.find("(PBX_MEMORY_LIMIT less the "), std::string::npos) << o.output;
  const std::string checkpoint = out + "/checkpoint_000005.h5";
  EXPECT_NE(o.output.find("the state of step 5 is in " + checkpoint), std::string::npos) << o.output;
  ASSERT_TRUE(fs::exists(checkpoint)) << o.output;
  // The initial refinement is checked the same way, with nothing computed yet to keep.
  const std::string first = test_output_path("regrid_memory_initial.xml");
  std::ofstream(first) << small_deck("regrid_memory_initial").set("Mesh/cells_x", 64).set("Mesh/cells_y", 64)
                              .set("Mesh/patch_cells_x", 8).set("Mesh/patch_cells_y", 8).set("Mesh/max_level", 2)
                              .set("Initial Condition/type", "shock_tube").xml();
  const auto i = testing_helpers::run_command("PBX_MEMORY_LIMIT=" + limit.str() + " " + PBX_EXECUTABLE + " " + first);
  EXPECT_EQ(i.exit_code, 3) << i.output;
  EXPECT_NE(i.output.find("Refinement: refining the initial mesh would take the mesh from 64 to "), std::string::npos)
      << i.output;
  // Without the limit, the restart from it runs to max_steps, refining as it goes.
  const auto r = testing_helpers::run_command(std::string(PBX_EXECUTABLE) + " " + path +
                                              " -s Output/restart_from=" + checkpoint);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(out + "/checkpoint_000012.h5")) << r.output;
}
