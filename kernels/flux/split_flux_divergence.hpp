// Launchers for the conservative finite-difference flux divergence in one direction:
// ENO3 reconstruction of local Lax-Friedrichs split fluxes (Shu & Osher, JCP 83 (1989)),
// applied component-wise. Three kernels per direction: cell fluxes, face fluxes, divergence.
#pragma once
#include "core/patch_shape.hpp"
#include "eos/eos.hpp"

namespace pbxshock {

// Scheme constants chosen in the deck (Numerics).
struct SchemeParams {
  Real eno3_bias = 1.0;  // see recon/eno3.hpp
};

// Scratch packs, allocated once per mesh and reused by every stage.
struct FluxScratch {
  Pack5 cell_flux;    // F_DIR at cells, (patch, var, k, j, i)
  Pack4 cell_speed;   // |u_DIR| + c at cells
  Pack5 face_flux;    // numerical flux at face i-1/2 stored at index i
};

FluxScratch allocate_flux_scratch(int np, int nvar, const PatchShape& shape);

// dU = -(F_{i+1/2} - F_{i-1/2}) / dx_DIR, added to dU when `accumulate`, else assigned.
// dx is (patch, dir).
template <int DIR>
void add_flux_divergence(const EosParams& eos, const SchemeParams& scheme, const PatchShape& shape, const Pack5& u,
                         const RealView2& dx, FluxScratch& scratch, const Pack5& du,
                         bool accumulate);

}  // namespace pbxshock
