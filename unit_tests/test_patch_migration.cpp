// Patch migration through Tpetra (tpetra/patch_migration.hpp), on however many ranks the test
// binary runs on (1 in the suites, 2 in mpi2.physics_tests): every patch must arrive, once,
// at the rank the new partition gives it, with its values unchanged.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <random>

#include "mesh/weighted_partition.hpp"
#include "tpetra/patch_migration.hpp"

using namespace pbxshock;

namespace {

double value_of(long gid, int k) { return 1000.0 * gid + k + 0.25; }

// The patches `rank` holds under partition `first`, in the order given by `scramble`.
PatchPayloads holding(const std::vector<int>& first, int rank, int per, unsigned scramble) {
  PatchPayloads p;
  p.values_per_patch = per;
  for (int g = first[rank]; g < first[rank + 1]; ++g) p.gids.push_back(g);
  std::shuffle(p.gids.begin(), p.gids.end(), std::mt19937(scramble));
  for (long g : p.gids)
    for (int k = 0; k < per; ++k) p.values.push_back(value_of(g, k));
  return p;
}

// How many ways `got` differs from what `rank` should own under `first`, summed over all
// ranks, so that rank 0 (the one that prints) reports every rank's mismatches.
long mismatches_everywhere(const PatchPayloads& got, const std::vector<int>& first, int rank, int per) {
  long bad = 0;
  if (got.values_per_patch != per || long(got.gids.size()) != long(first[rank + 1] - first[rank]) ||
      got.values.size() != got.gids.size() * per) {
    bad = 1000000;
  } else {
    for (std::size_t p = 0; p < got.gids.size(); ++p) {
      bad += got.gids[p] != first[rank] + long(p);
      for (int k = 0; k < per; ++k) bad += got.values[p * per + k] != value_of(got.gids[p], k);
    }
  }
  long total = 0;
  MPI_Allreduce(&bad, &total, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
  return total;
}

}  // namespace

TEST(PatchMigration, EveryPatchReachesItsNewOwner) {
  int rank = 0, nranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &nranks);
  const int n = 37, per = 13;
  // From the block partition to a weighted one (the same weights on every rank), and on to a
  // partition that leaves rank 0 nothing, each time from patches held in a scrambled order.
  std::vector<double> weights(n);
  std::mt19937 rng(4);
  std::lognormal_distribution<double> cost(0.0, 1.2);
  for (double& w : weights) w = cost(rng);
  const auto block = partition_by_weight(std::vector<double>(n, 1.0), nranks);
  const auto weighted = partition_by_weight(weights, nranks);
  std::vector<int> last_heavy(nranks + 1, n);
  last_heavy[0] = 0;
  for (int r = 1; r < nranks; ++r) last_heavy[r] = (n * (r - 1)) / std::max(1, nranks - 1);
  if (nranks > 1) last_heavy[1] = 0;  // rank 0 owns nothing
  const std::vector<int>* steps[] = {&block, &weighted, &last_heavy};
  for (int s = 0; s + 1 < 3; ++s) {
    const auto moved = migrate_patches(holding(*steps[s], rank, per, 17 + s), *steps[s + 1], MPI_COMM_WORLD);
    EXPECT_EQ(mismatches_everywhere(moved, *steps[s + 1], rank, per), 0) << "step " << s << " on " << nranks << " ranks";
  }
}

TEST(PatchMigration, RejectsAPartitionOfTheWrongSize) {
  PatchPayloads none;
  none.values_per_patch = 2;
  EXPECT_THROW(migrate_patches(none, {0}, MPI_COMM_WORLD), std::invalid_argument);
  none.gids = {0};
  EXPECT_THROW(migrate_patches(none, {0, 1}, MPI_COMM_WORLD), std::invalid_argument);  // no values for gid 0
}
