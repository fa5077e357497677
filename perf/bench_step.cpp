// The full TVD-RK3 step (3 ghost fills, 3 x 2 directional flux divergences, 3 stage
// combinations) on a 512 x 512 ideal-gas problem. Counter cell_steps_per_s = cells x steps /
// wall time, fenced, warm-up excluded (Google Benchmark runs warm-up iterations separately).
#include <benchmark/benchmark.h>

#include "bench_fixture.hpp"

static void BM_Rk3Step(benchmark::State& state) {
  // Args: cells per side, patch size, positivity limiter on (1) or off (0).
  auto pr = bench::make_problem(int(state.range(0)), int(state.range(1)), bench::Problem::ideal_gas(),
                                bench::riemann_config3(), 1.0, state.range(2) == 1);
  bench::time_steps(state, pr);
}
BENCHMARK(BM_Rk3Step)->Args({512, 32, 1})->Args({512, 16, 1})->Args({512, 64, 1})->Args({512, 32, 0})->Unit(benchmark::kMillisecond)->UseRealTime();

// The same step with Numerics/reconstruction = characteristic (512 x 512, 32 x 32 patches,
// limiter on), to compare with BM_Rk3Step/512/32/1.
static void BM_Rk3StepCharacteristic(benchmark::State& state) {
  auto pr = bench::make_problem(512, 32, bench::Problem::ideal_gas(), bench::riemann_config3(), 1.0, true, true);
  bench::time_steps(state, pr);
}
BENCHMARK(BM_Rk3StepCharacteristic)->Unit(benchmark::kMillisecond)->UseRealTime();

static void BM_StableDt(benchmark::State& state) {
  auto pr = bench::make_problem(512, 32);
  for (auto _ : state) benchmark::DoNotOptimize(pr.solver->stable_dt());
  state.counters["cells_per_s"] = benchmark::Counter(double(pr.cells()) * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_StableDt)->Unit(benchmark::kMillisecond)->UseRealTime();
