// Levelset transport and reinitialization as TVD-RK3 stages of the levelset kernels.
#include "solver/levelset_transport.hpp"

#include <algorithm>

#include "levelset/levelset_advection.hpp"
#include "levelset/material_patches.hpp"
#include "levelset/reinitialization.hpp"
#include "mesh/halo_plan.hpp"
#include "mesh/cell_centres_of.hpp"
#include "update/rk3_stage.hpp"

namespace pbxshock {

LevelsetTransport::LevelsetTransport(Mesh& mesh, int count, const LevelsetSettings& settings)
    : mesh_(mesh), settings_(settings) {
  const PatchShape& s = mesh.shape();
  const int np = mesh.num_local();
  auto alloc = [&](const char* label) { return Pack5(std::string(label), np, count, s.total(2), s.total(1), s.total(0)); };
  phi_ = alloc("levelsets");
  start_ = alloc("levelsets_stage_start");
  rate_ = alloc("levelsets_rate");
  distance0_ = alloc("levelset_distance_estimate");
  near_ = IntView1("levelset_patch_near_contour", np);
  near_ids_ = IntView1("levelset_patches_near_contour", np);
  centres_ = cell_centres_of(mesh);
  // The finest spacing of the tree, the same on every rank (a rank's own patches may all be
  // coarser, or none): the band is measured in the cells where the interfaces lie.
  h_ = Real(mesh.finest_spacing());
  band_ = settings.band_cells * h_;
}

void LevelsetTransport::fill_ghosts(GhostLayers layers) { exchange_halos(mesh_.halo(), phi_, layers); }

void LevelsetTransport::fill(int component, const DeviceShape& shape) {
  fill_signed_distance(shape, mesh_.shape(), centres_, phi_, component);
  clamp_outside_band(mesh_.shape(), phi_, component, band_);
  fill_ghosts();
}

// The stage combinations below stream over every component: the rates of the components not
// being moved must be zero, so each driver clears them first.
void LevelsetTransport::advance(int component, Real dt, const Pack5& velocity) {
  Kokkos::deep_copy(rate_, 0.0);
  for (int stage = 0; stage < 3; ++stage) {
    fill_ghosts();
    levelset_advection_rate(mesh_.shape(), mesh_.dx(), phi_, component, velocity, band_, rate_);
    if (stage == 0) rk3_first_stage(dt, phi_, rate_, start_);
    else rk3_combine(rk3_stage_weights[stage], dt, start_, rate_, phi_);
  }
  clamp_outside_band(mesh_.shape(), phi_, component, band_);
  fill_ghosts();
}

void LevelsetTransport::reinitialize(int component) { reinitialize_components(component, component + 1); }

void LevelsetTransport::reinitialize_all() { reinitialize_components(0, int(phi_.extent(1))); }

void LevelsetTransport::reinitialize_components(int first, int last) {
  fill_ghosts();
  Kokkos::deep_copy(rate_, 0.0);
  for (int c = first; c < last; ++c) estimate_distance(mesh_.shape(), mesh_.dx(), phi_, c, distance0_);
  PatchSet patches;
  if (settings_.skip_far_patches) {
    mark_patches_near_contour(mesh_.shape(), phi_, band_, near_);
    patches = patch_set_from_flags(near_, near_ids_);
  }
  const Real dtau = settings_.reinit_cfl * h_;
  for (int it = 0; it < settings_.reinit_iterations; ++it)
    for (int stage = 0; stage < 3; ++stage) {
      // The rate reads 3 ghost layers, current at every stage (the combination streams over the
      // halos too, so without a fill they would hold a blend of two stages' values, and the
      // result would depend on where the patch boundaries lie); the last fill refills them all.
      if (stage > 0 || it > 0) fill_ghosts(GhostLayers::stencil);
      for (int c = first; c < last; ++c)
        reinitialization_rate(mesh_.shape(), mesh_.dx(), distance0_, phi_, c, band_, rate_, patches);
      if (stage == 0) rk3_first_stage(dtau, phi_, rate_, start_, patches);
      else rk3_combine(rk3_stage_weights[stage], dtau, start_, rate_, phi_, patches);
    }
  for (int c = first; c < last; ++c) {
    hold_far_cells_at_band(mesh_.shape(), distance0_, phi_, c, band_);
    clamp_outside_band(mesh_.shape(), phi_, c, band_);
  }
  fill_ghosts();
}

void LevelsetTransport::stage_rate(int component, const Pack5& velocity) {
  levelset_advection_rate(mesh_.shape(), mesh_.dx(), phi_, component, velocity, band_, rate_);
}

void LevelsetTransport::stage_combine(int stage, Real dt) {
  if (stage == 0) rk3_first_stage(dt, phi_, rate_, start_);
  else rk3_combine(rk3_stage_weights[stage], dt, start_, rate_, phi_);
}

void LevelsetTransport::end_step() {
  for (int c = 0; c < int(phi_.extent(1)); ++c) clamp_outside_band(mesh_.shape(), phi_, c, band_);
  fill_ghosts();
}

}  // namespace pbxshock
