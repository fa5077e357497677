// Checks made before a run allocates or writes anything, each decided collectively so that
// every rank throws the same InputError (one message, exit code 2, never a hang):
//  - the mesh fits the code's index types (patches, cells of a patch);
//  - the run fits in memory: on each node, the estimate for its ranks (memory_estimate)
//    against what the node has (system_memory);
//  - Output/restart_from exists (a directory stands for its latest complete checkpoint);
//  - Output/directory is a directory or can be created, and a file can be written in it.
// Simulation's constructor calls it first, so every way of running a deck gets the checks.
#pragma once
#include <string>

#include "run/run_config.hpp"
#include "run/system_memory.hpp"

namespace pbxshock {

// Returns the checkpoint to restart from ("" for a fresh start). Collective.
std::string preflight_checks(const RunConfig& config);

// The parts, for tests: "" when fine, else the message.
std::string mesh_index_problem(const MeshSpec& mesh);
// `node_bytes`: the estimate for the `ranks_on_node` ranks of this node; `have`: its memory.
std::string memory_problem(const RunConfig& config, int nranks, int ranks_on_node, double node_bytes,
                           const AvailableMemory& have);
// The checkpoint Output/restart_from stands for, or throws InputError (rank-local).
std::string resolve_restart(const std::string& restart_from);

}  // namespace pbxshock
