// Patch migration through a Tpetra::Import between the old and the new ownership maps
// (tpetra/patch_migration.hpp). The Import sorts the gids into those kept in place ("same"
// and "permute" IDs) and those that change rank; its Distributor sends the latter's values in
// the order of the export LIDs, and they arrive in the order of the remote LIDs, which is how
// Tpetra's own DistObjects use it.
#include "tpetra/patch_migration.hpp"

#include <Teuchos_DefaultMpiComm.hpp>
#include <Tpetra_Distributor.hpp>
#include <Tpetra_Import.hpp>
#include <Tpetra_Map.hpp>

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

namespace pbxshock {

namespace {
using Map = Tpetra::Map<>;
using GO = Map::global_ordinal_type;
}  // namespace

PatchPayloads migrate_patches(const PatchPayloads& held, const std::vector<int>& new_first, MPI_Comm comm) {
  int rank = 0, nranks = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &nranks);
  const int per = held.values_per_patch;
  if (int(new_first.size()) != nranks + 1)
    throw std::invalid_argument("migrate_patches: the new partition has " + std::to_string(new_first.size()) +
                                " offsets for " + std::to_string(nranks) + " ranks");
  if (held.values.size() != held.gids.size() * std::size_t(per))
    throw std::invalid_argument("migrate_patches: " + std::to_string(held.values.size()) + " values for " +
                                std::to_string(held.gids.size()) + " patches of " + std::to_string(per));
  const GO total = new_first.back();
  auto teuchos_comm = Teuchos::rcp(new Teuchos::MpiComm<int>(comm));

  std::vector<GO> old_gids(held.gids.begin(), held.gids.end());
  std::vector<GO> new_gids(std::size_t(new_first[rank + 1] - new_first[rank]));
  std::iota(new_gids.begin(), new_gids.end(), GO(new_first[rank]));
  const auto old_map = Teuchos::rcp(new Map(total, Teuchos::ArrayView<const GO>(old_gids), 0, teuchos_comm));
  const auto new_map = Teuchos::rcp(new Map(total, Teuchos::ArrayView<const GO>(new_gids), 0, teuchos_comm));
  Tpetra::Import<> plan(old_map, new_map);

  PatchPayloads out;
  out.values_per_patch = per;
  out.gids.assign(new_gids.begin(), new_gids.end());
  out.values.assign(new_gids.size() * std::size_t(per), 0.0);
  auto copy_patch = [&](const double* from, int to_lid) {
    std::copy(from, from + per, out.values.begin() + std::size_t(to_lid) * per);
  };
  // Local IDs are positions in the gid lists above (a Map built from a list keeps its order).
  // Pointers by data() + offset: with no values per patch (a regrid that carries no pack) the
  // vectors are empty, and indexing one would bind a reference to null.
  for (std::size_t lid = 0; lid < plan.getNumSameIDs(); ++lid) copy_patch(held.values.data() + lid * per, int(lid));
  const auto from = plan.getPermuteFromLIDs(), to = plan.getPermuteToLIDs();
  for (Teuchos::Ordinal i = 0; i < from.size(); ++i) copy_patch(held.values.data() + std::size_t(from[i]) * per, to[i]);

  const auto exports_lid = plan.getExportLIDs();
  std::vector<double> exports(std::size_t(exports_lid.size()) * per);
  for (Teuchos::Ordinal i = 0; i < exports_lid.size(); ++i)
    std::copy_n(held.values.data() + std::size_t(exports_lid[i]) * per, per, exports.begin() + std::size_t(i) * per);
  const auto remote_lid = plan.getRemoteLIDs();
  std::vector<double> imports(std::size_t(remote_lid.size()) * per);
  plan.getDistributor().doPostsAndWaits(Teuchos::ArrayView<const double>(exports), std::size_t(per),
                                        Teuchos::ArrayView<double>(imports));
  for (Teuchos::Ordinal i = 0; i < remote_lid.size(); ++i) copy_patch(imports.data() + std::size_t(i) * per, remote_lid[i]);
  return out;
}

}  // namespace pbxshock
