// A box of ideal gas (gamma 1.4, the default MaterialModel) for the tests of refined meshes:
// the unit box's mesh spec, periodic boundaries, a smooth state with a strong off-centre
// pressure pulse, and the conserved totals over every rank.
#pragma once
#include <mpi.h>

#include <cmath>

#include "core/variables.hpp"
#include "mesh/mesh.hpp"
#include "solver/hydro_solver.hpp"

namespace testing_helpers {

using namespace pbxshock;

inline int world_rank() {
  int r;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}
inline int world_size() {
  int n;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}
inline double sum_over_ranks(double x) {
  double total = 0;
  MPI_Allreduce(&x, &total, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  return total;
}

inline MeshSpec unit_box(int dim, long root, int patch_cells) {
  MeshSpec spec;
  spec.dim = dim;
  for (int d = 0; d < 3; ++d) {
    spec.cells[d] = d < dim ? root * patch_cells : 1;
    spec.patch_cells[d] = d < dim ? patch_cells : 1;
  }
  return spec;
}

inline BoundaryConditions periodic_everywhere() {
  BoundaryConditions bc;
  for (auto& k : bc.kind) k = BoundaryKind::periodic;
  return bc;
}

// A smooth background with a strong off-centre pressure pulse, so that waves of every
// direction cross the coarse-fine faces within a few steps.
inline void set_gas_state(const Mesh& mesh, const Pack5& u) {
  const PatchShape& s = mesh.shape();
  auto h = Kokkos::create_mirror_view(u);
  const double gamma = 1.4;
  for (int lp = 0; lp < mesh.num_local(); ++lp) {
    const PatchGeometry& g = mesh.geometry(lp);
    for (int k = s.begin(2); k < s.end(2); ++k)
      for (int j = s.begin(1); j < s.end(1); ++j)
        for (int i = s.begin(0); i < s.end(0); ++i) {
          const int idx[3] = {i, j, k};
          double x[3] = {0.5, 0.5, 0.5};
          for (int d = 0; d < s.dim; ++d) x[d] = g.x0[d] + (idx[d] - s.ng[d] + 0.5) * g.dx[d];
          const double r2 = (x[0] - 0.42) * (x[0] - 0.42) + (x[1] - 0.47) * (x[1] - 0.47) + (x[2] - 0.45) * (x[2] - 0.45);
          const double rho = 1.0 + 0.2 * std::sin(2 * M_PI * x[0]) * std::cos(2 * M_PI * x[1] + 0.3) + 0.1 * std::cos(2 * M_PI * x[2]);
          const double p = 1.0 + 4.0 * std::exp(-r2 / 0.01);
          const double v[3] = {0.3 + 0.1 * std::sin(2 * M_PI * x[1]), -0.2, s.dim > 2 ? 0.15 : 0.0};
          h(lp, cons::density, k, j, i) = rho;
          for (int d = 0; d < 3; ++d) h(lp, cons::momentum(d), k, j, i) = rho * v[d];
          h(lp, cons::energy, k, j, i) = p / (gamma - 1) + 0.5 * rho * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        }
  }
  Kokkos::deep_copy(u, h);
}

// Mass, momentum (3) and energy summed over every rank's interior cells, each cell weighted
// by its volume; and the sum of the magnitudes of each, the scale of their round-off.
struct Totals {
  double value[cons::count] = {}, magnitude[cons::count] = {};
};
inline Totals totals(const Mesh& mesh, const Pack5& u) {
  const PatchShape& s = mesh.shape();
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), u);
  auto vol = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), mesh.cell_volume());
  Totals t;
  for (int lp = 0; lp < mesh.num_local(); ++lp)
    for (int v = 0; v < cons::count; ++v)
      for (int k = s.begin(2); k < s.end(2); ++k)
        for (int j = s.begin(1); j < s.end(1); ++j)
          for (int i = s.begin(0); i < s.end(0); ++i) {
            t.value[v] += h(lp, v, k, j, i) * vol(lp);
            t.magnitude[v] += std::fabs(h(lp, v, k, j, i)) * vol(lp);
          }
  for (int v = 0; v < cons::count; ++v) {
    t.value[v] = sum_over_ranks(t.value[v]);
    t.magnitude[v] = sum_over_ranks(t.magnitude[v]);
  }
  return t;
}

inline void set_gas_state(HydroSolver& solver) { set_gas_state(solver.mesh(), solver.conserved()); }
inline Totals totals(HydroSolver& solver) { return totals(solver.mesh(), solver.conserved()); }

}  // namespace testing_helpers
