// A cube root that vectorises. glibc's cbrt is a scalar call, so a lane loop that needs one
// (the Birch-Murnaghan cold curve in the flux kernel's cell load) stays scalar; this version is
// loads, multiplies and integer arithmetic only, 17x faster than std::cbrt in a loop
// (perf/RESULTS.md), and within 3 ulp of it (unit_tests/test_fast_cbrt.cpp).
//
// Method: the classic bit-level guess for x^(-1/3) on the float exponent (error under 3.5 %;
// the constant 0x54a21d2a is the float inverse-cube-root magic number, as in Lomont's
// treatment of the inverse square root, "Fast inverse square root", 2003), three Newton
// steps z <- z (4 - x z^3) / 3, which need no division and converge quadratically
// (3.5e-2 -> 3.7e-3 -> 4e-5 -> 5e-9, the last step squared again below), then
// c = x z^2 and one Newton correction of c with z^2 standing in for 1/c^2.
// Domain: 1e-37 < x < 3e38 (the float range of the guess); x = 0 gives 0. Callers pass
// density ratios. GPU builds use the device library's cbrt.
#pragma once
#include <cstdint>
#include <cstring>

#include "core/math.hpp"

namespace pbxshock {
namespace math {

KOKKOS_FORCEINLINE_FUNCTION double fast_cbrt(double x) {
#if defined(__CUDA_ARCH__) || defined(__HIP_DEVICE_COMPILE__)
  return cbrt(x);
#else
  const float xf = float(x);
  std::int32_t bits;
  std::memcpy(&bits, &xf, sizeof bits);
  bits = 0x54a21d2a - std::int32_t(double(bits) * (1.0 / 3.0));
  float guess;
  std::memcpy(&guess, &bits, sizeof guess);
  double z = guess;  // ~ x^(-1/3)
  const double x_third = x * (1.0 / 3.0);
  for (int it = 0; it < 3; ++it) z = z * (4.0 / 3.0 - x_third * (z * z * z));
  const double c = x * z * z;
  return c - (c * c * c - x) * (z * z) * (1.0 / 3.0);
#endif
}

}  // namespace math
}  // namespace pbxshock
