// Initial conditions as point functions of position: uniform state, a planar Riemann problem,
// planar layers (Woodward & Colella's interacting blast waves, JCP 54 (1984)), four quadrants
// (2D Riemann problems, Lax & Liu 1998), a round blast region (Sedov) and the isentropic vortex
// (Yee, Sandham & Djomehri 1999; Shu 1998, "Essentially non-oscillatory ... schemes", §4.2).
#pragma once
#include "core/types.hpp"

namespace pbxshock {

enum class InitialKind : int { uniform = 0, shock_tube = 1, quadrants = 2, isentropic_vortex = 3, layers = 4, blast = 5 };

struct FlowState {
  Real rho = 1, u[3] = {0, 0, 0}, p = 1;
  Real T = 0;  // K; when positive the state is (rho, T) and p is not used
};

struct InitialCondition {
  InitialKind kind = InitialKind::uniform;
  FlowState state[4];        // uniform: [0]; shock tube: [0] low side, [1] high side;
                             // quadrants: [0] NE, [1] NW, [2] SW, [3] SE; layers: low to high;
                             // blast: [0] ambient, [1] inside the radius
  int direction = 0;         // shock tube and layer normal
  Real split[3] = {0, 0, 0}; // shock tube position / quadrant corner / blast centre (m)
  Real layer_bounds[3] = {0, 0, 0};  // layers: upper bound of layers 0, 1, 2 (m)
  int n_layers = 3;
  Real blast_radius = 0;     // m
  int dim = 3;               // blast: directions of the mesh (the distance ignores the others)
  Real vortex_strength = 5;  // beta
  Real vortex_center[2] = {5, 5};
  Real gamma = 1.4;          // the vortex is isentropic for this gamma
};

KOKKOS_INLINE_FUNCTION FlowState initial_state(const InitialCondition& ic, const Real x[3]) {
  switch (ic.kind) {
    case InitialKind::uniform: return ic.state[0];
    case InitialKind::shock_tube: return x[ic.direction] < ic.split[ic.direction] ? ic.state[0] : ic.state[1];
    case InitialKind::layers: {
      int n = 0;
      while (n + 1 < ic.n_layers && x[ic.direction] >= ic.layer_bounds[n]) ++n;
      return ic.state[n];
    }
    case InitialKind::blast: {
      Real r2 = 0;
      for (int d = 0; d < ic.dim; ++d) r2 += (x[d] - ic.split[d]) * (x[d] - ic.split[d]);
      return r2 <= ic.blast_radius * ic.blast_radius ? ic.state[1] : ic.state[0];
    }
    case InitialKind::quadrants: {
      const bool east = x[0] >= ic.split[0], north = x[1] >= ic.split[1];
      return ic.state[north ? (east ? 0 : 1) : (east ? 3 : 2)];
    }
    case InitialKind::isentropic_vortex: {
      // Ambient rho = p = T = 1 (T = p / rho), velocity state[0].u; entropy p / rho^gamma = 1.
      const Real pi = 3.14159265358979323846, g = ic.gamma, b = ic.vortex_strength;
      const Real dx = x[0] - ic.vortex_center[0], dy = x[1] - ic.vortex_center[1];
      const Real r2 = dx * dx + dy * dy;
      const Real f = math::exp(0.5 * (1.0 - r2));
      FlowState s = ic.state[0];
      s.u[0] += -b / (2 * pi) * f * dy;
      s.u[1] += b / (2 * pi) * f * dx;
      const Real temperature = 1.0 - (g - 1.0) * b * b / (8.0 * g * pi * pi) * f * f;
      s.rho = math::pow(temperature, 1.0 / (g - 1.0));
      s.p = s.rho * temperature;
      return s;
    }
  }
  return ic.state[0];
}

}  // namespace pbxshock
