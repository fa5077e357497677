// One face flux of the ENO3 local Lax-Friedrichs scheme (Shu & Osher, JCP 83 (1989) §2):
// f_{n-1/2} = ENO3+(f + alpha q) + ENO3-(f - alpha q), from the six cells n-3..n+2 of one
// variable, whether that variable is a conserved component or a characteristic field (then q
// and f are projected by the left eigenvectors, recon/characteristic.hpp).
#pragma once
#include "recon/eno3.hpp"

namespace pbxshock {

// dq[s], df[s] (s = 1..5): differences of q and f between window cells s-1 and s (cell n-3+s);
// q2, f2 and q3, f3: cells n-1 and n, the centres of the two upwind reconstructions.
KOKKOS_FORCEINLINE_FUNCTION Real llf_eno3_face(Real q2, Real f2, Real q3, Real f3, const Real dq[6], const Real df[6],
                                               Real alpha, Real bias) {
  // Differences of the split fluxes f +- alpha q between cells s-1 and s.
  Real d_plus[6], d_minus[6];
  for (int s = 1; s < 6; ++s) {
    const Real t = alpha * dq[s];
    d_plus[s] = df[s] + t;
    d_minus[s] = df[s] - t;
  }
  // f+ from cells n-3..n+1 (centred on n-1); f- from n+2..n-2 (centred on n, mirrored, so its
  // differences change sign). The split fluxes' factor 1/2 is applied once.
  const Real plus_centre = f2 + alpha * q2;
  const Real minus_centre = f3 - alpha * q3;
  return 0.5 * (eno3_face_from_differences(plus_centre, d_plus[2], d_plus[3], d_plus[1], d_plus[4], bias) +
                eno3_face_from_differences(minus_centre, -d_minus[4], -d_minus[3], -d_minus[5], -d_minus[2], bias));
}

}  // namespace pbxshock
