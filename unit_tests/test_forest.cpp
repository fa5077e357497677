// The replicated forest of patches and the weighted partition: Morton order, neighbours
// across levels, 2:1-balanced adaptation and load balance, against orders and neighbour lists
// worked out by hand on small trees and against invariants on random adaptations.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "mesh/replicated_forest.hpp"
#include "mesh/weighted_partition.hpp"

using namespace pbxshock;

namespace {

LogicalLocation at(int level, long x, long y, long z = 0) {
  LogicalLocation l;
  l.level = level;
  l.lx = {x, y, z};
  return l;
}

// Fraction of the domain that the leaves cover, in units of one root patch.
double covered_root_patches(const ReplicatedForest& f) {
  double sum = 0;
  for (int g = 0; g < f.size(); ++g) sum += std::ldexp(1.0, -f.dim() * f.leaf(g).level);
  return sum;
}

// The invariants every adapted forest keeps.
void expect_consistent(const ReplicatedForest& f, double root_patches) {
  EXPECT_TRUE(f.is_balanced());
  EXPECT_DOUBLE_EQ(covered_root_patches(f), root_patches);  // no gap, no overlap (with sorted keys)
  for (int g = 0; g < f.size(); ++g) {
    EXPECT_EQ(f.find(f.leaf(g)), g);
    EXPECT_LE(f.leaf(g).level, f.max_level());
    if (g > 0) EXPECT_LT(morton_key(f.leaf(g - 1), f.max_level()), morton_key(f.leaf(g), f.max_level()));
  }
}

}  // namespace

TEST(Forest, RootLeavesFollowTheZCurve) {
  // 3 x 2 root patches. Keys by hand (x bits at even positions, y bits at odd):
  // (0,0)=0 (1,0)=1 (0,1)=2 (1,1)=3 (2,0)=4 (2,1)=6.
  ReplicatedForest f(2, {3, 2, 1}, {false, false, false}, 2);
  ASSERT_EQ(f.size(), 6);
  const LogicalLocation order[] = {at(0, 0, 0), at(0, 1, 0), at(0, 0, 1), at(0, 1, 1), at(0, 2, 0), at(0, 2, 1)};
  for (int g = 0; g < 6; ++g) EXPECT_EQ(f.leaf(g), order[g]) << "gid " << g;
  EXPECT_EQ(f.find(at(0, 2, 1)), 5);
  EXPECT_EQ(f.find(at(0, 3, 0)), -1);
  EXPECT_EQ(f.find(at(1, 0, 0)), -1);
}

TEST(Forest, RefinedLeafBecomesFourConsecutiveChildren) {
  ReplicatedForest f(2, {2, 2, 1}, {false, false, false}, 3);
  // Refine root (1, 0), gid 1.
  const auto sources = f.adapt({0, 1, 0, 0});
  ASSERT_EQ(f.size(), 7);
  const LogicalLocation order[] = {at(0, 0, 0), at(1, 2, 0), at(1, 3, 0), at(1, 2, 1), at(1, 3, 1), at(0, 0, 1), at(0, 1, 1)};
  for (int g = 0; g < 7; ++g) EXPECT_EQ(f.leaf(g), order[g]) << "gid " << g;
  ASSERT_EQ(sources.size(), 7u);
  EXPECT_EQ(sources[0].origin, LeafOrigin::kept);
  EXPECT_EQ(sources[0].old_gid, 0);
  for (int g = 1; g <= 4; ++g) {
    EXPECT_EQ(sources[g].origin, LeafOrigin::refined);
    EXPECT_EQ(sources[g].old_gid, 1);
  }
  EXPECT_EQ(sources[6].old_gid, 3);
  expect_consistent(f, 4);
}

