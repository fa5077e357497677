// Output fields of several materials on one mesh (issue 9, item 4). Each cell belongs to one
// material or to void (levelset/cell_material.hpp): the `material` id field holds 1 + that
// material's index, 0 for void. A composite field takes, in each cell, the value of that cell's material
// (0 in void, and 0 where the material has no such field: a fluid's von Mises stress).
#pragma once
#include <string>
#include <vector>

#include "core/patch_shape.hpp"
#include "gfm/ghost_fluid_materials.hpp"
#include "levelset/cell_material.hpp"
#include "output/derived_fields.hpp"

namespace pbxshock {

// Every material's output fields, each in its own pack (patch, field, k, j, i).
struct MaterialFieldPacks {
  int count = 0;
  Pack5 fields[max_materials];
};

// The composite field list: the union of the materials' fields, in order of first appearance.
// map(m, c) is material m's field index of composite field c, or -1.
std::vector<OutputField> composite_field_list(const std::vector<std::vector<OutputField>>& per_material,
                                              std::vector<std::vector<int>>& map);

// Writes composite field c into out(p, c, ...) for every c in map's columns and the material
// id into out(p, id_field, ...), interior cells. With mask_per_material, every material's
// own fields become NaN outside its cells, so a per-material dump shows only its cells.
void compose_output_fields(const PatchShape& shape, const Pack5& phi, const MaterialFieldPacks& per_material,
                           const IntView2& map, const Pack5& out, int id_field, bool mask_per_material);

// The composite values at listed cells (n, 4) = (local patch, k, j, i): values (n, fields),
// from each material's values at the same cells (n, its fields) and map; a column past map's
// last (values wider than map) gets the material id.
void compose_sampled_fields(const Pack5& phi, int count, const IntView2& cells, const RealView2* per_material,
                            const IntView2& map, const RealView2& values);

}  // namespace pbxshock
