// Carries the bond state (gfm/interface_laws.hpp: a bit per material pair and cell, set where
// the pair is not bonded) along with the interfaces it describes. The debonding decisions are
// made at ghost cells, which lie within a few cells of the interface; when the interface
// moves, cells that come near it must inherit the state of the interface point they face.
// So, after each step, every cell within `reach` of a bonded pair's mid-surface
// (levelset/pair_mid_surface.hpp) takes the bit of the cell nearest its closest point on that
// surface, x - psi n, or keeps its own bit if it already has it. Nearest cell rather than
// interpolation: a state that is 0 or 1 stays so, and a debonded stretch never spreads
// along the interface from one step to the next. Debonding is permanent, so a bit is only
// ever set here, never cleared, at the cell it was decided for.
#pragma once
#include "core/patch_shape.hpp"
#include "gfm/interface_laws.hpp"

namespace pbxshock {

// before: the bond state of the step's start with filled halos (a scratch copy; read only);
// the result goes to laws.state, interior cells. phi: (patch, material, k, j, i) with filled
// ghosts; count: the number of materials.
void carry_interface_state(const PatchShape& shape, const RealView2& dx, const Pack5& phi, int count,
                           const InterfaceLaws& laws, Real reach, const Pack5& before);

}  // namespace pbxshock
