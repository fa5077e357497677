// The cell centres of a mesh's local patches on the device (core/cell_centres.hpp): what the
// initial-condition and levelset-fill kernels evaluate their shapes and states at.
#pragma once
#include "core/cell_centres.hpp"
#include "mesh/mesh.hpp"

namespace pbxshock {

CellCentres cell_centres_of(const Mesh& mesh);

}  // namespace pbxshock
