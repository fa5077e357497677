// XDMF sidecar for a patch file, so ParaView opens the HDF5 data: one uniform grid per patch
// (CoRectMesh, cell-centred attributes as hyperslabs of the shared datasets) in a spatial
// collection, tagged with the dump's time. ParaView groups fields_*.xmf as a time series.
#pragma once
#include <string>
#include <vector>

#include "mesh/mesh.hpp"

namespace pbxshock {

// Written by rank 0, which knows every patch's geometry from the replicated tree.
void write_xdmf(const std::string& xmf_path, const std::string& h5_name, const Mesh& mesh,
                const std::vector<std::string>& field_names, double time);

}  // namespace pbxshock
