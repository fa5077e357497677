// One cell's chemistry over a time interval at fixed density: the embedded Runge-Kutta-
// Fehlberg 4(5) pair (Fehlberg, NASA TR R-315, 1969; Hairer, Norsett & Wanner, "Solving ODEs
// I", Table II.5.1) on y = (Y1..Y4, e_th). The step is accepted when the embedded error is
// within atol_Y on every mass fraction and within rtol_T of T on the temperature (the energy
// error divided by c_p,mix); the next step is 0.9 (1/err)^(1/5) times larger, between 0.2x
// and 5x. The 4th-order solution is propagated. The substep count is bounded: a cell that
// needs more, or whose step falls below 1e-12 of the interval, returns ok = false with its
// state at the failure so the caller can report it.
//
// Burn-out of first-order species. Reactions 1 and 2 are first order with rate constants that
// reach 1e18 1/s in hot products: an explicit method would need steps of 1e-18 s to integrate a
// species that is already gone. When a species of reaction 1 or 2 is below burnout_Y and its
// lifetime 1/k is under 1/50 of the time left in the interval, its exact solution over that
// time is depletion to exp(-50): it is converted to its product at once, with its heat of
// reaction, so the species sum and e + e_chem stay exact. The error is at most burnout_Y in a
// mass fraction (docs/materials.md).
//
// Frozen cells. Below frozen_temperature(dt) every rate constant is under frozen_change / dt,
// so one step changes no mass fraction by more than 2e-18 and e_th by less than 1e-18
// (|Q1| + |Q2| + |Q3|) = 7e-12 J/kg: below round-off for Y1 ~ 1, and under 1e-12 in Y after a
// million steps. Such a cell is left as it is, without evaluating its rates (three
// exponentials: most of a cold cell's cost).
//
// Quiescent cells. Most of a crystal is cold most of the time (r1 ~ 1e-18 1/s at 300 K). When
// one explicit Euler step over the whole interval changes every mass fraction by less than
// 1e-3 atol_Y and T by less than 1e-3 rtol_T T, that step is taken: RKF45 would accept the
// interval in one step too, with an error bound far below its tolerance, at six times the
// cost (measured in perf/RESULTS.md).
#pragma once
#include <cmath>

#include "chemistry/tarver.hpp"
#include "thermal/thermal_model.hpp"

