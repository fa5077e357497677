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
// Bit 9: the source is the mean of the 2^dim finer cells whose lowest corner is src_cell
// (fine-to-coarse restriction, an OR for bit flags; a remote source was restricted by its sender).
constexpr int restrict_source = 1 << 9;
// Bit 10: the destination is slot dst_cell of the coarse buffer, not a cell of the pack.
constexpr int to_coarse_buffer = 1 << 10;
}  // namespace ghost_op

// Column layout of GhostMap::entries.
namespace ghost_col {
constexpr int dst_patch = 0, dst_cell = 1, src_patch = 2, src_cell = 3, ops = 4, count = 5;
}

// Column layout of GhostMap::prolongations: a ghost cell of a finer patch whose source lies
// in a coarser one. Its value is prolonged from coarse-buffer slots (the parent cell, then its
// neighbours below and above along x, y, z; the parent's own slot beyond dim); child holds
// the cell's position in its parent, bit d set for the upper half along d. dst_patch,
// dst_cell and ops sit in the same columns as in ghost_col, so passes over ghost entries
// (the free-surface release) read both tables alike.
// Then the diagonal neighbours in each plane of two axes (xy, xz, yz), for the cross terms of
// unlimited prolongation: 4 per plane, below/above along the first axis fastest (the
// parent's own slot in planes beyond dim).
namespace prolong_col {
constexpr int dst_patch = 0, dst_cell = 1, parent = 2, child = 3, ops = 4, below = 5, diagonal = 11, count = 23;
KOKKOS_INLINE_FUNCTION constexpr int below_slot(int d) { return below + 2 * d; }
KOKKOS_INLINE_FUNCTION constexpr int above_slot(int d) { return below + 2 * d + 1; }
// The plane of axes d1 < d2: 0 for xy, 1 for xz, 2 for yz.
KOKKOS_INLINE_FUNCTION constexpr int plane_of(int d1, int d2) { return d1 + d2 - 1; }
// upper1, upper2: the neighbour lies above the parent along d1, along d2.
KOKKOS_INLINE_FUNCTION constexpr int diagonal_slot(int plane, int upper1, int upper2) {
  return diagonal + 4 * plane + 2 * upper2 + upper1;
}
}  // namespace prolong_col

// src_patch == remote_source: the value was received from another rank and sits in
// recv_buffer at slot src_cell (nvar consecutive values per slot).
constexpr int remote_source = -1;

// How deep a fill reaches: every ghost layer, or only the first `stencil_ghost_layers` (the
// cells within that many of the interior in every direction: what a stage's kernels read; the
// deeper layers of a ghost-fluid mesh serve only the extension's probes).
enum class GhostLayers { all, stencil };
constexpr int stencil_ghost_layers = eno3_ghosts;

// The most rows a prolongation group holds. A parent has 2^dim children, but a zero-gradient
// (outflow) side maps every ghost layer beyond it onto the same child, so one coarse cell can
// serve more ghost cells (10 on the adaptive Riemann deck's outflow sides, 2D); those are
// split into groups of at most this many.
constexpr int prolongation_group_rows = 8;

struct GhostMap {
  // (n, ghost_col::count); cells are flat (k, j, i) offsets. The coarse-buffer entries come
  // first (every fill runs them), then the entries of the stencil layers (patch by patch),
  // then the deeper ones (patch by patch).
  IntView2 entries;
  long stencil_entries = 0;  // how many of the first entries a stencil-layer fill runs
  // On a refined mesh: (n, prolong_col::count), the stencil layers' first, and how many of
  // them those are. Run after `entries`, from the coarse buffer they filled.
  IntView2 prolongations;
  long stencil_prolongations = 0;
  // The rows in groups of one patch's ghost cells prolonged from one coarse cell (consecutive
  // rows, at most prolongation_group_rows, no group across the stencil and the deeper layers):
  // the first row of each, in row order, and how many groups the stencil layers' rows make.
  // The fill prolongs a group at a time, its coarse stencil built once.
  IntView1 prolongation_groups;
  long stencil_prolongation_groups = 0;
  // The coarse cells that prolongation reads, vars.nvar values per slot: the coarser
  // neighbours' cells (copied), this rank's or a finer neighbour's cells restricted, each
  // mapped through the physical boundaries first.
  RealView1 coarse_buffer;
  // A state's prolonged ghost cells keep their central children where a variable's coarse
  // stencil spans at most this fraction of its magnitude (amr/coarse_fine_ops.hpp; 0: the
  // limiter everywhere). Mesh/prolongation_smooth_range.
  Real prolongation_smooth_range = 0;
  RealView1 side_velocity;   // (6): inflow normal velocity of each side's piston
  // (12): per side, the density and specific internal energy a piston pushes in; density 0
  // keeps the interior's (zero gradient).
  RealView1 side_inflow;
  RealView1 recv_buffer;     // values received from other ranks
  // A reflecting wall negates the shear stresses with one index normal to it (xy, xz, yz).
  VarLayout vars;
  long size() const { return long(entries.extent(0)); }
  long size(GhostLayers layers) const { return layers == GhostLayers::all ? size() : stencil_entries; }
  long prolongation_count(GhostLayers layers) const {
    return layers == GhostLayers::all ? long(prolongations.extent(0)) : stencil_prolongations;
  }
  long prolongation_group_count(GhostLayers layers) const {
    return layers == GhostLayers::all ? long(prolongation_groups.extent(0)) : stencil_prolongation_groups;
  }
};

// What a pack's values are, which decides how they cross a coarse-fine face.
enum class PackValues {
  continuous,  // restricted by the mean, prolonged by a slope (below)
  bit_flags,   // integers of bits (the ghost-fluid bond state): restricted by OR, prolonged by copying
};

// Fills every ghost cell of `u` (patch, var, k, j, i) from the map (after any receive): the
// entries (copies, restrictions, boundaries; the coarse buffer), then the prolongations.
// A state pack's prolongation is limited; a pack of scalar fields (levelsets, fewer
// variables than a state) takes the central slope, unlimited, which keeps a signed distance
// smooth (coarse_fine_ops.hpp); a pack of bit flags copies its parent.
// vars: the pack's layout, whose shear stresses a wall flips. only_patches, when given: per
// local patch, nonzero where its ghost cells are to be filled; the others are left as they are.
// layers: GhostLayers::stencil leaves the deeper layers as they are. deep_patches, when given
// (per local patch, nonzero to fill): the layers beyond the stencil are filled only there
// (and only where only_patches allows).
void fill_ghosts(const GhostMap& map, const Pack5& u, const VarLayout& vars, const IntView1& only_patches = IntView1(),
                 GhostLayers layers = GhostLayers::all, const IntView1& deep_patches = IntView1(),
                 PackValues values = PackValues::continuous);

// Copies the cells other ranks need into `send_buffer`: send_entries is (n, 3) with the local
// source patch, flat cell and whether to send the restriction of the 2^dim cells from there
// (nonzero) instead (the OR of their bits for PackValues::bit_flags); nvar consecutive values
// per entry.
void pack_halo_sends(const IntView2& send_entries, const Pack5& u, const RealView1& send_buffer,
                     PackValues values = PackValues::continuous);

}  // namespace pbxshock
