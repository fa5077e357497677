// The lower corner of each local patch's interior, (patch, direction), on the device: what
// the initial-condition and levelset-fill kernels place cell centres from.
#pragma once
#include "mesh/mesh.hpp"

namespace pbxshock {

RealView2 patch_corners(const Mesh& mesh);

}  // namespace pbxshock
