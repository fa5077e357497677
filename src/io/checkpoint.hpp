// Checkpoint and restart. A checkpoint is a patch file (same layout as field dumps) holding
// the conserved variables bit for bit, plus the run clock: time, step, the output schedule
// and where the levelsets' reinitialization stands. Restarting from it reproduces
// the uninterrupted run exactly.
#pragma once
#include <string>

#include "io/hdf5_patch_file.hpp"
#include "mesh/mesh.hpp"

namespace pbxshock {

struct RunClock {
  double time = 0;
  long step = 0;
  double next_field_time = 0;
  long field_index = 0;
  // Several materials: how far (cells) the interfaces travelled since the levelsets' last
  // reinitialization, and how many steps ago it was; the next one depends on both
  // (solver/ghost_fluid_solver.hpp). The travel is 0 and the steps -1 (unknown) in checkpoints
  // written before they were kept; with one material they are not used.
  double interface_travel = 0;
  long steps_since_reinitialization = -1;
};

// Writes `path` + ".partial" and renames it to `path` when every rank has written its part, so
// a checkpoint_NNNNNN.h5 is always complete; a failed write removes the .partial and leaves
// the previous checkpoints as they were. Collective; throws RunError naming the file.
// `fields` are every dataset the run's state needs (RunModel::checkpoint_fields);
// `patch_costs` each local patch's measured cost per step (RunModel::patch_costs), by which a
// restart on several ranks partitions a refined mesh.
void write_checkpoint(const std::string& path, const Mesh& mesh, const std::vector<PackField>& fields, const RunClock& clock,
                      const std::vector<double>& patch_costs = {});
RunClock read_checkpoint(const std::string& path, const Mesh& mesh, const std::vector<PackField>& fields);

// Every variable of a conserved pack: the five hydro ones by name (conserved_density, ...),
// then the material's branch stresses and species as conserved_variable_NN (their meaning is
// the deck's layout). A non-empty prefix goes in front of each name ("hmx_"), so several
// materials' packs share one file.
std::vector<PackField> conserved_checkpoint_fields(const Pack5& u, const std::string& prefix = "");

// The step of a file name checkpoint_NNNNNN.h5, or -1 for any other name (checkpoint_*.h5.partial).
long checkpoint_step(const std::string& file_name);
// The complete checkpoint with the highest step in `dir` ("" when there is none).
std::string latest_checkpoint(const std::string& dir);

}  // namespace pbxshock
