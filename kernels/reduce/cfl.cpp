// Kernel of the CFL reduction.
#include "reduce/cfl.hpp"

#include "flux/material_flux.hpp"

namespace pbxshock {

Real max_signal_rate(const MaterialModel& m, const PatchShape& shape, const Pack5& u, const RealView2& dx) {
  const int dim = shape.dim, nvar = m.vars.nvar;
  const bool diffusive = m.conduction || has_viscous_stress(m);
  Real rate = 0;
  par_reduce(
      "max_signal_rate", interior_box(int(u.extent(0)), shape),
      KOKKOS_LAMBDA(int p, int k, int j, int i, Real& r) {
        Real q[max_flux_variables];
        for (int v = 0; v < nvar; ++v) q[v] = u(p, v, k, j, i);
        const Primitive w = primitive_from_conserved(m, q);
        Real cell = 0, inv_dx2 = 0;
        const Real c = math::sqrt(w.c2);
        for (int d = 0; d < dim; ++d) {
          cell += (math::fabs(w.u[d]) + c) / dx(p, d);
          inv_dx2 += 2.0 / (dx(p, d) * dx(p, d));
        }
        if (diffusive) {
          Real Y[tarver_species];
          cell_mass_fractions(m.vars, q, Y);
          const Real T = material_temperature(m, w.rho, w.e, Y);
          Real nu = 4.0 / 3.0 * cell_viscosity(m, T, w.p) / w.rho;
          if (m.conduction) {
            const Real kappa = mixture_conductivity(m.thermal, Y, T) / (w.rho * mixture_heat_capacity(m.thermal, Y, T));
            nu = kappa > nu ? kappa : nu;
          }
          cell += nu * inv_dx2;
        }
        const bool ok = admissible(w, q[cons::energy]) && cell < bad_state_rate;
        r = math::fmax(r, ok ? cell : bad_state_rate);
      },
      Kokkos::Max<Real>(rate));
  return rate;
}

}  // namespace pbxshock
