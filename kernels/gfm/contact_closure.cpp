// Kernel of contact on closure (contact_closure.hpp).
#include "gfm/contact_closure.hpp"

#include "levelset/pair_mid_surface.hpp"
#include "strength/strength_model.hpp"

namespace pbxshock {

namespace {
// One side at the cell: its velocity along N, normal stress (tension positive) and impedance.
KOKKOS_INLINE_FUNCTION InterfaceSide cell_side(const FluxModel& fm, const Pack5& u, int p, int k, int j, int i,
                                               const Real* N, Real* stiffness) {
  Real q[max_flux_variables];
  for (int v = 0; v < fm.vars.nvar; ++v) q[v] = u(p, v, k, j, i);
  const Primitive w = primitive_from_conserved(fm, q);
  InterfaceSide side{0, -w.p, w.rho * math::sqrt(w.c2)};
  for (int a = 0; a < 3; ++a) {
    side.u_n += w.u[a] * N[a];
    for (int b = 0; b < 3; ++b) side.sigma_nn += N[a] * w.S[stress_component(a, b)] * N[b];
  }
  *stiffness = w.rho * w.c2;
  return side;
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
        Real stiff_a, stiff_b;
        const InterfaceSide sa = cell_side(mats.model[a], mats.u[a], p, k, j, i, N, &stiff_a);
        const InterfaceSide sb = cell_side(mats.model[b], mats.u[b], p, k, j, i, N, &stiff_b);
        if (!(sa.impedance > 0 && sb.impedance > 0)) continue;
        bool debond;
        if (!interface_transmits(l, a, b, state, gap, math::fmax(stiff_a, stiff_b), acoustic_contact(sa, sb), &debond))
          continue;
        phi(p, a, k, j, i) = ms.psi;
        phi(p, b, k, j, i) = -ms.psi;
      }
  });
}

}  // namespace pbxshock
