// Where the interfaces have debonded, for outputs (issue 9, item 4): a 0/1 field that is 1 at
// cells within 1.5 cells of the mid-surface of a pair that started bonded and has debonded
// there (gfm/interface_laws.hpp), and the number of cells within half a cell of such a
// mid-surface. A band one cell wide holds (length / dx) cells whatever the surface's
// orientation, so that count times dx is the debonded length in 2D (history.csv). Only
// surfaces still within 2 reach of each other count (as far as interface_state_transport
// carries the state): an opening wider than that is void between two free surfaces.
#pragma once
#include "core/patch_shape.hpp"
#include "gfm/interface_laws.hpp"

namespace pbxshock {

// out: component 0 written on interior cells. phi with filled ghosts. Returns this rank's count.
long mark_debonded_cells(const PatchShape& shape, const RealView2& dx, const Pack5& phi, int count,
                         const InterfaceLaws& laws, Real reach, const Pack5& out);

}  // namespace pbxshock
