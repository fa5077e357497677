// Launcher for the conservative finite-difference flux divergence in one direction:
// ENO3 reconstruction of local Lax-Friedrichs split fluxes (Shu & Osher, JCP 83 (1989)),
// component-wise or, for the hydrodynamic variables, characteristic-wise.
#pragma once
#include "core/patch_set.hpp"
#include "material/material.hpp"

namespace pbxshock {

// Scheme constants chosen in the deck (Numerics).
struct SchemeParams {
  Real eno3_bias = 1.0;  // see recon/eno3.hpp
  // Blend face fluxes toward first-order LLF where a cell would leave the EOS's admissible set
  // (flux/positivity_limiter.hpp).
  bool positivity_limiter = true;
  // Reconstruct rho, rho u, E in the characteristic fields of each face's mean state
  // (recon/characteristic.hpp); stresses stay component-wise. Species fluxes follow the
  // mass flux in both (flux/species_flux.hpp).
  bool characteristic = false;
};

// du = -(F_{i+1/2} - F_{i-1/2}) / dx_DIR over the interior, added to du when `accumulate`,
// else assigned. u must have its ghosts filled. dx is (patch, dir). stage_dt is the time step
// of the forward-Euler stage du will be applied with: the positivity limiter needs it (0
// leaves the fluxes unlimited). Only the patches of `patches` are visited.
// boundary_faces, when given (boundary_face_fluxes below): each visited patch's face fluxes
// on its two boundary faces along DIR are stored there too, as the divergence used them
// (after the positivity limiter), for the flux correction of a refined mesh.
template <int DIR>
void add_flux_divergence(const MaterialModel& mat, const SchemeParams& scheme, const PatchShape& shape, const Pack5& u,
                         const RealView2& dx, const Pack5& du, bool accumulate, Real stage_dt = 0,
                         const PatchSet& patches = PatchSet(), const Pack5& boundary_faces = Pack5());

// Room for the boundary face fluxes along `dir` of np patches: (patch, low/high face,
// transported variable (flux/transported_variables.hpp: the order of its `var` list),
// a, b), where a and b are the interior cell indices across dir counted from the first
// interior cell (j, k for x; i, k for y; i, j for z).
Pack5 boundary_face_fluxes(const MaterialModel& mat, const PatchShape& shape, int dir, int np);

// The characteristic-wise variant on its own (add_flux_divergence calls it when
// scheme.characteristic is set); compiled in characteristic_flux_divergence.cpp.
template <int DIR>
void add_characteristic_flux_divergence(const MaterialModel& mat, const SchemeParams& scheme, const PatchShape& shape,
                                        const Pack5& u, const RealView2& dx, const Pack5& du, bool accumulate,
                                        Real stage_dt, const PatchSet& patches, const Pack5& boundary_faces);

}  // namespace pbxshock
