// The viscous stress stencil (kernels/stress/stress_rate.cpp; issue 11): a plane shear layer
// u_x(y, t) = U erf(y / (2 sqrt(nu t))) decays by diffusion (Batchelor, "An Introduction to
// Fluid Dynamics", §4.3, the suddenly accelerated plane / Stokes' first problem). Started from
// the exact profile at t0 and advanced to t1 through the solver's stress-rate kernel with
// TVD-RK3, at 64 and 128 cells across [-1, 1]: the L1 error against the exact profile and
// its order. The kernel's viscous force is the difference of compact face tractions, stencil
// u_{j-1}, u_j, u_{j+1}. It replaced the central difference of cell-centred stresses (stencil
// u_{j-2}, u_j, u_{j+2}, two cells wide), which measured L1 2.650e-3 at 64 cells and 6.540e-4
// at 128 (order 2.02) here, against 6.569e-4 and 1.631e-4 (order 2.01) now: 4.0 times smaller,
// as the truncation errors of the two stencils say.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/variables.hpp"
#include "mesh/halo_plan.hpp"
#include "mesh/mesh.hpp"
#include "stress/stress_rate.hpp"
#include "update/rk3_stage.hpp"

using namespace pbxshock;

namespace {
constexpr double nu = 0.01, U = 1, t0 = 0.25, t1 = 1.0;

double exact_velocity(double y, double t) { return U * std::erf(y / (2 * std::sqrt(nu * t))); }

// L1 error of u_x at t1 over [-1, 1] with n cells across.
double shear_layer_error(int n) {
  MaterialModel m;  // ideal gas, rho = 1: the viscosity alone matters here
  m.strength.viscosity = nu;
  m.vars = make_layout(2, 0, false);
  const double dy = 2.0 / n;
  MeshSpec spec;
  spec.dim = 2;
  spec.cells = {4, n, 1};
  spec.patch_cells = {4, 16, 1};
  spec.lo = {0, -1, 0};
  spec.hi = {4 * dy, 1, 1};
  BoundaryConditions bc;
  bc.kind[0] = bc.kind[1] = BoundaryKind::periodic;  // y sides: outflow, the far field is uniform
  Mesh mesh(spec, bc, 0, 1, m.vars);
  const auto& s = mesh.shape();
  const int np = mesh.num_local();
  Pack5 u("u", np, m.vars.nvar, s.total(2), s.total(1), s.total(0)), u0("u0", np, m.vars.nvar, s.total(2), s.total(1), s.total(0));
  Pack5 du("du", np, m.vars.nvar, s.total(2), s.total(1), s.total(0));
  auto h = Kokkos::create_mirror_view(u);
  auto cell_y = [&](int p, int j) { return mesh.geometry(p).centre(1, j - s.ng[1]); };
  for (int p = 0; p < np; ++p)
    for (int j = 0; j < s.total(1); ++j)
      for (int i = 0; i < s.total(0); ++i) {
        const double ux = exact_velocity(cell_y(p, j), t0);
        h(p, cons::density, 0, j, i) = 1;
        h(p, cons::mom_x, 0, j, i) = ux;
        h(p, cons::mom_y, 0, j, i) = 0;
        h(p, cons::mom_z, 0, j, i) = 0;
        h(p, cons::energy, 0, j, i) = 2.5 + 0.5 * ux * ux;
      }
  Kokkos::deep_copy(u, h);
  // The explicit diffusion limit of the two-cell stencil is 4 times the compact one's; a
  // tenth of the compact limit keeps the time error far below the spatial one.
  const int steps = int(std::ceil((t1 - t0) / (0.05 * dy * dy / nu)));
  const double dt = (t1 - t0) / steps;
  Pack4 no_temperature;
  for (int n_step = 0; n_step < steps; ++n_step)
    for (int stage = 0; stage < 3; ++stage) {
      exchange_halos(mesh.halo(), u);
      Kokkos::deep_copy(du, 0.0);
      add_stress_rate(m, s, u, no_temperature, Pack4(), mesh.dx(), du);
      if (stage == 0) rk3_first_stage(dt, u, du, u0);
      else rk3_combine(rk3_stage_weights[stage], dt, u0, du, u);
    }
  Kokkos::deep_copy(h, u);
  double error = 0;
  for (int p = 0; p < np; ++p)
    for (int j = s.begin(1); j < s.end(1); ++j) {
      const int i = s.begin(0);
      error += std::fabs(h(p, cons::mom_x, 0, j, i) / h(p, cons::density, 0, j, i) - exact_velocity(cell_y(p, j), t1)) * dy;
    }
  return error;
}
}  // namespace

TEST(ViscousStress, ShearLayerDecaysAtTheDiffusionRate) {
  const double coarse = shear_layer_error(64), fine = shear_layer_error(128);
  const double order = std::log2(coarse / fine);
  std::printf("viscous shear layer, t = %.2f to %.2f: L1(u_x) %.4e at 64 cells, %.4e at 128 cells; order %.3f\n", t0, t1,
              coarse, fine, order);
  // Second order, as central differences must give on a smooth profile.
  EXPECT_GT(order, 1.8);
  EXPECT_LT(order, 2.3);
  // The compact stencil's error: measured 6.569e-4 at 64 cells; the bound has a 30 % margin
  // and fails the two-cell stencil (2.650e-3).
  EXPECT_LT(coarse, 1.3 * 6.569e-4);
}
