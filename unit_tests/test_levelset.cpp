// Levelset transport and reinitialization (kernels/levelset, solver/levelset_transport):
// Zalesak's slotted disk after one rigid rotation at two resolutions (area and shape errors,
// falling with resolution), and reinitialization of a circle's distance and of a distorted one
// (the contour moves by less than 0.05 dx; |grad phi| near 1 in the band afterwards).
#include <gtest/gtest.h>

#include <Teuchos_ParameterList.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "geometry/composite_boundary.hpp"
#include "geometry/device_shape.hpp"
#include "geometry/geometry_parameters.hpp"
#include "input/validate.hpp"
#include "levelset/hj_eno3.hpp"
#include "solver/levelset_transport.hpp"
#include "sanitizer_skip.hpp"

using namespace pbxshock;

namespace {
constexpr double pi = 3.14159265358979323846;

Mesh square_mesh(int cells, int patch, double size) {
  MeshSpec spec;
  spec.dim = 2;
  spec.cells = {cells, cells, 1};
  spec.patch_cells = {patch, patch, 1};
  spec.lo = {0, 0, 0};
  spec.hi = {size, size, 1};
  BoundaryConditions bc;
  for (auto& k : bc.kind) k = BoundaryKind::outflow;
  return Mesh(spec, bc, 0, 1);
}

// Zalesak (JCP 31 (1979) 335) as set by Rider & Kothe / Enright et al.: a disk of radius 15
// centred at (50, 75) in [0, 100]^2 with a slot 5 wide reaching from its bottom up to y = 85,
// rotating rigidly about (50, 50) once in 628 s.
Teuchos::ParameterList slotted_disk() {
  Teuchos::ParameterList g("Geometry");
  Teuchos::ParameterList disk;
  disk.set("type", std::string("circle"));
  disk.set("x", 50.0);
  disk.set("y", 75.0);
  disk.set("radius", 15.0);
  g.set("disk", disk);
  Teuchos::ParameterList slot;
  slot.set("type", std::string("rectangle"));
  slot.set("x_low", 47.5);
  slot.set("x_high", 52.5);
  slot.set("y_low", 55.0);
  slot.set("y_high", 85.0);
  g.set("slot", slot);
  Teuchos::ParameterList zalesak;
  zalesak.set("type", std::string("difference"));
  zalesak.set("of", std::string("disk, slot"));
  g.set("zalesak", zalesak);
  return g;
}

// Smoothed Heaviside of width eps (Sussman et al. 1994): its integral over a signed distance
// is the enclosed area to second order in eps.
double heaviside(double phi, double eps) {
  if (phi < -eps) return 0;
  if (phi > eps) return 1;
  return 0.5 * (1 + phi / eps + std::sin(pi * phi / eps) / pi);
}

struct ZalesakResult {
  double area_error;  // |A_final - A_exact| / A_exact
  double shape_error; // sum |H(phi_final) - H(phi_initial)| dx^2: the area of the symmetric difference
};

ZalesakResult rotate_slotted_disk(int cells) {
  Mesh mesh = square_mesh(cells, 25, 100.0);
  LevelsetSettings settings;
  LevelsetTransport ls(mesh, 1, settings);
  const ShapeSet set = read_geometry(validate_and_default(slotted_disk(), geometry_parameters(), "Geometry"));
  const double lo[2] = {0, 0}, hi[2] = {100, 100};
  ls.fill(0, to_device(shape_levelset(set, "zalesak", lo, hi)));
  const PatchShape& s = mesh.shape();
  const int np = mesh.num_local();
  const double omega = 2 * pi / 628, dx = 100.0 / cells;
  Pack5 velocity("velocity", np, 3, 1, s.total(1), s.total(0));
  auto hv = Kokkos::create_mirror_view(velocity);
  for (int p = 0; p < np; ++p)
    for (int j = 0; j < s.total(1); ++j)
      for (int i = 0; i < s.total(0); ++i) {
        const double x = mesh.geometry(p).centre(0, i - s.ng[0]), y = mesh.geometry(p).centre(1, j - s.ng[1]);
        hv(p, 0, 0, j, i) = -omega * (y - 50);
        hv(p, 1, 0, j, i) = omega * (x - 50);
        hv(p, 2, 0, j, i) = 0;
      }
  Kokkos::deep_copy(velocity, hv);
  // A copy, not a mirror view: on the host spaces a mirror view is the same memory.
  auto initial = Kokkos::create_mirror(ls.phi());
  Kokkos::deep_copy(initial, ls.phi());
  // CFL 0.5 on the fastest point of the disk (radius 40 from the rotation centre).
  const int steps = int(std::ceil(628 / (0.5 * dx / (omega * 40))));
  const double dt = 628.0 / steps;
  for (int n = 0; n < steps; ++n) {
    ls.advance(0, dt, velocity);
    if ((n + 1) % 5 == 0) ls.reinitialize(0);
  }
  auto final_phi = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), ls.phi());
  const double eps = 1.5 * dx;
  double area = 0, symmetric_difference = 0;
  for (int p = 0; p < np; ++p)
    for (int j = s.begin(1); j < s.end(1); ++j)
      for (int i = s.begin(0); i < s.end(0); ++i) {
        const double hf = heaviside(final_phi(p, 0, 0, j, i), eps), h0 = heaviside(initial(p, 0, 0, j, i), eps);
        area += hf * dx * dx;
        symmetric_difference += std::fabs(hf - h0) * dx * dx;
      }
  // The exact area: the disk less the part of the slot inside it, by quadrature of the slot's
  // height above the disk's lower arc (the slot's lower corners lie outside the disk).
  double slot_inside = 0;
  const int nq = 100000;
  for (int q = 0; q < nq; ++q) {
    const double x = 47.5 + (q + 0.5) * 5.0 / nq;
    slot_inside += (85 - (75 - std::sqrt(225 - (x - 50) * (x - 50)))) * 5.0 / nq;
  }
  const double exact = pi * 225 - slot_inside;
  return {std::fabs(area - exact) / exact, symmetric_difference};
}
}  // namespace