TEST(Forest, NeighboursAcrossLevelsFacesAndCorners) {
  ReplicatedForest f(2, {2, 2, 1}, {false, false, false}, 3);
  f.adapt({1, 0, 0, 0});  // root (0, 0) -> children (0..1, 0..1) on level 1
  const int root10 = f.find(at(0, 1, 0)), root01 = f.find(at(0, 0, 1)), root11 = f.find(at(0, 1, 1));
  const int c00 = f.find(at(1, 0, 0)), c10 = f.find(at(1, 1, 0)), c01 = f.find(at(1, 0, 1)), c11 = f.find(at(1, 1, 1));
  // A coarse leaf sees the two fine leaves along its face, in gid order.
  auto sorted = [](std::vector<int> v) { std::sort(v.begin(), v.end()); return v; };
  EXPECT_EQ(f.neighbours(root10, {-1, 0, 0}), sorted({c10, c11}));
  EXPECT_EQ(f.neighbours(root01, {0, -1, 0}), sorted({c01, c11}));
  // ... and one fine leaf across its corner.
  EXPECT_EQ(f.neighbours(root11, {-1, -1, 0}), std::vector<int>{c11});
  // A fine leaf sees the coarse leaf across a face and across a corner.
  EXPECT_EQ(f.neighbours(c10, {1, 0, 0}), std::vector<int>{root10});
  EXPECT_EQ(f.neighbours(c11, {1, 1, 0}), std::vector<int>{root11});
  EXPECT_EQ(f.neighbours(c10, {1, 1, 0}), std::vector<int>{root10});  // (2, 1) lies in root (1, 0)
  // Same level, and the domain edge.
  EXPECT_EQ(f.neighbours(c00, {1, 0, 0}), std::vector<int>{c10});
  EXPECT_TRUE(f.neighbours(c00, {-1, 0, 0}).empty());
  EXPECT_TRUE(f.neighbours(c00, {0, 0, 1}).empty());  // no z in 2D
}

TEST(Forest, PeriodicNeighboursWrapAcrossLevels) {
  ReplicatedForest f(2, {2, 1, 1}, {true, false, false}, 2);
  f.adapt({1, 0});  // root (0, 0) refined
  const int root1 = f.find(at(0, 1, 0));
  const int a = f.find(at(1, 0, 0)), b = f.find(at(1, 0, 1));
  std::vector<int> want{a, b};
  std::sort(want.begin(), want.end());
  EXPECT_EQ(f.neighbours(root1, {1, 0, 0}), want);  // wraps to the -x side of root (0, 0)
  EXPECT_EQ(f.neighbours(a, {-1, 0, 0}), std::vector<int>{root1});
}

TEST(Forest, BalanceRefinesTheCoarseLeavesNextToAFineCorner) {
  ReplicatedForest f(2, {4, 4, 1}, {false, false, false}, 3);
  std::vector<int> flags(f.size(), 0);
  flags[f.find(at(0, 0, 0))] = 1;
  f.adapt(flags);
  // Refining child (1, 1) of root (0, 0) puts level-2 leaves against roots (1, 0), (0, 1)
  // (faces) and (1, 1) (corner): those three must refine, and no other root.
  flags.assign(f.size(), 0);
  flags[f.find(at(1, 1, 1))] = 1;
  f.adapt(flags);
  expect_consistent(f, 16);
  const std::pair<int, int> refined_roots[] = {{1, 0}, {0, 1}, {1, 1}};
  const std::pair<int, int> kept_roots[] = {{2, 0}, {0, 2}, {2, 2}, {2, 1}, {1, 2}};
  for (auto [x, y] : refined_roots) {
    EXPECT_EQ(f.find(at(0, x, y)), -1) << x << "," << y;
    EXPECT_GE(f.find(at(1, 2 * x, 2 * y)), 0) << x << "," << y;
  }
  for (auto [x, y] : kept_roots) EXPECT_GE(f.find(at(0, x, y)), 0) << x << "," << y;
  EXPECT_GE(f.find(at(2, 2, 2)), 0);
  EXPECT_EQ(f.size(), 16 - 4 + 4 * 4 + 3);
}

TEST(Forest, FamiliesCoarsenOnlyWhenAllAgreeAndBalanceAllows) {
  ReplicatedForest f(2, {2, 2, 1}, {false, false, false}, 3);
  f.adapt({1, 1, 0, 0});  // roots (0, 0) and (1, 0) refined: 4 + 4 + 2 leaves
  ASSERT_EQ(f.size(), 10);
  // Three of root (0, 0)'s children ask to coarsen, one does not: nothing happens.
  std::vector<int> flags(f.size(), 0);
  for (int c = 0; c < 3; ++c) flags[f.find(child_of(at(0, 0, 0), c))] = -1;
  f.adapt(flags);
  EXPECT_EQ(f.size(), 10);
  // All four ask: the family becomes its parent again.
  flags.assign(f.size(), 0);
  for (int c = 0; c < 4; ++c) flags[f.find(child_of(at(0, 0, 0), c))] = -1;
  const int first_child = f.find(child_of(at(0, 0, 0), 0));
  const auto sources = f.adapt(flags);
  ASSERT_EQ(f.size(), 7);
  const int parent = f.find(at(0, 0, 0));
  ASSERT_GE(parent, 0);
  EXPECT_EQ(sources[parent].origin, LeafOrigin::coarsened);
  EXPECT_EQ(sources[parent].old_gid, first_child);
  expect_consistent(f, 4);
  // Refine child (2, 0) of root (1, 0): its level-2 leaves touch root (0, 0) along x = 1, so
  // balance refines root (0, 0) as well.
  flags.assign(f.size(), 0);
  flags[f.find(at(1, 2, 0))] = 1;
  f.adapt(flags);
  expect_consistent(f, 4);
  ASSERT_GE(f.find(at(2, 4, 0)), 0);
  ASSERT_GE(f.find(at(1, 1, 0)), 0);
  // Every level-1 leaf asks to coarsen. Root (0, 0)'s family would put level 0 against
  // level 2, so it is withdrawn; root (1, 0)'s family is not all leaves, so it stays.
  flags.assign(f.size(), 0);
  for (int g = 0; g < f.size(); ++g)
    if (f.leaf(g).level == 1) flags[g] = -1;
  const int before = f.size();
  f.adapt(flags);
  expect_consistent(f, 4);
  EXPECT_EQ(f.size(), before);
  EXPECT_GE(f.find(at(1, 1, 0)), 0);
  EXPECT_GE(f.find(at(1, 3, 0)), 0);
}

