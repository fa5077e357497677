// Flux correction plan construction and its exchange. For every coarse patch, each face
// neighbour one level finer covers part of that face: each coarse face cell there is fed by
// the mean of the 2^(dim-1) fine faces over it. Every rank walks the coarse patches in gid
// order, so a sender lists what it owes a peer in the order the peer's receive slots follow.
#include "mesh/flux_correction_plan.hpp"

#include <algorithm>
#include <array>
#include <map>

#include "amr/face_axes.hpp"
#include "mesh/peer_messages.hpp"
#include "mesh/weighted_partition.hpp"

namespace pbxshock {

namespace {

// One coarse face cell at a coarse-fine face, and the fine patch and lowest fine face over it.
struct CoarseFineFace {
  int dir, side, a, b;
  int fine_gid, fine_a, fine_b;
};

// Every coarse-fine face cell of patch gid, in a fixed order: directions, low side then high,
// fine neighbours in gid order, cells with a fastest.
std::vector<CoarseFineFace> coarse_fine_faces(const Forest& tree, const PatchShape& s, int gid) {
  const LogicalLocation& loc = tree.leaf(gid);
  std::vector<CoarseFineFace> out;
  for (int d = 0; d < s.dim; ++d)
    for (int side = 0; side < 2; ++side) {
      std::array<int, 3> offset{0, 0, 0};
      offset[d] = side == 0 ? -1 : 1;
      for (int fine : tree.neighbours(gid, offset)) {
        const LogicalLocation& floc = tree.leaf(fine);
        if (floc.level != loc.level + 1) continue;
        const int A = face_axis_a(d), B = face_axis_b(d);
        const int na = A < s.dim ? s.n[A] : 1, nb = B < s.dim ? s.n[B] : 1;
        // The fine face of a coarse face cell: twice its index on the finer level's grid,
        // counted from the fine patch's first cell. Across dir the grids agree (a face
        // neighbour shares the transverse coordinates, periodic wraps included).
        auto fine_index = [&](int axis, int c) {
          return axis < s.dim ? int(2 * (loc.lx[axis] * s.n[axis] + c) - floc.lx[axis] * s.n[axis]) : 0;
        };
        for (int b = 0; b < nb; ++b)
          for (int a = 0; a < na; ++a) {
            const int fa = fine_index(A, a), fb = fine_index(B, b);
            const bool inside = fa >= 0 && fa < (A < s.dim ? s.n[A] : 1) && fb >= 0 && fb < (B < s.dim ? s.n[B] : 1);
            if (inside) out.push_back(CoarseFineFace{d, side, a, b, fine, fa, fb});
          }
      }
    }
  return out;
}

}  // namespace

void count_flux_correction_tables(const Forest& tree, const std::vector<int>& partition, const PatchShape& shape, int rank,
                                  MeshTableSizes& sizes) {
  // The walks of build_flux_correction_plan, counted: an entry per coarse-fine face cell of
  // this rank's patches, a send per one of another rank's whose fine side is this rank's.
  sizes.flux_entries = sizes.flux_sends = 0;
  if (tree.max_level() == 0) return;
  for (int gid = 0; gid < tree.size(); ++gid) {
    const bool mine = gid >= partition[rank] && gid < partition[rank + 1];
    for (const CoarseFineFace& f : coarse_fine_faces(tree, shape, gid)) {
      if (mine) ++sizes.flux_entries;
      else if (owner_of(partition, f.fine_gid) == rank) ++sizes.flux_sends;
    }
  }
}

FluxCorrectionPlan build_flux_correction_plan(const Forest& tree, const std::vector<int>& partition,
                                              const PatchShape& shape, int rank) {
  FluxCorrectionPlan plan;
  const int nranks = int(partition.size()) - 1;
  const auto local = [&](int gid) { return gid - partition[rank]; };
  using Entry = std::array<int, flux_fix_col::count>;
  std::vector<Entry> entries;
  std::map<int, std::vector<size_t>> remote_entries;  // fine patch's rank -> entry indices
  if (tree.max_level() > 0)
    for (int gid = partition[rank]; gid < partition[rank + 1]; ++gid)
      for (const CoarseFineFace& f : coarse_fine_faces(tree, shape, gid)) {
        Entry e{local(gid), f.dir, f.side, f.a, f.b, remote_flux_source, 0, 0};
        const int owner = owner_of(partition, f.fine_gid);
        if (owner == rank) {
          e[flux_fix_col::src_patch] = local(f.fine_gid);
          e[flux_fix_col::src_a] = f.fine_a;
          e[flux_fix_col::src_b] = f.fine_b;
        } else {
          remote_entries[owner].push_back(entries.size());
        }
        entries.push_back(e);
      }
  long slot = 0;
  for (auto& [peer, list] : remote_entries) {
    plan.recvs.push_back(HaloPeer{peer, slot, long(list.size())});
    for (size_t n : list) entries[n][flux_fix_col::src_a] = int(slot++);
  }
  plan.recv_slots = slot;
  // Grouped by direction (each runs in its own pass); the order within one is the walk's.
  std::stable_sort(entries.begin(), entries.end(),
                   [](const Entry& x, const Entry& y) { return x[flux_fix_col::dir] < y[flux_fix_col::dir]; });
  for (int d = 0; d < 3; ++d)
    plan.map.dir_offset[d + 1] = long(std::count_if(entries.begin(), entries.end(), [d](const Entry& x) {
      return x[flux_fix_col::dir] <= d;
    }));
  // Sends: the fine faces of ours over other ranks' coarse face cells, in their walk order.
  std::vector<std::array<int, flux_send_col::count>> sends;
  if (tree.max_level() > 0)
    for (int peer = 0; peer < nranks; ++peer) {
      if (peer == rank) continue;
      const long first = long(sends.size());
      for (int gid = partition[peer]; gid < partition[peer + 1]; ++gid)
        for (const CoarseFineFace& f : coarse_fine_faces(tree, shape, gid))
          if (owner_of(partition, f.fine_gid) == rank)
            sends.push_back({local(f.fine_gid), f.dir, 1 - f.side, f.fine_a, f.fine_b});
      if (long(sends.size()) > first) plan.sends.push_back(HaloPeer{peer, first, long(sends.size()) - first});
    }

  plan.map.entries = IntView2("flux_correction_entries", entries.size(), flux_fix_col::count);
  auto he = Kokkos::create_mirror_view(plan.map.entries);
  for (size_t n = 0; n < entries.size(); ++n)
    for (int c = 0; c < flux_fix_col::count; ++c) he(n, c) = entries[n][c];
  Kokkos::deep_copy(plan.map.entries, he);
  plan.send_entries = IntView2("flux_correction_sends", sends.size(), flux_send_col::count);
  auto hs = Kokkos::create_mirror_view(plan.send_entries);
  for (size_t n = 0; n < sends.size(); ++n)
    for (int c = 0; c < flux_send_col::count; ++c) hs(n, c) = sends[n][c];
  Kokkos::deep_copy(plan.send_entries, hs);
  return plan;
}

void correct_coarse_fine_fluxes(FluxCorrectionPlan& plan, const BoundaryFaces& faces, const TransportedVariables& tv,
                                const PatchShape& shape, const RealView2& dx, const Pack5& du) {
  if (!plan.has_work()) return;
  const int nv = tv.count;
  if (!plan.sends.empty() || !plan.recvs.empty()) {
    // Sized for the widest material seen so far; the messages carry nv values per slot.
    const long send_size = long(plan.send_entries.extent(0)) * nv, recv_size = plan.recv_slots * nv;
    if (long(plan.send_buffer.extent(0)) < send_size) plan.send_buffer = RealView1("flux_correction_send", send_size);
    if (long(plan.map.recv_buffer.extent(0)) < recv_size)
      plan.map.recv_buffer = RealView1("flux_correction_recv", recv_size);
    pack_fine_face_means(plan.send_entries, faces, shape.dim, nv, plan.send_buffer);
    constexpr int flux_correction_tag = 23;
    exchange_device_buffers(plan.sends, plan.send_buffer, plan.recvs, plan.map.recv_buffer, nv, flux_correction_tag);
  }
  correct_coarse_fine_rates(plan.map, faces, tv, shape, dx, du);
}

}  // namespace pbxshock
