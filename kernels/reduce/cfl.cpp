// Kernel of the CFL reduction.
#include "reduce/cfl.hpp"

#include "core/variables.hpp"
#include "flux/euler_flux.hpp"

namespace pbxshock {

Real max_signal_rate(const EosParams& eos, const PatchShape& shape, const Pack5& u,
                     const RealView2& dx) {
  const int dim = shape.dim;
  Real rate = 0;
  par_reduce(
      "max_signal_rate", interior_box(int(u.extent(0)), shape),
      KOKKOS_LAMBDA(int p, int k, int j, int i, Real& r) {
        Real q[cons::count];
        for (int v = 0; v < cons::count; ++v) q[v] = u(p, v, k, j, i);
        const Primitive w = primitive_from_conserved(eos, q);
        Real cell = 0;
        const Real c = math::sqrt(w.c2);
        for (int d = 0; d < dim; ++d) cell += (math::fabs(w.u[d]) + c) / dx(p, d);
        const bool ok = admissible(w, q[cons::energy]) && cell < bad_state_rate;
        r = math::fmax(r, ok ? cell : bad_state_rate);
      },
      Kokkos::Max<Real>(rate));
  return rate;
}

}  // namespace pbxshock
