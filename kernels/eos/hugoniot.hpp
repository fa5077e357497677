// The shocked state on the Hugoniot of an EOS: the material at (rho0, e0), at rest, struck by
// a piston moving at up, from the Rankine-Hugoniot jump conditions (Zel'dovich & Raizer,
// "Physics of Shock Waves", ch. I §15):
//   rho0 Us = rho1 (Us - up),  p1 = p0 + rho0 Us up,  e1 = e0 + (p1 + p0)(1/rho0 - 1/rho1) / 2,
// closed by the EOS, p1 = p(rho1, e1). With the compression eta = 1 - rho0/rho1 (so Us = up /
// eta) the residual p(rho1, e1) - p1 runs from -infinity at eta -> 0 to positive at strong
// compression for the EOS here; the root is bracketed going up from weak compression and
// bisected.
#pragma once
#include "eos/eos.hpp"

namespace pbxshock {

// The first root of residual(eta) going up from weak compression, in (0, 1): bracketed by
// growing eta by 1.25 (closing in on 1 by halves once a step of 1.25 would pass it: a strong
// ideal-gas shock sits just below the limit compression 2/(gamma+1)), then refined by the
// Illinois variant of regula falsi (with a bisection step where it stalls) to a bracket of
// 1e-15 of eta. residual(eta) must be negative at weak compression and change sign once below
// the limit (true of the EOS here). The growth starts from 1e-9 (about 90 evaluations to the
// top), or from guess / 8 when a guess is given and the residual is still negative there (the
// interface Riemann problem gives the acoustic compression, and its many calls then cost
// about 10 bracket evaluations each instead of 60 or more). Returns false when no sign change
// lies below 1 - 1e-9.
template <class Residual>
KOKKOS_INLINE_FUNCTION bool first_compression_root(const Residual& residual, Real& eta, Real guess = 0) {
  Real lo = 0, hi = 1e-9;
  Real f_lo = -1, f_hi = 0;
  if (guess / 8 > hi && guess < 1) {
    const Real start = guess / 8, f_start = residual(start);
    if (f_start < 0) {
      lo = start;
      f_lo = f_start;
      hi = start * 1.25;
    }
  }
  while (!((f_hi = residual(hi)) > 0)) {
    lo = hi;
    f_lo = f_hi;
    hi = hi * 1.25 < 1 ? hi * 1.25 : 0.5 * (hi + 1);
    if (hi > 1 - 1e-9) return false;
  }
  if (lo == 0) {
    // The first try was already past the root: bisect from 0 (no residual value there).
    for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
      const Real mid = 0.5 * (lo + hi);
      if (residual(mid) > 0) hi = mid;
      else lo = mid;
    }
    eta = 0.5 * (lo + hi);
    return true;
  }
  int side = 0;
  Real width = hi - lo;  // the bracket three iterations ago
  for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
    Real mid = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
    // Very uneven end values (near a limit compression) can hold Illinois back: a bisection
    // whenever three iterations have not halved the bracket keeps it at least as fast as
    // bisection alone.
    const bool slow = it % 3 == 2 && hi - lo > 0.5 * width;
    if (it % 3 == 2) width = hi - lo;
    if (slow || !(mid > lo && mid < hi)) mid = 0.5 * (lo + hi);
    const Real f = residual(mid);
    if (f > 0) {
      hi = mid;
      f_hi = f;
      if (side == 1) f_lo *= 0.5;
      side = 1;
    } else {
      lo = mid;
      f_lo = f;
      if (side == -1) f_hi *= 0.5;
      side = -1;
    }
  }
  eta = 0.5 * (lo + hi);
  return true;
}

struct HugoniotState {
  Real rho = 0, e = 0, p = 0, us = 0;
  bool found = false;  // false: no root in (0, 1 - 1e-6) (the EOS cannot hold this shock)
};

KOKKOS_INLINE_FUNCTION HugoniotState hugoniot_state(const EosParams& eos, Real rho0, Real e0, Real up) {
  const Real p0 = eos_pressure(eos, rho0, e0);
  HugoniotState s;
  auto residual = [&](Real eta, HugoniotState& out) {
    out.us = up / eta;
    out.rho = rho0 / (1 - eta);
    out.p = p0 + rho0 * out.us * up;
    out.e = e0 + 0.5 * (out.p + p0) * eta / rho0;
    return eos_pressure(eos, out.rho, out.e) - out.p;
  };
  if (!(up > 0)) return s;
  // The first sign change going up from weak compression is the physical root: some EOS have
  // a limit compression (Us-Up: eta < 1/s), beyond which the residual means nothing.
  HugoniotState scratch;
  Real eta;
  if (!first_compression_root([&](Real x) { return residual(x, scratch); }, eta)) return s;
  residual(eta, s);
  s.found = true;
  return s;
}

}  // namespace pbxshock