TEST(Levelset, HjEno3DerivativesAreExactOnCubics) {
  // Third order: each candidate stencil differentiates a cubic's nodal values exactly... up to
  // the one-sided truncation, which for a cubic is zero for the 4-point stencils ENO3 uses.
  auto f = [](double x) { return 0.3 * x * x * x - x * x + 2 * x - 1; };
  auto df = [](double x) { return 0.9 * x * x - 2 * x + 2; };
  const double h = 0.1, x0 = 0.37;
  double v[7];
  for (int s = 0; s < 7; ++s) v[s] = f(x0 + (s - 3) * h);
  EXPECT_NEAR(hj_eno3_minus(v, 1 / h), df(x0), 1e-12);
  EXPECT_NEAR(hj_eno3_plus(v, 1 / h), df(x0), 1e-12);
  // Across a kink the one-sided derivatives take each side's slope.
  for (int s = 0; s < 7; ++s) v[s] = std::fabs((s - 3) * h);
  EXPECT_NEAR(hj_eno3_minus(v, 1 / h), -1.0, 1e-12);
  EXPECT_NEAR(hj_eno3_plus(v, 1 / h), 1.0, 1e-12);
}

TEST(Levelset, ZalesakDiskAfterOneRotation) {
  PBX_SKIP_UNDER_ASAN("two rotations of 10^4 and 4 10^4 cells: 11 s with OpenMP");
  const ZalesakResult coarse = rotate_slotted_disk(100), fine = rotate_slotted_disk(200);
  std::printf("Zalesak disk, one rotation: 100^2 area error %.3e shape error %.3f; 200^2 area error %.3e shape error %.3f\n",
              coarse.area_error, coarse.shape_error, fine.area_error, fine.shape_error);
  EXPECT_LT(fine.shape_error, coarse.shape_error / 1.5);
  EXPECT_LT(fine.area_error, coarse.area_error);
  EXPECT_LT(coarse.area_error, 0.05);
}

