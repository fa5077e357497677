// Kernel of the debonded-interface field and its length (debonded_interface.hpp).
#include "gfm/debonded_interface.hpp"

#include "levelset/pair_mid_surface.hpp"

namespace pbxshock {

long mark_debonded_cells(const PatchShape& shape, const RealView2& dx, const Pack5& phi, int count,
                         const InterfaceLaws& laws, Real reach, const Pack5& out) {
  const InterfaceLaws l = laws;
  long near_surface = 0;
  par_reduce("mark_debonded_cells", interior_box(int(phi.extent(0)), shape),
             KOKKOS_LAMBDA(int p, int k, int j, int i, long& n) {
               const Real state = l.state(p, 0, k, j, i);
               Real mark = 0;
               bool on_surface = false;
               for (int a = 0; a < count; ++a)
                 for (int b = a + 1; b < count; ++b) {
                   const int pair = material_pair(a, b);
                   if (!l.bonded[pair] || !pair_unbonded(state, pair)) continue;
                   const Real psi = math::fabs(mid_surface_value(phi, a, b, p, k, j, i));
                   // Surfaces apart by more than the bond state is carried over (2 reach) are void
                   // between, not an interface.
                   const Real gap = -(phi(p, a, k, j, i) + phi(p, b, k, j, i));
                   if (!(gap <= 2 * reach)) continue;
                   if (psi <= 1.5 * dx(p, 0)) mark = 1;
                   if (psi <= 0.5 * dx(p, 0)) on_surface = true;
                 }
               out(p, 0, k, j, i) = mark;
               if (on_surface) ++n;
             },
             Kokkos::Sum<long>(near_surface));
  return near_surface;
}

}  // namespace pbxshock
