// GoogleTest session main: it owns the MPI and Kokkos lifetimes for every test in the binary.
#include <gtest/gtest.h>
#include <mpi.h>

#include <Kokkos_Core.hpp>
#include <cstdlib>

int main(int argc, char** argv) {
  // The OpenMP placement every run should have (README), for the executables the tests start
  // and for Kokkos's check. ctest cannot give it: gtest_discover_tests flattens the
  // ENVIRONMENT list it is handed, so only its first entry (OMP_NUM_THREADS) reached the tests,
  // and a plain `ctest` outside scripts/test.sh failed the one-line-message checks on
  // Kokkos's OMP_PROC_BIND advice. An explicit setting in the environment wins (no overwrite).
  setenv("OMP_PROC_BIND", "spread", 0);
  setenv("OMP_PLACES", "threads", 0);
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
