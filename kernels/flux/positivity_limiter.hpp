// Positivity-preserving flux limiter for the conservative finite-difference scheme with local
// Lax-Friedrichs splitting (Hu, Adams & Shu, JCP 242 (2013) 169-180, §3).
//
// A forward-Euler stage in one direction, u_i' = u_i - lambda (F_{i+1/2} - F_{i-1/2}), is
// written as the mean of two "half states", one per face of the cell:
//   u_i' = 1/2 [u_i - 2 lambda (F_{i+1/2} - f_i)] + 1/2 [u_i + 2 lambda (F_{i-1/2} - f_i)].
// With the first-order LLF flux F^LF = 1/2 (f_i + f_{i+1} - alpha (u_{i+1} - u_i)) each half
// state is the convex combination
//   (1 - 2 lambda alpha) u_i + lambda (u_i alpha + f_i) + lambda (u_{i+1} alpha - f_{i+1}),
// and u +- f / alpha is admissible for alpha >= |u_n| + c, so the half states are admissible
// whenever 2 lambda alpha <= 1. The admissible set is convex, so their mean is too. The limiter
// therefore blends each face flux, F = F^LF + theta (F^high - F^LF), with the largest theta in
// [0, 1] that keeps the half states of both cells beside the face admissible; each face is
// limited on its own because each half state involves one face only. In D dimensions the
// update is split equally among the directions (lambda -> D lambda), so the guarantee needs
// 2 D dt max(alpha_d / dx_d) <= 1 in every direction d (docs/numerics.md).
//
// The admissible set (issue 8, SPEC §2): rho > 0 and a positive bulk c^2. For an ideal or
// stiffened gas c^2 = gamma (p + p_inf) / rho, so this is p + p_inf > 0; for Mie-Grueneisen
// solids it is c^2 > 0 itself. Margins are relative: a half state must keep a fraction
// `positivity_margin` of its cell's density and c^2 (or half of the first-order half state's
// value where that is smaller), Hu et al.'s eps = min(1e-13, rho^LF, p^LF) made scale-free.
#pragma once
#include "flux/material_flux.hpp"

namespace pbxshock {

constexpr Real positivity_margin = 1e-13;

// The half state u + sign * c (F - f) of a cell beside a face: sign -1 for the cell left of
// the face (its right face), +1 for the cell right of it; c = 2 D dt / dx. Fluid part only:
// admissibility depends on it alone.
KOKKOS_FORCEINLINE_FUNCTION void half_state(const Real* q, const Real* f, const Real* face, Real sign_c, Real* out) {
  for (int v = 0; v < cons::count; ++v) out[v] = q[v] + sign_c * (face[v] - f[v]);
}

// Density and bulk c^2 of a fluid-part state.
template <EosFamily F>
KOKKOS_FORCEINLINE_FUNCTION void density_and_c2(const FluxModel& m, const Real* u, Real& rho, Real& c2) {
  const Primitive w = fluid_primitive<F>(m, u);
  rho = w.rho;
  c2 = w.c2;
}

// One side of a face during the limiting: its cell's state and flux, the sign of its half
// state, and the floors its half state must stay above.
struct HalfStateSide {
  const Real* q;
  const Real* f;
  Real sign_c;
  Real rho_floor, c2_floor;
};

template <EosFamily F>
KOKKOS_FORCEINLINE_FUNCTION bool side_admissible(const FluxModel& m, const HalfStateSide& s, const Real* face) {
  Real u[cons::count], rho, c2;
  half_state(s.q, s.f, face, s.sign_c, u);
  density_and_c2<F>(m, u, rho, c2);
  return rho >= s.rho_floor && c2 >= s.c2_floor;  // false for NaN
}

// Replaces the high-order face flux `face` (nv variables) by the blend with the LLF flux
// F^LF = 1/2 (f_a + f_b - alpha (q_b - q_a)) that keeps both half states admissible. The cells
// a (left) and b (right) come with their bulk c^2. Called only for faces whose high-order half
// states failed the floors, so its cost does not matter. Returns theta.
template <EosFamily F>
KOKKOS_INLINE_FUNCTION Real limit_face_flux(const FluxModel& m, int nv, const Real* qa, const Real* fa, Real c2a,
                                            const Real* qb, const Real* fb, Real c2b, Real alpha, Real c,
                                            Real* face) {
  constexpr int nmax = max_flux_variables;
  Real low[nmax], high[nmax];
  for (int v = 0; v < nv; ++v) {
    low[v] = 0.5 * (fa[v] + fb[v] - alpha * (qb[v] - qa[v]));
    high[v] = face[v];
  }
  HalfStateSide side[2] = {{qa, fa, -c, 0, 0}, {qb, fb, c, 0, 0}};
  const Real c2_cell[2] = {c2a, c2b};
  Real rho_low[2], rho_high[2];
  for (int s = 0; s < 2; ++s) {
    Real u[cons::count], c2_low;
    half_state(side[s].q, side[s].f, low, side[s].sign_c, u);
    density_and_c2<F>(m, u, rho_low[s], c2_low);
    if (!(rho_low[s] > 0 && c2_low > 0)) {
      // Even the first-order flux leaves the set: the stage is beyond the CFL bound of the
      // guarantee. The first-order flux is still the most robust choice.
      for (int v = 0; v < nv; ++v) face[v] = low[v];
      return 0;
    }
    side[s].rho_floor = math::fmin(positivity_margin * side[s].q[cons::density], 0.5 * rho_low[s]);
    side[s].c2_floor = math::fmin(positivity_margin * c2_cell[s], 0.5 * c2_low);
    half_state(side[s].q, side[s].f, high, side[s].sign_c, u);
    rho_high[s] = u[cons::density];
  }
  // Density is linear in theta: the largest theta that keeps both floors, exactly.
  Real theta = 1;
  for (int s = 0; s < 2; ++s)
    if (!(rho_high[s] >= side[s].rho_floor))
      theta = math::fmin(theta, (rho_low[s] - side[s].rho_floor) / (rho_low[s] - rho_high[s]));
  auto blended = [&](Real t, Real* out) {
    for (int v = 0; v < cons::count; ++v) out[v] = low[v] + t * (high[v] - low[v]);
  };
  auto both_admissible = [&](Real t) {
    Real g[cons::count];
    blended(t, g);
    return side_admissible<F>(m, side[0], g) && side_admissible<F>(m, side[1], g);
  };
  // c^2 is a quasi-concave function of the state for these EOS (gases: p + p_inf is concave
  // in the conserved variables), so the admissible thetas form an interval [0, theta*]:
  // bisection keeps the lower end, which is admissible, and brackets theta* to 2^-30.
  if (!both_admissible(theta)) {
    Real lo = 0, hi = theta;
    for (int it = 0; it < 30; ++it) {
      const Real mid = 0.5 * (lo + hi);
      if (both_admissible(mid)) lo = mid;
      else hi = mid;
    }
    theta = lo;
  }
  for (int v = 0; v < nv; ++v) face[v] = low[v] + theta * (high[v] - low[v]);
  return theta;
}

}  // namespace pbxshock
