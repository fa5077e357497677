// The global stable time step. The largest rate sum_d (|u_d| + c) / dx_d over all interior
// cells bounds dt = cfl / rate. Summing over directions (rather than taking the worst single
// direction) is the conservative multi-D choice and keeps CFL 0.5 stable for ENO3-RK3.
// A cell with non-positive density, an imaginary sound speed or a non-finite value returns
// rate = bad_state_rate, so the caller can stop and say where.
#pragma once
#include "core/patch_shape.hpp"
#include "eos/eos.hpp"

namespace pbxshock {

constexpr Real bad_state_rate = 1e300;

// Largest signal rate (1/s) over this rank's interior cells.
Real max_signal_rate(const EosParams& eos, const PatchShape& shape, const Pack5& u,
                     const RealView2& dx);

}  // namespace pbxshock
