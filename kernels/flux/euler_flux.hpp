// Point functions of the Euler equations in direction DIR (0, 1, 2): primitive recovery from
// the conserved state, the physical flux and the signal speed |u_DIR| + c. Written once for
// any direction, so a 3D run needs no new kernels.
#pragma once
#include "core/variables.hpp"
#include "eos/eos.hpp"

namespace pbxshock {

struct Primitive {
  Real rho, u[3], p, c2;
};

// u[] holds the conserved variables of one cell in cons:: order.
KOKKOS_INLINE_FUNCTION Primitive primitive_from_conserved(const EosParams& eos, const Real* q) {
  Primitive w;
  w.rho = q[cons::density];
  const Real inv_rho = 1.0 / w.rho;
  w.u[0] = q[cons::mom_x] * inv_rho;
  w.u[1] = q[cons::mom_y] * inv_rho;
  w.u[2] = q[cons::mom_z] * inv_rho;
  const Real kinetic = 0.5 * w.rho * (w.u[0] * w.u[0] + w.u[1] * w.u[1] + w.u[2] * w.u[2]);
  const Real e = (q[cons::energy] - kinetic) * inv_rho;
  w.p = eos_pressure(eos, w.rho, e);
  w.c2 = eos_sound_speed_sq(eos, w.rho, w.p);
  return w;
}

// Physical flux F_DIR(q) of mass, momentum and total energy.
template <int DIR>
KOKKOS_INLINE_FUNCTION void euler_flux(const Primitive& w, const Real* q, Real* f) {
  const Real un = w.u[DIR];
  f[cons::density] = q[cons::density] * un;
  f[cons::mom_x] = q[cons::mom_x] * un;
  f[cons::mom_y] = q[cons::mom_y] * un;
  f[cons::mom_z] = q[cons::mom_z] * un;
  f[cons::momentum(DIR)] += w.p;
  f[cons::energy] = (q[cons::energy] + w.p) * un;
}

// Whether a cell's state lies in the EOS's domain: positive density, real sound speed, finite
// values (NaN fails every comparison, so the tests are written to catch it). One predicate for
// the time-step check on the device and the bad-cell report on the host.
KOKKOS_INLINE_FUNCTION bool admissible(const Primitive& w, Real total_energy) {
  return w.rho > 0 && w.c2 > 0 && w.p - w.p == 0 && total_energy - total_energy == 0;
}

template <int DIR>
KOKKOS_INLINE_FUNCTION Real signal_speed(const Primitive& w) {
  return math::fabs(w.u[DIR]) + math::sqrt(w.c2 > 0 ? w.c2 : 0.0);
}

}  // namespace pbxshock
