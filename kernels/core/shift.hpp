// Direction-generic neighbour access into a pack: the value s cells away from (k, j, i) along
// DIR. This is what lets one flux kernel serve x, y and z.
#pragma once
#include "core/types.hpp"

namespace pbxshock {

template <int DIR, class View>
KOKKOS_INLINE_FUNCTION Real shifted(const View& a, int p, int v, int k, int j, int i, int s) {
  if constexpr (DIR == 0) return a(p, v, k, j, i + s);
  else if constexpr (DIR == 1) return a(p, v, k, j + s, i);
  else return a(p, v, k + s, j, i);
}

template <int DIR, class View>
KOKKOS_INLINE_FUNCTION Real shifted4(const View& a, int p, int k, int j, int i, int s) {
  if constexpr (DIR == 0) return a(p, k, j, i + s);
  else if constexpr (DIR == 1) return a(p, k, j + s, i);
  else return a(p, k + s, j, i);
}

}  // namespace pbxshock
