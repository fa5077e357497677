// Kernel of contact on closure (contact_closure.hpp).
#include "gfm/contact_closure.hpp"

#include "levelset/pair_mid_surface.hpp"
#include "strength/strength_model.hpp"

namespace pbxshock {

namespace {
struct CellMotion {
  Real u_n, sigma_nn;  // velocity along N and normal stress (tension positive)
  Real stiffness;      // rho c^2 (c_L for a solid)
};

// A pair presses on itself when its normal stresses sum to a compression beyond this fraction
// of the softer side's rho c^2 (about 2 MPa in Estane, 30 MPa in HMX): a free surface's own
// cells, real or ghost, carry stresses of that order as its release passes, and must not
// close a gap that is opening.
constexpr Real pressing_fraction = 1e-3;

KOKKOS_INLINE_FUNCTION CellMotion cell_motion(const FluxModel& fm, const Pack5& u, int p, int k, int j, int i,
                                              const Real* N) {
  Real q[max_flux_variables];
  for (int v = 0; v < fm.vars.nvar; ++v) q[v] = u(p, v, k, j, i);
  const Primitive w = primitive_from_conserved(fm, q);
  CellMotion c{0, -w.p, w.rho * w.c2};
  for (int a = 0; a < 3; ++a) {
    c.u_n += w.u[a] * N[a];
    for (int b = 0; b < 3; ++b) c.sigma_nn += N[a] * w.S[stress_component(a, b)] * N[b];
  }
  return c;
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
        const int pair = material_pair(a, b);
        if (!l.bonded[pair] || pair_unbonded(state, pair)) {
          const Real N[3] = {-ms.n[0], -ms.n[1], -ms.n[2]};
          const CellMotion ca = cell_motion(mats.model[a], mats.u[a], p, k, j, i, N);
          const CellMotion cb = cell_motion(mats.model[b], mats.u[b], p, k, j, i, N);
          const bool approaching = ca.u_n - cb.u_n >= 0;
          const bool pressed = ca.sigma_nn + cb.sigma_nn < -pressing_fraction * math::fmin(ca.stiffness, cb.stiffness);
          if (!approaching && !pressed) continue;
        }
        phi(p, a, k, j, i) = ms.psi;
        phi(p, b, k, j, i) = -ms.psi;
      }
  });
}

}  // namespace pbxshock
