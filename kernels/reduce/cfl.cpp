// Kernel of the CFL reduction.
#include "reduce/cfl.hpp"

#include "flux/material_flux.hpp"

namespace pbxshock {

namespace {
// NV sizes the per-cell copy of the state: a fluid's 5 variables stay in registers.
template <int NV, EosFamily F>
Real max_rate(const MaterialModel& m, const PatchShape& shape, const Pack5& u, const RealView2& dx) {
  const int dim = shape.dim, nvar = NV == cons::count ? cons::count : m.vars.nvar;
  const FluxModel fm = flux_model(m);
  Real rate = 0;
  if (!(m.conduction || has_viscous_stress(m))) {
    // Two lambdas on purpose: this one captures only the small FluxModel and vectorises. A
    // shared per-cell helper struct for both measured 2x slower (perf/RESULTS.md).
    par_reduce(
        "max_signal_rate", interior_box(int(u.extent(0)), shape),
        KOKKOS_LAMBDA(int p, int k, int j, int i, Real& r) {
          Real q[NV];
          for (int v = 0; v < nvar; ++v) q[v] = u(p, v, k, j, i);
          const Primitive w = primitive_from_conserved<F, NV>(fm, q);
          Real cell = 0;
          const Real c = math::sqrt(w.c2);
          for (int d = 0; d < dim; ++d) cell += (math::fabs(w.u[d]) + c) / dx(p, d);
          const bool ok = admissible(w, q[cons::energy]) && cell < bad_state_rate;
          r = math::fmax(r, ok ? cell : bad_state_rate);
        },
        Kokkos::Max<Real>(rate));
    return rate;
  }
  // With explicit diffusion: the cell's viscosity and conductivity add their rates.
  par_reduce(
      "max_signal_rate", interior_box(int(u.extent(0)), shape),
      KOKKOS_LAMBDA(int p, int k, int j, int i, Real& r) {
        Real q[NV];
        for (int v = 0; v < nvar; ++v) q[v] = u(p, v, k, j, i);
        const Primitive w = primitive_from_conserved<F, NV>(fm, q);
        Real cell = 0, inv_dx2 = 0;
        const Real c = math::sqrt(w.c2);
        for (int d = 0; d < dim; ++d) {
          cell += (math::fabs(w.u[d]) + c) / dx(p, d);
          inv_dx2 += 2.0 / (dx(p, d) * dx(p, d));
        }
        {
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
}  // namespace

Real max_signal_rate(const MaterialModel& m, const PatchShape& shape, const Pack5& u, const RealView2& dx) {
  if (m.vars.nvar == cons::count)
    return is_gas(m.eos.kind) ? max_rate<cons::count, EosFamily::gas>(m, shape, u, dx)
                              : max_rate<cons::count, EosFamily::any>(m, shape, u, dx);
  return max_rate<max_flux_variables, EosFamily::any>(m, shape, u, dx);
}

}  // namespace pbxshock
