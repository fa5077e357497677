// One side of an interface as the ghost-fluid kernels see it: a material's state (at a probe,
// or at a cell) resolved along the interface normal N. The extension
// (gfm/ghost_fluid_extension.cpp) builds its Riemann problem from two of these; contact
// closure (gfm/contact_closure.cpp) asks the pair's law about the same acoustic contact.
#pragma once
#include "flux/material_flux.hpp"
#include "strength/strength_model.hpp"

namespace pbxshock {

// The normal stress n . S . n of a deviator stored as stress_component orders it (components
// a 2D run does not store are zero in Primitive::S).
KOKKOS_INLINE_FUNCTION Real normal_component(const Real* S, const Real* n) {
  Real s = 0;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) s += n[a] * S[stress_component(a, b)] * n[b];
  return s;
}

// The primitive state, its velocity along N and its normal stress (tension positive).
struct ProbeSide {
  Primitive w;
  Real un, sigma_nn;
};

KOKKOS_INLINE_FUNCTION ProbeSide probe_side(const FluxModel& fm, const Real* q, const Real* N) {
  ProbeSide s;
  s.w = primitive_from_conserved(fm, q);
  s.un = s.w.u[0] * N[0] + s.w.u[1] * N[1] + s.w.u[2] * N[2];
  s.sigma_nn = -s.w.p + normal_component(s.w.S, N);
  return s;
}

}  // namespace pbxshock
