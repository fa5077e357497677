// Refinement flags: every rank gathers every patch's score, then decides every patch's flag
// from the replicated tree.
#include "mesh/refinement_flags.hpp"

#include <mpi.h>

#include <algorithm>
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

// Whether the hot cells of leaf `hot` come within `buffer` of its own cells of leaf `other`,
// which touches it across `offset` (from hot to other). Distances are counted in cells of the
// finest level, exact integers: along an axis where other lies beyond hot's face, from the hot
// cells to that face; along an axis where they lie side by side, between the hot cells' span
// and other's. Using the offset rather than positions keeps periodic neighbours right.
bool hot_cells_reach(const Forest& tree, int hot, int other, const std::array<int, 3>& offset, const int* hot_cells,
                     const std::array<int, 3>& patch_cells, int buffer) {
  const LogicalLocation& h = tree.leaf(hot);
  const LogicalLocation& o = tree.leaf(other);
  const long fh = 1L << (tree.max_level() - h.level), fo = 1L << (tree.max_level() - o.level);
  long gap = 0;
  for (int d = 0; d < tree.dim(); ++d) {
    const long lo = hot_cells[2 * d], hi = hot_cells[2 * d + 1], n = patch_cells[d];
    long g = 0;
    if (offset[d] > 0) g = (n - 1 - hi) * fh;
    else if (offset[d] < 0) g = lo * fh;
    else {
      const long base = h.lx[d] * n * fh;
      const long hot_lo = base + lo * fh, hot_hi = base + (hi + 1) * fh;
      const long other_lo = o.lx[d] * n * fo, other_hi = other_lo + n * fo;
      g = std::max({0L, other_lo - hot_hi, hot_lo - other_hi});
    }
    gap = std::max(gap, g);
  }
  return gap < long(buffer) * fh;
}

}  // namespace

std::vector<double> gather_by_gid(const Mesh& mesh, const std::vector<double>& local, int per_patch) {
  const auto& part = mesh.partition();
  const int nranks = int(part.size()) - 1;
  if (nranks == 1) return local;
  std::vector<double> all(std::size_t(mesh.tree().size()) * per_patch, 0.0);
  std::vector<int> counts(nranks), offsets(nranks);
  for (int r = 0; r < nranks; ++r) counts[r] = (part[r + 1] - part[r]) * per_patch, offsets[r] = part[r] * per_patch;
  MPI_Allgatherv(local.data(), int(local.size()), MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE,
                 MPI_COMM_WORLD);
  return all;
}

std::vector<int> refinement_flags(const Mesh& mesh, const std::vector<double>& scores, const RefinementSpec& spec,
                                  const std::vector<int>& hot_cells) {
  if (int(scores.size()) != mesh.num_local()) throw std::logic_error("refinement_flags: one score per local patch");
  const bool by_cells = spec.buffer_cells > 0;
  if (by_cells && int(hot_cells.size()) != 6 * mesh.num_local())
    throw std::logic_error("refinement_flags: a buffer in cells needs the hot cells of every local patch");
  const Forest& tree = mesh.tree();
  const int n = tree.size(), dim = tree.dim();
  const std::vector<double> all = gather_by_gid(mesh, scores);
  std::vector<int> all_cells;
  if (by_cells) {
    const std::vector<double> gathered =
        gather_by_gid(mesh, std::vector<double>(hot_cells.begin(), hot_cells.end()), 6);
    all_cells.assign(gathered.begin(), gathered.end());  // small integers: exact in a double
  }
  std::vector<char> hot(n), in_box(n);
  for (int g = 0; g < n; ++g) {
    in_box[g] = touches_box(mesh, g, spec);
    hot[g] = all[g] > 1.0 || in_box[g];
  }
  // Whether hot leaf nb, reached from g across offset, makes g refine: always with a buffer of
  // one patch (and for the static box, which has no hot cells to measure from); with a buffer
  // in cells, only when nb's hot cells come within it.
  auto reaches = [&](int nb, int g, const std::array<int, 3>& offset) {
    if (!hot[nb]) return false;
    if (!by_cells || in_box[nb]) return true;
    const std::array<int, 3> back{-offset[0], -offset[1], -offset[2]};
    return hot_cells_reach(tree, nb, g, back, &all_cells[6 * std::size_t(nb)], mesh.spec().patch_cells,
                           spec.buffer_cells);
  };
  std::vector<int> flags(n, 0);
  for (int g = 0; g < n; ++g) {
    bool near_hot = hot[g];
    for (int oz = dim > 2 ? -1 : 0; oz <= (dim > 2 ? 1 : 0) && !near_hot; ++oz)
      for (int oy = dim > 1 ? -1 : 0; oy <= (dim > 1 ? 1 : 0) && !near_hot; ++oy)
        for (int ox = -1; ox <= 1 && !near_hot; ++ox) {
          if (ox == 0 && oy == 0 && oz == 0) continue;
          for (int nb : tree.neighbours(g, {ox, oy, oz})) near_hot = near_hot || reaches(nb, g, {ox, oy, oz});
        }
    const int level = tree.leaf(g).level;
    if (near_hot) flags[g] = level < tree.max_level() ? 1 : 0;
    else flags[g] = level > 0 && all[g] < spec.coarsen_fraction ? -1 : 0;
  }
  return flags;
}

}  // namespace pbxshock
