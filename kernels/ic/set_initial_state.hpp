// Launcher that fills a conserved-state pack from an InitialCondition at cell centres.
#pragma once
#include "core/patch_shape.hpp"
#include "eos/eos.hpp"
#include "ic/initial_states.hpp"

namespace pbxshock {

// x0 is (patch, dir): lower corner of each patch's interior; dx is (patch, dir).
void set_initial_state(const InitialCondition& ic, const EosParams& eos, const PatchShape& shape,
                       const RealView2& x0, const RealView2& dx, const Pack5& u);

}  // namespace pbxshock
