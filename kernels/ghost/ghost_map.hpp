// The ghost map: one entry per ghost cell of every patch, naming where its value comes from
// and what to do to it on the way. Built on the host from the forest of patches and
// the boundary conditions (build_halo_plan, src/mesh/halo_plan.cpp), filled on the device by
// one kernel (kernels/ghost/ghost_fill.cpp).
#pragma once
#include "core/var_layout.hpp"
#include "core/variables.hpp"

namespace pbxshock {

namespace ghost_op {
// Bits 0..2: negate the momentum component normal to a reflecting wall in x, y, z.
constexpr int flip_x = 1 << 0;
constexpr int flip_y = 1 << 1;
constexpr int flip_z = 1 << 2;
// Bits 3..5: 1 + index of the piston side (0..5 = x-,x+,y-,y+,z-,z+) whose prescribed velocity
// replaces the normal velocity, and whose inflow density and internal energy (side_inflow)
// replace the copied ones when set; tangential velocity, stresses and mass fractions copied.
constexpr int piston_shift = 3;
constexpr int piston_mask = 7 << piston_shift;
// Bits 6..8: 1 + index of the free-surface side whose ghosts the solver releases to zero
// traction after the fill (ghost/free_surface_ghosts.hpp; the fill itself copies).
constexpr int free_surface_shift = 6;
constexpr int free_surface_mask = 7 << free_surface_shift;
}  // namespace ghost_op

// Column layout of GhostMap::entries.
namespace ghost_col {
constexpr int dst_patch = 0, dst_cell = 1, src_patch = 2, src_cell = 3, ops = 4, count = 5;
}

// src_patch == remote_source: the value was received from another rank and sits in
// recv_buffer at slot src_cell (nvar consecutive values per slot).
constexpr int remote_source = -1;

// How deep a fill reaches: every ghost layer, or only the first `stencil_ghost_layers` (the
// cells within that many of the interior in every direction: what a stage's kernels read; the
// deeper layers of a ghost-fluid mesh serve only the extension's probes).
enum class GhostLayers { all, stencil };
constexpr int stencil_ghost_layers = eno3_ghosts;

struct GhostMap {
  // (n, ghost_col::count); cells are flat (k, j, i) offsets. The entries of the stencil layers
  // come first (patch by patch), then the deeper ones (patch by patch).
  IntView2 entries;
  long stencil_entries = 0;  // how many of the first entries lie in the stencil layers
  RealView1 side_velocity;   // (6): inflow normal velocity of each side's piston
  // (12): per side, the density and specific internal energy a piston pushes in; density 0
  // keeps the interior's (zero gradient).
  RealView1 side_inflow;
  RealView1 recv_buffer;     // values received from other ranks
  // A reflecting wall negates the shear stresses with one index normal to it (xy, xz, yz).
  VarLayout vars;
  long size() const { return long(entries.extent(0)); }
  long size(GhostLayers layers) const { return layers == GhostLayers::all ? size() : stencil_entries; }
};

// Fills every ghost cell of `u` (patch, var, k, j, i) from the map (after any receive).
// vars: the pack's layout, whose shear stresses a wall flips. only_patches, when given: per
// local patch, nonzero where its ghost cells are to be filled; the others are left as they are.
// layers: GhostLayers::stencil leaves the deeper layers as they are. deep_patches, when given
// (per local patch, nonzero to fill): the layers beyond the stencil are filled only there
// (and only where only_patches allows).
void fill_ghosts(const GhostMap& map, const Pack5& u, const VarLayout& vars, const IntView1& only_patches = IntView1(),
                 GhostLayers layers = GhostLayers::all, const IntView1& deep_patches = IntView1());

// Copies the cells other ranks need into `send_buffer`: send_entries is (n, 2) with the local
// source patch and flat cell; nvar consecutive values per entry.
void pack_halo_sends(const IntView2& send_entries, const Pack5& u, const RealView1& send_buffer);

}  // namespace pbxshock
