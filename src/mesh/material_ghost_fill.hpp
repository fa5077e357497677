// How one material's pack has its ghost cells filled, beyond what the mesh's halo plan holds
// for every pack alike: the material's own variable layout (a wall flips its shear stresses),
// the piston inflow state it takes (several materials: only the piston's material takes the
// mesh's, the others zero gradient), and its EOS for releasing free-surface sides. The solver
// fills with it before every stage, and a regrid fills the old parents with the same rule
// before prolonging them, so a new child sees the ghosts its parent's stages saw.
#pragma once
#include "flux/material_flux.hpp"
#include "mesh/mesh.hpp"

namespace pbxshock {

struct MaterialGhostFill {
  FluxModel model;            // model.vars: the pack's layout; the EOS releases free surfaces
  RealView1 side_inflow;      // (12): per side, inflow density and energy (ghost_map.hpp); empty: the mesh's
  bool free_surfaces = false;  // the mesh has free_surface sides: release them with `model`
};

// The rule of a material on `mesh`, with the mesh's own inflow states.
MaterialGhostFill material_ghost_fill(const Mesh& mesh, const FluxModel& model);

// exchange_halos in the rule's layout, with its inflow states swapped into the plan for this
// exchange (the plan is shared by every material's pack) and put back after, then the
// free-surface release. only_patches, layers, deep_patches: as exchange_halos.
void fill_material_ghosts(HaloPlan& plan, const Pack5& u, const MaterialGhostFill& rule,
                          const IntView1& only_patches = IntView1(), GhostLayers layers = GhostLayers::all,
                          const IntView1& deep_patches = IntView1());

}  // namespace pbxshock
