// Kernel that evaluates the initial condition at every interior cell centre.
#include "ic/set_initial_state.hpp"

#include "core/par_for.hpp"
#include "core/variables.hpp"

namespace pbxshock {

void set_initial_state(const InitialCondition& ic, const MaterialModel& m, const PatchShape& shape,
                       const CellCentres& centres, const Pack5& u) {
  const VarLayout v = m.vars;
  const int ng0 = shape.ng[0], ng1 = shape.ng[1], ng2 = shape.ng[2];
  par_for("set_initial_state", interior_box(int(u.extent(0)), shape), KOKKOS_LAMBDA(int p, int k, int j, int i) {
    const int idx[3] = {i - ng0, j - ng1, k - ng2};
    Real x[3];
    for (int d = 0; d < 3; ++d) x[d] = centres.at(p, d, idx[d]);
    Real q[max_flux_variables];
    initial_conserved(m, initial_state(ic, x), q);
    for (int n = 0; n < v.nvar; ++n) u(p, n, k, j, i) = q[n];
  });
}

}  // namespace pbxshock
