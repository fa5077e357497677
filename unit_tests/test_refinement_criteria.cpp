// The refinement criteria of a run (Refinement sublist): the per-patch scores of the
// indicator kernel against values worked out by hand on small fields, and the flags decided
// from them: a hot patch refines with the patches that touch it (the one-patch buffer, or
// those its hot cells come within Refinement/buffer_cells of), the
// static box refines what it touches, and fine patches coarsen only below the hysteresis band;
// the costs new leaves inherit for the load balance.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <utility>

#include "amr/refinement_indicator.hpp"
#include "gas_box.hpp"
#include "mesh/patch_costs.hpp"
#include "mesh/refinement_flags.hpp"

using namespace pbxshock;

namespace {

LogicalLocation at(int level, long x, long y) {
  LogicalLocation l;
  l.level = level;
  l.lx = {x, y, 0};
  return l;
}

}  // namespace

TEST(RefinementCriteria, ScoresAreTheLargestExcessOverEachThreshold) {
  PatchShape s;
  s.dim = 2;
  s.n[0] = s.n[1] = 8;
  s.ng[0] = s.ng[1] = 3;
  const int rho = 0, p = 1, T = 2;
  // The density comes from a state pack with its ghosts, the rest from the output fields (here
  // one pack serves as both: its variable 0 is the density, ghosts included).
  Pack5 fields("fields", 4, 3, 1, s.total(1), s.total(0));
  auto h = Kokkos::create_mirror_view(fields);
  for (int j = 0; j < s.total(1); ++j)
    for (int i = 0; i < s.total(0); ++i) {
      // Patch 0: a density step 1 -> 1.5 between columns 3 and 4 of the interior; warm gas.
      h(0, rho, 0, j, i) = i - s.ng[0] >= 4 ? 1.5 : 1.0;
      h(0, p, 0, j, i) = 1e5;
      h(0, T, 0, j, i) = 300;
      // Patch 1: uniform density, a pressure step of 3e8 Pa along y, one cell at 900 K.
      h(1, rho, 0, j, i) = 2.0;
      h(1, p, 0, j, i) = j - s.ng[1] >= 5 ? 1.3e9 : 1e9;
      h(1, T, 0, j, i) = i == 5 && j == 6 ? 900 : 300;
      // Patch 2: uniform, with a pressure jump into its ghost cells only, which the pressure
      // criterion must not read (the ghosts of an output pack hold nothing), and a density
      // jump beyond its first ghost layer, which no face neighbour reaches.
      h(2, rho, 0, j, i) = i < s.ng[0] - 1 ? 100.0 : 1.0;
      h(2, p, 0, j, i) = i < s.ng[0] ? 1e12 : 1e5;
      h(2, T, 0, j, i) = 300;
      // Patch 3: uniform inside, its lower ghost column (the neighbour across its low x face)
      // at 1.25 times its density: a jump on the patch face, 0.25 / 1.0 over 0.1.
      h(3, rho, 0, j, i) = i == s.ng[0] - 1 ? 1.25 : 1.0;
      h(3, p, 0, j, i) = 1e5;
      h(3, T, 0, j, i) = 300;
    }
  Kokkos::deep_copy(fields, h);
  RefinementCriteria c;
  c.density_var = rho, c.density_jump = 0.1;
  c.pressure_field = p, c.pressure_jump = 1e8;
  c.temperature_field = T, c.temperature = 600;
  auto scores = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), refinement_scores(s, fields, fields, c));
  // Patch 0: jump 0.5 / min 1.0 = 0.5, over 0.1: 5 (above its T / 600 = 0.5).
  EXPECT_NEAR(scores(0), 5.0, 1e-12);
  // Patch 1: 3e8 / 1e8 = 3, above its hottest cell's 900 / 600 = 1.5.
  EXPECT_NEAR(scores(1), 3.0, 1e-12);
  // Patch 2: only T / 600 = 0.5 counts.
  EXPECT_NEAR(scores(2), 0.5, 1e-12);
  // Patch 3: the jump across its face, 2.5.
  EXPECT_NEAR(scores(3), 2.5, 1e-12);
  // With the pressure criterion off, patch 1 scores by its temperature alone.
  c.pressure_field = -1;
  scores = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), refinement_scores(s, fields, fields, c));
  EXPECT_NEAR(scores(1), 1.5, 1e-12);
  // The temperature measured from a reference at the ambient 300 K: (T - 300) / (600 - 300).
  // Patch 1's hot cell scores (900 - 300) / 300 = 2, and patch 2, all at 300 K, 0, below any
  // coarsening fraction. From 0 K it scored 0.5, above the default fraction of 0.25: a patch at
  // the ambient temperature could never coarsen.
  c.temperature_reference = 300;
  scores = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), refinement_scores(s, fields, fields, c));
  EXPECT_NEAR(scores(1), 2.0, 1e-12);
  EXPECT_EQ(scores(2), 0.0);
}

