// Halo plan construction. For each ghost cell we map its global cell index back into the
// domain through the boundary conditions, then find the leaf that holds the source cell: on
// the same level (a copy), one finer (a restriction) or one coarser (a prolongation, from a
// per-patch coarse buffer whose cells are found the same way one level down). Every rank
// walks the same global order, so sender and receiver agree on message layouts without
// talking.
#include "mesh/halo_plan.hpp"

#include <algorithm>
#include <map>
#include <string>
#include <utility>

#include "core/error.hpp"
#include "mesh/weighted_partition.hpp"

namespace pbxshock {

namespace {

int flat_cell(const PatchShape& s, int k, int j, int i) { return (k * s.total(1) + j) * s.total(0) + i; }

// How many layers out of the interior a ghost cell lies (1 beside it; the largest over the
// directions, so a corner cell (2, 3) out is in layer 3).
int ghost_layer(const PatchShape& s, const int idx[3]) {
  int layer = 0;
  for (int d = 0; d < 3; ++d) {
    if (idx[d] < s.begin(d)) layer = std::max(layer, s.begin(d) - idx[d]);
    if (idx[d] >= s.end(d)) layer = std::max(layer, idx[d] - s.end(d) + 1);
  }
  return layer;
}

using Cell = std::array<long, 3>;  // a global cell index on one level's grid

// Maps cell g of `level`'s grid back into the domain through the boundary conditions (wrap,
// clamp or mirror, one direction at a time, so corners come out right) and returns the ops
// that the boundaries crossed ask of the copied value.
int map_into_domain(const Forest& tree, const PatchShape& s, const BoundaryConditions& bc, int level, Cell& g) {
  const auto npatch = tree.patches_at_level(level);
  int ops = 0;
  for (int d = 0; d < s.dim; ++d) {
    const long ncell = npatch[d] * s.n[d];
    if (g[d] >= 0 && g[d] < ncell) continue;
    const int side = 2 * d + (g[d] < 0 ? 0 : 1);
    switch (bc.kind[side]) {
      case BoundaryKind::periodic: g[d] = ((g[d] % ncell) + ncell) % ncell; break;
      case BoundaryKind::outflow: g[d] = g[d] < 0 ? 0 : ncell - 1; break;
      case BoundaryKind::piston:
        g[d] = g[d] < 0 ? 0 : ncell - 1;
        ops |= (side + 1) << ghost_op::piston_shift;
        break;
      case BoundaryKind::reflecting:
        g[d] = g[d] < 0 ? -1 - g[d] : 2 * ncell - 1 - g[d];
        ops |= 1 << d;
        break;
      case BoundaryKind::free_surface:  // the boundary cell, released by the solver
        g[d] = g[d] < 0 ? 0 : ncell - 1;
        ops |= (side + 1) << ghost_op::free_surface_shift;
        break;
    }
  }
  return ops;
}

// Where an in-domain cell of one level's grid lives: in a leaf of that level (copied), of
// the next finer level (the mean of its 2^dim children there), or of the next coarser one
// (prolonged from the coarse buffer). 2:1 balance leaves no other case within a patch's
// reach.
enum class Holder { same, finer, coarser, none };
struct Located {
  Holder holder = Holder::none;
  int gid = -1;
  int cell = 0;  // flat cell in that leaf: the cell itself, or the lowest of its children
};

Located locate(const Forest& tree, const PatchShape& s, int level, const Cell& g) {
  auto in_leaf = [&](int at_level, const Cell& c, Holder holder) {
    LogicalLocation loc;
    loc.level = at_level;
    int local[3] = {0, 0, 0};
    for (int d = 0; d < s.dim; ++d) {
      loc.lx[d] = c[d] / s.n[d];
      local[d] = int(c[d] - loc.lx[d] * s.n[d]) + s.ng[d];
    }
    const int gid = tree.find(loc);
    return gid < 0 ? Located{} : Located{holder, gid, flat_cell(s, local[2], local[1], local[0])};
  };
  Located found = in_leaf(level, g, Holder::same);
  if (found.holder != Holder::none) return found;
  if (level < tree.max_level()) {
    Cell child = g;
    for (int d = 0; d < s.dim; ++d) child[d] = 2 * g[d];
    found = in_leaf(level + 1, child, Holder::finer);
    if (found.holder != Holder::none) return found;
  }
  if (level > 0) {
    Cell parent = g;
    for (int d = 0; d < s.dim; ++d) parent[d] = g[d] / 2;
    found = in_leaf(level - 1, parent, Holder::coarser);
    if (found.holder != Holder::none) return found;
  }
  return Located{};
}

// A value one patch needs from a cell of the mesh: into one of its ghost cells, or into a
// slot of its coarse buffer.
struct CopyRequest {
  bool to_coarse_buffer;
  int dst;  // flat ghost cell, or the patch's own coarse-buffer index
  int src_gid, src_cell;
  int ops;  // ghost_op bits, restrict_source included
  int layer;
};
// A ghost cell prolonged from the patch's coarse buffer (indices into it).
struct ProlongRequest {
  int dst_cell;
  int parent, child, ops, layer;
  std::array<int, 6> neighbours;  // below and above along x, y, z (the parent beyond dim)
  std::array<int, 12> diagonals;  // per plane xy, xz, yz: (-,-), (+,-), (-,+), (+,+)
};
struct PatchGhosts {
  std::vector<CopyRequest> copies;  // ghost cells first, then the coarse buffer, in a fixed order
  std::vector<ProlongRequest> prolongs;
  int coarse_cells = 0;
};

[[noreturn]] void no_source(const LogicalLocation& loc, const char* what) {
  throw RunError(std::string("halo plan: no leaf within one level holds the source of ") + what + " of the patch at level " +
                 std::to_string(loc.level) + " (" + std::to_string(loc.lx[0]) + ", " + std::to_string(loc.lx[1]) + ", " +
                 std::to_string(loc.lx[2]) + "); the tree is not 2:1 balanced, or its patches are narrower than their ghost band");
}

// Every value patch gid's ghost cells need, in a fixed order, so that every rank walking the
// same patches lists the same messages.
PatchGhosts patch_ghosts(const Forest& tree, const PatchShape& s, const BoundaryConditions& bc, int gid) {
  const LogicalLocation& loc = tree.leaf(gid);
  PatchGhosts out;
  std::map<Cell, int> coarse_index;  // coarse cell (before the boundaries map it) -> buffer index
  std::vector<Cell> coarse_cells;
  auto coarse_slot = [&](const Cell& c) {
    auto [it, inserted] = coarse_index.emplace(c, int(coarse_cells.size()));
    if (inserted) coarse_cells.push_back(c);
    return it->second;
  };
  for (int k = 0; k < s.total(2); ++k)
    for (int j = 0; j < s.total(1); ++j)
      for (int i = 0; i < s.total(0); ++i) {
        const int idx[3] = {i, j, k};
        if (ghost_layer(s, idx) == 0) continue;
        Cell g{0, 0, 0};
        for (int d = 0; d < s.dim; ++d) g[d] = loc.lx[d] * s.n[d] + (idx[d] - s.ng[d]);
        const int ops = map_into_domain(tree, s, bc, loc.level, g);
        const Located src = locate(tree, s, loc.level, g);
        const int dst = flat_cell(s, k, j, i), layer = ghost_layer(s, idx);
        if (src.holder == Holder::same || src.holder == Holder::finer) {
          const int restrict_bit = src.holder == Holder::finer ? ghost_op::restrict_source : 0;
          out.copies.push_back(CopyRequest{false, dst, src.gid, src.cell, ops | restrict_bit, layer});
        } else if (src.holder == Holder::coarser) {
          ProlongRequest p{dst, 0, 0, ops, layer, {}, {}};
          Cell parent = g;
          for (int d = 0; d < s.dim; ++d) {
            parent[d] = g[d] / 2;
            p.child |= int(g[d] - 2 * parent[d]) << d;
          }
          p.parent = coarse_slot(parent);
          for (int d = 0; d < 3; ++d)
            for (int side = 0; side < 2; ++side) {
              Cell n = parent;
              if (d < s.dim) n[d] += side == 0 ? -1 : 1;
              p.neighbours[2 * d + side] = d < s.dim ? coarse_slot(n) : p.parent;
            }
          for (int d1 = 0; d1 < 3; ++d1)
            for (int d2 = d1 + 1; d2 < 3; ++d2)
              for (int corner = 0; corner < 4; ++corner) {
                Cell n = parent;
                n[d1] += (corner & 1) ? 1 : -1;
                n[d2] += (corner & 2) ? 1 : -1;
                const int slot = prolong_col::diagonal_slot(prolong_col::plane_of(d1, d2), corner & 1, (corner >> 1) & 1);
                p.diagonals[slot - prolong_col::diagonal] = d2 < s.dim ? coarse_slot(n) : p.parent;
              }
          out.prolongs.push_back(p);
        } else {
          no_source(loc, "a ghost cell");
        }
      }
  // The coarse buffer: each cell mapped through the boundaries on the coarser level, then
  // copied from a leaf of that level or restricted from one of this patch's level (this
  // patch's own interior included). Free-surface releases are left to the prolonged cells.
  out.coarse_cells = int(coarse_cells.size());
  for (std::size_t c = 0; c < coarse_cells.size(); ++c) {
    Cell g = coarse_cells[c];
    const int ops = map_into_domain(tree, s, bc, loc.level - 1, g) & ~ghost_op::free_surface_mask;
    const Located src = locate(tree, s, loc.level - 1, g);
    if (src.holder != Holder::same && src.holder != Holder::finer) no_source(loc, "a coarse-buffer cell");
    const int restrict_bit = src.holder == Holder::finer ? ghost_op::restrict_source : 0;
    out.copies.push_back(CopyRequest{true, int(c), src.gid, src.cell, ops | restrict_bit, 0});
  }
  return out;
}

}  // namespace

void count_halo_tables(const Forest& tree, const std::vector<int>& partition, const PatchShape& shape,
                       const BoundaryConditions& bc, int rank, MeshTableSizes& sizes) {
  sizes.ghost_entries = sizes.prolongations = sizes.prolongation_groups = sizes.coarse_cells = 0;
  for (int gid = partition[rank]; gid < partition[rank + 1]; ++gid) {
    const PatchGhosts ghosts = patch_ghosts(tree, shape, bc, gid);
    sizes.ghost_entries += long(ghosts.copies.size());
    sizes.prolongations += long(ghosts.prolongs.size());
    // build_halo_plan's groups: a parent's children in the stencil layers, and in the deeper.
    std::map<std::pair<bool, int>, long> rows;
    for (const ProlongRequest& r : ghosts.prolongs) ++rows[{r.layer <= stencil_ghost_layers, r.parent}];
    for (const auto& [key, n] : rows) sizes.prolongation_groups += (n + prolongation_group_rows - 1) / prolongation_group_rows;
    sizes.coarse_cells += ghosts.coarse_cells;
  }
}

HaloPlan build_halo_plan(const Forest& tree, const std::vector<int>& partition, const PatchShape& shape,
                         const BoundaryConditions& bc, int rank, const VarLayout& vars) {
  const int nvar = vars.nvar;
  const int nranks = int(partition.size()) - 1;
  // Local patch index of each gid this rank owns (its gids are one contiguous range).
  std::vector<int> local_index(tree.size(), -1);
  for (int g = partition[rank]; g < partition[rank + 1]; ++g) local_index[g] = g - partition[rank];
  // Receives: this rank's ghost cells and coarse-buffer cells, grouped by the rank that owns
  // their source. Entries fall in three groups, run in this order: the coarse buffer, the
  // stencil layers, the deeper layers (ghost_map.hpp).
  enum Group { coarse_group = 0, stencil_group = 1, deep_group = 2 };
  std::vector<std::array<int, ghost_col::count>> entries;
  std::vector<int> group;  // per entry
  std::map<int, std::vector<size_t>> remote_entries;  // source rank -> entry indices
  std::vector<std::array<int, prolong_col::count>> prolongs;
  std::vector<bool> prolong_in_stencil;
  int coarse_slots = 0;
  for (int gid = partition[rank]; gid < partition[rank + 1]; ++gid) {
    const PatchGhosts ghosts = patch_ghosts(tree, shape, bc, gid);
    for (const CopyRequest& r : ghosts.copies) {
      const int owner = owner_of(partition, r.src_gid);
      const int ops = r.ops | (r.to_coarse_buffer ? ghost_op::to_coarse_buffer : 0);
      std::array<int, ghost_col::count> e{local_index[gid], r.to_coarse_buffer ? coarse_slots + r.dst : r.dst,
                                          remote_source, 0, ops};
      if (owner == rank) {
        e[ghost_col::src_patch] = local_index[r.src_gid];
        e[ghost_col::src_cell] = r.src_cell;
      } else {
        // Its sender restricts (pack_halo_sends): what arrives is the value itself.
        e[ghost_col::ops] &= ~ghost_op::restrict_source;
        remote_entries[owner].push_back(entries.size());
      }
      entries.push_back(e);
      group.push_back(r.to_coarse_buffer ? coarse_group : r.layer <= stencil_ghost_layers ? stencil_group : deep_group);
    }
    for (const ProlongRequest& r : ghosts.prolongs) {
      std::array<int, prolong_col::count> p{};
      p[prolong_col::dst_patch] = local_index[gid];
      p[prolong_col::dst_cell] = r.dst_cell;
      p[prolong_col::parent] = coarse_slots + r.parent;
      p[prolong_col::child] = r.child;
      p[prolong_col::ops] = r.ops;
      for (int n = 0; n < 6; ++n) p[prolong_col::below + n] = coarse_slots + r.neighbours[n];
      for (int n = 0; n < 12; ++n) p[prolong_col::diagonal + n] = coarse_slots + r.diagonals[n];
      prolongs.push_back(p);
      prolong_in_stencil.push_back(r.layer <= stencil_ghost_layers);
    }
    coarse_slots += ghosts.coarse_cells;
  }
  HaloPlan plan;
  long slot = 0;
  for (auto& [peer, list] : remote_entries) {
    plan.recvs.push_back(HaloPeer{peer, slot, long(list.size())});
    for (size_t e : list) entries[e][ghost_col::src_cell] = int(slot++);
  }
  // The groups in order, so a shallow fill runs over a prefix of the map (each entry writes
  // its own cell or slot and reads only interior cells, so the order changes no value).
  // Receive slots are already set: the messages still carry every layer.
  {
    std::vector<std::array<int, ghost_col::count>> ordered;
    ordered.reserve(entries.size());
    for (int g = coarse_group; g <= deep_group; ++g)
      for (size_t n = 0; n < entries.size(); ++n)
        if (group[n] == g) ordered.push_back(entries[n]);
    plan.map.stencil_entries = long(std::count_if(group.begin(), group.end(), [](int g) { return g != deep_group; }));
    entries.swap(ordered);
  }
  // Sends: the cells of ours that other ranks' ghosts read, in their receive order, with
  // whether to restrict.
  std::vector<std::array<int, 3>> sends;
  for (int peer = 0; peer < nranks; ++peer) {
    if (peer == rank) continue;
    const long first = long(sends.size());
    for (int gid = partition[peer]; gid < partition[peer + 1]; ++gid)
      for (const CopyRequest& r : patch_ghosts(tree, shape, bc, gid).copies)
        if (owner_of(partition, r.src_gid) == rank)
          sends.push_back({local_index[r.src_gid], r.src_cell, (r.ops & ghost_op::restrict_source) ? 1 : 0});
    if (long(sends.size()) > first) plan.sends.push_back(HaloPeer{peer, first, long(sends.size()) - first});
  }

  // Mirror to the device.
  plan.map.entries = IntView2("ghost_entries", entries.size(), ghost_col::count);
  auto he = Kokkos::create_mirror_view(plan.map.entries);
  for (size_t n = 0; n < entries.size(); ++n)
    for (int c = 0; c < ghost_col::count; ++c) he(n, c) = entries[n][c];
  Kokkos::deep_copy(plan.map.entries, he);

  // The stencil layers' rows first, then the deeper ones; within each, grouped by parent slot
  // (slots are per patch, so a group is one patch's), in the order the cells were listed, at
  // most prolongation_group_rows to a group.
  std::vector<size_t> order(prolongs.size());
  for (size_t n = 0; n < order.size(); ++n) order[n] = n;
  auto group_key = [&](size_t n) { return std::make_pair(!prolong_in_stencil[n], prolongs[n][prolong_col::parent]); };
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return group_key(a) < group_key(b); });
  plan.map.prolongations = IntView2("ghost_prolongations", prolongs.size(), prolong_col::count);
  auto hp = Kokkos::create_mirror_view(plan.map.prolongations);
  std::vector<int> group_starts;
  for (size_t n_out = 0; n_out < order.size(); ++n_out) {
    const size_t n = order[n_out];
    for (int c = 0; c < prolong_col::count; ++c) hp(n_out, c) = prolongs[n][c];
    if (n_out == 0 || group_key(order[n_out - 1]) != group_key(n) ||
        long(n_out) - group_starts.back() == prolongation_group_rows) {
      group_starts.push_back(int(n_out));
      if (prolong_in_stencil[n]) ++plan.map.stencil_prolongation_groups;
    }
  }
  Kokkos::deep_copy(plan.map.prolongations, hp);
  plan.map.stencil_prolongations = long(std::count(prolong_in_stencil.begin(), prolong_in_stencil.end(), true));
  plan.map.prolongation_groups = IntView1("ghost_prolongation_groups", group_starts.size());
  auto hg = Kokkos::create_mirror_view(plan.map.prolongation_groups);
  for (size_t g = 0; g < group_starts.size(); ++g) hg(g) = group_starts[g];
  Kokkos::deep_copy(plan.map.prolongation_groups, hg);
  plan.map.coarse_buffer = RealView1("ghost_coarse_buffer", long(coarse_slots) * nvar);

  plan.send_entries = IntView2("halo_send_entries", sends.size(), 3);
  auto hs = Kokkos::create_mirror_view(plan.send_entries);
  for (size_t n = 0; n < sends.size(); ++n)
    for (int c = 0; c < 3; ++c) hs(n, c) = sends[n][c];
  Kokkos::deep_copy(plan.send_entries, hs);
  plan.send_buffer = RealView1("halo_send_buffer", sends.size() * nvar);
  plan.map.recv_buffer = RealView1("halo_recv_buffer", slot * nvar);
  plan.map.vars = vars;

  plan.map.side_velocity = RealView1("piston_side_velocity", 6);
  auto hv = Kokkos::create_mirror_view(plan.map.side_velocity);
  for (int side = 0; side < 6; ++side) {
    // The piston drives material into the domain: +speed on a low side, -speed on a high side.
    hv(side) = (side % 2 == 0 ? 1.0 : -1.0) * bc.piston_speed[side];
  }
  Kokkos::deep_copy(plan.map.side_velocity, hv);
  plan.map.side_inflow = RealView1("piston_side_inflow", 12);
  auto hi = Kokkos::create_mirror_view(plan.map.side_inflow);
  for (int side = 0; side < 6; ++side) {
    const bool set = bc.kind[side] == BoundaryKind::piston && bc.hugoniot_inflow;
    hi(2 * side) = set ? bc.inflow_density[side] : 0.0;
    hi(2 * side + 1) = set ? bc.inflow_energy[side] : 0.0;
  }
  Kokkos::deep_copy(plan.map.side_inflow, hi);
  return plan;
}

}  // namespace pbxshock
