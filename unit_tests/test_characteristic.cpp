// The hydrodynamic eigenvectors of recon/characteristic.hpp, checked against linear algebra
// computed here independently: L R = I, and R diag(lambda) L equals the flux Jacobian dF/dU,
// which the test builds by central finite differences of the physical flux (material_flux.hpp)
// with no use of the eigen-formulas. Four EOS: ideal gas, stiffened water, HMX's
// Birch-Murnaghan and Estane's Us-Up, at compressed and moving states, in all three directions.
#include <gtest/gtest.h>

#include <cmath>

#include "flux/material_flux.hpp"
#include "recon/characteristic.hpp"

using namespace pbxshock;

namespace {

struct EosCase {
  const char* name;
  EosParams eos;
  Real rho, e;      // density, specific internal energy
  Real u[3];        // velocity
};

EosParams make_eos(EosKind k) {
  EosParams p;
  p.kind = k;
  if (k == EosKind::stiffened_gas) { p.gamma = 4.4; p.p_inf = 6e8; }
  if (k == EosKind::us_up) { p.rho0 = 1190; p.c0 = 1750; p.s = 2.2; p.gamma0 = 1.0; }  // Estane, SPEC §2.2
  return p;
}

std::vector<EosCase> cases() {
  return {{"ideal gas", make_eos(EosKind::ideal_gas), 1.3, 2.1, {0.7, -0.4, 0.2}},
          {"stiffened water", make_eos(EosKind::stiffened_gas), 1100, 1.0e6, {300, 150, -80}},
          {"HMX Birch-Murnaghan", make_eos(EosKind::birch_murnaghan), 2400, 1.5e6, {1200, -300, 90}},
          {"Estane Us-Up", make_eos(EosKind::us_up), 1600, 8e5, {-900, 400, 250}}};
}

void conserved(const EosCase& c, Real U[5]) {
  U[cons::density] = c.rho;
  Real kinetic = 0;
  for (int d = 0; d < 3; ++d) {
    U[cons::momentum(d)] = c.rho * c.u[d];
    kinetic += 0.5 * c.u[d] * c.u[d];
  }
  U[cons::energy] = c.rho * (c.e + kinetic);
}

template <int DIR>
void hydro_flux(const FluxModel& m, const Real U[5], Real F[5]) {
  const Primitive w = fluid_primitive(m, U);
  material_flux<DIR>(w, U, cons::count, F);
}

template <int DIR>
void check_case(const EosCase& c) {
  SCOPED_TRACE(std::string(c.name) + " DIR " + std::to_string(DIR));
  FluxModel m;
  m.eos = c.eos;
  m.vars.nvar = cons::count;
  Real U[5];
  conserved(c, U);
  const Primitive w = fluid_primitive(m, U);
  ASSERT_GT(w.c2, 0);
  const Real gruneisen = eos_form(m.eos, w.rho).curve.b / w.rho;
  HydroEigenvectors ev;
  ASSERT_TRUE(hydro_eigenvectors<DIR>(w.u, (U[cons::energy] + w.p) / w.rho, w.c2, gruneisen, ev));

  // L R = I. Scale: entries of L R are dimensionless; 1e-12 is round-off for values of the
  // size of u^2/c^2 and H/c^2 (at most ~10 here).
  for (int a = 0; a < 5; ++a)
    for (int b = 0; b < 5; ++b) {
      Real s = 0;
      for (int k = 0; k < 5; ++k) s += ev.L[a][k] * ev.R[k][b];
      EXPECT_NEAR(s, a == b ? 1.0 : 0.0, 1e-12) << "(L R)[" << a << "][" << b << "]";
    }

  // dF/dU column by column from central differences, step 1e-6 of each variable's scale
  // (round-off ~1e-10, truncation ~1e-12 relative).
  Real A[5][5];
  for (int b = 0; b < 5; ++b) {
    const Real scale = b == cons::density ? U[0] : b == cons::energy ? U[4] : U[0] * std::sqrt(w.c2);
    const Real h = 1e-6 * scale;
    Real Up[5], Um[5], Fp[5], Fm[5];
    for (int v = 0; v < 5; ++v) Up[v] = Um[v] = U[v];
    Up[b] += h;
    Um[b] -= h;
    hydro_flux<DIR>(m, Up, Fp);
    hydro_flux<DIR>(m, Um, Fm);
    for (int a = 0; a < 5; ++a) A[a][b] = (Fp[a] - Fm[a]) / (2 * h);
  }
  const Real sound = std::sqrt(w.c2), un = w.u[DIR];
  const Real lambda[5] = {un - sound, un, un, un, un + sound};
  for (int a = 0; a < 5; ++a)
    for (int b = 0; b < 5; ++b) {
      Real s = 0;
      for (int k = 0; k < 5; ++k) s += ev.R[a][k] * lambda[k] * ev.L[k][b];
      // Tolerance: 1e-6 of the entry's natural size |A| ~ (speeds) x (unit ratios of row a
      // and column b), estimated from the FD Jacobian's own row and column maxima.
      Real row = 0, col = 0;
      for (int k = 0; k < 5; ++k) { row = std::fmax(row, std::fabs(A[a][k])); col = std::fmax(col, std::fabs(A[k][b])); }
      EXPECT_NEAR(s, A[a][b], 1e-6 * std::sqrt(row * col)) << "(R Lambda L)[" << a << "][" << b << "]";
    }
}

}  // namespace

TEST(CharacteristicEigenvectors, InverseOfEachOtherAndDiagonaliseTheJacobian) {
  for (const EosCase& c : cases()) {
    check_case<0>(c);
    check_case<1>(c);
    check_case<2>(c);
  }
}

TEST(CharacteristicEigenvectors, StateWithoutSoundSpeedFallsBackToIdentity) {
  const Real u[3] = {1, 2, 3};
  HydroEigenvectors ev;
  EXPECT_FALSE(hydro_eigenvectors<0>(u, 10.0, -1.0, 0.4, ev));
  EXPECT_FALSE(hydro_eigenvectors<1>(u, NAN, 1.0, 0.4, ev));
  for (int a = 0; a < 5; ++a)
    for (int b = 0; b < 5; ++b) {
      EXPECT_EQ(ev.L[a][b], a == b ? 1.0 : 0.0);
      EXPECT_EQ(ev.R[a][b], a == b ? 1.0 : 0.0);
    }
}
