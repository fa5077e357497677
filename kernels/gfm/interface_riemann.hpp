// The interface Riemann problem of the ghost-fluid method in its acoustic form (DESIGN.md,
// "Several materials"), along the interface normal n from material a to material b, with
// the normal stress sigma_nn positive in tension and the impedances Z = rho c_L (c_L^2 =
// (K + 4G/3) / rho for a solid). From linear acoustics, the characteristics reaching the
// interface carry sigma - Z_a u from a and sigma + Z_b u from b, so
//   u*     = (Z_a u_a + Z_b u_b + sigma_b - sigma_a) / (Z_a + Z_b),
//   sigma* = (Z_b sigma_a + Z_a sigma_b + Z_a Z_b (u_b - u_a)) / (Z_a + Z_b);
// against void sigma* = 0 and u* = u_a - sigma_a / Z_a (a compressive wave doubles its
// particle velocity at a free surface). Frictionless contact: these normal values are
// continuous; the shear traction is zero and the tangential velocity may jump, which the
// ghost states carry, not this function. A bonded interface separates where sigma* exceeds
// its cohesive strength. Used by the ghost-fluid extension (gfm/ghost_fluid_extension.hpp)
// wherever a solid is on either side, and against void; debonds by the interface laws
// (gfm/interface_laws.hpp).
#pragma once
#include "core/types.hpp"

namespace pbxshock {

// One side's state at its probe point: normal velocity (along n, from a to b), normal stress
// (tension positive) and impedance rho c_L.
struct InterfaceSide {
  Real u_n = 0, sigma_nn = 0, impedance = 0;
};

struct InterfaceState {
  Real u_n = 0, sigma_nn = 0;
};

KOKKOS_INLINE_FUNCTION InterfaceState acoustic_contact(const InterfaceSide& a, const InterfaceSide& b) {
  const Real za = a.impedance, zb = b.impedance, inv = 1.0 / (za + zb);
  InterfaceState s;
  s.u_n = (za * a.u_n + zb * b.u_n + b.sigma_nn - a.sigma_nn) * inv;
  s.sigma_nn = (zb * a.sigma_nn + za * b.sigma_nn + za * zb * (b.u_n - a.u_n)) * inv;
  return s;
}

KOKKOS_INLINE_FUNCTION InterfaceState acoustic_free_surface(const InterfaceSide& a) {
  InterfaceState s;
  s.u_n = a.u_n - a.sigma_nn / a.impedance;
  s.sigma_nn = 0;
  return s;
}

// Whether a bonded interface point with contact state s separates: tension beyond the
// cohesive strength (0 by default: any tension separates).
KOKKOS_INLINE_FUNCTION bool debonds(const InterfaceState& s, Real cohesive_strength) {
  return s.sigma_nn > cohesive_strength;
}

}  // namespace pbxshock