TEST(Forest, RandomAdaptationsStayBalancedAndRepeatable) {
  for (int dim : {2, 3}) {
    const std::array<long, 3> root = dim == 2 ? std::array<long, 3>{3, 2, 1} : std::array<long, 3>{2, 2, 1};
    const double roots = double(root[0] * root[1] * root[2]);
    ReplicatedForest f(dim, root, {dim == 2, false, false}, 3), twin = f;
    std::mt19937 rng(7 + dim);
    std::uniform_int_distribution<int> flag(-1, 1);
    for (int round = 0; round < (dim == 2 ? 30 : 8); ++round) {
      std::vector<int> flags(f.size());
      for (int& v : flags) v = flag(rng);
      const auto sources = f.adapt(flags);
      twin.adapt(flags);
      ASSERT_EQ(sources.size(), std::size_t(f.size()));
      expect_consistent(f, roots);
      ASSERT_EQ(twin.size(), f.size());
      for (int g = 0; g < f.size(); ++g) ASSERT_EQ(twin.leaf(g), f.leaf(g));
      // Each new leaf's source names an old leaf of a level it can come from.
      for (const auto& s : sources) EXPECT_GE(s.old_gid, 0);
    }
    int deepest = 0;
    for (int g = 0; g < f.size(); ++g) deepest = std::max(deepest, f.leaf(g).level);
    EXPECT_GE(deepest, 2) << "the random flags should have refined something twice (dim " << dim << ")";
  }
}

TEST(Forest, OctreeFaceNeighboursAreFourFinerLeaves) {
  ReplicatedForest f(3, {2, 2, 2}, {false, false, false}, 2);
  std::vector<int> flags(8, 0);
  flags[f.find(at(0, 0, 0, 0))] = 1;
  f.adapt(flags);
  ASSERT_EQ(f.size(), 15);
  expect_consistent(f, 8);
  const int east = f.find(at(0, 1, 0, 0));
  const auto face = f.neighbours(east, {-1, 0, 0});
  ASSERT_EQ(face.size(), 4u);
  for (int g : face) {
    EXPECT_EQ(f.leaf(g).level, 1);
    EXPECT_EQ(f.leaf(g).lx[0], 1);  // the children on root (0, 0, 0)'s +x side
  }
  EXPECT_EQ(f.neighbours(east, {-1, 1, 1}).size(), 1u);  // an edge: one coarse leaf, (0, 1, 1)
  EXPECT_EQ(f.neighbours(f.find(at(0, 1, 1, 1)), {-1, -1, -1}), std::vector<int>{f.find(at(1, 1, 1, 1))});
}

