// Eigenvectors of the hydrodynamic flux Jacobian for a general (Mie-Grueneisen) EOS, for
// characteristic-wise reconstruction (Harten, Engquist, Osher & Chakravarthy, JCP 71 (1987)
// §6; Shu, NASA/CR-97-206253 §4.2). Only the five hydrodynamic variables rho, rho u, E are
// projected; branch stresses stay component-wise (issue 11), and the species fluxes follow
// the mass flux (flux/species_flux.hpp).
//
// For p = p(rho, rho e) with Grueneisen Gamma = (1/rho) dp/de|rho and bulk sound speed c, the
// Jacobian dF_n/dU along the unit normal n has eigenvalues u_n - c, u_n (three times), u_n + c.
// With H = (E + p)/rho, |u|^2 and b1 = Gamma / c^2:
//   right: r-  = (1, u - c n, H - u_n c)         left: l-  = 1/2 (b2 + u_n/c, -b1 u - n/c, b1)
//          r+  = (1, u + c n, H + u_n c)               l+  = 1/2 (b2 - u_n/c, -b1 u + n/c, b1)
//          r_s = (Gamma, Gamma u, Gamma H - c^2)       l_s = ((H - |u|^2)/c^2, u/c^2, -1/c^2)
//          r_t = (0, t, u.t)                           l_t = (-u.t, t, 0)     (t: tangents)
// with b2 = 1 - b1 (H - |u|^2). The entropy pair is the textbook one scaled by Gamma and
// 1/Gamma (Toro §3.2 writes it for the ideal gas), so that it stays regular as Gamma -> 0,
// where p stops depending on e. The derivation uses only c^2 = (dp/drho)|rho e + Gamma h,
// h = e + p/rho, which holds for any EOS; unit_tests/test_characteristic.cpp checks
// R L = I and R diag(lambda) L = dF/dU against a finite-difference Jacobian.
#pragma once
#include "core/types.hpp"
#include "core/variables.hpp"

namespace pbxshock {

constexpr int hydro_fields = cons::count;

// Rows of L are the left eigenvectors (characteristic field k = L[k] . U), columns of R the
// right ones, ordered u_n - c, entropy, tangent 1, tangent 2, u_n + c.
struct HydroEigenvectors {
  Real L[hydro_fields][hydro_fields];
  Real R[hydro_fields][hydro_fields];
};

// The eigenvectors along DIR at the state (rho, u, H, c^2, Gamma). Returns false, with the
// identity in L and R (component-wise reconstruction), where the state has no real sound
// speed: the face then falls back to the component-wise scheme instead of dividing by zero.
// Branch-free (the fallback is a select at the end), so a lane loop around it vectorises.
template <int DIR>
KOKKOS_FORCEINLINE_FUNCTION bool hydro_eigenvectors(const Real u[3], Real H, Real c2, Real gamma, HydroEigenvectors& e) {
  // c2 - c2 != 0 catches NaN and infinity as in flux/material_flux.hpp's admissible().
  const bool ok = (c2 > 0) & (c2 - c2 == 0) & (H - H == 0) & (gamma - gamma == 0);
  const Real safe_c2 = ok ? c2 : 1.0, safe_H = ok ? H : 0.0, safe_gamma = ok ? gamma : 0.0;
  constexpr int t1 = DIR == 0 ? 1 : 0, t2 = DIR == 2 ? 1 : 2;  // the two tangential directions
  const Real c = math::sqrt(safe_c2), inv_c = 1.0 / c, inv_c2 = 1.0 / safe_c2;
  const Real un = u[DIR], u2 = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
  const Real b1 = safe_gamma * inv_c2, b2 = 1.0 - b1 * (safe_H - u2);
  constexpr int minus = 0, entropy = 1, tan1 = 2, tan2 = 3, plus = 4;
  for (int a = 0; a < hydro_fields; ++a)
    for (int b = 0; b < hydro_fields; ++b) e.L[a][b] = e.R[a][b] = 0;
  // Columns of R: acoustic (minus, plus), entropy, shear (tan1, tan2).
  e.R[cons::density][minus] = e.R[cons::density][plus] = 1.0;
  e.R[cons::density][entropy] = safe_gamma;
  for (int d = 0; d < 3; ++d) {
    const Real n = d == DIR ? 1.0 : 0.0;
    e.R[cons::momentum(d)][minus] = u[d] - c * n;
    e.R[cons::momentum(d)][plus] = u[d] + c * n;
    e.R[cons::momentum(d)][entropy] = safe_gamma * u[d];
  }
  e.R[cons::momentum(t1)][tan1] = 1.0;
  e.R[cons::momentum(t2)][tan2] = 1.0;
  e.R[cons::energy][minus] = safe_H - un * c;
  e.R[cons::energy][plus] = safe_H + un * c;
  e.R[cons::energy][entropy] = safe_gamma * safe_H - safe_c2;
  e.R[cons::energy][tan1] = u[t1];
  e.R[cons::energy][tan2] = u[t2];
  // Rows of L.
  e.L[minus][cons::density] = 0.5 * (b2 + un * inv_c);
  e.L[plus][cons::density] = 0.5 * (b2 - un * inv_c);
  e.L[entropy][cons::density] = (safe_H - u2) * inv_c2;
  for (int d = 0; d < 3; ++d) {
    const Real n = d == DIR ? 1.0 : 0.0;
    e.L[minus][cons::momentum(d)] = 0.5 * (-b1 * u[d] - n * inv_c);
    e.L[plus][cons::momentum(d)] = 0.5 * (-b1 * u[d] + n * inv_c);
    e.L[entropy][cons::momentum(d)] = u[d] * inv_c2;
  }
  e.L[minus][cons::energy] = e.L[plus][cons::energy] = 0.5 * b1;
  e.L[entropy][cons::energy] = -inv_c2;
  e.L[tan1][cons::density] = -u[t1];
  e.L[tan1][cons::momentum(t1)] = 1.0;
  e.L[tan2][cons::density] = -u[t2];
  e.L[tan2][cons::momentum(t2)] = 1.0;
  for (int a = 0; a < hydro_fields; ++a)
    for (int b = 0; b < hydro_fields; ++b) {
      const Real identity = a == b ? 1.0 : 0.0;
      e.L[a][b] = ok ? e.L[a][b] : identity;
      e.R[a][b] = ok ? e.R[a][b] : identity;
    }
  return ok;
}

}  // namespace pbxshock
