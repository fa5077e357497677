// Kernels of the composite (several-material) output fields, over whole patches and at probe
// cells; each cell reads its own material's value, so no kernel writes what another reads.
#include "output/composite_fields.hpp"

#include <cmath>
#include <limits>

#include "core/par_for.hpp"

namespace pbxshock {

std::vector<OutputField> composite_field_list(const std::vector<std::vector<OutputField>>& per_material,
                                              std::vector<std::vector<int>>& map) {
  std::vector<OutputField> list;
  for (const auto& fields : per_material)
    for (const auto& f : fields) {
      bool known = false;
      for (const auto& g : list) known = known || g.name == f.name;
      if (!known) list.push_back(f);
    }
  map.assign(per_material.size(), std::vector<int>(list.size(), -1));
  for (size_t m = 0; m < per_material.size(); ++m)
    for (size_t c = 0; c < list.size(); ++c)
      for (size_t f = 0; f < per_material[m].size(); ++f)
        if (per_material[m][f].name == list[c].name) map[m][c] = int(f);
  return list;
}

void compose_output_fields(const PatchShape& shape, const Pack5& phi, const MaterialFieldPacks& per_material,
                           const IntView2& map, const Pack5& out, int id_field, bool mask_per_material) {
  const MaterialFieldPacks packs = per_material;  // the lambda's by-value copy of the views
  const int count = packs.count, ncomposite = int(map.extent(1));
  const Real nan = std::numeric_limits<Real>::quiet_NaN();
  par_for("compose_output_fields", interior_box(int(out.extent(0)), shape), KOKKOS_LAMBDA(int p, int k, int j, int i) {
    const int owner = cell_material(phi, count, p, k, j, i);
    out(p, id_field, k, j, i) = owner + 1;
    for (int c = 0; c < ncomposite; ++c) {
      const int f = owner < 0 ? -1 : map(owner, c);
      out(p, c, k, j, i) = f < 0 ? 0.0 : packs.fields[owner](p, f, k, j, i);
    }
    if (!mask_per_material) return;
    for (int m = 0; m < count; ++m) {
      if (m == owner) continue;
      for (int f = 0; f < int(packs.fields[m].extent(1)); ++f) packs.fields[m](p, f, k, j, i) = nan;
    }
  });
}

void compose_sampled_fields(const Pack5& phi, int count, const IntView2& cells, const RealView2* per_material,
                            const IntView2& map, const RealView2& values) {
  // A plain array of views, wrapped so the lambda captures it by value.
  struct Sources { RealView2 v[max_materials]; } src;
  for (int m = 0; m < count; ++m) src.v[m] = per_material[m];
  const int ncomposite = int(map.extent(1));
  const int n = int(cells.extent(0));
  Kokkos::parallel_for("compose_sampled_fields", Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(int c) {
    const int owner = cell_material(phi, count, cells(c, 0), cells(c, 1), cells(c, 2), cells(c, 3));
    for (int f = 0; f < ncomposite; ++f) {
      const int g = owner < 0 ? -1 : map(owner, f);
      values(c, f) = g < 0 ? 0.0 : src.v[owner](c, g);
    }
    if (values.extent(1) > size_t(ncomposite)) values(c, ncomposite) = owner + 1;
  });
}

}  // namespace pbxshock
