// The non-conservative and viscous parts of the material equations, added to du after the
// flux divergence (SPEC §1):
//   rho S_b:  2 rho G_b D^d - rho (S_b W - W S_b) - rho S_b / tau_b   (Jaumann rate, per branch)
//   momentum and energy: the divergence of the viscous stress 2 eta D^d and of its work
// with D = sym(L), W = skew(L), L = grad u by central differences. Melted cells (T > Tm(p))
// get no elastic source and the liquid viscosity.
#pragma once
#include "amr/diffusive_face_store.hpp"
#include "core/patch_set.hpp"
#include "material/material.hpp"

namespace pbxshock {

// Whether a cell's viscosity varies (with T and p, under the melt switch): then the stress
// rate reads it from a field compute_cell_viscosity fills, one EOS evaluation per cell where
// each of a cell's four faces evaluated both of its cells'.
bool has_variable_viscosity(const MaterialModel& m);

// viscosity(p, k, j, i) = the model's eta(T, p) over the interior and one ghost layer of the
// patches of `patches`, from the temperatures over the same cells.
void compute_cell_viscosity(const MaterialModel& m, const PatchShape& shape, const Pack5& u, const Pack4& temperature,
                            const Pack4& viscosity, const PatchSet& patches = PatchSet());

// temperature is (patch, k, j, i), valid over the interior and one ghost layer; it is only
// read when the model melts. viscosity is compute_cell_viscosity's field when
// has_variable_viscosity(m), else empty. Only the patches of `patches` are visited. faces,
// when on: the viscous tractions and their work on each visited patch's boundary faces are
// added to the store (amr/diffusive_face_store.hpp), for the flux correction of a refined mesh.
void add_stress_rate(const MaterialModel& m, const PatchShape& shape, const Pack5& u, const Pack4& temperature,
                     const Pack4& viscosity, const RealView2& dx, const Pack5& du, const PatchSet& patches = PatchSet(),
                     const DiffusiveFaceStore& faces = DiffusiveFaceStore());

}  // namespace pbxshock
