// Pack redistribution: host staging of whole patches around the Tpetra migration.
#include "mesh/pack_redistribution.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "tpetra/patch_migration.hpp"

namespace pbxshock {

void redistribute_patches(Mesh& mesh, const std::vector<int>& new_partition, const std::vector<Pack5*>& packs) {
  const std::vector<int> old_gids = mesh.local_gids();
  const int new_count = new_partition[mesh.rank() + 1] - new_partition[mesh.rank()];
  // All packs of a patch travel in one payload: one migration, one message per rank pair.
  auto patch_size = [](const Pack5& u) { return long(u.extent(1) * u.extent(2) * u.extent(3) * u.extent(4)); };
  long per_patch = 0;
  for (const Pack5* u : packs) {
    if (long(u->extent(0)) != long(old_gids.size()))
      throw std::logic_error("redistribute_patches: a pack of " + std::to_string(u->extent(0)) + " patches on a rank of " +
                             std::to_string(old_gids.size()));
    per_patch += patch_size(*u);
  }
  PatchPayloads held;
  held.values_per_patch = int(per_patch);
  held.gids.assign(old_gids.begin(), old_gids.end());
  held.values.resize(old_gids.size() * std::size_t(per_patch));
  long offset = 0;
  for (const Pack5* u : packs) {
    const auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), *u);
    const long size = patch_size(*u);
    // LayoutRight: patch p's values are one contiguous block.
    for (std::size_t p = 0; p < old_gids.size(); ++p)
      std::copy(h.data() + p * size, h.data() + (p + 1) * size, held.values.begin() + p * per_patch + offset);
    offset += size;
  }
  const PatchPayloads arrived = migrate_patches(held, new_partition, MPI_COMM_WORLD);
  mesh.repartition(new_partition);
  offset = 0;
  for (Pack5* u : packs) {
    Pack5 moved(u->label(), new_count, u->extent(1), u->extent(2), u->extent(3), u->extent(4));
    auto h = Kokkos::create_mirror_view(moved);
    const long size = patch_size(*u);
    for (int p = 0; p < new_count; ++p)
      std::copy(arrived.values.begin() + std::size_t(p) * per_patch + offset,
                arrived.values.begin() + std::size_t(p) * per_patch + offset + size, h.data() + std::size_t(p) * size);
    Kokkos::deep_copy(moved, h);
    *u = moved;
    offset += size;
  }
}

}  // namespace pbxshock
