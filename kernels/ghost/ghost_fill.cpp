// The ghost-fill kernels over ghost-map entries: same-level copies, periodic wraps, outflow,
// reflecting walls and the piston, and on a refined mesh restriction from finer neighbours
// and the coarse buffer, all go through the first; the second prolongs a finer patch's
// ghosts from the coarse buffer the first filled (docs/refinement.md).
#include "amr/coarse_fine_ops.hpp"
#include "core/par_for.hpp"
#include "core/variables.hpp"
#include "ghost/ghost_map.hpp"

namespace pbxshock {

namespace {

// The dimension of a pack (patch, var, k, j, i): its unused directions have one cell.
int pack_dim(const Pack5& u) { return u.extent(2) > 1 ? 3 : u.extent(3) > 1 ? 2 : 1; }

// A physical boundary's changes to a ghost value q[v * stride] that was copied (or
// restricted, or prolonged) from its mirror image or boundary cell: momentum and shear
// flips at walls, the piston's velocity and inflow state (ghost_op).
KOKKOS_INLINE_FUNCTION void apply_boundary_ops(Real* q, long stride, int ops, int nv, const VarLayout& vars,
                                               const RealView1& side_velocity, const RealView1& side_inflow) {
  for (int d = 0; d < 3; ++d)
    if (ops & (1 << d)) {
      q[cons::momentum(d) * stride] *= -1.0;
      // Shear components xy (3), xz (4), yz (5) that have d as one index.
      for (int b = 0; b < vars.n_branches; ++b)
        for (int c = 3; c < vars.n_stress; ++c) {
          const bool has_d = c == 3 ? d < 2 : c == 4 ? d != 1 : d > 0;
          if (has_d) q[vars.stress(b, c) * stride] *= -1.0;
        }
    }
  const int piston = (ops & ghost_op::piston_mask) >> ghost_op::piston_shift;
  if (!piston) return;
  const int side = piston - 1, d = side / 2;
  const Real rho = q[cons::density * stride];
  const Real rho_in = side_inflow(2 * side);
  if (rho_in > 0) {
    // The shocked inflow state: density and internal energy prescribed; every other
    // density-weighted variable rescaled, so velocities, stresses and mass fractions stay
    // the interior's; the normal velocity the piston's.
    const Real ratio = rho_in / rho;
    Real kinetic = 0;
    for (int v = 0; v < nv; ++v)
      if (v != cons::energy) q[v * stride] *= ratio;
    q[cons::momentum(d) * stride] = rho_in * side_velocity(side);
    for (int c = 0; c < 3; ++c) {
      const Real m = q[cons::momentum(c) * stride];
      kinetic += 0.5 * m * m / rho_in;
    }
    q[cons::energy * stride] = rho_in * side_inflow(2 * side + 1) + kinetic;
  } else {
    // Zero gradient: density and specific internal energy kept, the normal velocity set.
    const Real m_old = q[cons::momentum(d) * stride];
    const Real m_new = rho * side_velocity(side);
    q[cons::momentum(d) * stride] = m_new;
    q[cons::energy * stride] += 0.5 * (m_new * m_new - m_old * m_old) / rho;
  }
}

// The mean (or, for bit flags, the OR) of the 2^dim cells of one variable whose lowest corner
// is at `first`, in a patch whose rows hold nx cells and whose planes ny rows.
KOKKOS_INLINE_FUNCTION Real restricted_at(const Real* first, int dim, long nx, long ny, bool bit_flags) {
  auto at = [&](int i, int j, int k) { return first[(k * ny + j) * nx + i]; };
  return bit_flags ? restricted_bits(at, dim) : restricted_value(at, dim);
}

}  // namespace

void fill_ghosts(const GhostMap& map, const Pack5& u, const VarLayout& layout, const IntView1& only_patches,
                 GhostLayers layers, const IntView1& deep_patches, PackValues values) {
  const IntView2 e = map.entries;
  const IntView1 receivers = only_patches, deep_receivers = deep_patches;
  const bool every_patch = receivers.data() == nullptr && deep_receivers.data() == nullptr;
  const bool any_receiver = receivers.data() == nullptr, any_deep = deep_receivers.data() == nullptr;
  const long stencil_entries = map.stencil_entries;
  const RealView1 side_velocity = map.side_velocity, side_inflow = map.side_inflow;
  const int nv = int(u.extent(1));
  const long nx = long(u.extent(4)), ny = long(u.extent(3));
  const long ncell = long(u.extent(2)) * ny * nx;
  const int dim = pack_dim(u);
  const RealView1 recv = map.recv_buffer;
  const VarLayout vars = layout;
  // A pack of scalar fields (levelsets: fewer components than a material state) is copied
  // even at walls and pistons: the momentum flips and the piston velocity are a state's.
  const bool state_ops = nv >= cons::count;
  const bool bit_flags = values == PackValues::bit_flags;
  Real* data = u.data();
  Real* coarse = map.coarse_buffer.data();
  auto fill_entry = KOKKOS_LAMBDA(const long n) {
    if (!every_patch) {
      const int patch = e(n, ghost_col::dst_patch);
      if (!any_receiver && !receivers(patch)) return;
      if (n >= stencil_entries && !any_deep && !deep_receivers(patch)) return;
    }
    const int src_patch = e(n, ghost_col::src_patch);
    const int ops = e(n, ghost_col::ops);
    // A map built for another mesh would write outside the pack: no bounds checking here.
    PBX_DEVICE_ASSERT(e(n, ghost_col::dst_patch) >= 0 && e(n, ghost_col::dst_patch) < int(u.extent(0)), "ghost map: destination patch out of range");
    PBX_DEVICE_ASSERT((ops & ghost_op::to_coarse_buffer) || (e(n, ghost_col::dst_cell) >= 0 && e(n, ghost_col::dst_cell) < ncell), "ghost map: destination cell out of range");
    PBX_DEVICE_ASSERT(src_patch == remote_source || (src_patch >= 0 && src_patch < int(u.extent(0))), "ghost map: source patch out of range");
    // The destination: a cell of the pack (variables ncell apart) or a coarse-buffer slot
    // (variables consecutive).
    const bool to_coarse = ops & ghost_op::to_coarse_buffer;
    Real* q = to_coarse ? coarse + long(e(n, ghost_col::dst_cell)) * nv
                        : data + long(e(n, ghost_col::dst_patch)) * nv * ncell + e(n, ghost_col::dst_cell);
    const long stride = to_coarse ? 1 : ncell;
    if (src_patch == remote_source) {
      const long slot = long(e(n, ghost_col::src_cell)) * nv;
      for (int v = 0; v < nv; ++v) q[v * stride] = recv(slot + v);
    } else if (ops & ghost_op::restrict_source) {
      const Real* src = data + long(src_patch) * nv * ncell + e(n, ghost_col::src_cell);
      for (int v = 0; v < nv; ++v) q[v * stride] = restricted_at(src + v * ncell, dim, nx, ny, bit_flags);
    } else {
      const long src = long(src_patch) * nv * ncell + e(n, ghost_col::src_cell);
      for (int v = 0; v < nv; ++v) q[v * stride] = data[src + v * ncell];
    }
    if (state_ops) apply_boundary_ops(q, stride, ops, nv, vars, side_velocity, side_inflow);
  };
  // The map lists entries patch by patch: the skipped patches' entries would sit in one
  // thread's static share (a material's far patches are contiguous runs of ids), so a filtered
  // fill hands out chunks dynamically (static: no time saved at all on the three-phase bench).
  // The stencil layers' entries are the map's first (ghost_map.hpp).
  if (every_patch) par_for_1d("fill_ghosts", map.size(layers), fill_entry);
  else par_for_1d_dynamic("fill_ghosts", map.size(layers), fill_entry);

  // Prolongation (a refined mesh only), from the coarse buffer the entries above filled: one
  // work item per group of a parent's ghost children (ghost_map.hpp).
  const long ngroups = map.prolongation_group_count(layers);
  if (ngroups == 0) return;
  const IntView2 p = map.prolongations;
  const IntView1 groups = map.prolongation_groups;
  const long nrows = long(p.extent(0)), all_groups = long(groups.extent(0));
  const long stencil_groups = map.stencil_prolongation_groups;
  const ProlongationSlope slope = bit_flags   ? ProlongationSlope::bit_flags
                                  : state_ops ? ProlongationSlope::limited
                                              : ProlongationSlope::central;
  const int species0 = state_ops ? vars.species0 : -1;  // rho and rho Y_i share one limiter factor
  const Real smooth_range = map.prolongation_smooth_range;
  par_for_1d("prolong_ghosts", ngroups, KOKKOS_LAMBDA(const long g) {
    const long first = groups(g);
    const int count = int((g + 1 < all_groups ? groups(g + 1) : nrows) - first);
    const int patch = p(first, prolong_col::dst_patch);
    if (!every_patch) {
      if (!any_receiver && !receivers(patch)) return;
      if (g >= stencil_groups && !any_deep && !deep_receivers(patch)) return;
    }
    PBX_DEVICE_ASSERT(count >= 1 && count <= prolongation_group_rows, "ghost map: a prolongation group's size out of range");
    Real* q = data + long(patch) * nv * ncell;
    int cell[prolongation_group_rows], bits[prolongation_group_rows];
    for (int r = 0; r < count; ++r) {
      cell[r] = p(first + r, prolong_col::dst_cell);
      bits[r] = p(first + r, prolong_col::child);
    }
    // The coarse-buffer offsets of the parent, its face and its plane-diagonal neighbours
    // (those within dim), the same for every row of the group, read once.
    long slot[prolong_col::count];
    slot[prolong_col::parent] = long(p(first, prolong_col::parent)) * nv;
    for (int c = prolong_col::below; c < prolong_col::below + 2 * dim; ++c) slot[c] = long(p(first, c)) * nv;
    for (int c = prolong_col::diagonal; c < prolong_col::diagonal + 2 * dim * (dim - 1); ++c) slot[c] = long(p(first, c)) * nv;
    // Variable v of the coarse cell at offset (ox, oy, oz) from the parent: only the parent,
    // its face neighbours and its diagonal neighbours in a plane of two axes are asked for.
    auto at = [&](int v, int ox, int oy, int oz) {
      const int o[3] = {ox, oy, oz};
      int column = prolong_col::parent, first_axis = -1;
      for (int d = 0; d < 3; ++d) {
        if (o[d] == 0) continue;
        if (first_axis < 0) {
          column = o[d] < 0 ? prolong_col::below_slot(d) : prolong_col::above_slot(d);
          first_axis = d;
        } else {
          column = prolong_col::diagonal_slot(prolong_col::plane_of(first_axis, d), o[first_axis] > 0, o[d] > 0);
        }
      }
      return coarse[slot[column] + v];
    };
    prolong_children(at, dim, nv, species0, count, [&](int r) { return bits[r]; }, slope,
                     [&](int r, int v, Real value) { q[v * ncell + cell[r]] = value; }, smooth_range);
    if (state_ops)
      for (int r = 0; r < count; ++r)
        apply_boundary_ops(q + cell[r], ncell, p(first + r, prolong_col::ops), nv, vars, side_velocity, side_inflow);
  });
}

void pack_halo_sends(const IntView2& send_entries, const Pack5& u, const RealView1& send_buffer, PackValues values) {
  const bool bit_flags = values == PackValues::bit_flags;
  const int nv = int(u.extent(1));
  const long nx = long(u.extent(4)), ny = long(u.extent(3));
  const long ncell = long(u.extent(2)) * ny * nx;
  const int dim = pack_dim(u);
  const Real* data = u.data();
  par_for_1d("pack_halo_sends", long(send_entries.extent(0)), KOKKOS_LAMBDA(const long n) {
    const Real* src = data + long(send_entries(n, 0)) * nv * ncell + send_entries(n, 1);
    if (send_entries(n, 2)) {
      for (int v = 0; v < nv; ++v) send_buffer(n * nv + v) = restricted_at(src + v * ncell, dim, nx, ny, bit_flags);
    } else {
      for (int v = 0; v < nv; ++v) send_buffer(n * nv + v) = src[v * ncell];
    }
  });
}

}  // namespace pbxshock
