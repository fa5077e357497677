// Checks made before a run allocates or writes anything, each decided collectively so that
// every rank throws the same InputError (one message, exit code 2, never a hang):
//  - the mesh fits the code's index types (patches, cells of a patch);
//  - the run fits in memory: on each node, the estimate for its ranks (memory_estimate)
//    against what the node has (system_memory); regrid_memory_problem repeats this for the
//    growth of each regrid during a refined run;
//  - Output/restart_from exists (a directory stands for its latest complete checkpoint);
//  - Output/directory is a directory or can be created, and a file can be written in it.
// Simulation's constructor calls it first, so every way of running a deck gets the checks.
#pragma once
#include <string>
#include <vector>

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
// Before a regrid that changes the mesh: `node_growth`, the bytes the regrid adds on this node
// (summed over its `ranks_on_node` ranks), against `have`. "" when it fits, else the message
// (the mesh going from patches_now to patches_next patches at `step`; step < 0: the initial
// refinement, before the first step).
std::string regrid_memory_problem(long step, long patches_now, long patches_next, double node_growth, int ranks_on_node,
                                  const AvailableMemory& have);
// Collective: each of `mine` summed over the ranks of this rank's node (one reduction); their
// number and this rank's place among them (0 for one rank per node) in the out-parameters.
std::vector<double> sum_over_node(const std::vector<double>& mine, int* ranks_on_node, int* node_rank);
// The checkpoint Output/restart_from stands for, or throws InputError (rank-local).
std::string resolve_restart(const std::string& restart_from);

}  // namespace pbxshock