// A restart rebuilds its tree from a checkpoint's leaf list (ReplicatedForest::set_leaf_list).
TEST(Forest, LeafListRebuildsTheSameTreeAndRejectsWhatIsNotOne) {
  ReplicatedForest f(2, {3, 2, 1}, {false, false, false}, 2);
  std::vector<int> flags(f.size(), 0);
  flags[f.find(at(0, 1, 1))] = 1;
  f.adapt(flags);
  flags.assign(f.size(), 0);
  flags[f.find(at(1, 3, 2))] = 1;
  f.adapt(flags);
  std::vector<LogicalLocation> leaves;
  for (int g = 0; g < f.size(); ++g) leaves.push_back(f.leaf(g));
  std::mt19937 shuffle_seed(7);
  std::shuffle(leaves.begin(), leaves.end(), shuffle_seed);  // a file's order need not be the tree's
  ReplicatedForest rebuilt(2, {3, 2, 1}, {false, false, false}, 2);
  rebuilt.set_leaf_list(leaves);
  ASSERT_EQ(rebuilt.size(), f.size());
  for (int g = 0; g < f.size(); ++g) EXPECT_EQ(rebuilt.leaf(g), f.leaf(g)) << g;

  auto rejects = [&](std::vector<LogicalLocation> bad, const char* what) {
    ReplicatedForest t(2, {3, 2, 1}, {false, false, false}, 2);
    EXPECT_THROW(t.set_leaf_list(std::move(bad)), std::invalid_argument) << what;
  };
  auto without = leaves;
  without.pop_back();
  rejects(without, "a gap");
  auto overlapping = leaves;
  overlapping.push_back(at(0, 1, 1));  // the refined root again, over its children
  rejects(overlapping, "an overlap");
  auto deep = leaves;
  deep.push_back(at(3, 0, 0));
  rejects(deep, "a level beyond max_level");
  // Root (0, 0) refined twice in its corner, with its neighbours left on level 0: a gap of two
  // levels across a face.
  std::vector<LogicalLocation> unbalanced;
  for (long x = 0; x < 3; ++x)
    for (long y = 0; y < 2; ++y)
      if (x != 0 || y != 0) unbalanced.push_back(at(0, x, y));
  for (long x = 0; x < 2; ++x)
    for (long y = 0; y < 2; ++y)
      if (x != 1 || y != 1) unbalanced.push_back(at(1, x, y));
  for (long x = 2; x < 4; ++x)
    for (long y = 2; y < 4; ++y) unbalanced.push_back(at(2, x, y));
  rejects(unbalanced, "unbalanced");
  rejects({}, "no leaves");
}

TEST(Forest, RejectsKeysThatWouldOverflow) {
  // 2^11 root patches refined 10 times fill the 21 bits of an axis; 2^12 do not fit.
  EXPECT_THROW(ReplicatedForest(2, {1L << 12, 1, 1}, {false, false, false}, 10), std::invalid_argument);
  EXPECT_NO_THROW(ReplicatedForest(2, {1L << 11, 1, 1}, {false, false, false}, 10));
  ReplicatedForest f(2, {2, 2, 1}, {false, false, false}, 1);
  EXPECT_THROW(f.adapt({1, 1}), std::invalid_argument);
  f.adapt({1, 1, 1, 1});
  f.adapt(std::vector<int>(f.size(), 1));  // already at max_level: nothing more
  EXPECT_EQ(f.size(), 16);
}

TEST(WeightedPartition, EqualWeightsGiveTheBlockPartition) {
  for (int n : {1, 5, 16, 17}) {
    for (int ranks : {1, 2, 3, 4}) {
      const auto first = partition_by_weight(std::vector<double>(n, 2.5), ranks);
      ASSERT_EQ(first.size(), std::size_t(ranks + 1));
      for (int r = 0; r < ranks; ++r)
        for (int g = first[r]; g < first[r + 1]; ++g) EXPECT_EQ(r, int((long(g) * ranks) / n)) << n << " " << ranks;
      EXPECT_EQ(first[ranks], n);
    }
  }
  EXPECT_EQ(partition_by_weight(std::vector<double>(6, 0.0), 2), (std::vector<int>{0, 3, 6}));  // all zero: equal
}

TEST(WeightedPartition, EveryRankWithinOnePatchOfItsShare) {
  std::mt19937 rng(3);
  std::lognormal_distribution<double> cost(0.0, 1.5);  // reacting patches cost many times more
  for (int trial = 0; trial < 50; ++trial) {
    const int n = 20 + trial * 7, ranks = 1 + trial % 7;
    std::vector<double> w(n);
    double total = 0, heaviest = 0;
    for (double& v : w) v = cost(rng), total += v, heaviest = std::max(heaviest, v);
    const auto first = partition_by_weight(w, ranks);
    EXPECT_EQ(first.front(), 0);
    EXPECT_EQ(first.back(), n);
    for (int r = 0; r < ranks; ++r) {
      ASSERT_LE(first[r], first[r + 1]);
      double load = 0;
      for (int g = first[r]; g < first[r + 1]; ++g) load += w[g];
      EXPECT_LT(std::abs(load - total / ranks), heaviest * (1 + 1e-12)) << "trial " << trial << " rank " << r;
    }
  }
  // One patch heavier than a rank's share: rank 0 takes it (it starts inside rank 0's share)
  // and rank 1 is left without a patch.
  const auto first = partition_by_weight({1, 100, 1, 1}, 3);
  EXPECT_EQ(first, (std::vector<int>{0, 2, 2, 4}));
  EXPECT_THROW(partition_by_weight({1, -1}, 2), std::invalid_argument);
  EXPECT_THROW(partition_by_weight({1, NAN}, 2), std::invalid_argument);
}
