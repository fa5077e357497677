// Levelset transport kernels.
#include "levelset/levelset_advection.hpp"

#include "levelset/hj_eno3.hpp"

namespace pbxshock {

void levelset_advection_rate(const PatchShape& shape, const RealView2& dx, const Pack5& phi, int component,
                             const Pack5& velocity, Real band, const Pack5& dphi) {
  const int dim = shape.dim, m = component;
  par_for("levelset_advection_rate", interior_box(int(phi.extent(0)), shape), KOKKOS_LAMBDA(int p, int k, int j, int i) {
    const Real centre = phi(p, m, k, j, i);
    Real rate = 0;
    if (math::fabs(centre) <= band) {
      for (int d = 0; d < dim; ++d) {
        Real v[7];
        for (int s = 0; s < 7; ++s) {
          const int o = s - 3;
          v[s] = phi(p, m, k + (d == 2 ? o : 0), j + (d == 1 ? o : 0), i + (d == 0 ? o : 0));
        }
        const Real u = velocity(p, d, k, j, i), inv_dx = 1.0 / dx(p, d);
        rate -= u * (u > 0 ? hj_eno3_minus(v, inv_dx) : hj_eno3_plus(v, inv_dx));
      }
    }
    dphi(p, m, k, j, i) = rate;
  });
}

void clamp_outside_band(const PatchShape& shape, const Pack5& phi, int component, Real band) {
  const int m = component;
  par_for("levelset_clamp", interior_box(int(phi.extent(0)), shape), KOKKOS_LAMBDA(int p, int k, int j, int i) {
    const Real v = phi(p, m, k, j, i);
    if (v > band) phi(p, m, k, j, i) = band;
    else if (v < -band) phi(p, m, k, j, i) = -band;
  });
}

}  // namespace pbxshock
