// Kernel of the TVD-RK3 stage combination over all interior cells and variables.
#include "update/rk3_stage.hpp"

namespace pbxshock {

void rk3_combine(const Rk3Weights& w, Real dt, const Pack5& u0, const Pack5& du, const Pack5& u) {
  // One contiguous stream over the whole pack, ghosts included (they are refilled before they
  // are read): 3x faster than a tiled loop over the interior, which touches 4 x nvar short rows
  // at a time. du must be finite in the ghosts (it is allocated zeroed and only the interior is
  // ever written).
  const Real a = w.a, b = w.b;
  Real* uu = u.data();
  const Real* uu0 = u0.data();
  const Real* ddu = du.data();
  par_for_1d("rk3_combine", long(u.span()), KOKKOS_LAMBDA(const long n) { uu[n] = a * uu0[n] + b * (uu[n] + dt * ddu[n]); });
}

void rk3_first_stage(Real dt, const Pack5& u, const Pack5& du, const Pack5& u0) {
  // Weights (0, 1): the copy of the step's initial state rides along in the same stream
  // (a separate deep copy cost another read and write of the whole pack).
  Real* uu = u.data();
  Real* uu0 = u0.data();
  const Real* ddu = du.data();
  par_for_1d("rk3_first_stage", long(u.span()), KOKKOS_LAMBDA(const long n) {
    const Real start = uu[n];
    uu0[n] = start;
    uu[n] = start + dt * ddu[n];
  });
}

}  // namespace pbxshock
