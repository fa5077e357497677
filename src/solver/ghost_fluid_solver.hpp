// The multi-material solver on one rank's patches: one HydroSolver (pack, stages, chemistry,
// time step) per material, coupled through the ghost-fluid method (SPEC §4): each material's
// levelset moves with its own velocity in the same TVD-RK3 stages as the flow, and before
// every stage every material's ghost band is filled from interface Riemann problems
// (gfm/ghost_fluid_extension.hpp). After each step the levelsets are held apart (non-
// penetration) and reinitialized to signed distances at most reinit_interval steps after the
// last reinitialization, and sooner when the interfaces may have travelled half a cell since
// it: the levelset band beyond the ghost band holds the far state at rest and does not move,
// so the interface must not come within ENO3's reach (3 cells) of it (see step()).
//
// Each pair of materials meets by its InterfaceLaw (gfm/interface_laws.hpp): bonded with a
// cohesive strength, debonding for good where the interfacial tension exceeds it, or
// unilateral; after each step the bond state is carried with the interfaces
// (gfm/interface_state_transport.hpp) and touching surfaces are closed into contacts
// (gfm/contact_closure.hpp). Chemistry runs in each material's own cells only. On a refined
// mesh the band, probes and gaps are measured in the finest cells, where every interface must
// lie (the levelset-band refinement criterion keeps them there; check_interface_levels stops
// a run where one escapes). Not done yet: an extension velocity over the whole band, which
// would let the levelsets go longer without reinitialization.
// Tested by unit_tests/test_ghost_fluid.cpp; decks run it through run/multi_material_run.hpp.
#pragma once
#include <array>
#include <memory>
#include <vector>

#include "gfm/ghost_fluid_extension.hpp"
#include "gfm/interface_laws.hpp"
#include "solver/hydro_solver.hpp"
#include "solver/levelset_transport.hpp"

namespace pbxshock {

struct GhostFluidMaterial {
  MaterialModel model;
  // The conserved state (in the model's layout) its cells far outside it hold: an admissible
  // state at rest (the outer levelset band moves with its velocity), never read by a real
  // cell's flux.
  std::vector<Real> far_state;
  // own_inflow: the piston inflow state (density, specific internal energy per side; density
  // 0: zero gradient) this material's pack takes instead of the mesh's (HydroSolver::set_piston_inflow).
  bool own_inflow = false;
  std::array<double, 6> inflow_density{}, inflow_energy{};
};

// How materials a and b meet: bonded (cohesive_strength in Pa, 0: any tension debonds) or
// never bonded.
struct InterfaceLaw {
  int a = 0, b = 1;
  bool bonded = true;
  double cohesive_strength = 0;
};

struct GhostFluidSettings {
  double cfl = 0.5;
  double max_dt = 0;  // 0: no limit
  LevelsetSettings levelset;
  int reinit_interval = 5;  // at most this many steps between reinitializations; 0: no schedule
  std::vector<InterfaceLaw> interfaces;  // pairs not listed are bonded without cohesion
  double contact_gap_cells = 0.5;        // surfaces closer than this (in cells) touch
  // Update each material only on the patches its levelset reaches within the ghost band and
  // two cells (the results are the same bit for bit: the other patches hold its far state),
  // and reinitialize the levelsets only on patches near a contour (levelset.skip_far_patches
  // is set from this).
  bool skip_far_patches = true;
};

class GhostFluidSolver {
 public:
  // The mesh needs shape().ng >= gfm_ghost_layers in every direction in use and a halo plan
  // whose buffers hold the largest material layout and one value per material.
  GhostFluidSolver(Mesh& mesh, const std::vector<GhostFluidMaterial>& materials, const SchemeParams& scheme,
                   const GhostFluidSettings& settings);

