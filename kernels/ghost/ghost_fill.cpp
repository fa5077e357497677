// The single ghost-fill kernel over (ghost-map entry): same-level copies, periodic wraps,
// outflow, reflecting walls and the piston all go through it.
#include "core/par_for.hpp"
#include "core/variables.hpp"
#include "ghost/ghost_map.hpp"

namespace pbxshock {

void fill_ghosts(const GhostMap& map, const Pack5& u, const VarLayout& layout, const IntView1& only_patches,
                 GhostLayers layers, const IntView1& deep_patches) {
  const IntView2 e = map.entries;
  const IntView1 receivers = only_patches, deep_receivers = deep_patches;
  const bool every_patch = receivers.data() == nullptr && deep_receivers.data() == nullptr;
  const bool any_receiver = receivers.data() == nullptr, any_deep = deep_receivers.data() == nullptr;
  const long stencil_entries = map.stencil_entries;
  const RealView1 side_velocity = map.side_velocity, side_inflow = map.side_inflow;
  const int nv = int(u.extent(1));
  const long ncell = long(u.extent(2)) * u.extent(3) * u.extent(4);
  const RealView1 recv = map.recv_buffer;
  const VarLayout vars = layout;
  // A pack of scalar fields (levelsets: fewer components than a material state) is copied
  // even at walls and pistons: the momentum flips and the piston velocity are a state's.
  const bool state_ops = nv >= cons::count;
  Real* data = u.data();
  auto fill_entry = KOKKOS_LAMBDA(const long n) {
    if (!every_patch) {
      const int patch = e(n, ghost_col::dst_patch);
      if (!any_receiver && !receivers(patch)) return;
      if (n >= stencil_entries && !any_deep && !deep_receivers(patch)) return;
    }
    const long dst = long(e(n, ghost_col::dst_patch)) * nv * ncell + e(n, ghost_col::dst_cell);
    const int src_patch = e(n, ghost_col::src_patch);
    const int ops = e(n, ghost_col::ops);
    // A map built for another mesh would write outside the pack: no bounds checking here.
    PBX_DEVICE_ASSERT(e(n, ghost_col::dst_cell) >= 0 && e(n, ghost_col::dst_cell) < ncell, "ghost map: destination cell out of range");
    PBX_DEVICE_ASSERT(e(n, ghost_col::dst_patch) >= 0 && e(n, ghost_col::dst_patch) < int(u.extent(0)), "ghost map: destination patch out of range");
    PBX_DEVICE_ASSERT(src_patch == remote_source || (src_patch >= 0 && src_patch < int(u.extent(0))), "ghost map: source patch out of range");
    if (src_patch == remote_source) {
      const long slot = long(e(n, ghost_col::src_cell)) * nv;
      for (int v = 0; v < nv; ++v) data[dst + v * ncell] = recv(slot + v);
    } else {
      const long src = long(src_patch) * nv * ncell + e(n, ghost_col::src_cell);
      for (int v = 0; v < nv; ++v) data[dst + v * ncell] = data[src + v * ncell];
    }
    if (!state_ops) return;
    for (int d = 0; d < 3; ++d)
      if (ops & (1 << d)) {
        data[dst + cons::momentum(d) * ncell] *= -1.0;
        // Shear components xy (3), xz (4), yz (5) that have d as one index.
        for (int b = 0; b < vars.n_branches; ++b)
          for (int c = 3; c < vars.n_stress; ++c) {
            const bool has_d = c == 3 ? d < 2 : c == 4 ? d != 1 : d > 0;
            if (has_d) data[dst + vars.stress(b, c) * ncell] *= -1.0;
          }
      }
    const int piston = (ops & ghost_op::piston_mask) >> ghost_op::piston_shift;
    if (piston) {
      const int side = piston - 1, d = side / 2;
      const Real rho = data[dst + cons::density * ncell];
      const Real rho_in = side_inflow(2 * side);
      if (rho_in > 0) {
        // The shocked inflow state: density and internal energy prescribed; every other
        // density-weighted variable rescaled, so velocities, stresses and mass fractions stay
        // the interior's; the normal velocity the piston's.
        const Real ratio = rho_in / rho;
        Real kinetic = 0;
        for (int v = 0; v < nv; ++v)
          if (v != cons::energy) data[dst + v * ncell] *= ratio;
        data[dst + cons::momentum(d) * ncell] = rho_in * side_velocity(side);
        for (int c = 0; c < 3; ++c) {
          const Real m = data[dst + cons::momentum(c) * ncell];
          kinetic += 0.5 * m * m / rho_in;
        }
        data[dst + cons::energy * ncell] = rho_in * side_inflow(2 * side + 1) + kinetic;
      } else {
        // Zero gradient: density and specific internal energy kept, the normal velocity set.
        const Real m_old = data[dst + cons::momentum(d) * ncell];
        const Real m_new = rho * side_velocity(side);
        data[dst + cons::momentum(d) * ncell] = m_new;
        data[dst + cons::energy * ncell] += 0.5 * (m_new * m_new - m_old * m_old) / rho;
      }
    }
  };
  // The map lists entries patch by patch: the skipped patches' entries would sit in one
  // thread's static share (a material's far patches are contiguous runs of ids), so a filtered
  // fill hands out chunks dynamically (static: no time saved at all on the three-phase bench).
  // The stencil layers' entries are the map's first (ghost_map.hpp).
  if (every_patch) par_for_1d("fill_ghosts", map.size(layers), fill_entry);
  else par_for_1d_dynamic("fill_ghosts", map.size(layers), fill_entry);
}

void pack_halo_sends(const IntView2& send_entries, const Pack5& u, const RealView1& send_buffer) {
  const int nv = int(u.extent(1));
  const long ncell = long(u.extent(2)) * u.extent(3) * u.extent(4);
  const Real* data = u.data();
  par_for_1d("pack_halo_sends", long(send_entries.extent(0)), KOKKOS_LAMBDA(const long n) {
    const long src = long(send_entries(n, 0)) * nv * ncell + send_entries(n, 1);
    for (int v = 0; v < nv; ++v) send_buffer(n * nv + v) = data[src + v * ncell];
  });
}

}  // namespace pbxshock
