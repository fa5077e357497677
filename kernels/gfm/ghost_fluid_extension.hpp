// The ghost-fluid extension of one material (SPEC §4; issue 9, item 3): before each stage,
// every cell of material m's ghost band (levelset phi_m in [-depth, 0)) gets the state m would
// have there if the interface were a Riemann problem along its normal (the Riemann ghost fluid
// method: Liu, Khoo & Yeo, JCP 190 (2003) 651; probes as in Sambasivan & Udaykumar, AIAA J.
// 47 (2009) 2907). For a ghost cell at x with unit normal n = grad phi_m / |grad phi_m|:
//   closest interface point  x_G = x - phi_m n
//   probe in m               x_a = x_G + delta n     (delta = 1.5 cells)
//   probe across             x_b = x_G - delta n, in the material k != m of largest phi_k
//                            there if phi_k(x_b) > 0, else void
// A Riemann problem along N = -n (from m to k) between the two probe states gives the normal
// velocity u* and normal stress sigma* (tension positive) of the interface:
//   two fluids:         the exact Riemann problem (gfm/exact_interface_riemann.hpp), which
//                        also gives m's star density;
//   a solid on a side:  the acoustic contact of the impedances rho c_L (interface_riemann.hpp),
//                        sigma_nn = -p + n.S.n;
//   void (or sides that separate): the acoustic release to sigma* = 0.
// Whether the contact holds is the pair's law at the cell (interface_laws.hpp): bonded (with
// tension up to the cohesive strength; beyond it the cell's bond state records a debonding),
// or unilateral (only touching surfaces that do not pull). Where it does not hold, the free-
// surface release is used. Every contact is frictionless. The ghost state of m is
//   velocity = m's tangential velocity + u* N (the tangential velocity may jump);
//   rho S_b and rho Y from m's probe (extrapolated from m's own side), each branch's shear
//     traction on the interface plane negated, so the face between real and ghost cells
//     carries none;
//   p = n.S.n - sigma*, so the ghost's normal stress is the interface's;
//   rho = the exact star density, or rho_m - (sigma* - sigma_m) / c_L^2 (at least rho_m / 2).
// Cells deeper than the band take the material's far state, so every cell of the pack stays
// admissible and no kernel sees garbage; no real cell's flux reads them.
#pragma once
#include "core/patch_shape.hpp"
#include "gfm/ghost_fluid_materials.hpp"
#include "gfm/interface_laws.hpp"

namespace pbxshock {

struct GhostBand {
  Real depth;           // m: cells with -depth <= phi < 0 get a ghost state
  Real probe_distance;  // m: delta
};

// Writes material m's ghost band and far cells, interior cells only: the caller exchanges
// halos afterwards; laws.state is read and written at the same cells. phi: (patch, material, k, j, i) with filled ghosts; every pack's real
// cells and halos must be filled (the probes read up to depth + delta + 1 cell away).
void extend_ghost_states(const PatchShape& shape, const RealView2& dx, const Pack5& phi,
                         const GhostFluidMaterials& materials, int m, const GhostBand& band,
                         const InterfaceLaws& laws);

}  // namespace pbxshock
