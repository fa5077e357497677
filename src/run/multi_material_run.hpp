// The physics of a run with several materials and void on one mesh (a `Materials` deck,
// issue 9): the ghost-fluid solver, its levelsets built from the Geometry shapes, each
// material's initial state from its own Initial Condition, and the outputs of several
// materials: composite fields (each cell its material's value), the `material` id, every
// levelset, optionally every material's own fields, per-material masses in the history, and
// checkpoints of every pack and levelset.
#pragma once
#include <memory>

#include "run/run_config.hpp"
#include "run/run_model.hpp"
#include "output/composite_fields.hpp"
#include "solver/ghost_fluid_solver.hpp"

namespace pbxshock {

class MultiMaterialRun : public RunModel {
 public:
  // Throws InputError where the solver cannot take the deck (a far state outside an EOS).
  MultiMaterialRun(const RunConfig& config, Mesh& mesh);

  void set_initial_state() override;
  double stable_dt() override { return solver_->stable_dt(); }
  void step(double dt) override { solver_->step(dt); }
  const std::vector<OutputField>& field_list() const override { return field_list_; }
  std::vector<PackField> compute_output_fields() override;
  Pack5 output_field_pack() const override { return composite_; }
  void sample_cells(const IntView2& cells, const RealView2& values) override;
  std::vector<std::string> history_columns() const override;
  std::vector<double> history_values() override;
  std::vector<PackField> checkpoint_fields() override;
  void restarted(const RunClock& clock) override;
  void record_model_clock(RunClock& clock) const override;
  ReinitializationCount reinitializations() const override {
    return {solver_->reinitializations(), solver_->travel_reinitializations()};
  }
  // A regrid carries every material's pack (limited), the levelsets (central, reinitialized
  // after the regrid) and the bond state (bit flags). The refinement criteria read the
  // composite density and keep every levelset's narrow band on the finest level.
  std::vector<CarriedPack> regrid_state() override;
  void adopt_regridded_state(const std::vector<CarriedPack>& state, long steps) override;
  RefinementInputs refinement_inputs() override;
  // A patch costs its cells once for each material updated on it, plus its chemistry.
  std::vector<double> patch_costs(long steps) const override;

  GhostFluidSolver& solver() { return *solver_; }

 private:
  const RunConfig& config_;
  Mesh& mesh_;
  std::unique_ptr<GhostFluidSolver> solver_;
  std::vector<std::vector<OutputField>> material_fields_;  // each material's own list
  std::vector<OutputField> field_list_;                    // composite fields, then `material`
  IntView2 composite_map_;                                 // (material, composite field)
  MaterialFieldPacks per_material_;
  Pack5 composite_;
  Pack5 debonded_;  // 0/1 beside debonded interfaces (output field `debonded`)
  Pack5 density_;   // the composite density with ghost cells, for the refinement criterion
};

// The layout the mesh's halo exchange must move: the widest material's (several materials),
// or the one material's.
VarLayout halo_layout(const RunConfig& config);

}  // namespace pbxshock
