// The flux kernel's boundary face fluxes (flux/split_flux_divergence.hpp), the input of the
// flux correction at coarse-fine faces (docs/refinement.md). Three properties, in 2D and 3D,
// component-wise and characteristic-wise, each of which a wrong index, a missed lane or a
// face stored before the positivity limiter would break:
// - storing them changes no rate, bit for bit;
// - along every line of cells, the rates telescope to the two stored faces:
//   sum over the line of dx du = -(F_high - F_low), to round-off;
// - a patch's high face is bit for bit its neighbour's low face: the same face flux from the
//   same six cells (periodic box, so every patch has a neighbour each way).
#include <gtest/gtest.h>

#include <cmath>

#include "core/variables.hpp"
#include "flux/split_flux_divergence.hpp"
#include "flux/transported_variables.hpp"
#include "material_fixtures.hpp"
#include "mesh/halo_plan.hpp"
#include "mesh/mesh.hpp"

using namespace pbxshock;

namespace {

using HostPack = Kokkos::View<Real*****, Layout, Kokkos::HostSpace>;

// A smooth, non-uniform solid state of HMX on a periodic box of `dim` dimensions, 2 patches
// a side, ghosts filled.
struct Box {
  MaterialModel material = testing_helpers::hmx_elastic_plastic();
  std::unique_ptr<Mesh> mesh;
  Pack5 u;
};

Box periodic_box(int dim) {
  Box b;
  MeshSpec spec;
  spec.dim = dim;
  const long n = dim == 3 ? 8 : 16;
  spec.cells = {n, n, dim == 3 ? n : 1};
  spec.patch_cells = {int(n / 2), int(n / 2), dim == 3 ? int(n / 2) : 1};
  spec.hi = {n * 1e-6, n * 1e-6, dim == 3 ? n * 1e-6 : 1.0};
  BoundaryConditions bc;
  for (auto& k : bc.kind) k = BoundaryKind::periodic;
  if (dim == 3) b.material.vars = make_layout(3, 1, false);
  b.mesh = std::make_unique<Mesh>(spec, bc, 0, 1, b.material.vars);
  const PatchShape& s = b.mesh->shape();
  b.u = Pack5("u", b.mesh->num_local(), b.material.vars.nvar, s.total(2), s.total(1), s.total(0));
  auto h = Kokkos::create_mirror_view(b.u);
  const double two_pi_over_l = 2 * M_PI / (n * 1e-6);
  for (int lp = 0; lp < b.mesh->num_local(); ++lp)
    for (int k = s.begin(2); k < s.end(2); ++k)
      for (int j = s.begin(1); j < s.end(1); ++j)
        for (int i = s.begin(0); i < s.end(0); ++i) {
          const PatchGeometry& g = b.mesh->geometry(lp);
          const double x = two_pi_over_l * (g.centre(0, i - s.ng[0]));
          const double y = two_pi_over_l * (g.centre(1, j - s.ng[1]));
          const double z = dim == 3 ? two_pi_over_l * (g.centre(2, k - s.ng[2])) : 0.0;
          const double rho = b.material.eos.rho0 * (1.0 + 0.05 * std::sin(x + 2 * y + z));
          const double vel[3] = {300 * std::cos(x - y), -150 * std::sin(2 * x + z), dim == 3 ? 80 * std::cos(y + z) : 0.0};
          const double e = 2e5 * (1.2 + std::cos(x) * std::sin(y - z));
          h(lp, cons::density, k, j, i) = rho;
          for (int d = 0; d < 3; ++d) h(lp, cons::momentum(d), k, j, i) = rho * vel[d];
          h(lp, cons::energy, k, j, i) = rho * (e + 0.5 * (vel[0] * vel[0] + vel[1] * vel[1] + vel[2] * vel[2]));
          const VarLayout& vl = b.material.vars;
          for (int c = 0; c < vl.n_stress; ++c) h(lp, vl.stress(0, c), k, j, i) = rho * 2e7 * std::sin(x + c * y - z);
          if (vl.n_stress == 4) h(lp, vl.stress(0, 2), k, j, i) = -(h(lp, vl.stress(0, 0), k, j, i) + h(lp, vl.stress(0, 1), k, j, i));
        }
  Kokkos::deep_copy(b.u, h);
  exchange_halos(b.mesh->halo(), b.u);
  return b;
}

template <int DIR>
void divergence(const Box& b, const SchemeParams& scheme, const Pack5& du, bool accumulate, const Pack5& faces) {
  add_flux_divergence<DIR>(b.material, scheme, b.mesh->shape(), b.u, b.mesh->dx(), du, accumulate, 1e-12, PatchSet(), faces);
}

Pack5 rates(const Box& b, const SchemeParams& scheme, const Pack5 faces[3]) {
  const PatchShape& s = b.mesh->shape();
  Pack5 du("du", b.mesh->num_local(), b.material.vars.nvar, s.total(2), s.total(1), s.total(0));
  divergence<0>(b, scheme, du, false, faces[0]);
  divergence<1>(b, scheme, du, true, faces[1]);
  if (s.dim == 3) divergence<2>(b, scheme, du, true, faces[2]);
  return du;
}

// Checks one direction's stored faces against that direction's rates alone.
template <int DIR>
void expect_faces_telescope_and_match(const Box& b, const SchemeParams& scheme) {
  const PatchShape& s = b.mesh->shape();
  const Pack5 faces = boundary_face_fluxes(b.material, s, DIR, b.mesh->num_local());
  Kokkos::deep_copy(faces, std::nan(""));
  Pack5 du("du", b.mesh->num_local(), b.material.vars.nvar, s.total(2), s.total(1), s.total(0));
  divergence<DIR>(b, scheme, du, false, faces);
  const HostPack f = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), faces);
  const HostPack r = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), du);
  const TransportedVariables tv = transported_variables(b.material.vars);
  const int across[2] = {DIR == 0 ? 1 : 0, DIR == 2 ? 1 : 2};
  long lines = 0, bad_sums = 0, bad_neighbours = 0;
  for (int lp = 0; lp < b.mesh->num_local(); ++lp) {
    const double dx = b.mesh->geometry(lp).dx[DIR];
    std::array<int, 3> offset{0, 0, 0};
    offset[DIR] = 1;
    const std::vector<int> next = b.mesh->tree().neighbours(b.mesh->local_gids()[lp], offset);
    ASSERT_EQ(next.size(), 1u);
    for (int bb = 0; bb < s.n[across[1]]; ++bb)
      for (int a = 0; a < s.n[across[0]]; ++a)
        for (int v = 0; v < tv.count; ++v) {
          ++lines;
          double sum = 0, scale = std::fabs(f(lp, 0, v, a, bb)) + std::fabs(f(lp, 1, v, a, bb));
          for (int n = s.begin(DIR); n < s.end(DIR); ++n) {
            int idx[3];
            idx[DIR] = n;
            idx[across[0]] = s.begin(across[0]) + a;
            idx[across[1]] = s.begin(across[1]) + bb;
            const double term = dx * r(lp, tv.var[v], idx[2], idx[1], idx[0]);
            sum += term;
            scale += std::fabs(term);
          }
          // dx du per cell is -(F+ - F-) rounded through a division by dx and back: a few
          // ulps of the faces each, 16 cells at most.
          const double want = -(f(lp, 1, v, a, bb) - f(lp, 0, v, a, bb));
          if (!(std::fabs(sum - want) <= 1e-13 * scale + 1e-300)) ++bad_sums;
          if (f(lp, 1, v, a, bb) != f(next[0], 0, v, a, bb)) ++bad_neighbours;
        }
  }
  EXPECT_GT(lines, 0);
  EXPECT_EQ(bad_sums, 0) << "lines whose rates do not add up to their stored faces, direction " << DIR;
  EXPECT_EQ(bad_neighbours, 0) << "high faces that are not the neighbour's low face, direction " << DIR;
}

