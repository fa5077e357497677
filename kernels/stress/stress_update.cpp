// Kernel of the per-stage stress constraints over the interior cells.
#include "stress/stress_update.hpp"

#include "core/par_for.hpp"

namespace pbxshock {

void apply_stress_constraints(const MaterialModel& m, const PatchShape& shape, const Pack5& u) {
  const VarLayout v = m.vars;
  if (v.n_branches == 0) return;
  par_for("stress_constraints", interior_box(int(u.extent(0)), shape), KOKKOS_LAMBDA(int p, int k, int j, int i) {
    Real q[max_flux_variables];
    for (int n = 0; n < v.nvar; ++n) q[n] = u(p, n, k, j, i);
    constrain_cell_stress(m, q);
    for (int n = cons::count; n < v.nvar; ++n) u(p, n, k, j, i) = q[n];
  });
}

}  // namespace pbxshock
