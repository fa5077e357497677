// Kernels of the cell temperatures and the conduction term.
#include "thermal/conduction.hpp"

#include "core/par_for.hpp"

namespace pbxshock {

void compute_temperature(const MaterialModel& m, const PatchShape& shape, const Pack5& u, const Pack4& T,
                         const Pack4& conductivity, const PatchSet& patches) {
  const IndexBox b = grown_box(restrict_to(interior_box(int(u.extent(0)), shape), patches), shape.dim, 1);
  if (!conductivity.data()) {
    par_for("temperature", b, KOKKOS_LAMBDA(int p, int k, int j, int i) { T(p, k, j, i) = pack_cell_temperature(m, u, p, k, j, i); });
    return;
  }
  par_for("temperature", b, KOKKOS_LAMBDA(int p, int k, int j, int i) {
    const CellThermo c = pack_cell_thermo(m.vars, u, p, k, j, i);
    const Real Tc = material_temperature(m, c.rho, c.e, c.Y);
    T(p, k, j, i) = Tc;
    conductivity(p, k, j, i) = mixture_conductivity(m.thermal, c.Y, Tc);
  });
}

void add_conduction(const MaterialModel& m, const PatchShape& shape, const Pack4& T, const Pack4& conductivity,
                    const RealView2& dx, const Pack5& du, const PatchSet& patches, const DiffusiveFaceStore& faces) {
  if (!m.conduction) return;
  const int dim = shape.dim;
  const bool store = faces.on();
  par_for("conduction", restrict_to(interior_box(int(du.extent(0)), shape), patches), KOKKOS_LAMBDA(int p, int k, int j, int i) {
    const Real Tc = T(p, k, j, i);
    const Real kc = conductivity(p, k, j, i);
    Real rate = 0;
    for (int d = 0; d < dim; ++d) {
      const int di = d == 0, dj = d == 1, dk = d == 2;
      const Real Tp = T(p, k + dk, j + dj, i + di), Tm = T(p, k - dk, j - dj, i - di);
      const Real kp = conductivity(p, k + dk, j + dj, i + di), km = conductivity(p, k - dk, j - dj, i - di);
      const Real fp = kp + kc > 0 ? 2 * kp * kc / (kp + kc) : 0.0, fm = km + kc > 0 ? 2 * km * kc / (km + kc) : 0.0;
      const Real h = dx(p, d);
      rate += (fp * (Tp - Tc) - fm * (Tc - Tm)) / (h * h);
      if (store) {  // F = -k dT/dx on the two faces
        faces.add(p, d, 0, cons::energy, k, j, i, -fm * (Tc - Tm) / h);
        faces.add(p, d, 1, cons::energy, k, j, i, -fp * (Tp - Tc) / h);
      }
    }
    du(p, cons::energy, k, j, i) += rate;
  });
}

}  // namespace pbxshock
