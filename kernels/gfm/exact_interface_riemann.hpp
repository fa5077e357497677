// The exact Riemann problem between two materials of the Mie-Grueneisen family, without
// strength, along the interface normal: the star pressure and velocity that the ghost-fluid
// method's interface state needs where the acoustic form (interface_riemann.hpp) is not
// accurate, as at a gas-water interface with a 1e4 pressure ratio (issue 9's gas-water tube).
//
// Side a lies behind the normal, side b ahead; u is the velocity along the normal. The star
// pressure p* solves f_a(p*) + f_b(p*) + u_b - u_a = 0 (Toro, "Riemann Solvers and Numerical
// Methods for Fluid Dynamics", 3rd ed., §4.2, written for any EOS), and
// u* = (u_a + u_b)/2 + (f_b(p*) - f_a(p*))/2. Each wave function f_K is the velocity jump
// across side K's wave:
//   shock (p* > p_K): the Rankine-Hugoniot state at p* (Zel'dovich & Raizer ch. I §15):
//     e* = e_K + (p* + p_K)(1/rho_K - 1/rho*)/2 and p(rho*, e*) = p*, a root in rho*
//     (eos/hugoniot.hpp's first_compression_root, started from the acoustic compression);
//     then f_K = sqrt((p* - p_K)(1/rho_K - 1/rho*));
//   rarefaction (p* < p_K): the Riemann invariant along the isentrope,
//     f_K = -integral from p* to p_K of dp / (rho c), with drho/dp = 1/c^2, de/dp = p/(rho c)^2,
//     integrated by classical RK4 (up to rarefaction_steps steps, fewer for a weak wave,
//     graded toward p*).
// f is increasing in p*; the root is bracketed and found by the Illinois variant of regula
// falsi. Where even the strongest rarefaction the EOS allows (c^2 -> 0) leaves the two sides
// moving apart, they separate: `vacuum` is set (cavitation; for the ghost-fluid method, two
// free surfaces). Cost: tens to hundreds of EOS evaluations per wave-function call and ~20
// calls; meant for interface cells and tests, not for every cell.
#pragma once
#include "eos/eos.hpp"
#include "eos/hugoniot.hpp"

