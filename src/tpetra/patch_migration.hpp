// Moves whole patches between ranks after a new partition (mesh/weighted_partition.hpp): the
// project's use of Tpetra. Patch ownership is a Tpetra::Map before and after; a Tpetra::Import
// between the two maps is the plan, and its Distributor ships each patch's packed values.
// This header has no Tpetra in it, so that callers stay cheap to compile; only
// patch_migration.cpp includes Tpetra (compiled once, into its own library: CMakeLists.txt).
#pragma once
#include <mpi.h>

#include <vector>

namespace pbxshock {

// Patches with the same number of packed values each: patch gids[p]'s values are
// values[p * values_per_patch, (p + 1) * values_per_patch).
struct PatchPayloads {
  int values_per_patch = 0;
  std::vector<long> gids;
  std::vector<double> values;
};

// Collective. held: the patches this rank holds now, in any order (every gid 0 .. n-1 held by
// exactly one rank, with the same values_per_patch everywhere). new_first: the new partition,
// nranks + 1 offsets over the gids (rank r then owns [new_first[r], new_first[r + 1])).
// Returns the patches this rank owns under the new partition, in gid order.
PatchPayloads migrate_patches(const PatchPayloads& held, const std::vector<int>& new_first, MPI_Comm comm);

}  // namespace pbxshock
