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

void write_checkpoint(const std::string& path, const Mesh& mesh, const Pack5& conserved, const RunClock& clock);
RunClock read_checkpoint(const std::string& path, const Mesh& mesh, const Pack5& conserved);

}  // namespace pbxshock
