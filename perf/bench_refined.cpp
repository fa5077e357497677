// The TVD-RK3 step on a refined mesh against the uniform mesh of its finest spacing: ideal
// gas, Riemann configuration 3 on the unit square, patches of 32 x 32. The refined mesh has
// 8 x 8 root patches (256^2 cells of 1/256); [0.25, 0.75)^2 is refined once and
// [0.375, 0.625)^2 twice, so the finest cells (1/1024) cover the sixteenth of the area where
// the four quadrants meet: 160 patches, 164k cells, against the 1024^2 of the uniform mesh.
// Counter cell_steps_per_s = leaf cells x steps / wall time: the real cells only. With the
// kernel timer (perf/kernel_timer.cpp) the coarse-fine ghost fill and the flux correction
// show as their own kernels (perf/RESULTS.md).
#include <benchmark/benchmark.h>

#include "bench_fixture.hpp"
#include "mesh/box_refinement.hpp"

static void BM_RefinedRk3Step(benchmark::State& state) {
  using namespace pbxshock;
  const bool refined = state.range(0) == 1;
  const int patch = 32;
  std::unique_ptr<Mesh> mesh;
  const MaterialModel material = bench::Problem::ideal_gas();
  if (refined) {
    const std::vector<RefineBox> rounds{RefineBox{{0.25, 0.25, 0}, {0.75, 0.75, 1}},
                                        RefineBox{{0.375, 0.375, 0}, {0.625, 0.625, 1}}};
    mesh = std::make_unique<Mesh>(bench::square_mesh(256, patch), BoundaryConditions(), 0, 1, material.vars,
                                  forest_refined_in_boxes(2, {8, 8, 1}, rounds, {false, false, false}, 2));
  } else {
    mesh = std::make_unique<Mesh>(bench::square_mesh(1024, patch), BoundaryConditions(), 0, 1, material.vars);
  }
  auto pr = bench::problem_on_mesh(std::move(mesh), material, bench::riemann_config3());
  bench::time_steps(state, pr);
  state.counters["patches"] = double(pr.mesh->tree().size());
}
BENCHMARK(BM_RefinedRk3Step)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();