TEST(RefinementCriteria, LevelsetNarrowBandsScoreForTheFinestLevel) {
  // Two levelsets clamped at +-band (6 units) beyond their narrow bands: a patch scores 2
  // where some |phi| < band in its interior, and nothing from clamped cells or from ghosts.
  PatchShape s;
  s.dim = 2;
  s.n[0] = s.n[1] = 8;
  s.ng[0] = s.ng[1] = 3;
  const Real band = 6;
  Pack5 phi("levelsets", 4, 2, 1, s.total(1), s.total(0));
  Pack5 fields("fields", 4, 1, 1, s.total(1), s.total(0));
  auto h = Kokkos::create_mirror_view(phi);
  for (int j = 0; j < s.total(1); ++j)
    for (int i = 0; i < s.total(0); ++i) {
      // Patch 0: both clamped (far from every interface).
      h(0, 0, 0, j, i) = -band, h(0, 1, 0, j, i) = band;
      // Patch 1: the second levelset is inside its band at one interior cell (5.9).
      h(1, 0, 0, j, i) = -band, h(1, 1, 0, j, i) = i == 7 && j == 4 ? 5.9 : band;
      // Patch 2: a zero contour in its ghost cells only.
      h(2, 0, 0, j, i) = i < s.ng[0] ? 0.0 : -band, h(2, 1, 0, j, i) = band;
      // Patch 3: the first levelset crosses zero inside.
      h(3, 0, 0, j, i) = Real(i - 7), h(3, 1, 0, j, i) = band;
    }
  Kokkos::deep_copy(phi, h);
  RefinementCriteria c;
  c.levelsets = phi;
  c.interface_band = band;
  auto scores = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), refinement_scores(s, fields, fields, c));
  EXPECT_EQ(scores(0), 0.0);
  EXPECT_EQ(scores(1), 2.0);
  EXPECT_EQ(scores(2), 0.0);
  EXPECT_EQ(scores(3), 2.0);
  // Where the hot cells lie, from the first interior cell: patch 1's one cell (7 - 3, 4 - 3);
  // all of patch 3 (|i - 7| <= 4 on its interior columns 3..10); none in patches 0 and 2.
  const auto hot = Kokkos::create_mirror_view_and_copy(
      Kokkos::HostSpace(), refinement_scores_and_hot_cells(s, fields, fields, c).hot_cells);
  const int want1[6] = {4, 4, 1, 1, 0, 0}, want3[6] = {0, 7, 0, 7, 0, 0};
  for (int b = 0; b < 6; ++b) {
    EXPECT_EQ(hot(1, b), want1[b]) << b;
    EXPECT_EQ(hot(3, b), want3[b]) << b;
  }
  for (int p : {0, 2})
    for (int d = 0; d < 3; ++d) EXPECT_GT(hot(p, 2 * d), hot(p, 2 * d + 1)) << p << " " << d;
  // Off without a band.
  c.interface_band = 0;
  scores = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), refinement_scores(s, fields, fields, c));
  EXPECT_EQ(scores(1), 0.0);
  EXPECT_EQ(scores(3), 0.0);
}

