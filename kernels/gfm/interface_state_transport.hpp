// Carries the bond state (gfm/interface_laws.hpp: a bit per material pair and cell, set where
// the pair is not bonded) along with the interfaces it describes. The debonding decisions are
// made at ghost cells, which lie within a few cells of the interface; when the interface
// moves, cells that come near it must inherit the state of the interface point they face.
// So, after each step, every cell within `reach` of a bonded pair's mid-surface
// (levelset/pair_mid_surface.hpp) takes the bit of its closest point on that surface,
// x - psi n: set where the multilinear sample of the neighbouring cells' bits there is at
// least 1/2. A cell keeps a bit it has (debonding is permanent where it was decided).
// Known limit (InterfaceKernels.BondStateMovesWithTheInterfaceAndCreepsOnlyAtTiltedEnds): along
// the grid a debonded stretch keeps its cells exactly; on a surface tilted across the cells it
// grows at its ends, by about one cell per 4 cells the surface moves along its normal
// (sampling the nearest cell instead grew it by 4 cells per 4). A Lagrangian marker would not.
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
