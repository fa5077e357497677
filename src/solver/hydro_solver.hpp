// The single-material ENO3 / TVD-RK3 hydro solver on one rank's patches: ghost fill, flux
// divergence per direction, stage combination, and the global stable time step.
#pragma once
#include "eos/eos.hpp"
#include "flux/split_flux_divergence.hpp"
#include "mesh/mesh.hpp"
#include "solver/state_packs.hpp"

namespace pbxshock {

class HydroSolver {
 public:
  HydroSolver(Mesh& mesh, const EosParams& eos, const SchemeParams& scheme, double cfl);

  // Largest stable dt over all ranks (collective). Throws RunError naming the first bad cell
  // when the state has left the EOS's domain (negative density, imaginary sound speed, NaN).
  double stable_dt();
  // One TVD-RK3 step of size dt.
  void step(double dt);

  Pack5 conserved() const { return state_.material[0]; }
  const StatePacks& state() const { return state_; }
  const EosParams& eos() const { return eos_; }
  Mesh& mesh() { return mesh_; }
  void fill_ghosts(const Pack5& u);

 private:
  void compute_rate(const Pack5& u);
  [[noreturn]] void report_bad_state();
  Mesh& mesh_;
  EosParams eos_;
  SchemeParams scheme_;
  double cfl_;
  StatePacks state_;
  Pack5 u0_, du_;
};

}  // namespace pbxshock
