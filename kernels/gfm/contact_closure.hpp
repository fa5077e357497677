// Contact on closure (issue 9, item 3): where two materials' surfaces are apart by less than
// laws.contact_gap, their levelsets are both moved to the mid-surface (phi_a = psi,
// phi_b = -psi; levelset/pair_mid_surface.hpp), which closes the gap, if
//   the pair is bonded there (a bonded interface has no gap; one that opens is the levelsets'
//     own numerical drift, each moving with its own material's velocity), or
//   the surfaces approach ((u_a - u_b) . N >= 0, N from a to b) or press on each other (the
//     sum of both sides' normal stresses is a compression beyond 1e-3 of the softer side's
//     rho c^2): free surfaces that meet again become a contact, and a contact in compression
//     stays one even where velocity noise has them part for a step.
// Surfaces that pull apart are left alone, so a debonded or unbonded pair separates freely.
// The velocities and stresses are those the two packs hold at the cell (real on one side,
// the ghost-fluid state on the other). Gaps wider than contact_gap are physical void, never
// touched; overlaps are the non-penetration step's (levelset/non_penetration.hpp).
#pragma once
#include "core/patch_shape.hpp"
#include "gfm/interface_laws.hpp"

namespace pbxshock {

// before: a copy of phi with filled ghosts (read only); phi: written, interior cells.
// reach: only cells within it of the mid-surface are moved.
void close_contact_gaps(const PatchShape& shape, const RealView2& dx, const GhostFluidMaterials& materials,
                        const InterfaceLaws& laws, Real reach, const Pack5& before, const Pack5& phi);

}  // namespace pbxshock
