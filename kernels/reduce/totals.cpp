// Kernels of the conserved-variable integrals.
#include "reduce/totals.hpp"

namespace pbxshock {

ConservedTotals conserved_totals(const PatchShape& shape, const Pack5& u, const RealView1& cell_volume) {
  ConservedTotals t{};
  for (int v = 0; v < cons::count; ++v) {
    Real sum = 0;
    par_reduce(
        "conserved_totals", interior_box(int(u.extent(0)), shape),
        KOKKOS_LAMBDA(int p, int k, int j, int i, Real& s) { s += u(p, v, k, j, i) * cell_volume(p); },
        Kokkos::Sum<Real>(sum));
    t[v] = sum;
  }
  return t;
}

}  // namespace pbxshock
