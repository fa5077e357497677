// Kernel of the free-surface pass: one thread per ghost-map entry (and per prolonged ghost
// cell of a refined mesh); only the entries flagged with a free-surface side do work.
#include "ghost/free_surface_ghosts.hpp"

#include "core/par_for.hpp"
#include "ghost/free_surface.hpp"

namespace pbxshock {

namespace {
// One table of ghost cells: the map's entries or its prolongations, whose dst_patch, dst_cell
// and ops columns are the same (ghost_map.hpp).
void release_table(const IntView2& e, long count, const FluxModel& material, const Pack5& u) {
  const int nv = int(u.extent(1));
  const long ncell = long(u.extent(2)) * u.extent(3) * u.extent(4);
  Real* data = u.data();
  const FluxModel m = material;
  par_for_1d("free_surface_ghosts", count, KOKKOS_LAMBDA(const long n) {
    const int side = ((e(n, ghost_col::ops) & ghost_op::free_surface_mask) >> ghost_op::free_surface_shift) - 1;
    if (side < 0) return;
    const long dst = long(e(n, ghost_col::dst_patch)) * nv * ncell + e(n, ghost_col::dst_cell);
    Real q[max_flux_variables];
    for (int v = 0; v < nv; ++v) q[v] = data[dst + v * ncell];
    release_to_free_surface(m, side / 2, side % 2 == 1 ? 1.0 : -1.0, q);
    for (int v = 0; v < nv; ++v) data[dst + v * ncell] = q[v];
  });
}
}  // namespace

void apply_free_surface_ghosts(const GhostMap& map, const FluxModel& material, const Pack5& u, GhostLayers layers) {
  // Coarse-buffer entries never carry a free-surface side: the ghost cells prolonged from
  // them do, and are released here.
  release_table(map.entries, map.size(layers), material, u);
  release_table(map.prolongations, map.prolongation_count(layers), material, u);
}

}  // namespace pbxshock
