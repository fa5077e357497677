// The chemistry kernel's cost per patch (chemistry/chemistry_step.hpp): the RKF45 substeps
// of each patch's cells, what a load balance weighs patches by. The reference is the same
// cell integration called cell by cell on the host; cold (frozen) cells cost nothing.
#include <gtest/gtest.h>

#include <Kokkos_Core.hpp>
#include <iostream>
#include <sstream>

#include "chemistry/chemistry_step.hpp"
#include "chemistry/rkf45_cell.hpp"
#include "core/variables.hpp"
#include "mesh/mesh.hpp"
#include "run_helpers.hpp"
#include "run/run_config.hpp"

using namespace pbxshock;

TEST(ChemistryCost, EachPatchCountsItsCellsSubsteps) {
  const auto deck = testing_helpers::shipped_deck("inputs/verification/adiabatic_explosion.xml");
  const MaterialModel m = read_run_config(deck).material;
  ASSERT_TRUE(m.reactive);
  MeshSpec spec;
  spec.cells = {8, 8, 1};
  spec.patch_cells = {4, 4, 1};
  Mesh mesh(spec, BoundaryConditions(), 0, 1, m.vars);
  const PatchShape& s = mesh.shape();
  const int np = mesh.num_local();
  ASSERT_EQ(np, 4);
  // HMX at 1900 kg/m3: patch 2 hot (1300 K, with a gradient so that cells differ), the others
  // at 300 K, below the frozen threshold.
  Pack5 u("u", np, m.vars.nvar, s.total(2), s.total(1), s.total(0));
  auto h = Kokkos::create_mirror_view(u);
  const double rho = 1900, dt = 1e-9;
  const Real T_frozen = frozen_temperature(m.tarver, dt);
  std::vector<long> expected(np, 0);
  for (int p = 0; p < np; ++p)
    for (int j = s.begin(1); j < s.end(1); ++j)
      for (int i = s.begin(0); i < s.end(0); ++i) {
        Real Y[tarver_species] = {1, 0, 0, 0};
        const double T = p == 2 ? 1300.0 + 10.0 * (i + 4 * j) : 300.0;
        Real e_th = thermal_energy(m.thermal, Y, T);
        h(p, cons::density, 0, j, i) = rho;
        for (int a = 0; a < 3; ++a) h(p, cons::momentum(a), 0, j, i) = 0;
        h(p, cons::energy, 0, j, i) = rho * (eos_cold_energy(m.eos, rho) + e_th);
        for (int sp = 0; sp < tarver_species; ++sp) h(p, m.vars.species0 + sp, 0, j, i) = rho * Y[sp];
        const ChemistryResult r = integrate_chemistry(m.tarver, m.thermal, m.chemistry, Y, e_th, dt, T_frozen);
        expected[p] += r.substeps + r.rejected;
      }
  Kokkos::deep_copy(u, h);
  PatchSubstepView cost("cost", np);
  const ChemistryStepReport rep = react(m, s, u, dt, Pack5(), -1, cost);
  EXPECT_EQ(rep.failed_cells, 0);
  auto got = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), cost);
  for (int p = 0; p < np; ++p) EXPECT_EQ(got(p), expected[p]) << "patch " << p;
  std::cout << "substeps per patch: " << got(0) << " " << got(1) << " " << got(2) << " " << got(3) << std::endl;
  EXPECT_GT(expected[2], 16);  // every hot cell integrated
  EXPECT_EQ(expected[0] + expected[1] + expected[3], 0);
  // A second call adds to the counts.
  react(m, s, u, dt, Pack5(), -1, cost);
  Kokkos::deep_copy(got, cost);
  EXPECT_GT(got(2), expected[2]);
  EXPECT_EQ(got(0), 0);
}

TEST(ChemistryCost, TheSolverKeepsItPerPatch) {
  // The adiabatic explosion deck, 4 identical patches: equal, growing costs per patch.
  auto deck = testing_helpers::shipped_deck("inputs/verification/adiabatic_explosion.xml");
  deck.sublist("Time").set("end_time", 2e-8);
  deck.sublist("Output").set("directory", testing_helpers::test_output_path("chemistry_cost"));
  std::ostringstream log;
  auto sim = testing_helpers::run_deck_list(deck, log);
  const auto cost = sim->solver().patch_chemistry_substeps();
  ASSERT_EQ(int(cost.size()), sim->mesh().num_local());
  // Two half steps per step, 16 cells per patch, at least one substep each.
  EXPECT_GE(cost[0], 2 * 16 * sim->clock().step);
  for (long c : cost) EXPECT_EQ(c, cost[0]);
}
