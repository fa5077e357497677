// Kernels of the patch scans (material_patches.hpp): one thread per patch, which stops at its
// first cell that qualifies. A few reads per cell once per step; a team reduction would suit a
// GPU better.
#include "levelset/material_patches.hpp"

namespace pbxshock {

namespace {
template <class Qualifies>
void mark_patches_where(const char* name, const IndexBox& box, const Qualifies& qualifies, const IntView1& near) {
  par_for_1d(name, box.np, KOKKOS_LAMBDA(const long p) {
    int found = 0;
    for (int k = box.k0; k < box.k1 && !found; ++k)
      for (int j = box.j0; j < box.j1 && !found; ++j)
        for (int i = box.i0; i < box.i1; ++i)
          if (qualifies(int(p), k, j, i)) {
            found = 1;
            break;
          }
    near(p) = found;
  });
}
}  // namespace

void mark_patches_near_material(const PatchShape& shape, const Pack5& phi, int m, Real reach, const IntView1& near) {
  mark_patches_where(
      "mark_patches_near_material", interior_box(int(phi.extent(0)), shape),
      KOKKOS_LAMBDA(int p, int k, int j, int i) { return phi(p, m, k, j, i) >= -reach; }, near);
}

void mark_patches_near_interfaces(const PatchShape& shape, const Pack5& phi, Real outside, Real inside,
                                  const IntView1& near) {
  const int count = int(phi.extent(1));
  mark_patches_where(
      "mark_patches_near_interfaces", interior_box(int(phi.extent(0)), shape),
      KOKKOS_LAMBDA(int p, int k, int j, int i) {
        for (int c = 0; c < count; ++c) {
          const Real v = phi(p, c, k, j, i);
          if (v >= -outside && v <= inside) return true;
        }
        return false;
      },
      near);
}

void mark_patches_near_contour(const PatchShape& shape, const Pack5& phi, Real band, const IntView1& near) {
  const int count = int(phi.extent(1));
  const IndexBox all{int(phi.extent(0)), 0, shape.total(2), 0, shape.total(1), 0, shape.total(0), IntView1()};
  mark_patches_where(
      "mark_patches_near_contour", all,
      KOKKOS_LAMBDA(int p, int k, int j, int i) {
        // Inside the band, or a sign change within the patch (a levelset jumping from +band to
        // -band between two cells still has a contour there).
        for (int c = 0; c < count; ++c) {
          const Real v = phi(p, c, k, j, i);
          if (math::fabs(v) < band || v * phi(p, c, 0, 0, 0) <= 0) return true;
        }
        return false;
      },
      near);
}

}  // namespace pbxshock