// A hot patch refines with the patches that touch it: all of them with the default buffer of
// one patch; with Refinement/buffer_cells, only those its hot cells come within the buffer
// of. Roots of 8 x 8 cells; the hot cells are placed by hand and the refining neighbours
// follow from the distances, counted in cells (all on level 0 here, which never coarsens).
TEST(RefinementCriteria, AHotPatchRefinesWithTheNeighboursItsBufferReaches) {
  MeshSpec spec = testing_helpers::unit_box(2, 4, 8);
  spec.max_level = 2;
  Mesh mesh(spec, BoundaryConditions(), 0, 1);
  const int hot = mesh.tree().find(at(0, 1, 1));
  std::vector<double> scores(mesh.num_local(), 0.0);
  scores[hot] = 2.0;  // one rank: local index = gid
  RefinementSpec r;
  r.buffer_cells = 2;
  auto refined = [&](std::array<int, 6> cells) {
    std::vector<int> hot_cells(6 * mesh.num_local(), 0);
    for (int b = 0; b < 6; ++b) hot_cells[6 * hot + b] = cells[b];
    const std::vector<int> flags = refinement_flags(mesh, scores, r, hot_cells);
    std::set<std::pair<long, long>> out;
    for (int g = 0; g < mesh.tree().size(); ++g)
      if (flags[g] == 1) out.insert({mesh.tree().leaf(g).lx[0], mesh.tree().leaf(g).lx[1]});
    return out;
  };
  using Set = std::set<std::pair<long, long>>;
  // One hot cell in the last column, middle row: 0 cells from the +x face, 3 from -y, 4 from
  // +y: only the +x neighbour is within 2 cells.
  EXPECT_EQ(refined({7, 7, 3, 3, 0, 0}), (Set{{1, 1}, {2, 1}}));
  // One cell 1 from the +x face and 1 from the +y face: the +x, +y and (+1, +1) neighbours.
  EXPECT_EQ(refined({6, 6, 6, 6, 0, 0}), (Set{{1, 1}, {2, 1}, {1, 2}, {2, 2}}));
  // Exactly 2 cells from the -x face (columns 0 and 1 are free) is outside a buffer of 2 ...
  EXPECT_EQ(refined({2, 5, 2, 5, 0, 0}), (Set{{1, 1}}));
  // ... and inside a buffer of 3, which then reaches every face and corner (each 2 cells off).
  r.buffer_cells = 3;
  EXPECT_EQ(refined({2, 5, 2, 5, 0, 0}), (Set{{1, 1}, {0, 1}, {1, 0}, {0, 0}, {2, 1}, {1, 2}, {2, 2}, {0, 2}, {2, 0}}));
  r.buffer_cells = 2;
  EXPECT_EQ(refined({1, 6, 3, 3, 0, 0}), (Set{{1, 1}, {0, 1}, {2, 1}}));
  // buffer_cells 0: every touching patch, roots (0..2, 0..2), whatever the hot cells.
  r.buffer_cells = 0;
  EXPECT_EQ(refined({7, 7, 3, 3, 0, 0}), (Set{{0, 0}, {1, 0}, {2, 0}, {0, 1}, {1, 1}, {2, 1}, {0, 2}, {1, 2}, {2, 2}}));
}

TEST(RefinementCriteria, TheStaticBoxRefinesWhatItTouches) {
  MeshSpec spec = testing_helpers::unit_box(2, 4, 8);
  spec.max_level = 1;
  Mesh mesh(spec, BoundaryConditions(), 0, 1);
  RefinementSpec r;
  r.has_box = true;
  r.box_lo = {0.55, 0.8, 0};  // inside root (2, 3), touching no other root
  r.box_hi = {0.7, 0.9, 0};
  const std::vector<int> flags = refinement_flags(mesh, std::vector<double>(mesh.num_local(), 0.0), r);
  for (int g = 0; g < mesh.tree().size(); ++g) {
    const auto& loc = mesh.tree().leaf(g);
    // The box's patch and its buffer: roots (1..3, 2..3).
    const bool near = loc.lx[0] >= 1 && loc.lx[1] >= 2;
    EXPECT_EQ(flags[g], near ? 1 : 0) << loc.lx[0] << "," << loc.lx[1];
  }
}

TEST(RefinementCriteria, FinePatchesCoarsenOnlyBelowTheHysteresisBand) {
  MeshSpec spec = testing_helpers::unit_box(2, 2, 8);
  spec.max_level = 1;
  ReplicatedForest tree = root_forest(spec, BoundaryConditions());
  tree.adapt(std::vector<int>(tree.size(), 1));  // every root refined: 16 level-1 leaves
  Mesh mesh(spec, BoundaryConditions(), 0, 1, VarLayout(), tree);
  RefinementSpec r;
  r.coarsen_fraction = 0.25;
  std::vector<double> scores(mesh.num_local(), 0.1);  // below 0.25 of every threshold
  scores[mesh.tree().find(at(1, 0, 0))] = 0.5;        // in the band [0.25, 1]: kept
  const std::vector<int> flags = refinement_flags(mesh, scores, r);
  for (int g = 0; g < mesh.tree().size(); ++g)
    EXPECT_EQ(flags[g], g == mesh.tree().find(at(1, 0, 0)) ? 0 : -1) << g;
}

// The load balance's weights after a regrid (mesh/patch_costs.hpp), by hand.
TEST(PatchCosts, NewLeavesInheritTheirSourcesCosts) {
  // 64 cells, 100 substeps over 4 steps: 64 + 0.44 * 25 = 75.
  EXPECT_DOUBLE_EQ(patch_cost(64, 100, 4), 64 + 0.44 * 25);
  EXPECT_DOUBLE_EQ(patch_cost(64, 100, 0), 64);
  const std::vector<double> old = {10, 20, 30, 40, 50, 60};
  // New leaves: old 0 kept; old 1 refined into 4 children; old 2..5 coarsened into one.
  std::vector<LeafSource> s = {{LeafOrigin::kept, 0}};
  for (int c = 0; c < 4; ++c) s.push_back({LeafOrigin::refined, 1});
  s.push_back({LeafOrigin::coarsened, 2});
  const std::vector<double> got = adapted_costs(s, old, 2);
  const std::vector<double> expected = {10, 20, 20, 20, 20, (30 + 40 + 50 + 60) / 4.0};
  EXPECT_EQ(got, expected);
}
