// The state of one rank: one conserved-variable pack per material and a levelset pack
// (patch, material, k, j, i). This version solves one material that fills the domain; the
// levelset pack is laid out now so that sharp interfaces plug in without a new layout.
#pragma once
#include <vector>

#include "core/patch_shape.hpp"

namespace pbxshock {

struct StatePacks {
  std::vector<Pack5> material;  // conserved variables, one pack per material
  Pack5 levelset;               // signed distance, > 0 inside the material
};

StatePacks allocate_state(int num_patches, int num_materials, int nvar, const PatchShape& shape);

}  // namespace pbxshock
