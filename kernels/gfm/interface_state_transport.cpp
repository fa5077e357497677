// Kernel of the bond state's transport (interface_state_transport.hpp).
#include "gfm/interface_state_transport.hpp"

#include "gfm/probe_interpolation.hpp"
#include "levelset/pair_mid_surface.hpp"

namespace pbxshock {

void carry_interface_state(const PatchShape& shape, const RealView2& dx, const Pack5& phi, int count,
                           const InterfaceLaws& laws, Real reach, const Pack5& before) {
  const InterfaceLaws l = laws;
  const Pack5 state = laws.state;
  const int dim = shape.dim;
  const int extent[3] = {int(before.extent(4)), int(before.extent(3)), int(before.extent(2))};
  par_for("carry_interface_state", interior_box(int(phi.extent(0)), shape), KOKKOS_LAMBDA(int p, int k, int j, int i) {
    Real s = before(p, 0, k, j, i);
    for (int a = 0; a < count; ++a)
      for (int b = a + 1; b < count; ++b) {
        const int pair = material_pair(a, b);
        if (!l.bonded[pair] || pair_unbonded(s, pair)) continue;
        const MidSurfacePoint ms = mid_surface(phi, a, b, dim, dx, p, k, j, i);
        const Real gap = -(phi(p, a, k, j, i) + phi(p, b, k, j, i));
        if (!ms.oriented || !(math::fabs(ms.psi) <= reach) || !(gap <= 2 * reach)) continue;
        // The multilinear sample of the pair's bit at the closest point.
        const int cell[3] = {i, j, k};
        Real offset[3] = {0, 0, 0}, w[3];
        int base[3], idx[3];
        for (int d = 0; d < dim; ++d) offset[d] = -ms.psi * ms.n[d] / dx(p, d);
        multilinear_stencil(extent, dim, cell, offset, base, w);
        Real debonded = 0;
        for (int c = 0; c < (1 << dim); ++c) {
          const Real weight = stencil_corner(c, dim, base, w, idx);
          if (weight > 0 && pair_unbonded(before(p, 0, idx[2], idx[1], idx[0]), pair)) debonded += weight;
        }
        if (debonded >= 0.5) s = with_pair_unbonded(s, pair);
      }
    state(p, 0, k, j, i) = s;
  });
}

}  // namespace pbxshock
