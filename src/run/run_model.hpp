// What the time loop (run/simulation.hpp) needs of a run's physics, whichever solver carries
// it: one material filling the domain (run/single_material_run.hpp) or several materials and
// void on one mesh, coupled by the ghost-fluid method (run/multi_material_run.hpp). The loop
// owns the clock, the output schedule and the files; a RunModel owns the state, steps it, and
// says what the field dumps, history, probes and checkpoints read of it.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "amr/coarse_fine_ops.hpp"
#include "io/checkpoint.hpp"
#include "io/hdf5_patch_file.hpp"
#include "input/param_spec.hpp"
#include "mesh/material_ghost_fill.hpp"
#include "output/derived_fields.hpp"
#include "reduce/reaction_totals.hpp"

namespace pbxshock {

// The history columns every run has, after step,time,dt: integrals over the domain (every
// material's own cells), F(t) and the hottest cell. A RunModel may add its own after them.
inline std::vector<std::string> common_history_columns() {
  return {"mass", "momentum_x", "momentum_y", "momentum_z", "energy", "final_gas_mass", "max_temperature"};
}

// The hotspot volumes' columns (Output/hotspot_temperatures), which every run puts last, and
// the same temperatures as the kernel takes them.
inline std::vector<std::string> hotspot_history_columns(const std::vector<double>& temperatures) {
  std::vector<std::string> c;
  for (double T : temperatures) c.push_back("hotspot_volume_" + number_text(T) + "K");
  return c;
}
inline HotspotThresholds hotspot_thresholds(const std::vector<double>& temperatures) {
  HotspotThresholds h;
  for (double T : temperatures)
    if (h.count < kMaxHotspotThresholds) h.temperature[h.count++] = Real(T);
  return h;
}

// Where field `name` is in a list of output fields (-1 if absent).
inline int field_index_of(const std::vector<OutputField>& list, const std::string& name) {
  for (size_t f = 0; f < list.size(); ++f)
    if (list[f].name == name) return int(f);
  return -1;
}

// A pack of state a regrid carries (mesh/regrid.hpp), with how it is prolonged: limited for a
// state, central for levelsets, bit_flags for the bond state.
struct CarriedPack {
  Pack5 pack;
  ProlongationSlope slope;
  std::optional<MaterialGhostFill> ghosts = std::nullopt;  // a state's solver's rule (mesh/regrid.hpp, RegridPack::ghosts)
};

// What the refinement criteria (amr/refinement_indicator.hpp) read of a run: a pack holding
// the density as variable density_var, ghost cells filled, and the levelsets whose narrow
// bands (|phi| < interface_band) must lie on the finest level (empty: none).
struct RefinementInputs {
  Pack5 density;
  int density_var = 0;
  Pack5 levelsets;
  Real interface_band = 0;
};

// How many times the steps reinitialized the levelsets, and how many of those the interfaces'
// travel forced before the schedule was due (solver/ghost_fluid_solver.hpp).
struct ReinitializationCount {
  long total = 0, forced = 0;
  ReinitializationCount& operator+=(const ReinitializationCount& other) {
    total += other.total;
    forced += other.forced;
    return *this;
  }
};

class RunModel {
 public:
  virtual ~RunModel() = default;

  // The initial state from the deck (before the first step of a run that is not a restart).
  virtual void set_initial_state() = 0;
  // Largest stable dt over all ranks (collective); throws RunError at a non-physical state.
  virtual double stable_dt() = 0;
  virtual void step(double dt) = 0;

  // The fields a probe samples and a test reads by name (composite fields with several
  // materials), in the order of output_field_pack()'s first entries.
  virtual const std::vector<OutputField>& field_list() const = 0;
  // Computes the output fields now and returns every dataset a field dump writes (the
  // field_list() ones first, then any others: levelsets, per-material fields).
  virtual std::vector<PackField> compute_output_fields() = 0;
  // The pack compute_output_fields() wrote field_list() into: (patch, field, k, j, i).
  virtual Pack5 output_field_pack() const = 0;
  // Probe sampling: values (n, field_list().size()) at cells (n, 4) = (local patch, k, j, i).
  virtual void sample_cells(const IntView2& cells, const RealView2& values) = 0;

  // History columns after step,time,dt, and their values (collective; valid on rank 0).
  virtual std::vector<std::string> history_columns() const = 0;
  virtual std::vector<double> history_values() = 0;

  // Every dataset a checkpoint holds (state and levelsets, bit for bit), and what a restart
  // does once they are read: ghosts refilled, counters set to the checkpoint's step.
  virtual std::vector<PackField> checkpoint_fields() = 0;
  virtual void restarted(const RunClock& clock) = 0;
  // What the checkpoint's clock carries for the model beyond the step: where the levelsets'
  // reinitialization stands (RunClock; nothing with one material).
  virtual void record_model_clock(RunClock& clock) const = 0;
  // This model's steps' reinitializations (none with one material; a regrid's own, which a
  // new model does when it takes the state over, are not counted).
  virtual ReinitializationCount reinitializations() const = 0;

  // Adaptive refinement (mesh/regrid.hpp): handles to the packs of state a regrid carries onto
  // the new leaves, each with its prolongation, and, on a model built anew on the regridded
  // mesh, taking them over (steps: the run's steps so far, which schedules such as the
  // levelsets' reinitialization count from).
  virtual std::vector<CarriedPack> regrid_state() = 0;
  virtual void adopt_regridded_state(const std::vector<CarriedPack>& state, long steps) = 0;
  // What the refinement criteria read, after compute_output_fields() (collective: it fills
  // the density's ghost cells).
  virtual RefinementInputs refinement_inputs() = 0;
  // The measured cost per step of each local patch over the `steps` steps this model has
  // taken (mesh/patch_costs.hpp), the weight of the partition after a regrid.
  virtual std::vector<double> patch_costs(long steps) const = 0;
};

}  // namespace pbxshock
