// Kernel of the stress sources and the viscous stress divergence. The viscous flux is the
// difference of compact face tractions (one cell wide across the face): conservative, second
// order, and only computed where the model has a viscosity. The earlier central difference of
// cell-centred stresses (two cells wide) had 4 times its error (ViscousStress.* measures both
// figures; docs/materials.md).
#include "stress/stress_rate.hpp"

#include <stdexcept>

#include "core/par_for.hpp"
#include "flux/material_flux.hpp"
#include "stress/velocity_gradient.hpp"

namespace pbxshock {

namespace {

KOKKOS_INLINE_FUNCTION void strain_rates(const Real L[3][3], Real D[3][3], Real W[3][3]) {
  const Real trace = (L[0][0] + L[1][1] + L[2][2]) / 3.0;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      D[a][b] = 0.5 * (L[a][b] + L[b][a]) - (a == b ? trace : 0.0);  // deviatoric
      W[a][b] = 0.5 * (L[a][b] - L[b][a]);
    }
}

KOKKOS_INLINE_FUNCTION Real cell_pressure(const MaterialModel& m, const Pack5& u, int p, int k, int j, int i) {
  const CellThermo c = pack_cell_thermo(m.vars, u, p, k, j, i);
  return eos_pressure(m.eos, c.rho, c.e);
}

// The viscous traction on the face between cell c0 = (k, j, i) and its neighbour c1 along +x_b:
// the row b of 2 eta D^d at the face, and the face velocity for its work. Compact: the normal
// derivatives du_a/dx_b are the one-cell differences across the face, the tangential ones the
// mean of the two cells' central differences L0 and L1, eta the mean of the two cells'
// viscosities (eta_face, given). Both cells beside a face call this with the same arguments,
// so the flux is conservative bit for bit.
KOKKOS_INLINE_FUNCTION void viscous_face_row(const Pack5& u, int p, int k, int j, int i, int dim, const Real* h, int b,
                                             const Real L0[3][3], const Real L1[3][3], Real eta_face, Real* s,
                                             Real* face_velocity) {
  const int di = b == 0, dj = b == 1, dk = b == 2;
  Real L[3][3], D[3][3], W[3][3];
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 3; ++c) L[a][c] = 0.5 * (L0[a][c] + L1[a][c]);
  for (int a = 0; a < 3; ++a) {
    const Real ua = cell_velocity(u, p, a, k, j, i), ub = cell_velocity(u, p, a, k + dk, j + dj, i + di);
    if (a < dim) L[a][b] = (ub - ua) / h[b];
    face_velocity[a] = 0.5 * (ua + ub);
  }
  strain_rates(L, D, W);
  for (int a = 0; a < 3; ++a) s[a] = 2.0 * eta_face * D[a][b];
}

// A cell's viscosity: the model's constant, or the field compute_cell_viscosity filled when
// it varies (the melt switch).
KOKKOS_INLINE_FUNCTION Real cell_eta(const MaterialModel& m, const Pack4& eta, int p, int k, int j, int i) {
  return eta.data() ? eta(p, k, j, i) : cell_viscosity(m, 0.0, 0.0);
}

