// The reinitialization rate kernel.
#include "levelset/reinitialization.hpp"

#include "levelset/hj_eno3.hpp"

namespace pbxshock {

namespace {
// Russo-Smereka's estimate of the distance to the contour, D = phi0 / |grad phi0|, with
// |grad phi0| per direction the largest of the central and one-sided differences (so that D
// never exceeds the distance by much). D also decides the band: phi0 itself may be far from a
// distance.
KOKKOS_INLINE_FUNCTION Real estimated_distance(const Pack5& phi0, const RealView2& dx, int dim, int p, int m, int k,
                                               int j, int i) {
  const Real c0 = phi0(p, m, k, j, i);
  Real grad0_sq = 0;
  for (int d = 0; d < dim; ++d) {
    const int di = d == 0, dj = d == 1, dk = d == 2;
    const Real lo0 = phi0(p, m, k - dk, j - dj, i - di), hi0 = phi0(p, m, k + dk, j + dj, i + di);
    const Real g = math::fmax(math::fmax(0.5 * math::fabs(hi0 - lo0), math::fabs(hi0 - c0)),
                              math::fmax(math::fabs(c0 - lo0), 1e-300)) / dx(p, d);
    grad0_sq += g * g;
  }
  return c0 / math::sqrt(grad0_sq);
}
}  // namespace

void estimate_distance(const PatchShape& shape, const RealView2& dx, const Pack5& phi0, int component,
                       const Pack5& distance) {
  const int dim = shape.dim, m = component;
  par_for("levelset_distance_estimate", grown_box(interior_box(int(phi0.extent(0)), shape), dim, 1),
          KOKKOS_LAMBDA(int p, int k, int j, int i) { distance(p, m, k, j, i) = estimated_distance(phi0, dx, dim, p, m, k, j, i); });
}

void reinitialization_rate(const PatchShape& shape, const RealView2& dx, const Pack5& distance, const Pack5& phi,
                           int component, Real band, const Pack5& dphi, const PatchSet& patches) {
  const int dim = shape.dim, m = component;
  par_for("levelset_reinitialization_rate", restrict_to(interior_box(int(phi.extent(0)), shape), patches), KOKKOS_LAMBDA(int p, int k, int j, int i) {
    const Real distance0 = distance(p, m, k, j, i);
    Real rate = 0;
    if (math::fabs(distance0) <= band) {
      // D has phi0's sign (|grad phi0| > 0), so the contour lies between two cells exactly
      // where D changes sign.
      Real h = dx(p, 0);
      bool beside_contour = false;
      for (int d = 0; d < dim; ++d) {
        const int di = d == 0, dj = d == 1, dk = d == 2;
        beside_contour = beside_contour || distance(p, m, k - dk, j - dj, i - di) * distance0 <= 0 ||
                         distance(p, m, k + dk, j + dj, i + di) * distance0 <= 0;
        h = math::fmin(h, dx(p, d));
      }
      const Real s = distance0 > 0 ? 1.0 : (distance0 < 0 ? -1.0 : 0.0);
      const Real c = phi(p, m, k, j, i);
      if (beside_contour) {
        rate = -(s * math::fabs(c) - distance0) / h;
      } else {
        Real grad_sq = 0;
        for (int d = 0; d < dim; ++d) {
          const int di = d == 0, dj = d == 1, dk = d == 2;
          Real v[7];
          for (int o = 0; o < 7; ++o) v[o] = phi(p, m, k + dk * (o - 3), j + dj * (o - 3), i + di * (o - 3));
          const Real inv_dx = 1.0 / dx(p, d);
          const Real a = hj_eno3_minus(v, inv_dx), b = hj_eno3_plus(v, inv_dx);
          // Godunov's Hamiltonian for |grad phi|, upwind away from the contour.
          const Real ap = math::fmax(a, 0.0), am = math::fmin(a, 0.0), bp = math::fmax(b, 0.0), bm = math::fmin(b, 0.0);
          grad_sq += s > 0 ? math::fmax(ap * ap, bm * bm) : math::fmax(am * am, bp * bp);
        }
        rate = s * (1.0 - math::sqrt(grad_sq));
      }
    }
    dphi(p, m, k, j, i) = rate;
  });
}

void hold_far_cells_at_band(const PatchShape& shape, const Pack5& distance, const Pack5& phi, int component, Real band) {
  const int m = component;
  par_for("levelset_hold_far_cells", interior_box(int(phi.extent(0)), shape), KOKKOS_LAMBDA(int p, int k, int j, int i) {
    const Real distance0 = distance(p, m, k, j, i);
    if (math::fabs(distance0) > band) phi(p, m, k, j, i) = distance0 > 0 ? band : -band;
  });
}

}  // namespace pbxshock
