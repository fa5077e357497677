// The preflight checks. Filesystem checks run on rank 0 (all ranks write through one shared
// file system) and memory checks on one rank per node; the verdict is broadcast and every
// rank throws the same InputError.
#include "run/preflight.hpp"

#include <mpi.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <filesystem>

#include "core/error.hpp"
#include "core/mpi_broadcast.hpp"
#include "io/checkpoint.hpp"
#include "io/output_directory.hpp"
#include "run/memory_estimate.hpp"

namespace pbxshock {

namespace {

std::string cells_text(const MeshSpec& m, bool patch) {
  std::string t;
  for (int d = 0; d < m.dim; ++d) t += (d ? " x " : "") + std::to_string(patch ? m.patch_cells[d] : m.cells[d]);
  return t;
}

// Runs `check` on rank 0 and throws its message, if any, as an InputError on every rank.
template <class Check>
void rank0_check(Check check) {
  int rank;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  std::string problem;
  if (rank == 0) {
    try {
      check();
    } catch (const InputError& e) {
      problem = e.what();
    }
  }
  problem = first_rank_text(problem);
  if (!problem.empty()) throw InputError(problem);
}

}  // namespace

std::string mesh_index_problem(const MeshSpec& m) {
  // Patch ids (gids) and the cells of a patch are int throughout the mesh and the kernels.
  const double patches = mesh_patches(m);
  if (patches > INT_MAX) {
    std::string per;
    for (int d = 0; d < m.dim; ++d) per += (d ? " x " : "") + std::to_string(m.cells[d] / m.patch_cells[d]);
    return "Mesh: " + per + " = " + number_text(patches) + " patches exceed the " + std::to_string(INT_MAX) +
           " a patch index holds; use larger patches (Mesh/patch_cells_*)";
  }
  double cells = 1;
  for (int d = 0; d < m.dim; ++d) cells *= m.patch_cells[d] + 2.0 * (m.ghost_layers > 0 ? m.ghost_layers : eno3_ghosts);
  if (cells > INT_MAX)
    return "Mesh: a patch of " + cells_text(m, true) + " cells holds " + number_text(cells) +
           " cells with its ghosts, more than the " + std::to_string(INT_MAX) +
           " a cell index holds; use smaller patches (Mesh/patch_cells_*)";
  return "";
}

std::string memory_problem(const RunConfig& c, int nranks, int ranks_on_node, double node_bytes,
                           const AvailableMemory& have) {
  if (node_bytes <= have.bytes) return "";
  const long largest = long(std::ceil(mesh_patches(c.mesh) / nranks));
  const MemoryEstimate e = estimate_run_memory(c, nranks, double(largest));
  auto items = e.items;
  std::sort(items.begin(), items.end(), [](const MemoryItem& a, const MemoryItem& b) { return a.bytes > b.bytes; });
  std::string parts;
  for (size_t n = 0; n < std::min<size_t>(3, items.size()); ++n)
    parts += (n ? ", " : "") + items[n].what + " " + byte_text(items[n].bytes);
  std::string need = byte_text(node_bytes) + " of memory on this node";
  if (ranks_on_node > 1) need += " for its " + std::to_string(ranks_on_node) + " ranks";
  if (nranks > ranks_on_node)
    need += ", " + byte_text(estimate_total_run_memory(c, nranks)) + " in all";
  return "Mesh: " + cells_text(c.mesh, false) + " cells need " + need + " (per rank: " + parts + ", ...) but this node has " +
         byte_text(have.bytes) + " available (" + have.source + "); use fewer cells or more nodes";
}

std::string regrid_memory_problem(long step, long patches_now, long patches_next, double node_growth, int ranks_on_node,
                                  const AvailableMemory& have) {
  if (node_growth <= have.bytes) return "";
  const std::string regrid = step < 0 ? "refining the initial mesh" : "the regrid at step " + std::to_string(step);
  return "Refinement: " + regrid + " would take the mesh from " +
         std::to_string(patches_now) + " to " + std::to_string(patches_next) + " patches and need " +
         byte_text(node_growth) + " more memory on this node" +
         (ranks_on_node > 1 ? " for its " + std::to_string(ranks_on_node) + " ranks" : std::string()) +
         " but it has " + byte_text(have.bytes) + " available (" + have.source +
         "); raise the Refinement thresholds, lower Mesh/max_level, or run on more nodes";
}

std::vector<double> sum_over_node(const std::vector<double>& mine, int* ranks_on_node, int* node_rank) {
  int rank;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm node;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank, MPI_INFO_NULL, &node);
  MPI_Comm_rank(node, node_rank);
  MPI_Comm_size(node, ranks_on_node);
  std::vector<double> sum(mine.size(), 0.0);
  MPI_Allreduce(mine.data(), sum.data(), int(mine.size()), MPI_DOUBLE, MPI_SUM, node);
  MPI_Comm_free(&node);
  return sum;
}

std::string resolve_restart(const std::string& from) {
  namespace fs = std::filesystem;
  if (from.empty()) return "";
  std::error_code ec;
  const auto status = fs::status(from, ec);
  if (fs::is_directory(status)) {
    const std::string latest = latest_checkpoint(from);
    if (latest.empty())
      throw InputError("Output/restart_from: \"" + from + "\" holds no complete checkpoint (checkpoint_NNNNNN.h5)");
    return latest;
  }
  if (!fs::exists(status)) throw InputError("Output/restart_from: \"" + from + "\" does not exist");
  if (!fs::is_regular_file(status)) throw InputError("Output/restart_from: \"" + from + "\" is not a file");
  return from;
}

std::string preflight_checks(const RunConfig& c) {
  int rank, nranks;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &nranks);

  // 1. Index ranges: every rank decides alike from the deck, so each throws on its own.
  if (const std::string p = mesh_index_problem(c.mesh); !p.empty()) throw InputError(p);

  // 2. Memory, node by node: this rank's estimate summed over the ranks sharing its node.
  const long patches = long(mesh_patches(c.mesh));
  const double mine =
      estimate_run_memory(c, nranks, double(patches_of_rank(patches, nranks, rank))).per_rank();
  int node_rank, node_size;
  const double node_bytes = sum_over_node({mine}, &node_size, &node_rank)[0];
  const std::string memory = node_rank == 0 ? memory_problem(c, nranks, node_size, node_bytes, available_memory()) : "";
  if (const std::string p = first_rank_text(memory); !p.empty()) throw InputError(p);

  // 3. The checkpoint to restart from, then 4. the output directory (rank 0, broadcast).
  std::string restart;
  rank0_check([&] { restart = resolve_restart(c.output.restart_from); });
  broadcast_string(restart, 0);
  rank0_check([&] {
    const std::string why = output_directory_problem(c.output.directory);
    if (!why.empty()) throw InputError("Output/directory: \"" + c.output.directory + "\" " + why);
  });
  return restart;
}

}  // namespace pbxshock
