// Kernel of the per-stage stress constraints over the interior cells.
#include "stress/stress_update.hpp"

#include "core/par_for.hpp"

namespace pbxshock {

namespace {
template <int NB, int NS>
void constrain_density_and_stress(const MaterialModel& m, const IndexBox& box, const Pack5& u) {
  const VarLayout v = m.vars;
  const int n_branches = NB > 0 ? NB : v.n_branches, n_stress = NS > 0 ? NS : v.n_stress;
  par_for("stress_constraints", box, KOKKOS_LAMBDA(int p, int k, int j, int i) {
    Real q[max_flux_variables];
    q[cons::density] = u(p, cons::density, k, j, i);
    for (int b = 0; b < n_branches; ++b)
      for (int c = 0; c < n_stress; ++c) q[v.stress(b, c)] = u(p, v.stress(b, c), k, j, i);
    constrain_cell_stress<NB, NS, false>(m, q);
    for (int b = 0; b < n_branches; ++b)
      for (int c = 0; c < n_stress; ++c) u(p, v.stress(b, c), k, j, i) = q[v.stress(b, c)];
  });
}
}  // namespace

void apply_stress_constraints(const MaterialModel& m, const PatchShape& shape, const Pack5& u,
                              const PatchSet& patches) {
  const VarLayout v = m.vars;
  if (v.n_branches == 0) return;
  const IndexBox box = restrict_to(interior_box(int(u.extent(0)), shape), patches);
  if (m.strength.melt.enabled) {  // the melt switch needs the whole cell state
    par_for("stress_constraints", box, KOKKOS_LAMBDA(int p, int k, int j, int i) {
      Real q[max_flux_variables];
      for (int n = 0; n < v.nvar; ++n) q[n] = u(p, n, k, j, i);
      constrain_cell_stress(m, q);
      for (int b = 0; b < v.n_branches; ++b)
        for (int c = 0; c < v.n_stress; ++c) u(p, v.stress(b, c), k, j, i) = q[v.stress(b, c)];
    });
    return;
  }
  if (m.strength.kind != StrengthKind::elastic_plastic && v.n_stress == 4) {
    // Maxwell branches in plane strain: the constraint only sets each branch's zz to
    // -(xx + yy), so only those are read and written (Estane's 7 branches).
    par_for("stress_constraints", box, KOKKOS_LAMBDA(int p, int k, int j, int i) {
      for (int b = 0; b < v.n_branches; ++b)
        u(p, v.stress(b, stress_zz), k, j, i) = plane_strain_zz(u(p, v.stress(b, 0), k, j, i), u(p, v.stress(b, 1), k, j, i));
    });
    return;
  }
  // Otherwise only the density and the branch stresses are read and written (the kernel was
  // a tenth of the HMX step with the whole state copied in and out: perf/RESULTS.md), and the
  // common layout (one branch, plane strain) has fixed loop counts so the cell loop vectorises.
  if (v.n_branches == 1 && v.n_stress == 4) return constrain_density_and_stress<1, 4>(m, box, u);
  constrain_density_and_stress<0, 0>(m, box, u);
}

}  // namespace pbxshock
