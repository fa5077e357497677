// A contact carried far along the tube without scheduled reinitialization
// (Levelsets/reinit_interval 0): the levelsets must follow it. Each levelset is moved only
// in its material's cells and ghost band (3.5 cells deep); band cells beyond hold the far
// state at rest and do not move. Until the solver reinitialized on the interfaces' travel,
// the material whose outside the contact runs into stalled where its frozen cells began,
// about 6 cells from the start, and a void gap opened behind the moving contact
// (the refined corner deck failed at 8.2 ns that way). The reinitialization schedule counts
// from the last reinitialization, whatever caused it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/variables.hpp"
#include "ghost_fluid_tube.hpp"

using namespace pbxshock;
using namespace testing_helpers;

namespace {

// The conserved state of an ideal gas moving at u along x.
std::vector<Real> moving(const MaterialModel& m, double rho, double p, double u) {
  std::vector<Real> q = at_rest(m, rho, p);
  q[cons::mom_x] = rho * u;
  q[cons::energy] += 0.5 * rho * u * u;
  return q;
}

// Two ideal gases (rho 1 and 0.5 kg/m3, 1 bar) on 400 cells moving together at 100 m/s for
// 12 cells of travel, reinitialized at most every reinit_interval steps (0: no schedule).
constexpr double travel_cells = 12, gas_speed = 100;
TubeResult carried_contact(int reinit_interval, Tube& tube) {
  EosParams air;
  air.kind = EosKind::ideal_gas;
  air.gamma = 1.4;
  const MaterialModel gas = fluid_model(air);
  const double p = 1e5;
  tube.cells = 400;
  tube.split = 0.5;
  const double dx = tube.length / tube.cells;
  tube.t_end = travel_cells * dx / gas_speed;
  tube.settings.reinit_interval = reinit_interval;
  tube.materials = {{gas, at_rest(gas, 1.0, p)}, {gas, at_rest(gas, 0.5, p)}};
  tube.initial = {moving(gas, 1.0, p, gas_speed), moving(gas, 0.5, p, gas_speed)};
  return run_tube(tube);
}

}  // namespace

// Two ideal gases (rho 1 and 0.5 kg/m3, 1 bar) moving together at 100 m/s: a contact that the
// exact solution carries at 100 m/s with both sides unchanged. After 12 cells of travel each
// material's zero contour lies at the exact contact within a quarter cell (the contact is
// resolved to within a cell; measured: see the printout), the two contours within a tenth of a
// cell of each other, and no cell of the line is void. Without reinitialization the first gas's
// contour stays 6.1 cells behind (measured before the fix).
TEST(InterfaceTravel, AContactCarriedTwelveCellsKeepsBothLevelsetsOnItWithoutScheduledReinitialization) {
  Tube tube;
  const TubeResult r = carried_contact(0, tube);
  const double dx = tube.length / tube.cells;
  const double contact = tube.split + gas_speed * tube.t_end;
  long void_cells = 0;
  for (const auto& c : r.line) void_cells += c.material < 0;
  std::printf("contact after %g cells of travel (%ld steps, %ld reinitializations): exact %.6f, gas 1's contour %.6f "
              "(%+.4f cells), gas 2's %.6f (%+.4f cells); %ld void cells\n",
              travel_cells, r.steps, r.travel_reinitializations, contact, r.surface_x[0], (r.surface_x[0] - contact) / dx,
              r.surface_x[1], (r.surface_x[1] - contact) / dx, void_cells);
  // Each stretch between two reinitializations travels at most half a cell by the speed bound,
  // which is at least u: at least 23 for 12 cells (the last stretch may be unfinished).
  EXPECT_GE(r.travel_reinitializations, long(travel_cells / 0.5) - 1);
  EXPECT_LT(std::fabs(r.surface_x[0] - contact), 0.25 * dx);
  EXPECT_LT(std::fabs(r.surface_x[1] - contact), 0.25 * dx);
  EXPECT_LT(std::fabs(r.surface_x[1] - r.surface_x[0]), 0.1 * dx);
  EXPECT_EQ(void_cells, 0);
}

// The schedule counts from the last reinitialization, whatever caused it. On the contact above
// the travel forces one every 11 or 12 steps (0.5 cell at the speed bound). With the schedule
// at 20 steps it is never due: the run is the unscheduled one exactly. (Counted from the run's
// step, as before, it fired at steps 20, 40, ... and often a step or two after a forced one.)
// With the schedule at 8 steps the travel never forces one, and the schedule fires every 8th.
TEST(InterfaceTravel, TheScheduleCountsFromTheLastReinitializationWhateverCausedIt) {
  Tube unscheduled_tube, rare_tube, frequent_tube;
  const TubeResult unscheduled = carried_contact(0, unscheduled_tube);
  const TubeResult rare = carried_contact(20, rare_tube);
  const TubeResult frequent = carried_contact(8, frequent_tube);
  std::printf("reinitializations (forced by travel) in %ld steps: no schedule %ld (%ld), every 20 steps %ld (%ld), "
              "every 8 steps %ld (%ld)\n",
              unscheduled.steps, unscheduled.reinitializations, unscheduled.travel_reinitializations, rare.reinitializations,
              rare.travel_reinitializations, frequent.reinitializations, frequent.travel_reinitializations);
  EXPECT_EQ(unscheduled.reinitializations, unscheduled.travel_reinitializations);
  EXPECT_EQ(rare.reinitializations, unscheduled.reinitializations);
  EXPECT_EQ(rare.travel_reinitializations, rare.reinitializations);
  EXPECT_EQ(rare.surface_x[0], unscheduled.surface_x[0]);  // the same run, bit for bit
  EXPECT_EQ(rare.surface_x[1], unscheduled.surface_x[1]);
  EXPECT_EQ(frequent.travel_reinitializations, 0);
  EXPECT_EQ(frequent.reinitializations, frequent.steps / 8);
}
