// Launcher that fills a conserved-state pack from an InitialCondition at cell centres: the
// material starts unstressed and, when reactive, as pure HMX (Y = 1, 0, 0, 0).
#pragma once
#include "core/patch_shape.hpp"
#include "ic/initial_states.hpp"
#include "material/material.hpp"

namespace pbxshock {

// x0 is (patch, dir): lower corner of each patch's interior; dx is (patch, dir).
void set_initial_state(const InitialCondition& ic, const MaterialModel& m, const PatchShape& shape,
                       const RealView2& x0, const RealView2& dx, const Pack5& u);

}  // namespace pbxshock
