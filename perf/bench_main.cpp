// Benchmark main: owns MPI and Kokkos, and prints the execution space so every result file
// says what it measured.
#include <benchmark/benchmark.h>
#include <mpi.h>

#include <Kokkos_Core.hpp>

#include "core/types.hpp"

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  {
    Kokkos::ScopeGuard kokkos(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::AddCustomContext("execution_space", pbxshock::ExecSpace::name());
    benchmark::AddCustomContext("concurrency", std::to_string(pbxshock::ExecSpace().concurrency()));
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
  }
  MPI_Finalize();
  return 0;
}
