// Refinement scores: one pass over the interior, a per-patch maximum by atomics.
#include "amr/refinement_indicator.hpp"

#include "core/math.hpp"

namespace pbxshock {

RealView1 refinement_scores(const PatchShape& s, const Pack5& state, const Pack5& fields, const RefinementCriteria& c) {
  return refinement_scores_and_hot_cells(s, state, fields, c).score;
}

RefinementScores refinement_scores_and_hot_cells(const PatchShape& s, const Pack5& state, const Pack5& fields,
                                                 const RefinementCriteria& c) {
  const int np = int(fields.extent(0));
  RealView1 scores("refinement_scores", np);  // zero-initialized
  IntView2 hot("refinement_hot_cells", np, 6);
  const int none = 1 << 30;  // no hot cell yet: lower bounds at +none, upper at -1
  par_for_1d("refinement_hot_cells_init", long(np) * 6, KOKKOS_LAMBDA(long n) {
    hot(int(n / 6), int(n % 6)) = n % 2 == 0 ? none : -1;
  });
  const int begin[3] = {s.begin(0), s.begin(1), s.begin(2)};
  const int b0 = begin[0], b1 = begin[1], b2 = begin[2];
  const int dim = s.dim;
  const int end[3] = {s.end(0), s.end(1), s.end(2)};
  const int end0 = end[0], end1 = end[1], end2 = end[2];
  const RefinementCriteria crit = c;
  const Pack5 phi = c.levelsets;
  const int nphi = c.interface_band > 0 && phi.data() ? int(phi.extent(1)) : 0;
  const Real band = c.interface_band;
  par_for("refinement_scores", interior_box(np, s), KOKKOS_LAMBDA(int p, int k, int j, int i) {
    Real score = 0;
    if (crit.temperature_field >= 0)
      score = (fields(p, crit.temperature_field, k, j, i) - crit.temperature_reference) /
              (crit.temperature - crit.temperature_reference);
    for (int m = 0; m < nphi; ++m)
      if (math::fabs(phi(p, m, k, j, i)) < band) score = math::fmax(score, Real(2));
    for (int d = 0; d < dim; ++d) {
      const int i1 = i + (d == 0), j1 = j + (d == 1), k1 = k + (d == 2);
      if (crit.density_var >= 0) {
        // Both neighbours along d: the lower one only matters at the patch's low face (inside,
        // the cell below has compared with this one already), but reading it is cheaper than a test.
        const int i0 = i - (d == 0), j0 = j - (d == 1), k0 = k - (d == 2);
        const Real a = state(p, crit.density_var, k, j, i);
        const Real below = state(p, crit.density_var, k0, j0, i0), above = state(p, crit.density_var, k1, j1, i1);
        score = math::fmax(score, math::fabs(a - below) / math::fmin(a, below) / crit.density_jump);
        score = math::fmax(score, math::fabs(a - above) / math::fmin(a, above) / crit.density_jump);
      }
      if (i1 >= end0 || j1 >= end1 || k1 >= end2) continue;  // the pressure pair would leave the interior
      if (crit.pressure_field >= 0) {
        const Real jump = math::fabs(fields(p, crit.pressure_field, k, j, i) - fields(p, crit.pressure_field, k1, j1, i1));
        score = math::fmax(score, jump / crit.pressure_jump);
      }
    }
    // Most cells of a patch score below its maximum: reading first spares their atomics.
    if (score > scores(p)) Kokkos::atomic_fetch_max(&scores(p), score);
    if (score > 1) {
      const int at[3] = {i - b0, j - b1, k - b2};
      for (int d = 0; d < 3; ++d) {
        if (at[d] < hot(p, 2 * d)) Kokkos::atomic_fetch_min(&hot(p, 2 * d), at[d]);
        if (at[d] > hot(p, 2 * d + 1)) Kokkos::atomic_fetch_max(&hot(p, 2 * d + 1), at[d]);
      }
    }
  });
  return RefinementScores{scores, hot};
}

}  // namespace pbxshock
