// Kernel of the CFL reduction.
#include "reduce/cfl.hpp"

#include "flux/material_flux.hpp"

namespace pbxshock {

namespace {
// A cell's rate as it counts for the time step: 0 outside the material's cells, and for a
// ghost-band cell outside the EOS's domain; bad_state_rate for a real cell outside it.
template <bool MASKED>
KOKKOS_FORCEINLINE_FUNCTION Real counted_rate(Real cell, bool ok, const Pack5& phi, int c, Real depth, int p, int k,
                                              int j, int i) {
  if constexpr (MASKED) {
    const Real level = phi(p, c, k, j, i);
    if (!(level >= -depth)) return 0;
    if (!ok) return level >= 0 ? bad_state_rate : 0;
  }
  return ok ? cell : bad_state_rate;
}

// Whether a cell does not count at all (deeper outside the material than its ghost band):
// counted_rate would give it 0, so its state is not even read.
template <bool MASKED>
KOKKOS_FORCEINLINE_FUNCTION bool skipped(const Pack5& phi, int c, Real depth, int p, int k, int j, int i) {
  if constexpr (MASKED) return !(phi(p, c, k, j, i) >= -depth);
  return false;
}

// NV sizes the per-cell copy of the state: a fluid's 5 variables stay in registers. MASKED:
// only one material's cells count (MaterialCells); false compiles the single-material kernel
// without the levelset load.
template <int NV, EosFamily F, bool MASKED>
Real max_rate(const MaterialModel& m, const PatchShape& shape, const Pack5& u, const RealView2& dx,
              const MaterialCells& cells) {
  const int dim = shape.dim, nvar = NV == cons::count ? cons::count : m.vars.nvar;
  const FluxModel fm = flux_model(m);
  const Pack5 phi = cells.phi;
  const int comp = cells.component;
  const Real depth = cells.ghost_depth;
  const IndexBox box = restrict_to(interior_box(int(u.extent(0)), shape), cells.patches);
  Real rate = 0;
  if (!(m.conduction || has_viscous_stress(m))) {
    // Two lambdas on purpose: this one captures only the small FluxModel and vectorises. A
    // shared per-cell helper struct for both measured 2x slower (perf/RESULTS.md).
    par_reduce(
        "max_signal_rate", box,
        KOKKOS_LAMBDA(int p, int k, int j, int i, Real& r) {
          if (skipped<MASKED>(phi, comp, depth, p, k, j, i)) return;
          Real q[NV];
          for (int v = 0; v < nvar; ++v) q[v] = u(p, v, k, j, i);
          const Primitive w = primitive_from_conserved<F, NV>(fm, q);
          Real cell = 0;
          const Real c = math::sqrt(w.c2);
          for (int d = 0; d < dim; ++d) cell += (math::fabs(w.u[d]) + c) / dx(p, d);
          const bool ok = admissible(w, q[cons::energy]) && cell < bad_state_rate;
          r = math::fmax(r, counted_rate<MASKED>(cell, ok, phi, comp, depth, p, k, j, i));
        },
        Kokkos::Max<Real>(rate));
    return rate;
  }
  // With explicit diffusion: the cell's viscosity and conductivity add their rates.
  par_reduce(
      "max_signal_rate", box,
      KOKKOS_LAMBDA(int p, int k, int j, int i, Real& r) {
        if (skipped<MASKED>(phi, comp, depth, p, k, j, i)) return;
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
        r = math::fmax(r, counted_rate<MASKED>(cell, ok, phi, comp, depth, p, k, j, i));
      },
      Kokkos::Max<Real>(rate));
  return rate;
}
}  // namespace

Real max_signal_rate(const MaterialModel& m, const PatchShape& shape, const Pack5& u, const RealView2& dx,
                     const MaterialCells& cells) {
  if (cells.component >= 0) return max_rate<max_flux_variables, EosFamily::any, true>(m, shape, u, dx, cells);
  if (m.vars.nvar == cons::count)
    return is_gas(m.eos.kind) ? max_rate<cons::count, EosFamily::gas, false>(m, shape, u, dx, cells)
                              : max_rate<cons::count, EosFamily::any, false>(m, shape, u, dx, cells);
  return max_rate<max_flux_variables, EosFamily::any, false>(m, shape, u, dx, cells);
}

}  // namespace pbxshock
