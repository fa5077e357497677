// A random state with the 4 Tarver species, for the tests that refined meshes keep a cell's
// mass fractions summing to 1 (test_coarse_fine_ghosts.cpp, test_regrid.cpp): density in
// [1, 3], the other hydro variables in [-1, 1], and mass fractions (products of two uniform
// numbers, so many lie near 0) scaled to sum to 1 in every interior cell. Each patch draws from
// a generator seeded by its gid, so the state is the same on any rank count.
#pragma once
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/var_layout.hpp"
#include "mesh/mesh.hpp"

namespace testing_helpers {

using namespace pbxshock;

inline void set_random_reacting_state(const Mesh& mesh, const Pack5& u, const VarLayout& layout, unsigned seed) {
  const PatchShape& s = mesh.shape();
  auto h = Kokkos::create_mirror_view(u);
  for (int lp = 0; lp < mesh.num_local(); ++lp) {
    std::mt19937 rng(seed + unsigned(mesh.local_gids()[lp]));
    std::uniform_real_distribution<double> density(1.0, 3.0), fraction(0.0, 1.0), other(-1.0, 1.0);
    for (int k = s.begin(2); k < s.end(2); ++k)
      for (int j = s.begin(1); j < s.end(1); ++j)
        for (int i = s.begin(0); i < s.end(0); ++i) {
          const double rho = density(rng);
          double y[tarver_species], sum = 0;
          for (double& f : y) sum += f = fraction(rng) * fraction(rng);
          h(lp, cons::density, k, j, i) = rho;
          for (int v = 1; v < layout.species0; ++v) h(lp, v, k, j, i) = other(rng);
          for (int c = 0; c < tarver_species; ++c) h(lp, layout.species0 + c, k, j, i) = rho * y[c] / sum;
        }
  }
  Kokkos::deep_copy(u, h);
}

// |sum_i rho Y_i / rho - 1| of cell (lp, k, j, i) of a host copy of such a pack.
template <class HostPack>
double fraction_sum_error(const HostPack& h, const VarLayout& layout, int lp, int k, int j, int i) {
  double sum = 0;
  for (int c = 0; c < tarver_species; ++c) sum += h(lp, layout.species0 + c, k, j, i);
  return std::fabs(sum / h(lp, cons::density, k, j, i) - 1.0);
}

inline double max_over_ranks(double x) {
  double most = 0;
  MPI_Allreduce(&x, &most, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return most;
}

}  // namespace testing_helpers
