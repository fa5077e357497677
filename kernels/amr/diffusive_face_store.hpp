// The diffusive fluxes (heat conduction, viscous tractions) at patch boundary faces, added to
// the flux kernel's store of boundary face fluxes (flux/split_flux_divergence.hpp:
// boundary_face_fluxes) for the flux correction at coarse-fine faces
// (amr/flux_correction.hpp). Those kernels add their terms after the flux divergence, as
// differences of face fluxes, so the correction replaces the whole face flux once every term
// is in the store. A flux is stored in the flux kernel's sign: du = -(F_hi - F_lo) / dx.
#pragma once
#include "amr/flux_correction.hpp"
#include "core/patch_shape.hpp"

namespace pbxshock {

struct DiffusiveFaceStore {
  Pack5 dir[3];
  int begin[3] = {0, 0, 0}, last[3] = {0, 0, 0};  // first and last interior index per direction

  DiffusiveFaceStore() = default;
  DiffusiveFaceStore(const BoundaryFaces& faces, const PatchShape& shape) {
    for (int d = 0; d < 3; ++d) {
      dir[d] = faces.dir[d];
      begin[d] = shape.begin(d);
      last[d] = shape.end(d) - 1;
    }
  }
  // Whether there is a store (a refined mesh whose rank takes part in the flux correction).
  bool on() const { return dir[0].data() != nullptr; }

  // Adds F to the store of window variable v (flux/transported_variables.hpp: the conserved
  // variables come first, in their own order) at the face of cell (k, j, i) on `side` (0 low,
  // 1 high) along d, where that face is the patch's boundary face.
  KOKKOS_INLINE_FUNCTION void add(int p, int d, int side, int v, int k, int j, int i, Real F) const {
    const int index = d == 0 ? i : d == 1 ? j : k;
    if (index != (side ? last[d] : begin[d])) return;
    const int a = (d == 0 ? j - begin[1] : i - begin[0]), b = (d == 2 ? j - begin[1] : k - begin[2]);
    dir[d](p, side, v, a, b) += F;
  }
};

}  // namespace pbxshock
