// Kernels of the levelset velocity.
#include "levelset/levelset_velocity.hpp"

#include "core/variables.hpp"

namespace pbxshock {

void material_velocity(const PatchShape& shape, const Pack5& u, const Pack5& velocity) {
  const int dim = shape.dim;
  par_for("material_velocity", interior_box(int(u.extent(0)), shape), KOKKOS_LAMBDA(int p, int k, int j, int i) {
    const Real inv_rho = 1.0 / u(p, cons::density, k, j, i);
    for (int d = 0; d < dim; ++d) velocity(p, d, k, j, i) = u(p, cons::momentum(d), k, j, i) * inv_rho;
  });
}

Real max_band_speed(const PatchShape& shape, const Pack5& phi, int component, const Pack5& velocity, Real band) {
  const int dim = shape.dim;
  Real speed2 = 0;
  par_reduce(
      "max_band_speed", interior_box(int(phi.extent(0)), shape),
      KOKKOS_LAMBDA(int p, int k, int j, int i, Real& r) {
        if (!(math::fabs(phi(p, component, k, j, i)) <= band)) return;
        Real s2 = 0;
        for (int d = 0; d < dim; ++d) s2 += velocity(p, d, k, j, i) * velocity(p, d, k, j, i);
        r = math::fmax(r, s2);
      },
      Kokkos::Max<Real>(speed2));
  return math::sqrt(speed2);
}

}  // namespace pbxshock
