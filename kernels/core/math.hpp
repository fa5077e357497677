// Device-safe math functions. Kokkos 3.4 keeps them in Kokkos::Experimental (later versions
// move them to Kokkos::); this header is the one place that knows.
#pragma once
#include <Kokkos_Core.hpp>

namespace pbxshock {
namespace math {
using Kokkos::Experimental::cbrt;
using Kokkos::Experimental::exp;
using Kokkos::Experimental::fabs;
using Kokkos::Experimental::floor;
using Kokkos::Experimental::fmax;
using Kokkos::Experimental::fmin;
using Kokkos::Experimental::log;
using Kokkos::Experimental::pow;
using Kokkos::Experimental::sqrt;
}  // namespace math
}  // namespace pbxshock
