// Posts every receive, then every send, and waits for all; for device buffers through host
// mirrors (mesh/peer_messages.hpp).
#include "mesh/peer_messages.hpp"

#include <mpi.h>

namespace pbxshock {

void exchange_with_peers(const std::vector<HaloPeer>& sends, const double* send, const std::vector<HaloPeer>& recvs,
                         double* recv, int values_per_entry, int tag) {
  const long nv = values_per_entry;
  std::vector<MPI_Request> requests;
  requests.reserve(sends.size() + recvs.size());
  for (const auto& r : recvs) {
    requests.emplace_back();
    MPI_Irecv(recv + r.offset * nv, int(r.count * nv), MPI_DOUBLE, r.rank, tag, MPI_COMM_WORLD, &requests.back());
  }
  for (const auto& s : sends) {
    requests.emplace_back();
    MPI_Isend(send + s.offset * nv, int(s.count * nv), MPI_DOUBLE, s.rank, tag, MPI_COMM_WORLD, &requests.back());
  }
  MPI_Waitall(int(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
}

void exchange_device_buffers(const std::vector<HaloPeer>& sends, const RealView1& send, const std::vector<HaloPeer>& recvs,
                             const RealView1& recv, int values_per_entry, int tag) {
  Kokkos::fence();
  auto send_host = Kokkos::create_mirror_view(send);
  Kokkos::deep_copy(send_host, send);
  auto recv_host = Kokkos::create_mirror_view(recv);
  exchange_with_peers(sends, send_host.data(), recvs, recv_host.data(), values_per_entry, tag);
  Kokkos::deep_copy(recv, recv_host);
}

}  // namespace pbxshock
