// Kernel of the levelset velocity.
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

}  // namespace pbxshock
