// Benchmarks of the material models (issue 3) on 512 x 512 cells, and the whole step of a 2D
// HMX problem with stress and chemistry: a four-quadrant Riemann problem of HMX states over
// 1 mm (solid_quadrants below). BM_TarverRkf45/1000 integrates hot, reacting cells instead.
#include <benchmark/benchmark.h>

#include "bench_fixture.hpp"
#include "chemistry/chemistry_step.hpp"
#include "core/par_for.hpp"
#include "solver/hmx_thermal_table.hpp"
#include "solver/maxwell_spectrum.hpp"
#include "stress/stress_rate.hpp"
#include "stress/stress_update.hpp"
#include "thermal/conduction.hpp"

using namespace pbxshock;

namespace {
MaterialModel hmx(bool reactive, bool melt_and_conduction) {
  MaterialModel m;
  m.eos.kind = EosKind::birch_murnaghan;
  m.thermal = hmx_thermal_table();
  m.strength.kind = StrengthKind::elastic_plastic;
  m.strength.n_branches = 1;
  m.strength.G[0] = 10e9;
  m.strength.yield = 260e6;
  m.strength.melt.enabled = melt_and_conduction;
  m.conduction = melt_and_conduction;
  m.reactive = reactive;
  m.vars = make_layout(2, 1, reactive);
  return m;
}
MaterialModel estane_maxwell() {
  MaterialModel m;
  m.eos.kind = EosKind::us_up;
  m.eos.rho0 = 1190;
  m.thermal.cv = 2076;
  m.thermal.T0 = 298.14;
  LumpingRule rule;
  rule.elastic_above = 100 * 20e-9;  // a 20 ns run
  m.strength = lump_spectrum(box_spectrum(22, 1e9, 2e6, 1e-11, 1e10), rule, nullptr);
  m.vars = make_layout(2, m.strength.n_branches, false);
  return m;
}
// Four quadrants given by density and temperature: shocked (near the 1000 m/s Hugoniot
// state, 2375 kg/m3) at 700 K, cold material at rest and moving, and a mildly compressed warm
// one: the mix a crystal holds behind and ahead of a shock.
InitialCondition solid_quadrants(double rho0) {
  InitialCondition ic;
  ic.kind = InitialKind::quadrants;
  ic.split[0] = ic.split[1] = 0.5e-3;
  ic.state[0] = {rho0 * 1.25, {0, 0, 0}, 0, 700};
  ic.state[1] = {rho0, {500, 0, 0}, 0, 298.15};
  ic.state[2] = {rho0, {0, 0, 0}, 0, 298.15};
  ic.state[3] = {rho0 * 1.1, {0, 500, 0}, 0, 400};
  return ic;
}
// Sets every branch stress to rho (3e8, -1e8, -2e8, 2e8) Pa, beyond the 260 MPa yield.
void overstress(const bench::Problem& pr) {
  const Pack5 u = pr.solver->conserved();
  const VarLayout v = pr.material.vars;
  par_for("overstress", interior_box(int(u.extent(0)), pr.mesh->shape()), KOKKOS_LAMBDA(int p, int k, int j, int i) {
    const Real S[4] = {3e8, -1e8, -2e8, 2e8}, rho = u(p, cons::density, k, j, i);
    for (int b = 0; b < v.n_branches; ++b)
      for (int c = 0; c < 4; ++c) u(p, v.stress(b, c), k, j, i) = rho * S[c];
  });
}
}  // namespace