  int count() const { return int(solvers_.size()); }
  Pack5 conserved(int m) const { return solvers_[m]->conserved(); }
  const MaterialModel& material(int m) const { return solvers_[m]->material(); }
  // The levelsets: (patch, material, k, j, i), > 0 inside. Set them (fill or write, then
  // fill_ghosts) and every material's state everywhere before the first step.
  LevelsetTransport& levelsets() { return levelsets_; }
  // Largest stable dt over every material's cells and ghost band, all ranks (collective).
  double stable_dt();
  void step(double dt);
  long steps() const { return steps_; }
  // Steps taken before (a restart, a regrid).
  void set_steps(long steps) { steps_ = steps; }
  // Where the next reinitialization stands: how far (in cells, at most) the interfaces
  // travelled since the last one, and how many steps ago it was (the schedule counts from
  // it). Checkpoints carry both, so that a restart reinitializes where the run did; a regrid,
  // which reinitializes, sets them to 0.
  double interface_travel() const { return travel_cells_; }
  long steps_since_reinitialization() const { return steps_since_reinit_; }
  void set_reinitialization_clock(double travel_cells, long steps_since) {
    travel_cells_ = travel_cells;
    steps_since_reinit_ = steps_since;
  }
  // The travel that forces a reinitialization: the ghost band's depth less ENO3's reach.
  double travel_limit_cells() const { return band_.depth / spacing_ - eno3_ghosts; }
  // How many reinitializations the steps of this solver did, and how many of them the travel
  // forced before the schedule was due (diagnostics).
  long reinitializations() const { return reinits_; }
  long travel_reinitializations() const { return travel_reinits_; }
  // How many local patches material m's last step updated, and which (1: updated).
  int active_patch_count(int m) const;
  std::vector<int> active_patch_flags(int m) const;
  const HydroSolver& material_solver(int m) const { return *solvers_[m]; }
  // Exchanges every pack's halos, extends every material into its ghost band and exchanges
  // again, so ghost bands are current (done by step; call it after setting the state).
  void fill_ghosts();
  // The bond state: (patch, 0, k, j, i), a bit per material pair (gfm/interface_laws.hpp),
  // set where that pair is not bonded. Checkpoints carry it; write it before fill_ghosts.
  Pack5 interface_state() const { return laws_.state; }
  // Marks (0/1, component 0 of out) the cells beside interfaces that started bonded and have
  // debonded; returns how many of this rank's cells lie on them (gfm/debonded_interface.hpp).
  long mark_debonded_cells(const Pack5& out) const;

 private:
  void set_interface_laws(const GhostFluidSettings& settings, double h);
  void close_interfaces();
  // Sets each material's active patches from the levelsets (settings_.skip_far_patches) and
  // the patches that may hold a ghost band (always on a refined mesh, for the check below).
  void select_active_patches();
  // Collective: throws CollectiveRunError where a patch coarser than the finest level may hold
  // a ghost band this step (interface_patches_).
  void check_interface_levels() const;
  // How far from a mid-surface the bond state is carried and gaps closed: the ghost band, its
  // probes and the contact gap.
  Real interface_reach() const { return band_.depth + band_.probe_distance + laws_.contact_gap; }

  Mesh& mesh_;
  GhostFluidSettings settings_;
  std::vector<std::unique_ptr<HydroSolver>> solvers_;
  LevelsetTransport levelsets_;
  GhostFluidMaterials device_;
  Real spacing_ = 0;  // the cell size (cells are square)
  GhostBand band_;
  InterfaceLaws laws_;
  bool any_bond_ = false;  // whether some pair starts bonded (else the bond state never changes)
  Pack5 state_before_, phi_before_;  // scratch copies for the end-of-step kernels
  Pack5 velocity_;  // one material's velocity at a time, for its levelset
  std::vector<IntView1> active_ids_;  // per material: its active patches' ids (device)
  std::vector<IntView1> near_;        // per material: per patch, whether it reaches it (its set's flags)
  IntView1 interface_patches_;        // per patch, whether it may hold a ghost band this step
  long steps_ = 0;
  double travel_cells_ = 0;     // see interface_travel()
  long steps_since_reinit_ = 0;  // see steps_since_reinitialization()
  long reinits_ = 0, travel_reinits_ = 0;
  // Whether the ghost bands match the state: true after fill_ghosts, which a caller that
  // writes the state must call before the next step.
  bool ghosts_current_ = false;
};

// Ghost layers the ghost-fluid method needs (a ghost cell 3.5 cells out, its probe 1.5 cells
// inside the interface, one more cell for the interpolation).
constexpr int gfm_ghost_layers = 6;

}  // namespace pbxshock
