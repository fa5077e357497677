// ENO3 point tests. Reference: for cell averages of a polynomial of degree <= 2, every
// 3-cell stencil reproduces the face value exactly (Shu, "Essentially non-oscillatory and
// weighted ENO schemes", NASA/CR-97-206253, §2.1), so ENO3 must be exact whatever it picks.
#include <gtest/gtest.h>

#include <cmath>

#include "recon/eno3.hpp"

using pbxshock::eno3_right_face;

namespace {
// Exact average over [a, b] of q(x) = c0 + c1 x + c2 x^2, from its antiderivative.
double average(double c0, double c1, double c2, double a, double b) {
  auto Q = [&](double x) { return c0 * x + c1 * x * x / 2 + c2 * x * x * x / 3; };
  return (Q(b) - Q(a)) / (b - a);
}
}  // namespace

TEST(Eno3, ExactOnQuadratics) {
  const double h = 0.1;
  for (double c2 : {0.0, 1.0, -3.0})
    for (double c1 : {0.0, 2.0, -1.5}) {
      const double c0 = 0.7;
      double v[5];
      for (int s = -2; s <= 2; ++s) v[s + 2] = average(c0, c1, c2, (s - 0.5) * h, (s + 0.5) * h);
      const double exact = c0 + c1 * (0.5 * h) + c2 * (0.5 * h) * (0.5 * h);
      EXPECT_NEAR(eno3_right_face(v[0], v[1], v[2], v[3], v[4]), exact, 1e-14) << "c1=" << c1 << " c2=" << c2;
    }
}

TEST(Eno3, PicksTheSmoothSideOfAJump) {
  // A step between cells 0 and 1: the stencil {-2,-1,0} avoids the jump, so the face value
  // from the left equals the left state exactly (no overshoot).
  EXPECT_DOUBLE_EQ(eno3_right_face(1, 1, 1, 0, 0), 1.0);
  // A step between cells -1 and 0: the stencil {0,1,2} lies in the right state.
  EXPECT_DOUBLE_EQ(eno3_right_face(1, 1, 0, 0, 0), 0.0);
}

TEST(Eno3, ThirdOrderOnSmoothData) {
  // Error of the face value of cell averages of sin(x) falls by ~2^3 when h halves.
  double err[2];
  for (int r = 0; r < 2; ++r) {
    const double h = 0.2 / (1 << r), x0 = 0.3;
    double v[5];
    for (int s = -2; s <= 2; ++s) {
      const double a = x0 + (s - 0.5) * h, b = a + h;
      v[s + 2] = (std::cos(a) - std::cos(b)) / h;
    }
    err[r] = std::fabs(eno3_right_face(v[0], v[1], v[2], v[3], v[4]) - std::sin(x0 + 0.5 * h));
  }
  EXPECT_GT(std::log2(err[0] / err[1]), 2.7);
}
