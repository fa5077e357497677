// The physics of a run with one material filling the domain (a `Material` deck): one
// HydroSolver, its state set from the deck's Initial Condition, the material's own output
// fields, and the history totals over every cell.
#pragma once
#include "run/run_config.hpp"
#include "run/run_model.hpp"
#include "solver/hydro_solver.hpp"

namespace pbxshock {

class SingleMaterialRun : public RunModel {
 public:
  SingleMaterialRun(const RunConfig& config, Mesh& mesh);

  void set_initial_state() override;
  double stable_dt() override { return solver_.stable_dt(); }
  void step(double dt) override { solver_.step(dt); }
  const std::vector<OutputField>& field_list() const override { return field_list_; }
  std::vector<PackField> compute_output_fields() override;
  Pack5 output_field_pack() const override { return output_fields_; }
  void sample_cells(const IntView2& cells, const RealView2& values) override;
  std::vector<std::string> history_columns() const override;
  std::vector<double> history_values() override;
  std::vector<PackField> checkpoint_fields() override;
  void restarted(const RunClock&) override {}
  void record_model_clock(RunClock&) const override {}
  ReinitializationCount reinitializations() const override { return {}; }
  std::vector<CarriedPack> regrid_state() override { return {{solver_.conserved(), ProlongationSlope::limited, solver_.ghost_fill()}}; }
  void adopt_regridded_state(const std::vector<CarriedPack>& state, long steps) override;
  RefinementInputs refinement_inputs() override;
  std::vector<double> patch_costs(long steps) const override;

  HydroSolver& solver() { return solver_; }

 private:
  const RunConfig& config_;
  Mesh& mesh_;
  HydroSolver solver_;
  std::vector<OutputField> field_list_;
  Pack5 output_fields_;
};

}  // namespace pbxshock
