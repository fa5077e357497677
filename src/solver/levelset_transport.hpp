// Host driver of the levelsets on one mesh: a pack (patch, levelset, k, j, i) of signed
// distances, their initial fill from shapes, TVD-RK3 transport with a given velocity in a
// narrow band, and reinitialization to a signed distance. The ghost cells are filled through
// the mesh's halo plan, whose buffers must hold at least as many values per cell as there are
// levelsets.
#pragma once
#include "geometry/device_shape.hpp"
#include "mesh/mesh.hpp"

namespace pbxshock {

struct LevelsetSettings {
  Real band_cells = 6;          // narrow-band half-width, in cells of the smallest spacing
  Real reinit_cfl = 0.3;        // pseudo-time step / smallest spacing
  int reinit_iterations = 10;   // TVD-RK3 pseudo-time steps per reinitialization
  // Reinitialize only the patches where some levelset is inside its band (the others are
  // held at +-band and would not change: the same result bit for bit).
  bool skip_far_patches = false;
};

class LevelsetTransport {
 public:
  LevelsetTransport(Mesh& mesh, int count, const LevelsetSettings& settings);

  Pack5 phi() const { return phi_; }
  Real band() const { return band_; }
  // Levelset `component` from a shape's signed distance, then held to the band.
  void fill(int component, const DeviceShape& shape);
  // One TVD-RK3 step of dt with velocity (patch, direction, k, j, i), held constant over it.
  void advance(int component, Real dt, const Pack5& velocity);
  // settings.reinit_iterations pseudo-time steps toward a signed distance, contour held: of
  // one levelset, or of every one together (one halo exchange and one stage stream per
  // pseudo-stage for all of them: a quarter less work than one after another, for two).
  void reinitialize(int component);
  void reinitialize_all();
  void fill_ghosts(GhostLayers layers = GhostLayers::all);
  // Transport in the stages of a flow solver's TVD-RK3 step, every levelset with its own
  // material's velocity of that stage: stage_rate for each component (ghosts filled), then
  // stage_combine. end_step holds every component to the band and fills the ghosts.
  void stage_rate(int component, const Pack5& velocity);
  void stage_combine(int stage, Real dt);
  void end_step();

 private:
  Mesh& mesh_;
  LevelsetSettings settings_;
  Real band_, h_;
  CellCentres centres_;
  Pack5 phi_, start_, rate_, distance0_;  // distance0_: the estimate of the reinitialization start
  IntView1 near_, near_ids_;  // scratch of the patch scan
  void reinitialize_components(int first, int last);  // components [first, last)
};

}  // namespace pbxshock