namespace {
struct ReinitResult {
  double moved, off_distance, grad_error;  // in dx, dx, and 1
};

// patch: the patches' cells per side; global, when given, receives phi after it on the whole
// grid (index gy * 64 + gx).
ReinitResult reinitialize_distorted_circle(double distortion_floor, double distortion_slope, int patch = 16,
                                           std::vector<double>* global = nullptr) {
  // A circle of radius 0.3 in [0, 1]^2, times the positive factor floor + slope |x - (0.3, 0.4)|^2
  // (Russo & Smereka's test, scaled), reinitialized.
  const int cells = 64;
  Mesh mesh = square_mesh(cells, patch, 1.0);
  LevelsetSettings settings;
  settings.reinit_iterations = 40;
  LevelsetTransport ls(mesh, 1, settings);
  const PatchShape& s = mesh.shape();
  const int np = mesh.num_local();
  const double dx = 1.0 / cells, R = 0.3;
  auto centre_of = [&](int p, int j, int i, double& x, double& y) {
    x = mesh.geometry(p).centre(0, i - s.ng[0]);
    y = mesh.geometry(p).centre(1, j - s.ng[1]);
  };
  auto h = Kokkos::create_mirror_view(ls.phi());
  for (int p = 0; p < np; ++p)
    for (int j = 0; j < s.total(1); ++j)
      for (int i = 0; i < s.total(0); ++i) {
        double x, y;
        centre_of(p, j, i, x, y);
        const double r = std::hypot(x - 0.5, y - 0.5);
        h(p, 0, 0, j, i) = (R - r) * (distortion_floor + distortion_slope * ((x - 0.3) * (x - 0.3) + (y - 0.4) * (y - 0.4)));
      }
  Kokkos::deep_copy(ls.phi(), h);
  ls.fill_ghosts();
  auto before = Kokkos::create_mirror(ls.phi());  // a copy: a mirror view would alias
  Kokkos::deep_copy(before, ls.phi());
  ls.reinitialize(0);
  Kokkos::deep_copy(h, ls.phi());
  if (global) {
    global->assign(cells * cells, 0.0);
    for (int p = 0; p < np; ++p)
      for (int j = s.begin(1); j < s.end(1); ++j)
        for (int i = s.begin(0); i < s.end(0); ++i) {
          double x, y;
          centre_of(p, j, i, x, y);
          const int gx = int(x / dx), gy = int(y / dx);
          (*global)[gy * cells + gx] = h(p, 0, 0, j, i);
        }
  }
  // The contour's crossings of the grid lines between x-neighbours and y-neighbours, by linear
  // interpolation, before and after: how far reinitialization moved it. Also, in every cell
  // beside it, phi against the exact signed distance R - r.
  double moved = 0, off_distance = 0, grad_error = 0;
  int crossings = 0, band_cells = 0;
  auto crossing = [](double a, double b) { return a / (a - b); };  // fraction of the way from a to b
  for (int p = 0; p < np; ++p)
    for (int j = s.begin(1); j < s.end(1); ++j)
      for (int i = s.begin(0); i < s.end(0); ++i) {
        double x, y;
        centre_of(p, j, i, x, y);
        const double exact = R - std::hypot(x - 0.5, y - 0.5), v = h(p, 0, 0, j, i);
        for (int d = 0; d < 2; ++d) {
          const int di = d == 0, dj = d == 1;
          const double a0 = before(p, 0, 0, j, i), b0 = before(p, 0, 0, j + dj, i + di);
          const double a1 = v, b1 = h(p, 0, 0, j + dj, i + di);
          if (a0 * b0 < 0) {
            EXPECT_LT(a1 * b1, 0) << "the contour left the cell pair at " << x << " " << y;
            moved = std::max(moved, std::fabs(crossing(a1, b1) - crossing(a0, b0)) * dx);
            off_distance = std::max(off_distance, std::fabs(v - exact));
            ++crossings;
          }
        }
        if (std::fabs(exact) > 1.5 * dx && std::fabs(exact) < 4 * dx) {
          // |grad phi| by central differences, 1.5 to 4 cells from the contour.
          const double gx = (h(p, 0, 0, j, i + 1) - h(p, 0, 0, j, i - 1)) / (2 * dx);
          const double gy = (h(p, 0, 0, j + 1, i) - h(p, 0, 0, j - 1, i)) / (2 * dx);
          grad_error = std::max(grad_error, std::fabs(std::hypot(gx, gy) - 1));
          ++band_cells;
        }
      }
  std::printf("reinitialization of (R - r) (%.1f + %.0f |x - x1|^2): the contour moved by at most %.4f dx over %d "
              "grid-line crossings; beside it phi is within %.4f dx of the distance; max | |grad phi| - 1 | = %.4f over "
              "%d cells 1.5-4 dx from it\n", distortion_floor, distortion_slope, moved / dx, crossings, off_distance / dx,
              grad_error, band_cells);
  EXPECT_GT(crossings, 100);
  return {moved / dx, off_distance / dx, grad_error};
}
}  // namespace

TEST(Levelset, ReinitializationHoldsTheContour) {
  // A distance function already: reinitialization must leave it nearly alone.
  const ReinitResult exact = reinitialize_distorted_circle(1, 0);
  EXPECT_LT(exact.moved, 0.05);          // the bound (measured 0.0003 dx)
  EXPECT_LT(exact.grad_error, 0.01);     // measured 0.0024
  // Distorted by a factor 0.5 to 1.6 near the contour (|grad phi0| likewise), as transport
  // distorts a levelset between reinitializations.
  const ReinitResult mild = reinitialize_distorted_circle(0.5, 4);
  EXPECT_LT(mild.moved, 0.05);           // the bound (measured 0.020 dx)
  EXPECT_LT(mild.off_distance, 0.1);     // measured 0.049 dx: D = phi0 / |grad phi0| is first order
  // |grad phi| - 1 reaches 0.17 (measured) next to the contour cells, whose D values carry
  // that first-order error; the bound is a regression bound.
  EXPECT_LT(mild.grad_error, 0.25);
}

TEST(Levelset, ReinitializationDoesNotDependOnThePatches) {
  // The same distorted levelset on 4 x 4 patches of 16 cells and 2 x 2 of 32: every cell's
  // pseudo-time update reads its neighbours' current values whether they lie in its patch or
  // in a halo, so the two agree bit for bit. (Before 2026-12-20 the first stage of each
  // iteration after the first read halos left from the last stage's combination, and the two
  // differed by up to 0.025, 1.6 dx, in this test.)
  std::vector<double> small, large;
  reinitialize_distorted_circle(0.5, 4, 16, &small);
  reinitialize_distorted_circle(0.5, 4, 32, &large);
  ASSERT_EQ(small.size(), large.size());
  double most = 0;
  for (size_t n = 0; n < small.size(); ++n) most = std::max(most, std::fabs(small[n] - large[n]));
  EXPECT_EQ(most, 0.0) << "phi differs by up to " << most << " m between the patch layouts";
}
