// Thermal models: temperature from the thermal energy e_th = e - e_cold(rho) and the
// composition Y (SPEC §2.1, §2.2), its inverse, the mixture heat capacity and conductivity.
//   constant_cv: e_th = c_v (T - T0)
//   cp_table:    e_th = integral from T0 to T of c_p,mix(T', Y) dT',  c_p,mix = sum_i Y_i c_p,i(T)
// Each c_p,i is piecewise linear through the table points and constant outside them (SPEC
// fixes "constant above the last point"; below the first point we hold it constant too). The
// integral of a piecewise-linear function is piecewise quadratic, so temperature_from_energy
// solves the quadratic of the right segment exactly instead of iterating Newton: the same
// (rho, e, Y) always gives the same T, on every caller, with no tolerance to choose.
#pragma once
#include "core/types.hpp"

namespace pbxshock {

enum class ThermalKind : int { constant_cv = 0, cp_table = 1 };

constexpr int thermal_species = 4;  // Tarver species; a single-species material uses slot 0
constexpr int thermal_max_points = 8;

struct ThermalParams {
  ThermalKind kind = ThermalKind::constant_cv;
  Real T0 = 0;          // K, temperature where e_th = 0
  Real cv = 718;        // J/(kg K), constant_cv
  Real k = 0;           // W/(m K), constant conductivity (constant_cv)
  // cp_table: n_cp points; cp[i][n] in J/(kg K) at cp_T[n]; H[i][n] = integral of cp_i from
  // cp_T[0] to cp_T[n] (filled by finalize_cp_table on the host).
  int n_cp = 0;
  Real cp_T[thermal_max_points] = {};
  Real cp[thermal_species][thermal_max_points] = {};
  Real H[thermal_species][thermal_max_points] = {};
  Real H0[thermal_species] = {};  // integral from cp_T[0] to T0
  int n_k = 0;
  Real k_T[thermal_max_points] = {};
  Real kt[thermal_species][thermal_max_points] = {};  // W/(m K)
};

namespace thermal_detail {
// Piecewise-linear table value at T, constant outside [T[0], T[n-1]]. `segment`, when given,
// is tried first: the m with T[m-1] <= t < T[m] (a caller that just inverted for t knows it);
// a wrong guess falls back to the search, so the value is the same either way.
KOKKOS_INLINE_FUNCTION Real table_value(const Real* T, const Real* v, int n, Real t, int segment = 0) {
  if (t <= T[0]) return v[0];
  if (segment >= 1 && segment < n && T[segment - 1] <= t && t < T[segment]) {
    const int m = segment;
    return v[m - 1] + (v[m] - v[m - 1]) * (t - T[m - 1]) / (T[m] - T[m - 1]);
  }
  for (int m = 1; m < n; ++m)
    if (t < T[m]) return v[m - 1] + (v[m] - v[m - 1]) * (t - T[m - 1]) / (T[m] - T[m - 1]);
  return v[n - 1];
}
// sum_s Y_s table[s][m]: a mixture's value at table node m.
KOKKOS_FORCEINLINE_FUNCTION Real mixture_node(const Real (*table)[thermal_max_points], const Real* Y, int m) {
  Real c = 0;
  for (int s = 0; s < thermal_species; ++s) c += Y[s] * table[s][m];
  return c;
}
// Mixture enthalpy-like integral from cp_T[0] to t.
KOKKOS_INLINE_FUNCTION Real mixture_integral(const ThermalParams& th, const Real* Y, Real t) {
  const int n = th.n_cp;
  Real h = 0;
  for (int s = 0; s < thermal_species; ++s) {
    if (Y[s] == 0) continue;
    const Real* T = th.cp_T;
    const Real* c = th.cp[s];
    Real hs;
    if (t <= T[0]) {
      hs = c[0] * (t - T[0]);
    } else if (t >= T[n - 1]) {
      hs = th.H[s][n - 1] + c[n - 1] * (t - T[n - 1]);
    } else {
      int m = 1;
      while (t >= T[m]) ++m;
      const Real tau = t - T[m - 1], slope = (c[m] - c[m - 1]) / (T[m] - T[m - 1]);
      hs = th.H[s][m - 1] + c[m - 1] * tau + 0.5 * slope * tau * tau;
    }
    h += Y[s] * hs;
  }
  return h;
}
}  // namespace thermal_detail

// Fills H and H0 of a cp table from its points (host, once).
inline void finalize_cp_table(ThermalParams& th) {
  for (int s = 0; s < thermal_species; ++s) {
    th.H[s][0] = 0;
    for (int m = 1; m < th.n_cp; ++m)
      th.H[s][m] = th.H[s][m - 1] + 0.5 * (th.cp[s][m] + th.cp[s][m - 1]) * (th.cp_T[m] - th.cp_T[m - 1]);
  }
  for (int s = 0; s < thermal_species; ++s) {
    Real Y[thermal_species] = {0, 0, 0, 0};
    Y[s] = 1;
    th.H0[s] = thermal_detail::mixture_integral(th, Y, th.T0);
  }
}

// segment: as for table_value (0: search).
KOKKOS_INLINE_FUNCTION Real mixture_heat_capacity(const ThermalParams& th, const Real* Y, Real T, int segment = 0) {
  if (th.kind == ThermalKind::constant_cv) return th.cv;
  Real c = 0;
  for (int s = 0; s < thermal_species; ++s)
    c += Y[s] * thermal_detail::table_value(th.cp_T, th.cp[s], th.n_cp, T, segment);
  return c;
}

KOKKOS_INLINE_FUNCTION Real mixture_conductivity(const ThermalParams& th, const Real* Y, Real T) {
  if (th.kind == ThermalKind::constant_cv) return th.k;
  Real k = 0;
  for (int s = 0; s < thermal_species; ++s) k += Y[s] * thermal_detail::table_value(th.k_T, th.kt[s], th.n_k, T);
  return k;
}

// e_th(T, Y) = integral of c_p,mix from T0 to T.
KOKKOS_INLINE_FUNCTION Real thermal_energy(const ThermalParams& th, const Real* Y, Real T) {
  if (th.kind == ThermalKind::constant_cv) return th.cv * (T - th.T0);
  Real h0 = 0;
  for (int s = 0; s < thermal_species; ++s) h0 += Y[s] * th.H0[s];
  return thermal_detail::mixture_integral(th, Y, T) - h0;
}

// The inverse of thermal_energy: exact on each piecewise-quadratic segment.
// `segment` (optional, in and out): the table segment m of the result (cp_T[m-1] <= T <
// cp_T[m] up to rounding; 0 below the table, n past it). Given the previous call's, the segment
// is checked first and the search skipped when it still holds: a cell's RKF45 stages stay in
// one segment, and the search was most of a reacting cell's cost (perf/RESULTS.md). The
// result is the same with or without it.
KOKKOS_INLINE_FUNCTION Real temperature_from_energy(const ThermalParams& th, const Real* Y, Real e_th,
                                                    int* segment = nullptr) {
  using thermal_detail::mixture_node;
  if (th.kind == ThermalKind::constant_cv) return th.T0 + e_th / th.cv;
  const int n = th.n_cp;
  Real h = e_th;  // target of the integral from cp_T[0]
  for (int s = 0; s < thermal_species; ++s) h += Y[s] * th.H0[s];
  // H_lo + c_lo tau + slope tau^2 / 2 = h on segment m, solved in the cancellation-free form.
  auto solve = [&](int m, Real c_lo, Real c_hi, Real H_lo) {
    const Real slope = (c_hi - c_lo) / (th.cp_T[m] - th.cp_T[m - 1]), d = h - H_lo;
    if (segment) *segment = m;
    return th.cp_T[m - 1] + 2.0 * d / (c_lo + math::sqrt(c_lo * c_lo + 2.0 * slope * d));
  };
  if (segment && *segment >= 1 && *segment < n && h > 0) {
    const int m = *segment;
    const Real H_lo = m == 1 ? 0.0 : mixture_node(th.H, Y, m - 1), H_hi = mixture_node(th.H, Y, m);
    if (h >= H_lo && h < H_hi) return solve(m, mixture_node(th.cp, Y, m - 1), mixture_node(th.cp, Y, m), H_lo);
  }
  Real c_lo = mixture_node(th.cp, Y, 0), H_lo = 0;
  if (h <= 0) {
    if (segment) *segment = 0;
    return th.cp_T[0] + h / c_lo;
  }
  for (int m = 1; m < n; ++m) {
    const Real c_hi = mixture_node(th.cp, Y, m), H_hi = mixture_node(th.H, Y, m);
    if (h < H_hi) return solve(m, c_lo, c_hi, H_lo);
    c_lo = c_hi;
    H_lo = H_hi;
  }
  if (segment) *segment = n;
  return th.cp_T[n - 1] + (h - H_lo) / c_lo;
}

}  // namespace pbxshock
