// Reinitialization of a levelset to a signed distance without moving its zero contour: the
// pseudo-time PDE phi_tau = sign(phi0) (1 - |grad phi|) (Sussman, Smereka & Osher, JCP 114
// (1994)) with Godunov's upwind |grad phi| on HJ-ENO3 derivatives, and Russo & Smereka's
// sub-cell fix (JCP 163 (2000) 51): in a cell beside the contour (phi0 changes sign to a
// neighbour) the rate is -(sign(phi0) |phi| - D) / dx with D = phi0 / |grad phi0| from phi0's
// own central or one-sided differences, which holds the contour where phi0 put it.
#pragma once
#include "core/patch_set.hpp"

namespace pbxshock {

// D = phi0 / |grad phi0|, Russo & Smereka's estimate of the distance, over the interior and
// one ghost layer of every patch: computed once per reinitialization (the rate needs it in
// every pseudo-stage). phi0 needs 2 filled ghost layers.
void estimate_distance(const PatchShape& shape, const RealView2& dx, const Pack5& phi0, int component,
                       const Pack5& distance);

// The pseudo-time rate in the interior cells whose estimated distance D (estimate_distance's)
// is at most band (m); 0 elsewhere. D has phi0's sign. phi needs 3 filled ghost layers. Only
// the patches of `patches` are visited.
void reinitialization_rate(const PatchShape& shape, const RealView2& dx, const Pack5& distance, const Pack5& phi,
                           int component, Real band, const Pack5& dphi, const PatchSet& patches = PatchSet());

// After the iterations: phi = +-band in the cells beyond the band by that estimate, which the
// iterations left at phi0 (itself no distance there).
void hold_far_cells_at_band(const PatchShape& shape, const Pack5& distance, const Pack5& phi, int component, Real band);

}  // namespace pbxshock
