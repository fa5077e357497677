// Contact on closure (issue 9, item 3): where two materials' surfaces are apart by less than
// laws.contact_gap, their levelsets are both moved to the mid-surface (phi_a = psi,
// phi_b = -psi; levelset/pair_mid_surface.hpp), which closes the gap, if the pair's law
// (interface_laws.hpp) would hold a contact there: the acoustic contact of the two packs'
// states at the cell (one real, one ghost-fluid), along N from a to b, is
//   bonded:      any contact up to the cohesive strength (a bonded interface has no gap; one
//                that opens is the levelsets' own numerical drift, each moving with its own
//                material's velocity);
//   unilateral:  a contact not in tension, that is surfaces that approach or press on each
//                other: free surfaces that meet again become a contact, and a contact in
//                compression stays one.
// Surfaces that pull apart are left alone, so a debonded or unbonded pair separates freely.
// (A gas at any pressure presses: its free surface would fill the gap at once.) Gaps wider than
// contact_gap are physical void, never touched; overlaps are the non-penetration step's
// (levelset/non_penetration.hpp).
#pragma once
#include "core/patch_shape.hpp"
#include "gfm/interface_laws.hpp"

namespace pbxshock {

// before: a copy of phi with filled ghosts (read only); phi: written, interior cells.
// reach: only cells within it of the mid-surface are moved.
void close_contact_gaps(const PatchShape& shape, const RealView2& dx, const GhostFluidMaterials& materials,
                        const InterfaceLaws& laws, Real reach, const Pack5& before, const Pack5& phi);

}  // namespace pbxshock
