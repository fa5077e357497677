// Flux correction at coarse-fine faces (kernels/amr/flux_correction.hpp,
// src/mesh/flux_correction_plan.cpp) through whole solver steps on refined meshes:
// - a periodic box refined on three levels (2D) and two (3D) conserves mass, momentum and
//   energy to round-off: every coarse face flux at a coarse-fine face is replaced by the mean
//   of the fine ones over it, so what leaves one side enters the other. Without the
//   correction the same runs drift by 1e-5 to 1e-4 relative (docs/refinement.md);
// - the result does not depend on the rank count, bit for bit (on 2 ranks in
//   mpi2.physics_tests, where the fine means cross ranks in messages);
// - a forest refined everywhere to level 1 runs bit for bit as the uniform mesh of the same
//   spacing, walls and outflow included.
// The gas is ideal (gamma 1.4, the default MaterialModel).
#include <gtest/gtest.h>
#include <mpi.h>

#include <array>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/variables.hpp"
#include "mesh/flux_correction_plan.hpp"
#include "mesh/mesh.hpp"
#include "gas_box.hpp"
#include "refined_forests.hpp"
#include "solver/hydro_solver.hpp"

using namespace pbxshock;
using namespace testing_helpers;

namespace {

// Runs `steps` steps at the stable time step; returns the largest density change of a cell,
// over every rank, so a test can tell that the flow moved.
double run_steps(HydroSolver& solver, int steps) {
  // A copy (create_mirror_view would alias the state on a host build).
  auto before = Kokkos::create_mirror(Kokkos::HostSpace(), solver.conserved());
  Kokkos::deep_copy(before, solver.conserved());
  for (int n = 0; n < steps; ++n) solver.step(solver.stable_dt());
  auto after = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), solver.conserved());
  const PatchShape& s = solver.mesh().shape();
  double change = 0;
  for (int lp = 0; lp < solver.mesh().num_local(); ++lp)
    for (int k = s.begin(2); k < s.end(2); ++k)
      for (int j = s.begin(1); j < s.end(1); ++j)
        for (int i = s.begin(0); i < s.end(0); ++i)
          change = std::max(change, std::fabs(after(lp, cons::density, k, j, i) - before(lp, cons::density, k, j, i)));
  double most = 0;
  MPI_Allreduce(&change, &most, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return most;
}

// The plan's corrected face cells and sent fine faces, summed over the ranks.
std::array<double, 2> correction_counts(Mesh& mesh) {
  FluxCorrectionPlan& plan = mesh.flux_correction();
  return {sum_over_ranks(double(plan.map.size())), sum_over_ranks(double(plan.send_entries.extent(0)))};
}

void expect_conserved(int dim, ReplicatedForest tree, long root, int patch_cells, int steps) {
  Mesh mesh(unit_box(dim, root, patch_cells), periodic_everywhere(), world_rank(), world_size(), VarLayout(),
            std::move(tree));
  const auto counts = correction_counts(mesh);
  ASSERT_GT(counts[0], 0) << "the plan corrects no face: the test would prove nothing";
  if (world_size() > 1) EXPECT_GT(counts[1], 0) << "no fine face crosses ranks";
  HydroSolver solver(mesh, MaterialModel(), SchemeParams(), 0.4);
  set_gas_state(solver);
  const Totals first = totals(solver);
  const double moved = run_steps(solver, steps);
  EXPECT_GT(moved, 0.05) << "the flow hardly moved";
  const Totals last = totals(solver);
  // Round-off: each step adds and subtracts O(1) face fluxes in every cell; summed over
  // ~1e4 cells and a few dozen steps the totals drift by ~1e-15 of the sum of magnitudes.
  // 1e-13 leaves room; the uncorrected mesh drifts by 1e-5 and more.
  double worst = 0;
  for (int v = 0; v < cons::count; ++v) {
    if (v == cons::momentum(2) && dim < 3) continue;
    EXPECT_NEAR(last.value[v], first.value[v], 1e-13 * first.magnitude[v]) << "variable " << v;
    worst = std::max(worst, std::fabs(last.value[v] - first.value[v]) / first.magnitude[v]);
  }
  if (world_rank() == 0)
    std::printf("%dD refined periodic box, %d steps: largest drift %.2e of the sum of magnitudes\n", dim, steps, worst);
}

}  // namespace

TEST(FluxCorrection, RefinedPeriodicBoxConservesToRoundOffIn2D) {
  // 4 x 4 root patches of 8 cells; the middle refined, a quarter of it again (three levels).
  expect_conserved(2, refined_forest(2, 4, 0.25, 0.75, 0.5, 0.625, {true, true, true}), 4, 8, 30);
}

