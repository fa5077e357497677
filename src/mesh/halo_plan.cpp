// Halo plan construction. For each ghost cell we map its global cell index back into the
// domain through the boundary conditions (wrap, clamp or mirror, one direction at a time, so
// corners come out right), then find the patch that owns the source cell. Every rank walks
// the same global order, so sender and receiver agree on message layouts without talking.
#include "mesh/halo_plan.hpp"

#include <algorithm>
#include <functional>

#include "core/error.hpp"
#include "mesh/weighted_partition.hpp"

namespace pbxshock {

namespace {

struct GhostSource {
  int src_gid;
  int src_cell;
  int ops;
  int layer;  // ghost_layer of the destination cell
};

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

// Calls f(dst_cell, source) for every ghost cell of patch gid, in a fixed order.
void for_each_ghost(const Forest& tree, const PatchShape& s, const BoundaryConditions& bc, int gid,
                    const std::function<void(int, const GhostSource&)>& f) {
  const LogicalLocation& loc = tree.leaf(gid);
  const auto npatch = tree.patches_at_level(loc.level);
  for (int k = 0; k < s.total(2); ++k)
    for (int j = 0; j < s.total(1); ++j)
      for (int i = 0; i < s.total(0); ++i) {
        const int idx[3] = {i, j, k};
        bool interior = true;
        for (int d = 0; d < 3; ++d) interior = interior && idx[d] >= s.begin(d) && idx[d] < s.end(d);
        if (interior) continue;
        long g[3];
        int ops = 0;
        for (int d = 0; d < 3; ++d) {
          const long ncell = npatch[d] * s.n[d];
          g[d] = loc.lx[d] * s.n[d] + (idx[d] - s.ng[d]);
          if (g[d] >= 0 && g[d] < ncell) continue;
          const int side = 2 * d + (g[d] < 0 ? 0 : 1);
          switch (bc.kind[side]) {
            case BoundaryKind::periodic: g[d] = (g[d] + ncell) % ncell; break;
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
        LogicalLocation src_loc = loc;
        int local[3];
        for (int d = 0; d < 3; ++d) {
          src_loc.lx[d] = g[d] / s.n[d];
          local[d] = int(g[d] - src_loc.lx[d] * s.n[d]) + s.ng[d];
        }
        const int src = tree.find(src_loc);
        if (src < 0) throw RunError("halo plan: no patch holds the source of a ghost cell");
        f(flat_cell(s, k, j, i), GhostSource{src, flat_cell(s, local[2], local[1], local[0]), ops, ghost_layer(s, idx)});
      }
}

}  // namespace

HaloPlan build_halo_plan(const Forest& tree, const std::vector<int>& partition, const PatchShape& shape,
                         const BoundaryConditions& bc, int rank, const VarLayout& vars) {
  const int nvar = vars.nvar;
  const int nranks = int(partition.size()) - 1;
  // Local patch index of each gid this rank owns (its gids are one contiguous range).
  std::vector<int> local_index(tree.size(), -1);
  for (int g = partition[rank]; g < partition[rank + 1]; ++g) local_index[g] = g - partition[rank];
  // Receives: this rank's ghost cells, grouped by the rank that owns their source.
  std::vector<std::array<int, ghost_col::count>> entries;
  std::vector<bool> in_stencil;  // per entry: within stencil_ghost_layers of the interior
  std::map<int, std::vector<size_t>> remote_entries;  // source rank -> entry indices
  for (int gid = partition[rank]; gid < partition[rank + 1]; ++gid)
    for_each_ghost(tree, shape, bc, gid, [&](int dst_cell, const GhostSource& g) {
      const int owner = owner_of(partition, g.src_gid);
      std::array<int, ghost_col::count> e{local_index[gid], dst_cell, remote_source, 0, g.ops};
      if (owner == rank) {
        e[ghost_col::src_patch] = local_index[g.src_gid];
        e[ghost_col::src_cell] = g.src_cell;
      } else {
        remote_entries[owner].push_back(entries.size());
      }
      entries.push_back(e);
      in_stencil.push_back(g.layer <= stencil_ghost_layers);
    });
  HaloPlan plan;
  long slot = 0;
  for (auto& [peer, list] : remote_entries) {
    plan.recvs.push_back(HaloPeer{peer, slot, long(list.size())});
    for (size_t e : list) entries[e][ghost_col::src_cell] = int(slot++);
  }
  // The stencil layers' entries first, so a shallow fill runs over a prefix of the map (each
  // entry writes its own cell, so the order changes no value). Receive slots are already set:
  // the messages still carry every layer.
  {
    std::vector<std::array<int, ghost_col::count>> ordered;
    ordered.reserve(entries.size());
    for (int pass = 0; pass < 2; ++pass)
      for (size_t n = 0; n < entries.size(); ++n)
        if (in_stencil[n] == (pass == 0)) ordered.push_back(entries[n]);
    plan.map.stencil_entries = long(std::count(in_stencil.begin(), in_stencil.end(), true));
    entries.swap(ordered);
  }
  // Sends: the cells of ours that other ranks' ghosts read, in their receive order.
  std::vector<std::array<int, 2>> sends;
  for (int peer = 0; peer < nranks; ++peer) {
    if (peer == rank) continue;
    const long first = long(sends.size());
    for (int gid = partition[peer]; gid < partition[peer + 1]; ++gid)
      for_each_ghost(tree, shape, bc, gid, [&](int, const GhostSource& g) {
        if (owner_of(partition, g.src_gid) == rank) sends.push_back({local_index[g.src_gid], g.src_cell});
      });
    if (long(sends.size()) > first) plan.sends.push_back(HaloPeer{peer, first, long(sends.size()) - first});
  }

  // Mirror to the device.
  plan.map.entries = IntView2("ghost_entries", entries.size(), ghost_col::count);
  auto he = Kokkos::create_mirror_view(plan.map.entries);
  for (size_t n = 0; n < entries.size(); ++n)
    for (int c = 0; c < ghost_col::count; ++c) he(n, c) = entries[n][c];
  Kokkos::deep_copy(plan.map.entries, he);

  plan.send_entries = IntView2("halo_send_entries", sends.size(), 2);
  auto hs = Kokkos::create_mirror_view(plan.send_entries);
  for (size_t n = 0; n < sends.size(); ++n) { hs(n, 0) = sends[n][0]; hs(n, 1) = sends[n][1]; }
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
