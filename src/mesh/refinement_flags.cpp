// Refinement flags: every rank gathers every patch's score, then decides every patch's flag
// from the replicated tree.
#include "mesh/refinement_flags.hpp"

#include <mpi.h>

#include <stdexcept>

namespace pbxshock {

namespace {

// Whether leaf `gid`'s extent overlaps the static box.
bool touches_box(const Mesh& mesh, int gid, const RefinementSpec& r) {
  if (!r.has_box) return false;
  const MeshSpec& m = mesh.spec();
  const LogicalLocation& loc = mesh.tree().leaf(gid);
  const auto patches = mesh.tree().patches_at_level(loc.level);
  for (int d = 0; d < m.dim; ++d) {
    const double width = (m.hi[d] - m.lo[d]) / double(patches[d]);
    const double lo = m.lo[d] + double(loc.lx[d]) * width, hi = lo + width;
    if (hi <= r.box_lo[d] || lo >= r.box_hi[d]) return false;
  }
  return true;
}

}  // namespace

std::vector<double> gather_by_gid(const Mesh& mesh, const std::vector<double>& local) {
  const auto& part = mesh.partition();
  const int nranks = int(part.size()) - 1;
  if (nranks == 1) return local;
  std::vector<double> all(mesh.tree().size(), 0.0);
  std::vector<int> counts(nranks), offsets(nranks);
  for (int r = 0; r < nranks; ++r) counts[r] = part[r + 1] - part[r], offsets[r] = part[r];
  MPI_Allgatherv(local.data(), int(local.size()), MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE,
                 MPI_COMM_WORLD);
  return all;
}

std::vector<int> refinement_flags(const Mesh& mesh, const std::vector<double>& scores, const RefinementSpec& spec) {
  if (int(scores.size()) != mesh.num_local()) throw std::logic_error("refinement_flags: one score per local patch");
  const Forest& tree = mesh.tree();
  const int n = tree.size(), dim = tree.dim();
  const std::vector<double> all = gather_by_gid(mesh, scores);
  std::vector<char> hot(n);
  for (int g = 0; g < n; ++g) hot[g] = all[g] > 1.0 || touches_box(mesh, g, spec);
  std::vector<int> flags(n, 0);
  for (int g = 0; g < n; ++g) {
    bool near_hot = hot[g];
    for (int oz = dim > 2 ? -1 : 0; oz <= (dim > 2 ? 1 : 0) && !near_hot; ++oz)
      for (int oy = dim > 1 ? -1 : 0; oy <= (dim > 1 ? 1 : 0) && !near_hot; ++oy)
        for (int ox = -1; ox <= 1 && !near_hot; ++ox) {
          if (ox == 0 && oy == 0 && oz == 0) continue;
          for (int nb : tree.neighbours(g, {ox, oy, oz})) near_hot = near_hot || hot[nb];
        }
    const int level = tree.leaf(g).level;
    if (near_hot) flags[g] = level < tree.max_level() ? 1 : 0;
    else flags[g] = level > 0 && all[g] < spec.coarsen_fraction ? -1 : 0;
  }
  return flags;
}

}  // namespace pbxshock