TEST(FluxCorrection, RefinedPeriodicBoxConservesToRoundOffIn3D) {
  // 2 x 2 x 2 root patches of 6 cells, one of them refined (8 patches of 6^3 at level 1).
  expect_conserved(3, refined_forest(3, {2, 2, 2}, {RefineBox{{0, 0, 0}, {0.5, 0.5, 0.5}}}, {true, true, true}), 2, 6, 8);
}

TEST(FluxCorrection, RankCountDoesNotChangeTheResult) {
  // The mesh over every rank against the whole mesh on each rank alone (a one-rank mesh
  // needs no messages; both runs' time steps come out of the same reductions, which every
  // rank joins with the same values).
  const auto tree = [] { return refined_forest(2, 4, 0.25, 0.75, 0.5, 0.625, {true, true, true}); };
  const MeshSpec spec = unit_box(2, 4, 8);
  Mesh split(spec, periodic_everywhere(), world_rank(), world_size(), VarLayout(), tree());
  Mesh whole(spec, periodic_everywhere(), 0, 1, VarLayout(), tree());
  HydroSolver split_run(split, MaterialModel(), SchemeParams(), 0.4);
  HydroSolver whole_run(whole, MaterialModel(), SchemeParams(), 0.4);
  set_gas_state(split_run);
  set_gas_state(whole_run);
  const int steps = 12;
  for (int n = 0; n < steps; ++n) split_run.step(split_run.stable_dt());
  for (int n = 0; n < steps; ++n) whole_run.step(whole_run.stable_dt());
  auto a = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), split_run.conserved());
  auto b = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), whole_run.conserved());
  const PatchShape& s = split.shape();
  long differ = 0, compared = 0;
  for (int lp = 0; lp < split.num_local(); ++lp) {
    const int gid = split.local_gids()[lp];  // its index in the whole mesh, which owns every gid
    for (int v = 0; v < cons::count; ++v)
      for (int j = s.begin(1); j < s.end(1); ++j)
        for (int i = s.begin(0); i < s.end(0); ++i, ++compared)
          if (a(lp, v, 0, j, i) != b(gid, v, 0, j, i)) ++differ;
  }
  EXPECT_GT(compared, 0);
  EXPECT_EQ(sum_over_ranks(double(differ)), 0) << "cells that differ from the one-rank run";
}

TEST(FluxCorrection, RefinedEverywhereRunsAsTheUniformMeshOfItsSpacing) {
  // 2 x 2 root patches of 8 cells all refined once, against 4 x 4 root patches of 8: the same
  // 32 x 32 cells of 1/32. No coarse-fine face is left, so what is tested is that the levels
  // (cell sizes, positions, the ghost map of a refined forest) add nothing of their own.
  BoundaryConditions bc;
  bc.kind = {BoundaryKind::reflecting, BoundaryKind::reflecting, BoundaryKind::outflow, BoundaryKind::reflecting,
             BoundaryKind::outflow, BoundaryKind::outflow};
  Mesh refined(unit_box(2, 2, 8), bc, world_rank(), world_size(), VarLayout(),
               refined_forest(2, {2, 2, 1}, {RefineBox{}}, {false, false, false}, 1));
  Mesh uniform(unit_box(2, 4, 8), bc, world_rank(), world_size());
  ASSERT_EQ(refined.num_local(), uniform.num_local());
  HydroSolver refined_run(refined, MaterialModel(), SchemeParams(), 0.4);
  HydroSolver uniform_run(uniform, MaterialModel(), SchemeParams(), 0.4);
  set_gas_state(refined_run);
  set_gas_state(uniform_run);
  for (int n = 0; n < 15; ++n) {
    const double dt = refined_run.stable_dt();
    ASSERT_EQ(dt, uniform_run.stable_dt()) << "step " << n;
    refined_run.step(dt);
    uniform_run.step(dt);
  }
  auto a = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), refined_run.conserved());
  auto b = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), uniform_run.conserved());
  const PatchShape& s = refined.shape();
  long differ = 0, matched = 0;
  for (int p = 0; p < refined.num_local(); ++p)
    for (int q = 0; q < uniform.num_local(); ++q) {
      const Real* x = refined.geometry(p).x0;
      const Real* y = uniform.geometry(q).x0;
      if (x[0] != y[0] || x[1] != y[1]) continue;  // not the same patch of cells
      ++matched;
      for (int v = 0; v < cons::count; ++v)
        for (int j = s.begin(1); j < s.end(1); ++j)
          for (int i = s.begin(0); i < s.end(0); ++i)
            if (a(p, v, 0, j, i) != b(q, v, 0, j, i)) ++differ;
    }
  EXPECT_EQ(matched, refined.num_local());
  EXPECT_EQ(sum_over_ranks(double(differ)), 0) << "cells that differ from the uniform run";
}
