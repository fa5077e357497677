// The acoustic interface Riemann problem (kernels/gfm/interface_riemann.hpp) against the
// acoustic transmission and reflection coefficients, 2 Z_b / (Z_a + Z_b) and
// (Z_b - Z_a) / (Z_a + Z_b) (Kolsky, "Stress Waves in Solids", ch. 1; Meyers, "Dynamic
// Behavior of Materials", §3.3), free-surface doubling, the debonding threshold
// Z_a Z_b du / (Z_a + Z_b) of two bars pulled apart, and the symmetry of swapping the sides.
#include <gtest/gtest.h>

#include <cmath>

#include "gfm/interface_riemann.hpp"

using namespace pbxshock;

namespace {
// HMX (rho 1900, c_L = sqrt((K + 4G/3) / rho) with K 16.5 GPa, G 7 GPa) and Estane (rho 1190,
// c0 2350 m/s, no shear stiffness here), by hand (Python): Z_HMX = 1900 sqrt(2.58333e10 /
// 1900) = 7.00595e6, Z_Estane = 1190 * 2350 = 2.7965e6 kg/(m^2 s). The coefficients are
// checked for both orders: transmitted 2 Z_b / (Z_a + Z_b) = 1.429428 into HMX, 0.570572 into Estane.
const double z_hmx = 1900 * std::sqrt((16.5e9 + 4.0 / 3.0 * 7e9) / 1900), z_estane = 1190.0 * 2350.0;
}  // namespace

TEST(InterfaceRiemann, ImpedancesAndCoefficientsByHand) {
  EXPECT_NEAR(z_hmx, 7005949.852327901, 1e-6);
  const InterfaceState into_hmx = acoustic_contact({1e8 / z_estane, -1e8, z_estane}, {0, 0, z_hmx});
  EXPECT_NEAR(into_hmx.sigma_nn / -1e8, 1.4294283486008585, 1e-14);
}

TEST(InterfaceRiemann, TransmissionAndReflectionCoefficients) {
  for (const auto& [za, zb] : {std::pair{z_estane, z_hmx}, std::pair{z_hmx, z_estane}}) {
    // A right-going compressive wave in a of amplitude sigma_i < 0 (u = -sigma / Z_a), b at rest.
    const double sigma_i = -1e8;
    const InterfaceState s = acoustic_contact({-sigma_i / za, sigma_i, za}, {0, 0, zb});
    EXPECT_NEAR(s.sigma_nn / sigma_i, 2 * zb / (za + zb), 1e-14);            // transmitted
    EXPECT_NEAR((s.sigma_nn - sigma_i) / sigma_i, (zb - za) / (za + zb), 1e-14);  // reflected
    EXPECT_NEAR(s.u_n, -s.sigma_nn / zb, 1e-14 * std::fabs(s.u_n));          // b's transmitted wave
  }
  // Equal impedances: no reflection, full transmission.
  const InterfaceState same = acoustic_contact({10, -5e7, z_hmx}, {0, 0, z_hmx});
  EXPECT_NEAR(same.sigma_nn, (-5e7 - z_hmx * 10) / 2, 1e-6);
}

TEST(InterfaceRiemann, FreeSurfaceDoublesTheParticleVelocity) {
  const double up = 250, sigma = -z_hmx * up;  // a compressive wave reaching void
  const InterfaceState s = acoustic_free_surface({up, sigma, z_hmx});
  EXPECT_DOUBLE_EQ(s.sigma_nn, 0.0);
  EXPECT_NEAR(s.u_n / (2 * up), 1.0, 1e-14);
  // The contact formula against a side of vanishing impedance tends to the same state.
  const InterfaceState c = acoustic_contact({up, sigma, z_hmx}, {0, 0, 1e-6});
  EXPECT_NEAR(c.u_n / (2 * up), 1.0, 1e-9);
  EXPECT_NEAR(c.sigma_nn / sigma, 0.0, 1e-9);
}

TEST(InterfaceRiemann, DebondingThresholdOfBarsPulledApart) {
  // Bars at rest relative to each other's centre, pulled apart at du: the interface tension
  // is Z_a Z_b du / (Z_a + Z_b); it separates if and only if that exceeds the strength.
  const double du = 40, tension = z_estane * z_hmx * du / (z_estane + z_hmx);
  const InterfaceState s = acoustic_contact({-du / 2, 0, z_estane}, {du / 2, 0, z_hmx});
  EXPECT_NEAR(s.sigma_nn / tension, 1.0, 1e-14);
  EXPECT_TRUE(debonds(s, 0.0));                   // no cohesion: any tension separates
  EXPECT_TRUE(debonds(s, tension * (1 - 1e-9)));  // just below the tension: separates
  EXPECT_FALSE(debonds(s, tension * (1 + 1e-9))); // just above: holds
  // Pushed together: compression, never separates.
  EXPECT_FALSE(debonds(acoustic_contact({du / 2, 0, z_estane}, {-du / 2, 0, z_hmx}), 0.0));
}

TEST(InterfaceRiemann, SwappingTheSidesFlipsTheNormalVelocity) {
  const InterfaceSide a{37, -2e8, z_estane}, b{-12, 5e7, z_hmx};
  const InterfaceState ab = acoustic_contact(a, b);
  // Seen from b with the normal reversed: velocities change sign, stresses do not.
  const InterfaceState ba = acoustic_contact({-b.u_n, b.sigma_nn, b.impedance}, {-a.u_n, a.sigma_nn, a.impedance});
  EXPECT_NEAR(ba.u_n, -ab.u_n, 1e-12 * std::fabs(ab.u_n));
  EXPECT_NEAR(ba.sigma_nn, ab.sigma_nn, 1e-12 * std::fabs(ab.sigma_nn));
  // Both characteristic relations hold at the star state.
  EXPECT_NEAR(ab.sigma_nn - a.impedance * ab.u_n, a.sigma_nn - a.impedance * a.u_n, 1e-6 * std::fabs(a.sigma_nn));
  EXPECT_NEAR(ab.sigma_nn + b.impedance * ab.u_n, b.sigma_nn + b.impedance * b.u_n, 1e-6 * std::fabs(b.sigma_nn));
}
