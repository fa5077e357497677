// Which local patches a levelset reaches, for the kernels that visit only those
// (core/patch_set.hpp): a material's update (solver/ghost_fluid_solver) and the levelsets'
// reinitialization (solver/levelset_transport).
#pragma once
#include "core/patch_shape.hpp"

namespace pbxshock {

// near(p) = 1 where patch p has an interior cell at phi_m >= -reach, else 0.
void mark_patches_near_material(const PatchShape& shape, const Pack5& phi, int m, Real reach, const IntView1& near);

// near(p) = 1 where some levelset has -outside <= phi <= inside in an interior cell of patch p
// (a ghost band, with room for the interfaces' motion), else 0.
void mark_patches_near_interfaces(const PatchShape& shape, const Pack5& phi, Real outside, Real inside,
                                  const IntView1& near);

// near(p) = 1 where some levelset has |phi| < band in a cell of patch p, ghost layers
// included (their halos must be filled), or changes sign there; else 0. Elsewhere every
// levelset is held at one of +-band throughout, so the reinitialization would leave it as is.
void mark_patches_near_contour(const PatchShape& shape, const Pack5& phi, Real band, const IntView1& near);

}  // namespace pbxshock