void expect_boundary_faces_right(int dim, bool characteristic) {
  const Box b = periodic_box(dim);
  SchemeParams scheme;
  scheme.characteristic = characteristic;
  const Pack5 none[3];
  Pack5 faces[3];
  for (int d = 0; d < dim; ++d) faces[d] = boundary_face_fluxes(b.material, b.mesh->shape(), d, b.mesh->num_local());
  const HostPack without = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), rates(b, scheme, none));
  const HostPack with = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), rates(b, scheme, faces));
  long differ = 0;
  for (std::size_t n = 0; n < with.size(); ++n) differ += !(with.data()[n] == without.data()[n] || (std::isnan(with.data()[n]) && std::isnan(without.data()[n])));
  EXPECT_EQ(differ, 0) << "storing the faces changed the rates";
  expect_faces_telescope_and_match<0>(b, scheme);
  expect_faces_telescope_and_match<1>(b, scheme);
  if (dim == 3) expect_faces_telescope_and_match<2>(b, scheme);
}

}  // namespace

TEST(BoundaryFaceFluxes, StoredFacesAreTheOnesTheRatesUsedIn2D) { expect_boundary_faces_right(2, false); }
TEST(BoundaryFaceFluxes, StoredFacesAreTheOnesTheRatesUsedIn2DCharacteristic) { expect_boundary_faces_right(2, true); }
TEST(BoundaryFaceFluxes, StoredFacesAreTheOnesTheRatesUsedIn3D) { expect_boundary_faces_right(3, false); }

TEST(BoundaryFaceFluxes, RefusesAViewShapedForAnotherMaterial) {
  const Box b = periodic_box(2);
  const PatchShape& s = b.mesh->shape();
  Pack5 wrong("wrong", b.mesh->num_local(), 2, cons::count, s.n[1], s.n[2]);  // a fluid's 5 variables
  Pack5 du("du", b.mesh->num_local(), b.material.vars.nvar, s.total(2), s.total(1), s.total(0));
  EXPECT_THROW(divergence<0>(b, SchemeParams(), du, false, wrong), std::logic_error);
}
