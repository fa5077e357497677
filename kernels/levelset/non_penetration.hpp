// Non-penetration of several materials' levelsets (issue 9, item 2): where two or more are
// positive, the largest wins and each other positive one is clipped to minus the winner's
// value, so the cell belongs to one material and the loser's contour moves to the winner's.
// Gaps (every levelset negative) are void and are left alone: this step never closes them.
// Reinitialization afterwards restores the clipped levelsets to signed distances.
#pragma once
#include "core/patch_shape.hpp"

namespace pbxshock {

// phi: (patch, material, k, j, i); interior cells of every component.
void clip_overlapping_levelsets(const PatchShape& shape, const Pack5& phi);

// The initial regions' priority (the material listed first keeps an overlap): every component
// becomes its region less every earlier one's, phi_c = min(phi_c, -phi_e) for e < c (the
// levelset of a difference; exact at the contour away from corners, and reinitialized after).
void subtract_earlier_levelsets(const PatchShape& shape, const Pack5& phi);

}  // namespace pbxshock