namespace pbxshock {

struct RiemannSide {
  Real rho = 0, e = 0, u = 0;  // density, specific internal energy, velocity along the normal
};

struct RiemannStar {
  Real p = 0, u = 0;          // star pressure and velocity
  Real rho_a = 0, rho_b = 0;  // density behind each wave
  bool vacuum = false;        // the sides separate (no star state)
  bool converged = false;
};

namespace exact_riemann_detail {

constexpr int rarefaction_steps = 128;  // for a drop of rho c^2 or more; fewer below

// Side K's wave at star pressure p: the velocity jump f and the density behind the wave.
// `admissible` turns false where the isentrope leaves the EOS's domain before reaching p.
KOKKOS_INLINE_FUNCTION Real wave_function(const EosParams& eos, Real rho, Real e, Real pk, Real p, Real& rho_star,
                                          bool& admissible) {
  admissible = true;
  if (p >= pk) {
    // Shock: residual of p(rho*, e*) - p over the compression eta = 1 - rho/rho*, from 0
    // (residual p_K - p < 0) up to the first sign change (eos/hugoniot.hpp).
    auto residual = [&](Real eta) {
      const Real rs = rho / (1 - eta);
      const Real es = e + 0.5 * (p + pk) * eta / rho;
      return eos_pressure(eos, rs, es) - p;
    };
    if (p == pk) {
      rho_star = rho;
      return 0;
    }
    // The acoustic compression (p - p_K) / (rho c^2) starts the bracket near the root.
    const Real c2 = eos_sound_speed_sq(eos, rho, e);
    Real eta;
    if (!first_compression_root(residual, eta, c2 > 0 ? (p - pk) / (rho * c2) : 0)) {
      admissible = false;
      rho_star = rho;
      return 0;
    }
    rho_star = rho / (1 - eta);
    return math::sqrt((p - pk) * eta / rho);
  }
  // Rarefaction: integrate (rho, e, f) from p_K down to p along p(t) = p + (p_K - p)(1 - t)^3,
  // t from 0 to 1, whose steps shrink toward p: toward a vacuum the integrand 1/(rho c) grows
  // like a power of the pressure, and uniform steps in p missed Toro's 123 problem (p* 200
  // times below p_K) by 2 %; graded, it is within 1e-5. Steps even in log(p - p*) converged
  // more slowly. Accuracy falls for star pressures many decades below p_K (measured in
  // unit_tests/test_exact_interface_riemann.cpp): such sides are all but separated.
  const Real drop = pk - p;
  Real r = rho, en = e, f = 0;
  auto rates = [&](Real t, Real rr, Real ee, Real& dr, Real& de, Real& df) {
    const Real one_t = 1 - t;
    const Real pp = p + drop * one_t * one_t * one_t, dp_dt = -3 * drop * one_t * one_t;
    const Real c2 = eos_sound_speed_sq(eos, rr, ee);
    if (!(c2 > 0) || !(rr > 0)) {
      admissible = false;
      dr = de = df = 0;
      return;
    }
    dr = dp_dt / c2;
    de = dp_dt * pp / (rr * rr * c2);
    df = dp_dt / (rr * math::sqrt(c2));
  };
  // A weak rarefaction, of strength s = drop / (rho c^2) < 1, varies its integrand less: with
  // h = 1/steps, RK4's error relative to f is about s h^4, so 128 s^(1/4) steps (at least 8)
  // hold the relative error of the strong case at a fraction of the cost (the ghost-fluid
  // method calls this for every ghost cell, mostly with weak waves).
  const Real c2k = eos_sound_speed_sq(eos, rho, e);
  const Real strength = c2k > 0 ? drop / (rho * c2k) : 1;
  int steps = rarefaction_steps;
  if (strength < 1) {
    const int scaled = int(rarefaction_steps * math::sqrt(math::sqrt(strength))) + 1;
    steps = scaled < 8 ? 8 : scaled;
  }
  const Real h = 1.0 / steps;
  for (int s = 0; s < steps && admissible; ++s) {
    const Real t = s * h;
    Real r1, e1, f1, r2, e2, f2, r3, e3, f3, r4, e4, f4;
    rates(t, r, en, r1, e1, f1);
    rates(t + 0.5 * h, r + 0.5 * h * r1, en + 0.5 * h * e1, r2, e2, f2);
    rates(t + 0.5 * h, r + 0.5 * h * r2, en + 0.5 * h * e2, r3, e3, f3);
    rates(t + h, r + h * r3, en + h * e3, r4, e4, f4);
    r += h / 6 * (r1 + 2 * r2 + 2 * r3 + r4);
    en += h / 6 * (e1 + 2 * e2 + 2 * e3 + e4);
    f += h / 6 * (f1 + 2 * f2 + 2 * f3 + f4);
  }
  rho_star = r;
  return f;  // negative: the integral runs downward in p
}

}  // namespace exact_riemann_detail

KOKKOS_INLINE_FUNCTION RiemannStar exact_interface_riemann(const EosParams& eos_a, const RiemannSide& a,
                                                           const EosParams& eos_b, const RiemannSide& b) {
  using exact_riemann_detail::wave_function;
  RiemannStar out;
  const Real pa = eos_pressure(eos_a, a.rho, a.e), pb = eos_pressure(eos_b, b.rho, b.e);
  // The wave functions and star densities of the last pressure tried.
  Real rho_a = a.rho, rho_b = b.rho, fa = 0, fb = 0;
  bool ok_a = true, ok_b = true;
  // The total velocity mismatch at p, and whether both waves exist there.
  auto mismatch = [&](Real p, bool& ok) {
    fa = wave_function(eos_a, a.rho, a.e, pa, p, rho_a, ok_a);
    fb = wave_function(eos_b, b.rho, b.e, pb, p, rho_b, ok_b);
    ok = ok_a && ok_b;
    return fa + fb + b.u - a.u;
  };
  // Pressure scale of the bracket steps: the larger of the two pressures and of the two
  // stiffnesses rho c^2, so a gas at 1 bar against water steps in sensible amounts.
  const Real ca2 = eos_sound_speed_sq(eos_a, a.rho, a.e), cb2 = eos_sound_speed_sq(eos_b, b.rho, b.e);
  const Real scale = math::fmax(math::fmax(math::fabs(pa), math::fabs(pb)), 1e-3 * math::fmin(a.rho * ca2, b.rho * cb2));
  Real lo = math::fmin(pa, pb), hi = math::fmax(pa, pb);
  bool ok;
  Real f_lo = mismatch(lo, ok);
  // Lower end: step down toward the EOS's limit; if the sides still separate there, vacuum.
  for (Real step = scale; f_lo > 0; step *= 2) {
    Real trial = lo - step;
    Real f = mismatch(trial, ok);
    if (!ok) {
      // Halve toward the last admissible pressure; vacuum if the sides separate at the limit.
      Real good = lo, bad = trial;
      for (int it = 0; it < 60; ++it) {
        const Real mid = 0.5 * (good + bad);
        const Real fm = mismatch(mid, ok);
        if (!ok) bad = mid;
        else if (fm > 0) good = mid;
        else {
          trial = mid;
          f = fm;
          break;
        }
      }
      if (!ok || f > 0) {
        out.vacuum = true;
        return out;
      }
    }
    hi = lo;
    lo = trial;
    f_lo = f;
  }
  Real f_hi = mismatch(hi, ok);
  for (Real step = scale; f_hi < 0; step *= 2) {
    lo = hi;
    f_lo = f_hi;
    hi += step;
    f_hi = mismatch(hi, ok);
    if (!ok) return out;  // no Hugoniot state up there: not converged
  }
  // Illinois regula falsi on [lo, hi], f_lo <= 0 <= f_hi, to a velocity mismatch of 1e-12 of
  // the problem's speeds or a bracket of 1e-13 of its pressures.
  const Real speed = math::sqrt(ca2) + math::sqrt(cb2) + math::fabs(a.u) + math::fabs(b.u);
  int side = 0;
  Real p = lo;
  for (int it = 0; it < 100; ++it) {
    p = f_hi - f_lo != 0 ? (lo * f_hi - hi * f_lo) / (f_hi - f_lo) : 0.5 * (lo + hi);
    const Real f = mismatch(p, ok);
    if (math::fabs(f) <= 1e-12 * speed || hi - lo <= 1e-13 * math::fmax(math::fabs(p), scale)) {
      out.converged = true;
      break;
    }
    if (f < 0) {
      lo = p;
      f_lo = f;
      if (side == -1) f_hi *= 0.5;
      side = -1;
    } else {
      hi = p;
      f_hi = f;
      if (side == 1) f_lo *= 0.5;
      side = 1;
    }
  }
  // The loop's last call was at p (converged or not), so fa, fb, rho_a, rho_b belong to it.
  out.p = p;
  out.u = 0.5 * (a.u + b.u) + 0.5 * (fb - fa);
  out.rho_a = rho_a;
  out.rho_b = rho_b;
  return out;
}

}  // namespace pbxshock
