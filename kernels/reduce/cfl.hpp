// The global stable time step. The largest rate sum_d (|u_d| + c_L) / dx_d over all interior
// cells bounds dt = cfl / rate (c_L includes the elastic shear stiffness of a solid). Summing
// over directions (rather than taking the worst single direction) is the conservative multi-D
// choice and keeps CFL 0.5 stable for ENO3-RK3. Explicit diffusion (viscosity, conduction)
// adds nu sum_d 2 / dx_d^2, nu the larger of 4 eta / (3 rho) and k / (rho c_p): with
// cfl <= 1 this keeps the RK3 diffusion step inside its stability interval.
// A cell with non-positive density, an imaginary sound speed or a non-finite value returns
// rate = bad_state_rate, so the caller can stop and say where.
#pragma once
#include "core/patch_set.hpp"
#include "core/patch_shape.hpp"
#include "material/material.hpp"

namespace pbxshock {

constexpr Real bad_state_rate = 1e300;

// The cells of one material among several (the ghost-fluid method): its real cells (levelset
// phi(p, component, ...) >= 0) and its ghost band (phi >= -ghost_depth) count for the time
// step; a ghost-band cell outside the EOS's domain is skipped, not reported (it is rebuilt
// before the next stage), and cells deeper outside do not count. component < 0: every cell.
// `patches`: the patches that can hold such a cell (the material's active patches); the others
// are not visited.
struct MaterialCells {
  Pack5 phi;
  int component = -1;
  Real ghost_depth = 0;
  PatchSet patches;
};

// Largest signal rate (1/s) over this rank's interior cells (of one material's cells).
Real max_signal_rate(const MaterialModel& m, const PatchShape& shape, const Pack5& u, const RealView2& dx,
                     const MaterialCells& cells = MaterialCells());

}  // namespace pbxshock