namespace pbxshock {

struct ChemistryControl {
  Real atol_Y = 1e-6;
  Real rtol_T = 1e-5;
  int max_substeps = 20000;
  Real burnout_Y = 1e-9;
};

struct ChemistryResult {
  bool ok = true;
  int substeps = 0;  // accepted
  int rejected = 0;
  Real t_reached = 0;
};

constexpr Real frozen_change = 1e-18;

// The temperature below which k_i(T) dt < frozen_change for all three reactions: k_i is
// increasing in T, and Z_i exp(-E_i / (R T)) dt = frozen_change gives
// T_i = (E_i / R) / (ln Z_i - ln(frozen_change / dt)), or no limit where Z_i dt is already
// below it. Computed once per sub-step on the host.
inline Real frozen_temperature(const TarverParams& c, Real dt) {
  if (!(dt > 0)) return 0;
  Real T = 1e300;
  for (int i = 0; i < 3; ++i) {
    const Real denominator = c.lnZ[i] - std::log(frozen_change / dt);
    if (denominator > 0) T = std::fmin(T, c.E_over_R[i] / denominator);
  }
  return T;
}

namespace rkf45_detail {
// The right-hand side at y, whose temperature is T.
KOKKOS_INLINE_FUNCTION void rhs_at(const TarverParams& c, const Real* y, Real T, Real* f) {
  const TarverRates r = tarver_rates(c, y, T);
  for (int s = 0; s < tarver_species; ++s) f[s] = r.dY[s];
  f[tarver_species] = r.heat;
}
// segment: the c_p-table segment hint carried through a cell's integration (thermal_model.hpp).
KOKKOS_INLINE_FUNCTION void rhs(const TarverParams& c, const ThermalParams& th, const Real* y, Real* f, int* segment) {
  rhs_at(c, y, temperature_from_energy(th, y, y[tarver_species], segment), f);
}
// Converts species 0 or 1 to the next one where it is burnt out over the time left; returns
// whether y changed. The temperature is only computed when a species is small enough.
KOKKOS_INLINE_FUNCTION bool burn_out(const TarverParams& c, const ThermalParams& th, const ChemistryControl& ctl, Real* y,
                                     Real time_left, int* segment) {
  bool changed = false;
  Real T = 0;
  for (int s = 0; s < 2; ++s) {
    if (y[s] == 0 || y[s] > ctl.burnout_Y) continue;
    if (T == 0) T = temperature_from_energy(th, y, y[tarver_species], segment);
    const Real k = math::exp(c.lnZ[s] - c.E_over_R[s] / T);
    if (k * time_left < 50) continue;
    y[tarver_species] -= c.Q[s] * y[s];
    y[s + 1] += y[s];
    y[s] = 0;
    changed = true;
  }
  return changed;
}
}  // namespace rkf45_detail

// Y (4) and e_th are advanced in place over dt. T_frozen: frozen_temperature(c, dt), or 0 to
// integrate every cell. A frozen cell returns with substeps = 0 and Y, e_th untouched.
KOKKOS_INLINE_FUNCTION ChemistryResult integrate_chemistry(const TarverParams& c, const ThermalParams& th,
                                                           const ChemistryControl& ctl, Real* Y, Real& e_th,
                                                           Real dt, Real T_frozen = 0) {
  constexpr int n = tarver_species + 1;
  // Fehlberg's tableau.
  constexpr Real a21 = 1.0 / 4;
  constexpr Real a31 = 3.0 / 32, a32 = 9.0 / 32;
  constexpr Real a41 = 1932.0 / 2197, a42 = -7200.0 / 2197, a43 = 7296.0 / 2197;
  constexpr Real a51 = 439.0 / 216, a52 = -8.0, a53 = 3680.0 / 513, a54 = -845.0 / 4104;
  constexpr Real a61 = -8.0 / 27, a62 = 2.0, a63 = -3544.0 / 2565, a64 = 1859.0 / 4104, a65 = -11.0 / 40;
  constexpr Real b1 = 25.0 / 216, b3 = 1408.0 / 2565, b4 = 2197.0 / 4104, b5 = -1.0 / 5;          // 4th order
  constexpr Real d1 = 16.0 / 135, d3 = 6656.0 / 12825, d4 = 28561.0 / 56430, d5 = -9.0 / 50, d6 = 2.0 / 55;  // 5th
  ChemistryResult res;
  Real y[n];
  for (int s = 0; s < tarver_species; ++s) y[s] = Y[s];
  y[tarver_species] = e_th;
  // f at the start: the quiescence test's, and the first step's k1 unless burn-out changes y.
  Real f[n];
  bool f_is_current = true;
  int segment = 0;
  {
    const Real T = temperature_from_energy(th, y, y[tarver_species], &segment);
    if (T < T_frozen) {
      res.t_reached = dt;
      return res;
    }
    rkf45_detail::rhs_at(c, y, T, f);
    const Real cp = mixture_heat_capacity(th, y, T, segment);
    bool quiet = math::fabs(f[tarver_species]) * dt < 1e-3 * ctl.rtol_T * T * cp;
    for (int s = 0; s < tarver_species; ++s) quiet = quiet && math::fabs(f[s]) * dt < 1e-3 * ctl.atol_Y;
    if (quiet) {
      for (int s = 0; s < tarver_species; ++s) Y[s] = y[s] + dt * f[s];
      e_th = y[tarver_species] + dt * f[tarver_species];
      res.substeps = 1;
      res.t_reached = dt;
      return res;
    }
  }
  Real t = 0, h = dt;
  while (t < dt) {
    if (res.substeps + res.rejected >= ctl.max_substeps || h < 1e-12 * dt) {
      res.ok = false;
      break;
    }
    if (t + h > dt) h = dt - t;
    if (rkf45_detail::burn_out(c, th, ctl, y, dt - t, &segment)) f_is_current = false;
    Real k1[n], k2[n], k3[n], k4[n], k5[n], k6[n], z[n];
    if (f_is_current) {
      for (int m = 0; m < n; ++m) k1[m] = f[m];
    } else {
      rkf45_detail::rhs(c, th, y, k1, &segment);
    }
    for (int m = 0; m < n; ++m) z[m] = y[m] + h * a21 * k1[m];
    rkf45_detail::rhs(c, th, z, k2, &segment);
    for (int m = 0; m < n; ++m) z[m] = y[m] + h * (a31 * k1[m] + a32 * k2[m]);
    rkf45_detail::rhs(c, th, z, k3, &segment);
    for (int m = 0; m < n; ++m) z[m] = y[m] + h * (a41 * k1[m] + a42 * k2[m] + a43 * k3[m]);
    rkf45_detail::rhs(c, th, z, k4, &segment);
    for (int m = 0; m < n; ++m) z[m] = y[m] + h * (a51 * k1[m] + a52 * k2[m] + a53 * k3[m] + a54 * k4[m]);
    rkf45_detail::rhs(c, th, z, k5, &segment);
    for (int m = 0; m < n; ++m) z[m] = y[m] + h * (a61 * k1[m] + a62 * k2[m] + a63 * k3[m] + a64 * k4[m] + a65 * k5[m]);
    rkf45_detail::rhs(c, th, z, k6, &segment);
    Real y4[n], err = 0;
    for (int m = 0; m < n; ++m) {
      y4[m] = y[m] + h * (b1 * k1[m] + b3 * k3[m] + b4 * k4[m] + b5 * k5[m]);
      const Real y5 = y[m] + h * (d1 * k1[m] + d3 * k3[m] + d4 * k4[m] + d5 * k5[m] + d6 * k6[m]);
      Real scaled;
      if (m < tarver_species) {
        scaled = math::fabs(y5 - y4[m]) / ctl.atol_Y;
      } else {
        const Real T = temperature_from_energy(th, y4, y4[m], &segment);
        const Real cp = mixture_heat_capacity(th, y4, T, segment);
        scaled = math::fabs(y5 - y4[m]) / (cp * ctl.rtol_T * T);
      }
      // NaN must count as failure: written so that NaN makes err NaN, caught below.
      err = scaled > err || scaled != scaled ? scaled : err;
    }
    if (err != err) {
      h *= 0.2;
      ++res.rejected;
      for (int m = 0; m < n; ++m) f[m] = k1[m];  // y is unchanged: k1 serves the retry
      f_is_current = true;
      continue;
    }
    if (err <= 1.0) {
      t += h;
      for (int m = 0; m < n; ++m) y[m] = y4[m];
      ++res.substeps;
      f_is_current = false;
    } else {
      for (int m = 0; m < n; ++m) f[m] = k1[m];
      f_is_current = true;
      ++res.rejected;
    }
    const Real grow = err > 0 ? 0.9 * math::pow(err, -0.2) : 5.0;
    h *= grow < 0.2 ? 0.2 : (grow > 5.0 ? 5.0 : grow);
  }
  for (int s = 0; s < tarver_species; ++s) Y[s] = y[s];
  e_th = y[tarver_species];
  res.t_reached = t;
  return res;
}

}  // namespace pbxshock
