// GoogleTest session main: it owns the MPI and Kokkos lifetimes for every test in the binary.
#include <gtest/gtest.h>
#include <mpi.h>

#include <Kokkos_Core.hpp>

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank != 0) {
    // Only rank 0 prints results, so an MPI test's output reads like a serial one.
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  // Listing tests (ctest's discovery) must print nothing but test names: Kokkos would add its
  // OMP_PROC_BIND advice, which the discovery step would read as three more "tests".
  const bool listing = GTEST_FLAG_GET(list_tests);
  int code;
  if (listing) {
    code = RUN_ALL_TESTS();
  } else {
    Kokkos::ScopeGuard kokkos(argc, argv);
    code = RUN_ALL_TESTS();
  }
  MPI_Finalize();
  return code;
}
