// The index shape shared by every patch of a mesh: interior cells per direction and ghost
// layers per direction (zero in directions the run does not use, so nk = 1 in 2D).
#pragma once
#include "core/cell_centres.hpp"
#include "core/par_for.hpp"
#include "core/types.hpp"

namespace pbxshock {

struct PatchShape {
  int dim = 2;
  int n[3] = {16, 16, 1};   // interior cells per direction
  int ng[3] = {3, 3, 0};    // ghost layers per direction

  KOKKOS_INLINE_FUNCTION int total(int d) const { return n[d] + 2 * ng[d]; }
  KOKKOS_INLINE_FUNCTION int interior_cells() const { return n[0] * n[1] * n[2]; }
  KOKKOS_INLINE_FUNCTION int total_cells() const { return total(0) * total(1) * total(2); }
  // First and one-past-last interior index in direction d.
  KOKKOS_INLINE_FUNCTION int begin(int d) const { return ng[d]; }
  KOKKOS_INLINE_FUNCTION int end(int d) const { return ng[d] + n[d]; }
};

// Geometry of one patch: lower corner of its interior (for outputs), the cell size, and what
// places its cell centres independently of the patch layout (core/cell_centres.hpp).
struct PatchGeometry {
  Real x0[3] = {0, 0, 0};
  Real dx[3] = {1, 1, 1};
  Real lo[3] = {0, 0, 0};          // the domain's lower bound
  Real first_cell[3] = {0, 0, 0};  // global index, on the patch's level, of its first interior cell
  // The centre along d of interior cell idx (0-based).
  Real centre(int d, int idx) const { return cell_centre(lo[d], first_cell[d], idx, dx[d]); }
};

// The interior cells of all np patches.
inline IndexBox interior_box(int np, const PatchShape& s) {
  return IndexBox{np, s.begin(2), s.end(2), s.begin(1), s.end(1), s.begin(0), s.end(0), IntView1()};
}

// A box grown by `layers` cells in each direction the mesh uses (kernels whose results the
// interior's stencils read one layer out: temperatures, viscosities).
inline IndexBox grown_box(IndexBox b, int dim, int layers) {
  b.i0 -= layers; b.i1 += layers;
  if (dim > 1) { b.j0 -= layers; b.j1 += layers; }
  if (dim > 2) { b.k0 -= layers; b.k1 += layers; }
  return b;
}

}  // namespace pbxshock