static void BM_HmxEosAndTemperature(benchmark::State& state) {
  // p, c^2 and T of every cell: the Birch-Murnaghan form (one pow) plus the c_p-table inverse.
  auto pr = bench::make_problem(512, 32, hmx(true, false), solid_quadrants(1900), 1e-3);
  const Pack5 u = pr.solver->conserved();
  Pack4 out("out", pr.mesh->num_local(), 1, u.extent(3), u.extent(4));
  const MaterialModel m = pr.material;
  for (auto _ : state) {
    par_for("hmx_eos", interior_box(int(u.extent(0)), pr.mesh->shape()), KOKKOS_LAMBDA(int p, int k, int j, int i) {
      const Real rho = u(p, cons::density, k, j, i), e = u(p, cons::energy, k, j, i) / rho;
      const EosForm f = eos_form(m.eos, rho);
      const Real pr_ = f.curve.a + f.curve.b * e;
      const Real Y[4] = {1, 0, 0, 0};
      out(p, k, j, i) = pr_ + eos_sound_speed_sq(f, rho, e, pr_) + temperature_from_energy(m.thermal, Y, e - f.e_cold);
    });
    Kokkos::fence();
  }
  state.counters["cells_per_s"] = benchmark::Counter(double(pr.cells()) * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_HmxEosAndTemperature)->Unit(benchmark::kMillisecond)->UseRealTime();

static void BM_RadialReturn(benchmark::State& state) {
  auto pr = bench::make_problem(512, 32, hmx(false, false), solid_quadrants(1900), 1e-3);
  for (auto _ : state) {
    state.PauseTiming();
    overstress(pr);
    Kokkos::fence();
    state.ResumeTiming();
    apply_stress_constraints(pr.material, pr.mesh->shape(), pr.solver->conserved());
    Kokkos::fence();
  }
  state.counters["cells_per_s"] = benchmark::Counter(double(pr.cells()) * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RadialReturn)->Unit(benchmark::kMillisecond)->UseRealTime();

static void BM_MaxwellStressRate(benchmark::State& state) {
  // Estane with the default box spectrum lumped for a 20 ns run: 7 transported branches.
  auto pr = bench::make_problem(512, 32, estane_maxwell(), solid_quadrants(1190), 1e-3);
  overstress(pr);
  const auto& s = pr.mesh->shape();
  Pack5 du("du", pr.mesh->num_local(), pr.material.vars.nvar, s.total(2), s.total(1), s.total(0));
  Pack4 none;
  for (auto _ : state) {
    add_stress_rate(pr.material, s, pr.solver->conserved(), none, none, pr.mesh->dx(), du);
    Kokkos::fence();
  }
  state.counters["cells_per_s"] = benchmark::Counter(double(pr.cells()) * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["branches"] = pr.material.strength.n_branches;
}
BENCHMARK(BM_MaxwellStressRate)->Unit(benchmark::kMillisecond)->UseRealTime();

static void BM_TarverRkf45(benchmark::State& state) {
  // One chemistry half step of 5 ps on every cell: at 298 K (inert, one RKF45 step) or at
  // 1000 K (reacting: reaction 1 has a 4 ns lifetime there).
  InitialCondition ic;
  ic.state[0].rho = 1900;
  ic.state[0].T = double(state.range(0));
  auto pr = bench::make_problem(512, 32, hmx(true, false), ic, 1e-3);
  long substeps = 0;
  // Second arg 1: with the per-patch cost count, as the solver calls it; 0: without.
  PatchSubstepView patch_substeps("patch_substeps", state.range(1) ? pr.mesh->num_local() : 0);
  for (auto _ : state) {
    const ChemistryStepReport r =
        react(pr.material, pr.mesh->shape(), pr.solver->conserved(), 5e-12, Pack5(), -1, patch_substeps);
    substeps = r.most_substeps;
    Kokkos::fence();
  }
  state.counters["cells_per_s"] = benchmark::Counter(double(pr.cells()) * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["substeps"] = double(substeps);
}
BENCHMARK(BM_TarverRkf45)->Args({298, 1})->Args({1000, 1})->Args({1000, 0})->Unit(benchmark::kMillisecond)->UseRealTime();

static void BM_HmxStep(benchmark::State& state) {
  // The whole step: chemistry dt/2, RK3 with stress sources and radial return, chemistry dt/2.
  // Arg 0: elastic-plastic + Tarver; arg 1: also the melt switch and conduction. Second arg:
  // positivity limiter on (1) or off (0).
  auto pr = bench::make_problem(512, 32, hmx(true, state.range(0) == 1), solid_quadrants(1900), 1e-3, state.range(1) == 1);
  bench::time_steps(state, pr);
}
BENCHMARK(BM_HmxStep)->Args({0, 1})->Args({1, 1})->Args({0, 0})->Unit(benchmark::kMillisecond)->UseRealTime();

// BM_HmxStep/0/1 with Numerics/reconstruction = characteristic.
static void BM_HmxStepCharacteristic(benchmark::State& state) {
  auto pr = bench::make_problem(512, 32, hmx(true, false), solid_quadrants(1900), 1e-3, true, true);
  bench::time_steps(state, pr);
}
BENCHMARK(BM_HmxStepCharacteristic)->Unit(benchmark::kMillisecond)->UseRealTime();
