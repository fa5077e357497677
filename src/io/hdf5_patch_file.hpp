// Parallel HDF5 files of patch data. Layout (see docs/output.md):
//   attributes on /: time, step, dimensions, patch_cells (3), ghosts (3), format
//   /patches/level (np), /patches/logical_location (np,3), /patches/x0 (np,3), /patches/dx (np,3)
//   /fields/<name> (np, nk, nj, ni): interior cells, one dataset per variable
// Every rank writes the contiguous block of patches it owns (one hyperslab each).
#pragma once
#include <map>
#include <string>
#include <vector>

#include "mesh/mesh.hpp"

namespace pbxshock {

// Fields to write: name -> (pack, variable index within the pack).
struct PackField {
  std::string name;
  Pack5 pack;
  int var;
};

// Writes a field file. Scalars go in as double attributes on the root group. patch_costs, when
// not empty, is each local patch's measured cost per step (mesh/patch_costs.hpp), written as
// /patches/cost: a restart on several ranks partitions the patches by it.
void write_patch_file(const std::string& path, const Mesh& mesh, const std::vector<PackField>& fields,
                      const std::map<std::string, double>& attributes, const std::vector<double>& patch_costs = {});

// Reads the named fields' interior cells back into packs (checkpoint restart) and returns the
// root attributes. Throws RunError if the file's patch layout differs from `mesh`.
std::map<std::string, double> read_patch_file(const std::string& path, const Mesh& mesh,
                                              const std::vector<PackField>& fields);

// Every patch's logical location in a patch file, in its row order (collective: every rank
// reads them all). A restart builds its mesh's tree from them. Throws InputError if the file
// cannot be opened.
std::vector<LogicalLocation> read_patch_locations(const std::string& path);

// Every patch's cost per step in a patch file (/patches/cost), in its row order; empty when the
// file has none (a field dump, or a checkpoint written before 2026-12-25). Collective, as above.
std::vector<double> read_patch_costs(const std::string& path);

}  // namespace pbxshock
