// Point functions of the material equations in direction DIR (0, 1, 2): primitive recovery
// from the conserved state, the physical flux, and the signal speed. Written once for any
// direction, so a 3D run needs no new kernels (SPEC §1):
//   mass      rho u_n
//   momentum  rho u_i u_n + p delta_in - S_in
//   energy    (rho E + p) u_n - S_in u_i
//   others    q u_n            (branch stresses rho S_b, species rho Y_i)
// S = sum_b S_b is the transported (elastic) deviatoric stress; a viscous stress is added by
// the stress-rate kernel. The signal speed uses the longitudinal elastic wave speed
// c_L^2 = c^2 + (4/3) G / rho (SPEC §5).
#pragma once
#include "material/material.hpp"

namespace pbxshock {

// What the flux needs of a material: its EOS, its variable layout and the shear stiffness of
// its branches. Small on purpose: kernels capture it by value (a whole MaterialModel is ~2 KB).
struct FluxModel {
  EosParams eos;
  VarLayout vars;
  Real shear_modulus = 0;  // sum of the branch moduli
};

inline FluxModel flux_model(const MaterialModel& m) {
  FluxModel f;
  f.eos = m.eos;
  f.vars = m.vars;
  f.shear_modulus = shear_modulus(m.strength);
  return f;
}

struct Primitive {
  Real rho, u[3], e, p, c2;  // c2: c_L^2 (bulk c^2 for a fluid)
  Real S[6];                 // deviatoric stress, storage order of stress_component
};

// The fluid part of the recovery: density, velocity, internal energy, p and the bulk c^2, with
// S = 0. No loops, so a lane loop around it vectorises (the flux kernel's cell loads).
template <EosFamily F = EosFamily::any>
KOKKOS_FORCEINLINE_FUNCTION Primitive fluid_primitive(const FluxModel& m, const Real* q) {
  Primitive w;
  w.rho = q[cons::density];
  const Real inv_rho = 1.0 / w.rho;
  w.u[0] = q[cons::mom_x] * inv_rho;
  w.u[1] = q[cons::mom_y] * inv_rho;
  w.u[2] = q[cons::mom_z] * inv_rho;
  const Real kinetic = 0.5 * w.rho * (w.u[0] * w.u[0] + w.u[1] * w.u[1] + w.u[2] * w.u[2]);
  w.e = (q[cons::energy] - kinetic) * inv_rho;
  const EosForm f = eos_form<F>(m.eos, w.rho);
  w.p = f.curve.a + f.curve.b * w.e;
  w.c2 = eos_sound_speed_sq(f, w.rho, w.e, w.p);
  for (int c = 0; c < 6; ++c) w.S[c] = 0;
  return w;
}

// The solid part: S = sum_b (rho S_b) / rho and c_L^2 = c^2 + (4/3) G / rho.
KOKKOS_FORCEINLINE_FUNCTION void add_branch_stresses(const FluxModel& m, const Real* q, Primitive& w) {
  const VarLayout& v = m.vars;
  if (v.n_branches == 0) return;
  const Real inv_rho = 1.0 / w.rho;
  for (int b = 0; b < v.n_branches; ++b)
    for (int c = 0; c < v.n_stress; ++c) w.S[c] += q[v.stress(b, c)] * inv_rho;
  w.c2 += 4.0 / 3.0 * m.shear_modulus * inv_rho;
}

// q holds the conserved variables of one cell in the material's layout.
// F: the EOS fixed at compile time (see eos_form). NV: the size of q when the caller knows it
// at compile time; a 5-variable state has no branch stresses to read.
template <EosFamily F = EosFamily::any, int NV = max_flux_variables>
KOKKOS_FORCEINLINE_FUNCTION Primitive primitive_from_conserved(const FluxModel& m, const Real* q) {
  Primitive w = fluid_primitive<F>(m, q);
  if constexpr (NV > cons::count) add_branch_stresses(m, q, w);
  return w;
}

template <int DIR>
KOKKOS_FORCEINLINE_FUNCTION void material_flux(const Primitive& w, const Real* q, int nvar, Real* f) {
  const Real un = w.u[DIR];
  f[cons::density] = q[cons::density] * un;
  Real work = 0;  // S_in u_i
  for (int d = 0; d < 3; ++d) {
    const Real s = w.S[stress_component(d, DIR)];
    f[cons::momentum(d)] = q[cons::momentum(d)] * un - s;
    work += s * w.u[d];
  }
  f[cons::momentum(DIR)] += w.p;
  f[cons::energy] = (q[cons::energy] + w.p) * un - work;
  for (int n = cons::count; n < nvar; ++n) f[n] = q[n] * un;
}

// Whether a cell's state lies in the EOS's domain: positive density, real sound speed, finite
// values (NaN fails every comparison, so the tests are written to catch it). One predicate for
// the time-step check on the device and the bad-cell report on the host.
KOKKOS_FORCEINLINE_FUNCTION bool admissible(const Primitive& w, Real total_energy) {
  return w.rho > 0 && w.c2 > 0 && w.p - w.p == 0 && total_energy - total_energy == 0;
}

template <int DIR>
KOKKOS_FORCEINLINE_FUNCTION Real signal_speed(const Primitive& w) {
  return math::fabs(w.u[DIR]) + math::sqrt(w.c2 > 0 ? w.c2 : 0.0);
}

}  // namespace pbxshock