// NB, NS, DIM: the branch count, stress components and dimension when fixed at compile time
// (0: the run's), so the common case (one branch, plane strain) has no run-time loop counts.
template <int NB, int NS, int DIM>
void launch_stress_rate(const MaterialModel& m, const PatchShape& shape, const Pack5& u, const Pack4& temperature,
                        const Pack4& viscosity, const RealView2& dx, const Pack5& du, const PatchSet& patches,
                        const DiffusiveFaceStore& faces) {
  const VarLayout v = m.vars;
  const bool viscous = has_viscous_stress(m);
  const bool store = faces.on();
  const int dim = DIM > 0 ? DIM : shape.dim;
  const int n_branches = NB > 0 ? NB : v.n_branches, n_stress = NS > 0 ? NS : v.n_stress;
  par_for("stress_rate", restrict_to(interior_box(int(u.extent(0)), shape), patches), KOKKOS_LAMBDA(int p, int k, int j, int i) {
    const Real h[3] = {dx(p, 0), dx(p, 1), dx(p, 2)};
    Real L[3][3], D[3][3], W[3][3];
    velocity_gradient(u, p, k, j, i, dim, h, L);
    strain_rates(L, D, W);
    const Real rho = u(p, cons::density, k, j, i), inv_rho = 1.0 / rho;
    const bool melted = m.strength.melt.enabled && is_melted(m, temperature(p, k, j, i), cell_pressure(m, u, p, k, j, i));
    for (int b = 0; b < n_branches; ++b) {
      Real S[3][3];
      for (int a = 0; a < 3; ++a)
        for (int c = 0; c < 3; ++c) {
          const int n = stress_component(a, c);
          S[a][c] = n < n_stress ? u(p, v.stress(b, n), k, j, i) * inv_rho : 0.0;
        }
      const Real G = melted ? 0.0 : m.strength.G[b], relax = m.strength.inv_tau[b];
      for (int n = 0; n < n_stress; ++n) {
        // Plane strain's zz is not a state: the stage's stress constraint overwrites it with
        // -(xx + yy), so its rate is not needed (flux/transported_variables.hpp).
        if (n_stress == 4 && n == stress_zz) continue;
        // Component n = (a, c): xx, yy, zz, xy, xz, yz.
        const int a = n < 3 ? n : (n == 5 ? 1 : 0), c = n < 3 ? n : (n == 3 ? 1 : 2);
        Real rotation = 0;  // (S W - W S)_ac
        for (int q = 0; q < 3; ++q) rotation += S[a][q] * W[q][c] - W[a][q] * S[q][c];
        du(p, v.stress(b, n), k, j, i) += rho * (2.0 * G * D[a][c] - rotation - S[a][c] * relax);
      }
    }
    if (!viscous) return;
    // d(rho u_a)/dt += d(2 eta D_ab)/dx_b ; d(rho E)/dt += d(2 eta D_ab u_a)/dx_b, as
    // differences of the face tractions. A face where eta is zero carries none, so its
    // neighbour's gradient is not computed (a solid crystal below its melting point).
    const Real eta_c = cell_eta(m, viscosity, p, k, j, i);
    for (int b = 0; b < dim; ++b) {
      const int di = b == 0, dj = b == 1, dk = b == 2;
      Real sp[3] = {0, 0, 0}, sm[3] = {0, 0, 0}, up[3] = {0, 0, 0}, um[3] = {0, 0, 0};
      const Real eta_plus = 0.5 * (eta_c + cell_eta(m, viscosity, p, k + dk, j + dj, i + di));
      const Real eta_minus = 0.5 * (cell_eta(m, viscosity, p, k - dk, j - dj, i - di) + eta_c);
      if (eta_plus == 0 && eta_minus == 0) continue;
      Real Ln[3][3];
      if (eta_plus != 0) {
        velocity_gradient(u, p, k + dk, j + dj, i + di, dim, h, Ln);
        viscous_face_row(u, p, k, j, i, dim, h, b, L, Ln, eta_plus, sp, up);
      }
      if (eta_minus != 0) {
        velocity_gradient(u, p, k - dk, j - dj, i - di, dim, h, Ln);
        viscous_face_row(u, p, k - dk, j - dj, i - di, dim, h, b, Ln, L, eta_minus, sm, um);
      }
      const Real inv = 1.0 / h[b];
      Real work = 0;
      for (int a = 0; a < 3; ++a) {
        du(p, cons::momentum(a), k, j, i) += (sp[a] - sm[a]) * inv;
        work += sp[a] * up[a] - sm[a] * um[a];
      }
      du(p, cons::energy, k, j, i) += work * inv;
      if (store) {  // F = -(traction), -(its work) on the two faces
        Real work_m = 0, work_p = 0;
        for (int a = 0; a < 3; ++a) {
          faces.add(p, b, 0, cons::momentum(a), k, j, i, -sm[a]);
          faces.add(p, b, 1, cons::momentum(a), k, j, i, -sp[a]);
          work_m += sm[a] * um[a];
          work_p += sp[a] * up[a];
        }
        faces.add(p, b, 0, cons::energy, k, j, i, -work_m);
        faces.add(p, b, 1, cons::energy, k, j, i, -work_p);
      }
    }
  });
}

}  // namespace

bool has_variable_viscosity(const MaterialModel& m) { return m.strength.melt.enabled; }

void compute_cell_viscosity(const MaterialModel& m, const PatchShape& shape, const Pack5& u, const Pack4& temperature,
                            const Pack4& viscosity, const PatchSet& patches) {
  IndexBox b = grown_box(restrict_to(interior_box(int(u.extent(0)), shape), patches), shape.dim, 1);
  par_for("cell_viscosity", b, KOKKOS_LAMBDA(int p, int k, int j, int i) {
    const Real T = temperature(p, k, j, i);
    viscosity(p, k, j, i) = cell_viscosity(m, T, cell_pressure(m, u, p, k, j, i));
  });
}

void add_stress_rate(const MaterialModel& m, const PatchShape& shape, const Pack5& u, const Pack4& temperature,
                     const Pack4& viscosity, const RealView2& dx, const Pack5& du, const PatchSet& patches,
                     const DiffusiveFaceStore& faces) {
  if (m.vars.n_branches == 0 && !has_viscous_stress(m)) return;
  if (has_variable_viscosity(m) && !viscosity.data())
    throw std::invalid_argument("add_stress_rate: this model's viscosity varies; give compute_cell_viscosity's field");
  if (m.vars.n_branches == 1 && m.vars.n_stress == 4 && shape.dim == 2)
    return launch_stress_rate<1, 4, 2>(m, shape, u, temperature, viscosity, dx, du, patches, faces);
  // Estane's Maxwell branches in 2D: fixed component count and dimension, run-time branches.
  if (m.vars.n_stress == 4 && shape.dim == 2)
    return launch_stress_rate<0, 4, 2>(m, shape, u, temperature, viscosity, dx, du, patches, faces);
  launch_stress_rate<0, 0, 0>(m, shape, u, temperature, viscosity, dx, du, patches, faces);
}

}  // namespace pbxshock
