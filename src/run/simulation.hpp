// One run of a deck: mesh, solver, initial state or restart, then the time loop with its
// outputs (fields, history, probes, checkpoints), progress lines and the final summary.
#pragma once
#include <iosfwd>
#include <memory>

#include <Teuchos_ParameterList.hpp>

#include "io/checkpoint.hpp"
#include "io/csv_series.hpp"
#include "io/line_probes.hpp"
#include "output/derived_fields.hpp"
#include "run/run_config.hpp"
#include "run/run_model.hpp"
#include "solver/hydro_solver.hpp"

namespace pbxshock {

struct RunSummary {
  long steps = 0;           // steps taken by this invocation
  double wall_seconds = 0;
  double cell_updates_per_second = 0;  // real cells updated per wall second, over every rank
  double cell_updates = 0;             // real cells updated by this invocation (a refined mesh's vary)
  double regrid_seconds = 0;           // wall time in regrids (scores, flags, regrid, new solver)
  ReinitializationCount reinitializations;  // the levelsets', by this invocation's steps
  std::string stop_reason;
};

class Simulation {
 public:
  // `deck` is the defaulted deck written beside the outputs; `log` receives progress (rank 0).
  // Runs the preflight checks first (run/preflight.hpp): a run that cannot start throws
  // InputError on every rank before anything is allocated or written.
  Simulation(const RunConfig& config, const Teuchos::ParameterList& deck, std::ostream& log);
  ~Simulation();
  RunSummary run();

  const RunClock& clock() const { return clock_; }
  RunModel& model() { return *model_; }
  // The single-material solver (a `Material` deck; throws std::logic_error for a Materials deck).
  HydroSolver& solver();
  Mesh& mesh() { return *mesh_; }
  // Output fields (patch, field, k, j, i) of this rank's patches, on the host (the composite
  // fields with several materials).
  Kokkos::View<Real*****, Layout, Kokkos::HostSpace> host_output_fields();
  // The names of those fields, in order; field_index("pressure") finds one (-1 if absent).
  const std::vector<OutputField>& output_field_list() const { return model_->field_list(); }
  int field_index(const std::string& name) const;
  // The costs (by gid) the last rebuild of the mesh partitioned by (empty before any), and the
  // number of rebuilds in this invocation's time loop (a new tree or a new partition).
  const std::vector<double>& last_patch_costs() const { return last_patch_costs_; }
  long regrids() const { return regrids_; }

 private:
  RunSummary run_steps();
  void allocate();  // mesh, solver and output fields; a failed allocation becomes an InputError
  void write_fields(bool scheduled = true);  // scheduled: on the field_interval schedule
  void write_history_row(double dt);
  void write_checkpoint_now(const std::string& name);
  void sample_probes();
  void progress_line(double dt, double wall_now);
  // The tree a run starts on: the deck's root patches, or a restart's checkpoint's leaves.
  ReplicatedForest initial_tree() const;
  // The owners of a restart's `patches` patches (Mesh's partition argument; empty: the block
  // partition).
  std::vector<int> restart_partition(int patches) const;
  std::unique_ptr<RunModel> make_model(Mesh& mesh) const;
  // Adaptive refinement (Mesh/max_level > 0): one regrid by the Refinement criteria, the
  // model rebuilt on the new mesh, with its state carried over (or not: the initial state is
  // set again). The new mesh is partitioned by the patches' measured costs; with the tree
  // unchanged, the patches move only when the load has drifted. Collective; false when the
  // mesh is kept as it is.
  bool regrid_mesh(bool carry_state);
  std::vector<int> regrid_flags();
  // Collective: "" when the regrid to `tree`'s patches, split by `partition`, fits in the
  // memory each node has left, else the message (run/preflight.hpp, regrid_memory_problem);
  // running: a regrid between steps, not the initial refinement.
  std::string regrid_memory_text(const ReplicatedForest& tree, const std::vector<int>& partition, bool running) const;
  // Whether the current partition's dearest rank carries more than (1 + tolerance) times its
  // share of `costs` (by gid), so that moving to `balanced` is worth a new solver.
  static constexpr double load_drift_tolerance = 0.1;
  bool load_drifted(const std::vector<int>& balanced, const std::vector<double>& costs) const;
  void refine_initial_mesh();
  std::string patches_per_level() const;  // "12/40/96": leaves on levels 0, 1, 2
  // "65 regrid checks took 0.52 s (3.1 %), 14 rebuilt the mesh (...)".
  std::string regrid_share(const RunSummary& s) const;
  static std::string reinitialization_text(const ReinitializationCount& c);
  bool is_root() const { return mesh_->rank() == 0; }
  std::string path(const std::string& file) const { return config_.output.directory + "/" + file; }

  RunConfig config_;
  std::ostream& log_;
  std::unique_ptr<Mesh> mesh_;
  std::unique_ptr<RunModel> model_;
  RunClock clock_;
  std::unique_ptr<CsvSeries> history_;
  std::unique_ptr<LinePlotProbes> probes_;
  long regrid_checks_ = 0, regrids_ = 0;  // in this invocation: regrids tried, and those that rebuilt the mesh
  double cell_updates_ = 0, progress_last_updates_ = 0;
  long steps_on_model_ = 0;  // steps the current model has taken (since the last regrid)
  ReinitializationCount earlier_models_reinitializations_;  // of the models regrids replaced
  std::vector<double> last_patch_costs_;
  double progress_last_wall_ = 0, progress_last_time_ = 0;
};

}  // namespace pbxshock
