// Strength models as a list of Maxwell branches plus a viscosity (SPEC §2.1, §2.2):
//   none             no branches, no viscosity (a fluid)
//   elastic_plastic  one branch with shear modulus G, no relaxation, J2 radial return at sigma_Y
//   maxwell          generalized Maxwell (Prony) series: branch b has G_b and relaxation rate
//                    1/tau_b (0 for the rubbery G_0 branch); branches lumped at read time
//                    (lump_spectrum, src/solver/maxwell_spectrum.cpp) become one elastic
//                    branch and a viscosity
// Each transported branch obeys  D_J S_b / Dt = 2 G_b D^d - S_b / tau_b  (Jaumann rate), and
// the deviatoric stress is S = sum_b S_b + 2 eta D^d. The HMX melt switch (Tm(p), SPEC §2.1)
// zeroes the branch stresses of a cell above Tm and gives it the liquid viscosity mu(T, p).
#pragma once
#include "core/types.hpp"

namespace pbxshock {

enum class StrengthKind : int { none = 0, elastic_plastic = 1, maxwell = 2 };
enum class ViscosityLaw : int { constant = 0, arrhenius = 1 };

constexpr int max_branches = 24;
constexpr Real gas_constant = 8.314462618;  // J/(mol K), CODATA 2018

struct MeltParams {
  bool enabled = false;
  Real Tm0 = 551.0;      // K
  Real p_ref = 0.0;      // Pa
  Real a = 0.305e9;      // Pa
  Real c = 3.27;
  ViscosityLaw law = ViscosityLaw::arrhenius;
  Real mu_ref = 1e-3;    // Pa s at T_ref (placeholder, SPEC §2.1)
  Real E_mu = 1e4;       // J/mol (placeholder)
  Real T_ref = 551.0;    // K
};

struct StrengthParams {
  StrengthKind kind = StrengthKind::none;
  int n_branches = 0;
  Real G[max_branches] = {};        // Pa
  Real inv_tau[max_branches] = {};  // 1/s; 0 for a purely elastic branch
  Real yield = 0;                   // Pa, J2 yield stress (elastic_plastic)
  Real viscosity = 0;               // Pa s, lumped viscous branches
  MeltParams melt;
};

// Sum of the branch moduli: the shear stiffness seen by an elastic wave.
KOKKOS_FORCEINLINE_FUNCTION Real shear_modulus(const StrengthParams& s) {
  Real g = 0;
  for (int b = 0; b < s.n_branches; ++b) g += s.G[b];
  return g;
}

// Tm(p) = Tm0 (1 + (p - p_ref)/a)^(1/c) in compression (SPEC §2.1), and Tm0 in tension
// (p < p_ref). The law is a fit to compression data; followed into tension it reaches 0 K at
// p_ref - a (-0.305 GPa for HMX), so any crystal in that much tension (release waves, free
// surfaces) would "melt" at once and lose its strength. Held at Tm0, a crystal in tension
// melts only where it is hot enough to melt at p_ref (docs/materials.md).
KOKKOS_INLINE_FUNCTION Real melt_temperature(const MeltParams& m, Real p) {
  if (!(p > m.p_ref)) return m.Tm0;
  return m.Tm0 * math::pow(1.0 + (p - m.p_ref) / m.a, 1.0 / m.c);
}

// The liquid viscosity law; the Arrhenius default mu_ref exp(E/R (1/T - 1/T_ref)).
KOKKOS_INLINE_FUNCTION Real liquid_viscosity(const MeltParams& m, Real T, Real /*p*/) {
  if (m.law == ViscosityLaw::constant) return m.mu_ref;
  return m.mu_ref * math::exp(m.E_mu / gas_constant * (1.0 / T - 1.0 / m.T_ref));
}

// Stress components in storage order: xx, yy, zz, xy, xz, yz. Plane strain keeps the first
// four; a 3D run keeps all six.
KOKKOS_FORCEINLINE_FUNCTION int stress_component(int a, int b) {
  if (a == b) return a;
  const int lo = a < b ? a : b, hi = a < b ? b : a;
  return lo == 0 ? (hi == 1 ? 3 : 4) : 5;
}

// Plane strain (2D and 1D: n = 4 components): the storage component zz, and the value the
// stress constraint gives it, which keeps S traceless (stress/stress_update.hpp).
constexpr int stress_zz = 2;
KOKKOS_FORCEINLINE_FUNCTION Real plane_strain_zz(Real xx, Real yy) { return -(xx + yy); }

// S:S of a symmetric deviator stored as above (n = 4 or 6 components).
KOKKOS_INLINE_FUNCTION Real stress_contraction(const Real* S, int n) {
  Real ss = S[0] * S[0] + S[1] * S[1] + S[2] * S[2];
  for (int c = 3; c < n; ++c) ss += 2.0 * S[c] * S[c];
  return ss;
}

// J2 radial return (Wilkins 1964; Simo & Hughes, "Computational Inelasticity", §3.3): the
// factor that brings the trial deviator back to the yield surface sqrt(3/2 S:S) = sigma_Y,
// 1 when the trial state is elastic.
KOKKOS_INLINE_FUNCTION Real radial_return_factor(const Real* S, int n, Real yield) {
  const Real equivalent = math::sqrt(1.5 * stress_contraction(S, n));
  return equivalent > yield ? yield / equivalent : 1.0;
}

}  // namespace pbxshock
