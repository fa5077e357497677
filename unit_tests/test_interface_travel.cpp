// A contact carried far along the tube without scheduled reinitialization
// (Levelsets/reinit_interval 0): the levelsets must follow it. Each levelset is moved only
// in its material's cells and ghost band (3.5 cells deep); band cells beyond hold the far
// state at rest and do not move. Until the solver reinitialized on the interfaces' travel,
// the material whose outside the contact runs into stalled where its frozen cells began,
// about 6 cells from the start, and a void gap opened behind the moving contact
// (the refined corner deck failed at 8.2 ns that way).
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

}  // namespace

// Two ideal gases (rho 1 and 0.5 kg/m3, 1 bar) moving together at 100 m/s: a contact that the
// exact solution carries at 100 m/s with both sides unchanged. After 12 cells of travel each
// material's zero contour lies at the exact contact within a quarter cell (the contact is
// resolved to within a cell; measured: see the printout), the two contours within a tenth of a
// cell of each other, and no cell of the line is void. Without reinitialization the first gas's
// contour stays 6.1 cells behind (measured before the fix).
TEST(InterfaceTravel, AContactCarriedTwelveCellsKeepsBothLevelsetsOnItWithoutScheduledReinitialization) {
  EosParams air;
  air.kind = EosKind::ideal_gas;
  air.gamma = 1.4;
  const MaterialModel gas = fluid_model(air);
  const double u = 100, p = 1e5, travel_cells = 12;
  Tube tube;
  tube.cells = 400;
  tube.split = 0.5;
  const double dx = tube.length / tube.cells;
  tube.t_end = travel_cells * dx / u;
  tube.settings.reinit_interval = 0;
  tube.materials = {{gas, at_rest(gas, 1.0, p)}, {gas, at_rest(gas, 0.5, p)}};
  tube.initial = {moving(gas, 1.0, p, u), moving(gas, 0.5, p, u)};
  const TubeResult r = run_tube(tube);
  const double contact = tube.split + u * tube.t_end;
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
