// Kernel of the conserved-variable integrals: one pass over the cells summing all five
// variables at once (five separate reductions cost 20 % of a run that writes history every step).
#include "reduce/totals.hpp"

#include "levelset/cell_material.hpp"

namespace pbxshock {

namespace detail {
struct TotalsValue {
  Real v[cons::count];
  KOKKOS_INLINE_FUNCTION TotalsValue() {
    for (int n = 0; n < cons::count; ++n) v[n] = 0;
  }
  KOKKOS_INLINE_FUNCTION TotalsValue& operator+=(const TotalsValue& o) {
    for (int n = 0; n < cons::count; ++n) v[n] += o.v[n];
    return *this;
  }
  // Kokkos 3.4 joins reduction values through volatile references.
  KOKKOS_INLINE_FUNCTION void operator+=(const volatile TotalsValue& o) volatile {
    for (int n = 0; n < cons::count; ++n) v[n] += o.v[n];
  }
};
}  // namespace detail

}  // namespace pbxshock

namespace Kokkos {
template <>
struct reduction_identity<pbxshock::detail::TotalsValue> {
  KOKKOS_FORCEINLINE_FUNCTION static pbxshock::detail::TotalsValue sum() { return pbxshock::detail::TotalsValue(); }
};
}  // namespace Kokkos

namespace pbxshock {

ConservedTotals conserved_totals(const PatchShape& shape, const Pack5& u, const RealView1& cell_volume,
                                 const Pack5& phi, int material) {
  detail::TotalsValue sum;
  const int count = material < 0 ? 0 : int(phi.extent(1));
  par_reduce(
      "conserved_totals", interior_box(int(u.extent(0)), shape),
      KOKKOS_LAMBDA(int p, int k, int j, int i, detail::TotalsValue& s) {
        if (count > 0 && cell_material(phi, count, p, k, j, i) != material) return;
        for (int v = 0; v < cons::count; ++v) s.v[v] += u(p, v, k, j, i) * cell_volume(p);
      },
      Kokkos::Sum<detail::TotalsValue>(sum));
  ConservedTotals t{};
  for (int v = 0; v < cons::count; ++v) t[v] = sum.v[v];
  return t;
}

}  // namespace pbxshock
