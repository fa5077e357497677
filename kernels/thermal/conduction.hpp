// Heat conduction, explicit (SPEC §3): the cell temperatures, and d(rho E)/dt += div(k grad T)
// with face conductivities the harmonic mean of the two cells' k(T, Y) (so a face to a
// non-conducting cell carries no heat).
#pragma once
#include "amr/diffusive_face_store.hpp"
#include "core/patch_set.hpp"
#include "material/material.hpp"

namespace pbxshock {

// T over the interior and one ghost layer in each used direction (ghosts must be filled), and
// the cells' conductivities k(T, Y) over the same cells when `conductivity` is given (a
// conducting model). Both kernels visit only the patches of `patches`.
void compute_temperature(const MaterialModel& m, const PatchShape& shape, const Pack5& u, const Pack4& T,
                         const Pack4& conductivity, const PatchSet& patches = PatchSet());

// d(rho E)/dt += div(k grad T) from compute_temperature's T and conductivity. Each cell's k
// is evaluated once per stage there, where each of its faces evaluated it here (4 table
// look-ups per species and cell, 5 cells per cell).
// faces, when on: each visited patch's heat fluxes on its boundary faces are added to the
// store (amr/diffusive_face_store.hpp), for the flux correction of a refined mesh.
void add_conduction(const MaterialModel& m, const PatchShape& shape, const Pack4& T, const Pack4& conductivity,
                    const RealView2& dx, const Pack5& du, const PatchSet& patches = PatchSet(),
                    const DiffusiveFaceStore& faces = DiffusiveFaceStore());

// Temperature of one cell of a pack: the one formula every kernel uses.
KOKKOS_INLINE_FUNCTION Real pack_cell_temperature(const MaterialModel& m, const Pack5& u, int p, int k, int j, int i) {
  const CellThermo c = pack_cell_thermo(m.vars, u, p, k, j, i);
  return material_temperature(m, c.rho, c.e, c.Y);
}

}  // namespace pbxshock
