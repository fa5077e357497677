// Launcher that fills one component of a levelset pack (patch, material, k, j, i) with a
// shape's exact signed distance at every cell centre, ghost cells included (they are geometry,
// so they need no exchange).
#pragma once
#include "core/patch_shape.hpp"
#include "levelset/signed_distance.hpp"

namespace pbxshock {

// A shape's program and boundary pieces on the device.
struct DeviceShape {
  Kokkos::View<ShapeOp*, Layout, MemSpace> ops;
  RealView1 vx, vy;
  Kokkos::View<BoundaryPiece*, Layout, MemSpace> pieces;
};

void fill_signed_distance(const DeviceShape& s, const PatchShape& shape, const CellCentres& centres, const Pack5& phi,
                          int component);

}  // namespace pbxshock
