// Point-to-point messages of a precomputed plan (the halo exchange, the flux correction):
// every peer's slice of a host send buffer goes out and every peer's slice of the receive
// buffer comes in, all posted at once, then waited for together.
#pragma once
#include <vector>

#include "mesh/mesh.hpp"

namespace pbxshock {

// Entries are `values_per_entry` doubles; a peer's offset and count are in entries.
void exchange_with_peers(const std::vector<HaloPeer>& sends, const double* send, const std::vector<HaloPeer>& recvs,
                         double* recv, int values_per_entry, int tag);

// The same for device buffers, through host mirrors (which alias them on Serial and OpenMP
// and are real copies on a GPU build): waits for the kernels that filled `send`, then fills
// `recv`.
void exchange_device_buffers(const std::vector<HaloPeer>& sends, const RealView1& send, const std::vector<HaloPeer>& recvs,
                             const RealView1& recv, int values_per_entry, int tag);

}  // namespace pbxshock
