// TVD-RK3 (Shu & Osher, JCP 77 (1988), eq. 2.18) stage combination:
//   u <- a * u0 + b * (u + dt * du)
// with (a, b) = (0, 1), (3/4, 1/4), (1/3, 2/3) for the three stages.
#pragma once
#include "core/patch_shape.hpp"

namespace pbxshock {

struct Rk3Weights {
  Real a, b;
};
constexpr Rk3Weights rk3_stage_weights[3] = {{0.0, 1.0}, {0.75, 0.25}, {1.0 / 3.0, 2.0 / 3.0}};

// Streams over the whole pack, ghosts included; du must be finite there (allocate it zeroed).
void rk3_combine(const Rk3Weights& w, Real dt, const Pack5& u0, const Pack5& du, const Pack5& u);

}  // namespace pbxshock
