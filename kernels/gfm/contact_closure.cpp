// Kernel of contact on closure (contact_closure.hpp).
#include "gfm/contact_closure.hpp"

#include "levelset/pair_mid_surface.hpp"
#include "gfm/interface_side.hpp"

namespace pbxshock {

namespace {
// One side at the cell, from its pack's state there, as the acoustic contact takes it.
KOKKOS_INLINE_FUNCTION ProbeSide cell_side(const FluxModel& fm, const Pack5& u, int p, int k, int j, int i,
                                           const Real* N) {
  Real q[max_flux_variables];
  for (int v = 0; v < fm.vars.nvar; ++v) q[v] = u(p, v, k, j, i);
  return probe_side(fm, q, N);
}
}  // namespace

void close_contact_gaps(const PatchShape& shape, const RealView2& dx, const GhostFluidMaterials& materials,
                        const InterfaceLaws& laws, Real reach, const Pack5& before, const Pack5& phi) {
  const GhostFluidMaterials mats = materials;
  const InterfaceLaws l = laws;
  const int dim = shape.dim, count = mats.count;
  if (count < 2) return;
  par_for("close_contact_gaps", interior_box(int(phi.extent(0)), shape), KOKKOS_LAMBDA(int p, int k, int j, int i) {
    const Real state = l.state(p, 0, k, j, i);
    for (int a = 0; a < count; ++a)
      for (int b = a + 1; b < count; ++b) {
        const Real gap = -(before(p, a, k, j, i) + before(p, b, k, j, i));
        if (!(gap > 0 && gap <= l.contact_gap)) continue;
        const MidSurfacePoint ms = mid_surface(before, a, b, dim, dx, p, k, j, i);
        if (!ms.oriented || !(math::fabs(ms.psi) <= reach)) continue;
        // Closed where the pair's law would hold the contact of the two cells' states.
        const Real N[3] = {-ms.n[0], -ms.n[1], -ms.n[2]};
        const ProbeSide sa = cell_side(mats.model[a], mats.u[a], p, k, j, i, N);
        const ProbeSide sb = cell_side(mats.model[b], mats.u[b], p, k, j, i, N);
        if (!(sa.w.rho > 0 && sa.w.c2 > 0 && sb.w.rho > 0 && sb.w.c2 > 0)) continue;
        const InterfaceState contact = acoustic_contact(InterfaceSide{sa.un, sa.sigma_nn, sa.w.rho * math::sqrt(sa.w.c2)},
                                                        InterfaceSide{sb.un, sb.sigma_nn, sb.w.rho * math::sqrt(sb.w.c2)});
        bool debond;
        const Real stiffness = math::fmax(sa.w.rho * sa.w.c2, sb.w.rho * sb.w.c2);
        if (!interface_transmits(l, a, b, state, gap, stiffness, contact, &debond)) continue;
        phi(p, a, k, j, i) = ms.psi;
        phi(p, b, k, j, i) = -ms.psi;
      }
  });
}

}  // namespace pbxshock
