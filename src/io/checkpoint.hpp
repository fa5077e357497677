// Checkpoint and restart. A checkpoint is a patch file (same layout as field dumps) holding
// the conserved variables bit for bit, plus the run clock: time, step, and the output
// schedule. Restarting from it reproduces the uninterrupted run exactly.
#pragma once
#include <string>

#include "mesh/mesh.hpp"

namespace pbxshock {

struct RunClock {
  double time = 0;
  long step = 0;
  double next_field_time = 0;
  long field_index = 0;
};

// Writes `path` + ".partial" and renames it to `path` when every rank has written its part, so
// a checkpoint_NNNNNN.h5 is always complete; a failed write removes the .partial and leaves
// the previous checkpoints as they were. Collective; throws RunError naming the file.
void write_checkpoint(const std::string& path, const Mesh& mesh, const Pack5& conserved, const RunClock& clock);
RunClock read_checkpoint(const std::string& path, const Mesh& mesh, const Pack5& conserved);

// The step of a file name checkpoint_NNNNNN.h5, or -1 for any other name (checkpoint_*.h5.partial).
long checkpoint_step(const std::string& file_name);
// The complete checkpoint with the highest step in `dir` ("" when there is none).
std::string latest_checkpoint(const std::string& dir);

}  // namespace pbxshock
