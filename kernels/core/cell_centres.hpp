// Cell centres of the local patches on the device, placed from the domain's lower bound and
// each cell's global index on its patch's level: x = lo + (first_cell + idx + 0.5) dx.
//
// Why not x0 + (idx + 0.5) dx from each patch's lower corner: x0 = lo + first_cell dx is
// itself rounded, so a cell's centre then depended on how the mesh was cut into patches. On
// the corner deck the 45-degree notch walls pass exactly through a diagonal of cell centres,
// where the levelset is 0 up to round-off: patches of 32 x 32 and of 20 x 12 put 21 of those
// cells in different materials, and the runs drifted apart (perf/RESULTS.md, "Cell centres
// independent of the patch layout"). With the global index the centre of a cell is the same
// number whatever the patches, and on the finest level of a refined mesh it is the uniform
// mesh's.
#pragma once
#include "core/types.hpp"

namespace pbxshock {

// The one formula, for the host (PatchGeometry) and the device (CellCentres).
KOKKOS_INLINE_FUNCTION Real cell_centre(Real lo, Real first_cell, int idx, Real dx) {
  return lo + (first_cell + (idx + 0.5)) * dx;
}

struct CellCentres {
  Real lo[3] = {0, 0, 0};  // the domain's lower bound
  RealView2 first_cell;    // (patch, dir): global index, on the patch's level, of its first interior cell
  RealView2 dx;            // (patch, dir)

  // The centre along d of interior cell idx (0-based from the patch's first interior cell;
  // negative and past-the-end values give ghost cells' centres).
  KOKKOS_INLINE_FUNCTION Real at(int p, int d, int idx) const {
    return cell_centre(lo[d], first_cell(p, d), idx, dx(p, d));
  }
};

}  // namespace pbxshock
