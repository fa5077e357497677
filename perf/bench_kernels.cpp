// Kernel benchmarks on the 512 x 512 problem: ENO3 reconstruction + LLF flux divergence in one
// direction (one pencil kernel), the EOS-heavy derived-field kernel, and the ghost fill.
#include <benchmark/benchmark.h>

#include "bench_fixture.hpp"
#include "core/variables.hpp"
#include "flux/split_flux_divergence.hpp"
#include "mesh/halo_plan.hpp"
#include "output/derived_fields.hpp"

using namespace pbxshock;

template <int DIR>
static void BM_FluxDivergence(benchmark::State& state) {
  auto pr = bench::make_problem(512, 32);
  const auto& s = pr.mesh->shape();
  const int np = pr.mesh->num_local();
  Pack5 du("du", np, pr.material.vars.nvar, s.total(2), s.total(1), s.total(0));
  for (auto _ : state) {
    add_flux_divergence<DIR>(pr.material, SchemeParams{2.0}, s, pr.solver->conserved(), pr.mesh->dx(), du, false);
    Kokkos::fence();
  }
  state.counters["cells_per_s"] = benchmark::Counter(double(pr.cells()) * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK_TEMPLATE(BM_FluxDivergence, 0)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_TEMPLATE(BM_FluxDivergence, 1)->Unit(benchmark::kMillisecond)->UseRealTime();

static void BM_EosDerivedFields(benchmark::State& state) {
  auto pr = bench::make_problem(512, 32);
  const auto& s = pr.mesh->shape();
  Pack5 out("out", pr.mesh->num_local(), int(output_fields(pr.material).size()), s.total(2), s.total(1), s.total(0));
  for (auto _ : state) {
    compute_output_fields(pr.material, s, pr.solver->conserved(), out);
    Kokkos::fence();
  }
  state.counters["cells_per_s"] = benchmark::Counter(double(pr.cells()) * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_EosDerivedFields)->Unit(benchmark::kMillisecond)->UseRealTime();

static void BM_GhostFill(benchmark::State& state) {
  auto pr = bench::make_problem(512, 32);
  for (auto _ : state) {
    pr.solver->fill_ghosts(pr.solver->conserved());
    Kokkos::fence();
  }
  state.counters["cells_per_s"] = benchmark::Counter(double(pr.cells()) * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_GhostFill)->Unit(benchmark::kMillisecond)->UseRealTime();

