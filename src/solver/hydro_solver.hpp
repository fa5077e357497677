// The single-material ENO3 / TVD-RK3 solver on one rank's patches, for any MaterialModel:
// ghost fill, flux divergence per direction, stress sources and conduction, stage combination
// with the stress constraints, the Strang-split chemistry around the transport step, and the
// global stable time step.
#pragma once
#include <array>
#include <vector>

#include "chemistry/chemistry_step.hpp"
#include "flux/split_flux_divergence.hpp"
#include "material/material.hpp"
#include "mesh/material_ghost_fill.hpp"
#include "mesh/mesh.hpp"
#include "reduce/cfl.hpp"
#include "solver/state_packs.hpp"

namespace pbxshock {

struct ChemistryStepReport;

class HydroSolver {
 public:
  HydroSolver(Mesh& mesh, const MaterialModel& material, const SchemeParams& scheme, double cfl, double max_dt = 0);

  // Largest stable dt over all ranks (collective). Throws RunError naming the first bad cell
  // when the state has left the EOS's domain (negative density, imaginary sound speed, NaN).
  // With `cells`, only that material's cells among several count (reduce/cfl.hpp), and only
  // its real cells are reported as non-physical.
  double stable_dt(const MaterialCells& cells = MaterialCells());
  // One step of size dt: chemistry dt/2, TVD-RK3 transport dt, chemistry dt/2 (Strang).
  // Throws CollectiveRunError naming a cell whose chemistry did not converge.
  void step(double dt);
  // The parts of a step, for a solver that couples several materials between them (the
  // ghost-fluid method fills every material's ghosts before any material's stage):
  // stage s of TVD-RK3 (0, 1, 2) from ghosts already filled, and chemistry over dt (only in
  // the cells where levelset `material` of phi is >= 0, when phi is given).
  void stage(int s, double dt);
  void react(double dt, const Pack5& phi = Pack5(), int material = -1);

  Pack5 conserved() const { return state_.material[0]; }
  const StatePacks& state() const { return state_; }
  const MaterialModel& material() const { return material_; }
  Mesh& mesh() { return mesh_; }
  // Fills u's ghost cells: on the active patches only, unless every_patch (the first fill of a
  // run, when no patch's ghosts hold a state yet); only the stencil layers when `layers` says so,
  // and the deeper ones only on deep_patches when it is given (ghost/ghost_map.hpp).
  void fill_ghosts(const Pack5& u, bool every_patch = false, GhostLayers layers = GhostLayers::all,
                   const IntView1& deep_patches = IntView1());
  // The Rankine-Hugoniot state (density, specific internal energy) this material's pack takes
  // at each piston side, in place of the mesh's (several materials: the piston's material has
  // the mesh's, every other one zero gradient: density 0).
  void set_piston_inflow(const std::array<double, 6>& density, const std::array<double, 6>& energy);
  // How fill_ghosts fills this material's pack (a regrid fills the old parents with it).
  const MaterialGhostFill& ghost_fill() const { return ghost_fill_; }
  // The patches stage() updates (default: all). A material among several leaves the patches
  // its levelset band does not reach as they are: they hold its far state, which no update
  // would change (solver/ghost_fluid_solver).
  void set_active_patches(const PatchSet& patches) { active_ = patches; }
  const PatchSet& active_patches() const { return active_; }
  // Largest RKF45 substep count of any cell in the last step (0 without chemistry).
  int chemistry_substeps() const { return chemistry_substeps_; }
  // Per local patch: the RKF45 substeps (accepted + rejected) of its cells since the run
  // began, the measured chemistry cost a load balance weighs patches by (empty without
  // chemistry).
  std::vector<long> patch_chemistry_substeps() const;

 private:
  void compute_rate(const Pack5& u, double dt);
  [[noreturn]] void report_bad_state(const MaterialCells& cells);
  // The signal rate of the given piston inflow states (sides without one: none).
  double piston_inflow_rate(const std::array<double, 6>& density, const std::array<double, 6>& energy) const;
  // "patch G cell (i,j,k) at x=(x, y) m" for a local pack index, for error messages.
  std::string cell_location(int p, int k, int j, int i) const;
  [[noreturn]] void report_chemistry_failure(const ChemistryStepReport& r, double dt);
  Mesh& mesh_;
  MaterialModel material_;
  SchemeParams scheme_;
  double cfl_, max_dt_;
  // The signal rate (1/s) of the states pistons push in, which the time step must cover from
  // the first step on, before any interior cell holds them.
  double inflow_rate_ = 0;
  // This material's ghost rule: its layout, its inflow states (set_piston_inflow; else the
  // mesh's) and its free-surface release. A regrid fills the parents with it too.
  MaterialGhostFill ghost_fill_;
  StatePacks state_;
  Pack5 u0_, du_;
  // The sweeps' boundary face fluxes, per direction, where the mesh has coarse-fine faces
  // this rank corrects or feeds (mesh/flux_correction_plan.hpp); else empty.
  BoundaryFaces boundary_faces_;
  Pack4 temperature_;  // cell temperatures for conduction and the melt switch
  Pack4 conductivity_;  // cell conductivities k(T, Y) when the model conducts
  Pack4 viscosity_;    // cell viscosities where they vary (the melt switch); else empty
  int chemistry_substeps_ = 0;
  PatchSubstepView patch_substeps_;  // (local patch), only with chemistry
  PatchSet active_;
};

}  // namespace pbxshock
