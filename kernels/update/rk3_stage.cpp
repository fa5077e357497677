// Kernel of the TVD-RK3 stage combination over all interior cells and variables.
#include "update/rk3_stage.hpp"

namespace pbxshock {

void rk3_combine(const PatchShape& shape, const Rk3Weights& w, Real dt, const Pack5& u0,
                 const Pack5& du, const Pack5& u) {
  const int nv = int(u.extent(1));
  const Real a = w.a, b = w.b;
  par_for("rk3_combine", interior_box(int(u.extent(0)), shape),
          KOKKOS_LAMBDA(int p, int k, int j, int i) {
            for (int v = 0; v < nv; ++v)
              u(p, v, k, j, i) = a * u0(p, v, k, j, i) + b * (u(p, v, k, j, i) + dt * du(p, v, k, j, i));
          });
}

}  // namespace pbxshock
