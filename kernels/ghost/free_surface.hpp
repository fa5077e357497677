// The traction-free boundary (`free_surface`): a side of the domain that borders void, through
// which material may leave (an Eulerian free surface moves). Its ghost cells hold the state the
// boundary cell reaches when it is released to zero normal traction, so that the face between
// them carries sigma . n = 0 and the release wave runs back into the material.
//
// The released state is the acoustic (linearised) solution of the half Riemann problem against
// void, the ghost-fluid method's interface state (Fedkiw, Aslam, Merriman & Osher, JCP 152
// (1999); SPEC §4 uses the elastic impedance rho c_L for solids):
//   sigma_nn = -p + S_nn -> 0:    u_n* = u_n - sigma_nn / (rho c_L)   (outward positive)
//                                 rho* = rho + sigma_nn / c_L^2       (at least rho / 2)
//                                 p*   = S_nn                          (so -p* + S_nn = 0)
// with S kept, the shear components with one index normal to the side negated (no shear
// traction: their face average vanishes), tangential velocity, Y and S unchanged.
#pragma once
#include "flux/material_flux.hpp"
#include "strength/strength_model.hpp"

namespace pbxshock {

// Replaces the conserved state q (the boundary cell's copy) by its release to zero normal
// traction across the side normal to `d`; `outward` is +1 on a high side, -1 on a low side.
// A state outside the EOS's domain is left as it is (the time-step check reports its cell).
KOKKOS_INLINE_FUNCTION void release_to_free_surface(const FluxModel& m, int d, Real outward, Real* q) {
  const Primitive w = primitive_from_conserved(m, q);
  if (!(w.rho > 0 && w.c2 > 0)) return;
  const Real S_nn = w.S[d];
  const Real sigma_nn = -w.p + S_nn;
  const Real impedance = w.rho * math::sqrt(w.c2);
  Real u[3] = {w.u[0], w.u[1], w.u[2]};
  u[d] = outward * (outward * w.u[d] - sigma_nn / impedance);
  // The linear estimate overshoots a strong release; half the density bounds it well inside
  // the EOS's domain (a release from 36 GPa in HMX ends near rho0, about 0.6 rho).
  const Real rho_lin = w.rho + sigma_nn / w.c2;
  const Real rho = rho_lin > 0.5 * w.rho ? rho_lin : 0.5 * w.rho;
  const EosForm f = eos_form(m.eos, rho);
  const Real e = (S_nn - f.curve.a) / f.curve.b;
  const Real ratio = rho / w.rho;
  q[cons::density] = rho;
  Real kinetic = 0;
  for (int k = 0; k < 3; ++k) {
    q[cons::momentum(k)] = rho * u[k];
    kinetic += 0.5 * rho * u[k] * u[k];
  }
  q[cons::energy] = rho * e + kinetic;
  const VarLayout& v = m.vars;
  for (int n = cons::count; n < v.nvar; ++n) q[n] *= ratio;  // rho S_b and rho Y: S and Y kept
  for (int b = 0; b < v.n_branches; ++b)
    for (int c = 3; c < v.n_stress; ++c) {
      const bool has_d = c == 3 ? d < 2 : c == 4 ? d != 1 : d > 0;  // xy, xz, yz
      if (has_d) q[v.stress(b, c)] = -q[v.stress(b, c)];
    }
}

}  // namespace pbxshock
