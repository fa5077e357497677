// Copies a shape's levelset data (program, polygon vertices, boundary pieces) to the device.
#pragma once
#include "geometry/composite_boundary.hpp"
#include "levelset/fill_signed_distance.hpp"

namespace pbxshock {

DeviceShape to_device(const ShapeLevelset& s);

}  // namespace pbxshock
