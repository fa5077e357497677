// Moves a mesh's patches, and the packs that hold their data, to the owners of a new
// partition (issue 10, "load balance and redistribution"): each pack's patches are packed
// whole (every variable, ghosts included) into one payload per patch, shipped through
// Tpetra (tpetra/patch_migration.hpp), and unpacked in the new gid order; the mesh then
// rebuilds its patch list, geometry and halo plan (Mesh::repartition).
#pragma once
#include <vector>

#include "mesh/mesh.hpp"

namespace pbxshock {

// Collective. new_partition: nranks + 1 offsets over the gids, the same on every rank (from
// partition_by_weight, mesh/weighted_partition.hpp). Every pack in `packs` must be laid out
// (local patch, var, k, j, i) over the mesh's current local patches; each is replaced by a
// pack over the new ones, with the same variables and labels.
void redistribute_patches(Mesh& mesh, const std::vector<int>& new_partition, const std::vector<Pack5*>& packs);

}  // namespace pbxshock
