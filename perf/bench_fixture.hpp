// A 2D problem set up in memory for the benchmarks: N x N cells in patches of P x P, state
// initialised and ghosts filled. By default the ideal-gas Riemann configuration 3 of
// inputs/perf/; any material and initial condition can be given.
#pragma once
#include <benchmark/benchmark.h>

#include <memory>

#include "ic/set_initial_state.hpp"
#include "mesh/cell_centres_of.hpp"
#include "mesh/halo_plan.hpp"
#include "solver/hydro_solver.hpp"

namespace bench {

struct Problem {
  std::unique_ptr<pbxshock::Mesh> mesh;
  std::unique_ptr<pbxshock::HydroSolver> solver;
  pbxshock::MaterialModel material = ideal_gas();
  static pbxshock::MaterialModel ideal_gas() {
    pbxshock::MaterialModel m;
    m.thermal.cv = 2.5;
    return m;
  }
  long cells() const { return mesh->global_cells(); }
};

inline pbxshock::InitialCondition riemann_config3() {
  using namespace pbxshock;
  InitialCondition ic;
  ic.kind = InitialKind::quadrants;
  ic.split[0] = ic.split[1] = 0.5;
  ic.state[0] = {1.5, {0, 0, 0}, 1.5};
  ic.state[1] = {0.5323, {1.206, 0, 0}, 0.3};
  ic.state[2] = {0.138, {1.206, 1.206, 0}, 0.029};
  ic.state[3] = {0.5323, {0, 1.206, 0}, 0.3};
  return ic;
}

// An N x N square of side `length` in patches of P x P: the root grid of a problem's mesh.
inline pbxshock::MeshSpec square_mesh(int n, int patch, double length = 1.0) {
  pbxshock::MeshSpec m;
  m.dim = 2;
  m.cells = {n, n, 1};
  m.patch_cells = {patch, patch, 1};
  m.hi = {length, length, 1};
  return m;
}

// The problem on a given mesh (uniform or refined): the solver with the decks' default
// scheme but ENO3 bias 2, the initial state set on every patch, ghosts filled.
// `limiter`: the positivity limiter (on by default, as in a deck); `characteristic`:
// Numerics/reconstruction = characteristic (off by default, as in a deck).
inline Problem problem_on_mesh(std::unique_ptr<pbxshock::Mesh> mesh, const pbxshock::MaterialModel& material,
                               const pbxshock::InitialCondition& ic, bool limiter = true, bool characteristic = false) {
  using namespace pbxshock;
  Problem pr;
  pr.material = material;
  pr.mesh = std::move(mesh);
  SchemeParams scheme;
  scheme.eno3_bias = 2.0;
  scheme.positivity_limiter = limiter;
  scheme.characteristic = characteristic;
  pr.solver = std::make_unique<HydroSolver>(*pr.mesh, pr.material, scheme, 0.5);
  set_initial_state(ic, pr.material, pr.mesh->shape(), cell_centres_of(*pr.mesh), pr.solver->conserved());
  pr.solver->fill_ghosts(pr.solver->conserved());
  Kokkos::fence();
  return pr;
}

// The N x N problem on a uniform mesh of P x P patches, walls zero-gradient (outflow).
inline Problem make_problem(int n, int patch, const pbxshock::MaterialModel& material = Problem::ideal_gas(),
                            const pbxshock::InitialCondition& ic = riemann_config3(), double length = 1.0,
                            bool limiter = true, bool characteristic = false) {
  auto mesh = std::make_unique<pbxshock::Mesh>(square_mesh(n, patch, length), pbxshock::BoundaryConditions(), 0, 1,
                                               material.vars);
  return problem_on_mesh(std::move(mesh), material, ic, limiter, characteristic);
}

// Times whole steps at the problem's stable dt: one warm-up step (first touch of every pack),
// then fenced steps. Counter cell_steps_per_s = cells x steps / wall time.
inline void time_steps(benchmark::State& state, Problem& pr) {
  const double dt = pr.solver->stable_dt();
  pr.solver->step(dt);
  Kokkos::fence();
  for (auto _ : state) {
    pr.solver->step(dt);
    Kokkos::fence();
  }
  state.counters["cell_steps_per_s"] = benchmark::Counter(double(pr.cells()) * state.iterations(), benchmark::Counter::kIsRate);
}

}  // namespace bench
