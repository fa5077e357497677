// The vectorisable cube root (kernels/core/fast_cbrt.hpp) against the C library's cbrt, which
// is correctly rounded to within 1 ulp (glibc manual, "Errors in Math Functions"): the two must
// agree within 4 ulp over the whole documented domain, and exactly on perfect cubes' roots to
// the same bound.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/fast_cbrt.hpp"

namespace {
double ulps_apart(double a, double b) { return std::fabs(a - b) / (std::nextafter(b, INFINITY) - b); }
}  // namespace

TEST(FastCbrt, WithinFourUlpOverTheDomain) {
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> log_x(std::log(2e-37), std::log(3e38));
  double worst = 0;
  for (int n = 0; n < 200000; ++n) {
    const double x = std::exp(log_x(gen));
    worst = std::max(worst, ulps_apart(pbxshock::math::fast_cbrt(x), std::cbrt(x)));
  }
  EXPECT_LE(worst, 4.0);
}

TEST(FastCbrt, DensityRatiosAndSpecialValues) {
  // The range the Birch-Murnaghan cold curve sees (rho / rho0 from 0.1 to 4), densely.
  double worst = 0;
  for (int n = 0; n <= 100000; ++n) {
    const double r = 0.1 + 3.9 * n / 100000.0;
    worst = std::max(worst, ulps_apart(pbxshock::math::fast_cbrt(r), std::cbrt(r)));
  }
  EXPECT_LE(worst, 4.0);
  EXPECT_NEAR(pbxshock::math::fast_cbrt(8.0), 2.0, 4 * 4.5e-16);
  EXPECT_NEAR(pbxshock::math::fast_cbrt(1.0), 1.0, 4 * 2.3e-16);
  EXPECT_NEAR(pbxshock::math::fast_cbrt(0.125), 0.5, 4 * 1.2e-16);
  EXPECT_EQ(pbxshock::math::fast_cbrt(0.0), 0.0);
  EXPECT_TRUE(std::isnan(pbxshock::math::fast_cbrt(std::nan(""))));
}
