// The one launch wrapper every kernel goes through. A 4D index space (patch, k, j, i) is
// flattened into a RangePolicy and decoded in the lambda: it keeps one code path for 2D and 3D
// and lets Kokkos split the work evenly over all patches (AthenaK's par_for idea).
#pragma once
#include <string>
#include "core/types.hpp"

namespace pbxshock {

struct IndexBox {
  int np = 0;           // number of patches
  int k0 = 0, k1 = 0;   // [k0, k1)
  int j0 = 0, j1 = 0;
  int i0 = 0, i1 = 0;
  KOKKOS_INLINE_FUNCTION long size() const {
    return long(np) * (k1 - k0) * (j1 - j0) * (i1 - i0);
  }
};

template <class Functor>
inline void par_for(const std::string& name, const IndexBox& box, const Functor& f) {
  const int ni = box.i1 - box.i0, nj = box.j1 - box.j0, nk = box.k1 - box.k0;
  if (ni <= 0 || nj <= 0 || nk <= 0 || box.np <= 0) return;
  const long nji = long(nj) * ni, nkji = long(nk) * nji;
  const int i0 = box.i0, j0 = box.j0, k0 = box.k0;
  Kokkos::parallel_for(
      name, Kokkos::RangePolicy<ExecSpace>(0, box.size()), KOKKOS_LAMBDA(const long idx) {
        const int p = int(idx / nkji);
        long r = idx - p * nkji;
        const int k = int(r / nji) + k0;
        r -= (k - k0) * nji;
        const int j = int(r / ni) + j0;
        const int i = int(r - (j - j0) * ni) + i0;
        f(p, k, j, i);
      });
}

// Flat 1D loop, for lists (ghost maps, probes).
template <class Functor>
inline void par_for_1d(const std::string& name, long n, const Functor& f) {
  if (n <= 0) return;
  Kokkos::parallel_for(name, Kokkos::RangePolicy<ExecSpace>(0, n), f);
}

// Reduction over the same flattened 4D space. `Reducer` is a Kokkos reducer type (Min, Max,
// Sum) or a custom reducer; the functor takes (p, k, j, i, value&).
template <class Functor, class Reducer>
inline void par_reduce(const std::string& name, const IndexBox& box, const Functor& f,
                       const Reducer& reducer) {
  const int ni = box.i1 - box.i0, nj = box.j1 - box.j0, nk = box.k1 - box.k0;
  const long nji = long(nj) * ni, nkji = long(nk) * nji;
  const int i0 = box.i0, j0 = box.j0, k0 = box.k0;
  using value_type = typename Reducer::value_type;
  Kokkos::parallel_reduce(
      name, Kokkos::RangePolicy<ExecSpace>(0, box.size()),
      KOKKOS_LAMBDA(const long idx, value_type& v) {
        const int p = int(idx / nkji);
        long r = idx - p * nkji;
        const int k = int(r / nji) + k0;
        r -= (k - k0) * nji;
        const int j = int(r / ni) + j0;
        const int i = int(r - (j - j0) * ni) + i0;
        f(p, k, j, i, v);
      },
      reducer);
}


}  // namespace pbxshock
