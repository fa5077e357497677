// The ghost-fluid solver (solver/ghost_fluid_solver, gfm/ghost_fluid_extension): issue 9's
// gas-water shock tube. Water (stiffened gas rho 1000, p 1 GPa, gamma 4.4, p_inf 0.6 GPa) at
// x < 0.7 m against air (ideal gas rho 50, p 1 bar, gamma 1.4), two materials with their own
// packs and levelsets on a 2D mesh one patch high, 8 patches along x.
// The reference is the exact Riemann solution computed here from Toro's closed-form wave
// functions for the stiffened gas ("Riemann Solvers and Numerical Methods for Fluid Dynamics",
// 3rd ed., §4.2, with p replaced by p + p_inf), solved by bisection: independent of the
// solver's own exact Riemann kernel, which works on the general Mie-Grueneisen form.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "sanitizer_skip.hpp"
#include "core/variables.hpp"
#include "ic/set_initial_state.hpp"
#include "run/piston_inflow.hpp"
#include "solver/ghost_fluid_solver.hpp"
#include "ghost_fluid_tube.hpp"
#include "material_fixtures.hpp"

using namespace pbxshock;
using namespace testing_helpers;

namespace {
struct Gas {
  double rho, p, gamma, p_inf;
};

// Toro's f_K(p) for a stiffened gas (shock branch above p_K, rarefaction below).
double wave_function(const Gas& k, double p) {
  const double g = k.gamma, pk = k.p + k.p_inf, pp = p + k.p_inf;
  if (p > k.p) {
    const double A = 2 / ((g + 1) * k.rho), B = (g - 1) / (g + 1) * pk;
    return (p - k.p) * std::sqrt(A / (pp + B));
  }
  const double c = std::sqrt(g * pk / k.rho);
  return 2 * c / (g - 1) * (std::pow(pp / pk, (g - 1) / (2 * g)) - 1);
}

struct Star {
  double p, u;
};

Star exact_star(const Gas& left, const Gas& right) {
  double lo = 1, hi = std::max(left.p, right.p) * 10;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (wave_function(left, mid) + wave_function(right, mid) > 0 ? hi : lo) = mid;
  }
  const double p = 0.5 * (lo + hi);
  return {p, 0.5 * (wave_function(right, p) - wave_function(left, p))};
}

MaterialModel gas_model(const Gas& g) {
  MaterialModel m;
  m.eos.kind = g.p_inf > 0 ? EosKind::stiffened_gas : EosKind::ideal_gas;
  m.eos.gamma = g.gamma;
  m.eos.p_inf = g.p_inf;
  m.vars = make_layout(2, 0, false);
  return m;
}

}  // namespace

// Star pressure and velocity within 1 % of the exact solution (the bound), averaged over
// the 40 water cells behind the interface; the interface where the contact is (u* t + 0.7
// within 2 cells); and no oscillation across the interface: from 40 cells behind it to 4 cells
// before the (smeared) air shock, pressure and velocity stay within 1 % of their exact values.
// Measured at 400 cells: p* and u* within 3e-5; in that window pressure wiggles by +-0.5 %
// (strictly it is not monotone; the wiggles sit where the interface has swept) and velocity by
// 0.02 %; the water beside the interface is up to 1 % too light (the ghost-fluid method's
// entropy error, "overheating"). Farther back, at the rarefaction tail, the single-material
// scheme undershoots the pressure by 11 % (stiffened-gas pressure is a small difference of
// large terms there); that is no interface effect and outside the window.
// Mass: the ghost-fluid method does not conserve. Bound: one cell of star density per
// material (rho* dx), the mass a misplaced interface cell carries; that is 0.29 % of the water
// and 4.8 % of the air here.
TEST(GhostFluid, GasWaterShockTube) {
  const Gas water{1000, 1e9, 4.4, 6e8}, air{50, 1e5, 1.4, 0};
  const Star star = exact_star(water, air);
  const int cells = 400;
  const double t_end = 2.4e-4, dx = 1.0 / cells;
  Tube tube;
  tube.cells = cells;
  tube.t_end = t_end;
  tube.materials = {{gas_model(water), at_rest(gas_model(water), water.rho, water.p)},
                    {gas_model(air), at_rest(gas_model(air), air.rho, air.p)}};
  const TubeResult r = run_tube(tube);
  const double contact = 0.7 + star.u * t_end;
  // The exact air shock and the star densities.
  const double rho_air_star = air.rho * (star.p / air.p + 1.0 / 6.0) / (star.p / air.p / 6.0 + 1.0);
  const double shock = 0.7 + star.u * t_end * rho_air_star / (rho_air_star - air.rho);
  const double rho_water_star = water.rho * std::pow((star.p + water.p_inf) / (water.p + water.p_inf), 1 / water.gamma);
  double p_sum = 0, u_sum = 0, n = 0, worst_p = 0, worst_u = 0;
  for (const auto& c : r.line) {
    if (c.x < contact - 40 * dx || c.x > shock - 4 * dx) continue;
    worst_p = std::max(worst_p, std::fabs(c.p / star.p - 1));
    worst_u = std::max(worst_u, std::fabs(c.u / star.u - 1));
    if (c.x > contact - 40 * dx && c.x < contact) {
      p_sum += c.p;
      u_sum += c.u;
      n += 1;
    }
  }
  const double p_mean = p_sum / n, u_mean = u_sum / n;
  std::printf("gas-water tube, %d cells: p* %.6e (exact %.6e), u* %.3f (exact %.3f) m/s, interface %.5f (exact %.5f); "
              "star region worst p %.2e, u %.2e\n",
              cells, p_mean, star.p, u_mean, star.u, r.interface_x, contact, worst_p, worst_u);
  EXPECT_NEAR(star.p, 1.41905e7, 1e3);  // the closed form's own check (test_exact_interface_riemann.cpp)
  EXPECT_LT(std::fabs(p_mean / star.p - 1), 0.01);
  EXPECT_LT(std::fabs(u_mean / star.u - 1), 0.01);
  EXPECT_LT(std::fabs(r.interface_x - contact), 2 * dx);
  EXPECT_LT(worst_p, 0.01);
  EXPECT_LT(worst_u, 0.01);
  const double drift_water = r.mass_after[0] - r.mass_before[0], drift_air = r.mass_after[1] - r.mass_before[1];
  std::printf("mass drift: water %.3e kg/m2 (%.2e relative), air %.3e kg/m2 (%.2e relative); bound rho* dx = %.3e, %.3e\n",
              drift_water, drift_water / r.mass_before[0], drift_air, drift_air / r.mass_before[1],
              rho_water_star * dx, rho_air_star * dx);
  EXPECT_LT(std::fabs(drift_water), rho_water_star * dx);
  EXPECT_LT(std::fabs(drift_air), rho_air_star * dx);
}

namespace {
// A Rankine-Hugoniot solver of this test's own: the shock from (rho0, e0) at rest (in its
// frame) with particle-velocity jump du. Along the compression eta = 1 - rho0/rho the energy
// jump e = e0 + (p + p0) eta / (2 rho0) and p = a(rho) + b(rho) e give p in closed form,
//   p = (a + b (e0 + p0 dv / 2)) / (1 - b dv / 2),  dv = eta / rho0,
// and du = sqrt((p - p0) dv) grows with eta; bisection on eta finds the shock.
struct ShockedState {
  double rho, e, p;
};

ShockedState shock_with_jump(const EosParams& eos, double rho0, double e0, double du) {
  const double p0 = eos_pressure(eos, rho0, e0);
  auto state = [&](double eta) {
    const double rho = rho0 / (1 - eta), dv = eta / rho0;
    const EosForm f = eos_form(eos, rho);
    const double p = (f.curve.a + f.curve.b * (e0 + 0.5 * p0 * dv)) / (1 - 0.5 * f.curve.b * dv);
    return ShockedState{rho, e0 + 0.5 * (p + p0) * dv, p};
  };
  double lo = 0, hi = 0.5;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    const ShockedState s = state(mid);
    (std::sqrt(std::max(s.p - p0, 0.0) * mid / rho0) > du ? hi : lo) = mid;
  }
  return state(0.5 * (lo + hi));
}

struct ImpedanceCase {
  double up;
};

class PlanarBinderToHmx : public ::testing::TestWithParam<ImpedanceCase> {};
}  // namespace

namespace {
// A piston at Up drives a shock into Estane (Us-Up 1190, 1750, 2.2, Gamma 1), which meets HMX
// (Birch-Murnaghan, SPEC §2.1); Estane is without strength, HMX with or without. The exact
// impedance match without strength, of the same EOS (shock_with_jump above): the HMX shock
// from rest at u2 and the Estane reflected shock from its first shocked state (Up) down to u2
// reach the same pressure p2. Returned with the measured plateaus, sampled away from the
// smeared shocks and the interface: HMX's pressure, normal stress -sigma_xx and velocity,
// and the reflected Estane's pressure and velocity.
struct ImpedanceRun {
  double p2, u2, first_p;
  double pc, sc, uc, pb, ub;
  long steps;
};

ImpedanceRun binder_to_hmx(double up, bool crystal_strength) {
  const EosParams estane = testing_helpers::us_up_eos(1190, 1750, 2.2, 1.0);  // SPEC §2.2
  EosParams hmx;
  hmx.kind = EosKind::birch_murnaghan;
  const MaterialModel binder = fluid_model(estane);
  const MaterialModel crystal = crystal_strength ? testing_helpers::hmx_elastic_plastic() : fluid_model(hmx);
  Tube tube;
  tube.length = 1e-3;
  tube.split = 0.3e-3;
  tube.cells = 200;
  tube.materials = {{binder, at_rest(binder, estane.rho0, 0)}, {crystal, at_rest(crystal, hmx.rho0, 0)}};
  tube.bc.kind[0] = BoundaryKind::piston;
  tube.bc.piston_speed[0] = up;
  InitialCondition ic;
  ic.state[0].rho = estane.rho0;
  ic.state[0].p = 0;
  MeshSpec spec;
  spec.hi = {tube.length, 1, 1};
  set_piston_inflow_states(tube.bc, binder, ic, spec);
  // Exact states.
  const double e_binder = tube.materials[0].far_state[cons::energy] / estane.rho0;
  const double e_crystal = tube.materials[1].far_state[cons::energy] / hmx.rho0;
  const ShockedState first = shock_with_jump(estane, estane.rho0, e_binder, up);
  const double us_binder = up / (1 - estane.rho0 / first.rho);
  double lo = 0, hi = up;
  for (int it = 0; it < 200; ++it) {
    const double u2 = 0.5 * (lo + hi);
    const double p_crystal = shock_with_jump(hmx, hmx.rho0, e_crystal, u2).p;
    const double p_binder = shock_with_jump(estane, first.rho, first.e, up - u2).p;
    (p_crystal > p_binder ? hi : lo) = u2;
  }
  const double u2 = 0.5 * (lo + hi);
  const ShockedState transmitted = shock_with_jump(hmx, hmx.rho0, e_crystal, u2);
  const double p2 = transmitted.p;
  // Run until the transmitted shock is 0.35 mm into the HMX.
  const double arrival = tube.split / us_binder;
  const double us_crystal = u2 / (1 - hmx.rho0 / transmitted.rho);
  tube.t_end = arrival + 0.35e-3 / us_crystal;
  const TubeResult r = run_tube(tube);
  const double dx = tube.length / tube.cells;
  // Shock fronts from the profile: the transmitted one is the last cell above p2 / 2; the
  // reflected one the first cell above (p1 + p2) / 2.
  double front = 0, back = tube.length;
  for (const auto& c : r.line) {
    if (c.p > 0.5 * p2) front = c.x;
    if (c.p > 0.5 * (first.p + p2) && c.x < back) back = c.x;
  }
  ImpedanceRun out{p2, u2, first.p, 0, 0, 0, 0, 0, r.steps};
  double nc = 0, nb = 0;
  for (const auto& c : r.line) {
    if (c.material == 1 && c.x > r.interface_x + 10 * dx && c.x < front - 10 * dx) {
      out.pc += c.p;
      out.sc -= c.sigma_xx;
      out.uc += c.u;
      nc += 1;
    }
    if (c.material == 0 && c.x > back + 10 * dx && c.x < r.interface_x - 10 * dx) {
      out.pb += c.p;
      out.ub += c.u;
      nb += 1;
    }
  }
  EXPECT_GT(nc, 5);
  EXPECT_GT(nb, 5);
  out.pc /= nc;
  out.sc /= nc;
  out.uc /= nc;
  out.pb /= nb;
  out.ub /= nb;
  std::printf("Estane -> HMX%s at Up %.0f m/s (%ld steps): exact p2 %.5e Pa, u2 %.2f m/s (Estane first shock %.5e Pa); "
              "HMX plateau p %.5e -sigma_xx %.5e u %.2f, Estane reflected p %.5e u %.2f\n",
              crystal_strength ? " (strength on)" : "", up, out.steps, p2, u2, first.p, out.pc, out.sc, out.uc, out.pb,
              out.ub);
  return out;
}
}  // namespace

// Issue 9, strength off: the HMX plateau and the reflected Estane plateau within 0.5 % (the
// issue's bound) of p2 and u2.
// Then, "with strength on, state and explain the difference": the same run with HMX
// elastic-perfectly-plastic (G 10 GPa, yield Y 260 MPa). Behind its plastic shock the deviator
// sits on the yield surface in uniaxial strain, S_xx = -2Y/3, so at a given compression the
// normal stress -sigma_xx = p + 2Y/3 exceeds the fluid's p: the crystal is stiffer, so the
// interface stress is higher and its velocity lower than without strength. The stress can
// rise by at most the added 2Y/3 = 173 MPa (all of it only against a rigid binder); acoustically
// by Z_b / (Z_a + Z_b) of it. Asserted against the strength-off run (whose own plateau error,
// up to 0.24 % in the Estane, is larger than the effect there): HMX's -sigma_xx and the
// reflected Estane pressure higher by more than 0 and less than 2Y/3, the HMX velocity lower.
// The numbers are in docs/verification.md. Not under ASan (a second run per piston speed).
TEST_P(PlanarBinderToHmx, TransmittedAndReflectedStatesMatchTheImpedanceMatch) {
  const double up = GetParam().up;
  const ImpedanceRun r = binder_to_hmx(up, false);
  EXPECT_LT(std::fabs(r.pc / r.p2 - 1), 0.005);
  EXPECT_LT(std::fabs(r.uc / r.u2 - 1), 0.005);
  EXPECT_LT(std::fabs(r.pb / r.p2 - 1), 0.005);
  EXPECT_LT(std::fabs(r.ub / r.u2 - 1), 0.005);
#if !defined(__SANITIZE_ADDRESS__)
  const double two_thirds_yield = 2.0 / 3.0 * 260e6;
  const ImpedanceRun s = binder_to_hmx(up, true);
  std::printf("strength on, Up %.0f: HMX -sigma_xx %+.4e Pa (2Y/3 = %.4e), u %+.3f m/s, Estane p %+.4e Pa against strength off\n",
              up, s.sc - r.sc, two_thirds_yield, s.uc - r.uc, s.pb - r.pb);
  EXPECT_GT(s.sc - r.sc, 0);
  EXPECT_LT(s.sc - r.sc, two_thirds_yield);
  EXPECT_LT(s.uc, r.uc);
  EXPECT_GT(s.pb - r.pb, 0);
  EXPECT_LT(s.pb - r.pb, two_thirds_yield);
#endif
}

INSTANTIATE_TEST_SUITE_P(Pistons, PlanarBinderToHmx, ::testing::Values(ImpedanceCase{1500}, ImpedanceCase{2500}),
                         [](const auto& info) { return "Up" + std::to_string(int(info.param.up)); });

// Issue 9: an elastic wave (up = 1 m/s, sigma_i = -Z_a up) in HMX crosses its bonded interface
// with Estane. The acoustic coefficients: reflected amplitude R sigma_i and transmitted T
// sigma_i with R = (Z_b - Z_a) / (Z_a + Z_b), T = 2 Z_b / (Z_a + Z_b), both within 1 % (the
// issue's bound). Estane is taken without strength: its Maxwell branches would relax and
// attenuate the wave, which the coefficients do not describe; Z_b = rho0 c0 then. The solid
// side makes this the acoustic interface solve with Z_a = rho c_L (gfm/interface_riemann.hpp).
TEST(GhostFluid, ElasticWaveAcrossHmxEstane) {
  const HmxOntoEstane wave(1);
  const ElasticHmx& hmx = wave.hmx;
  const EosParams& estane = wave.estane;
  const MaterialModel& binder = wave.binder;
  const std::vector<Real>& binder_rest = wave.binder_rest;
  const double zb = wave.zb, up = wave.up, sigma_i = wave.sigma_i, R = wave.R, T = wave.T;
  Tube tube = elastic_wave_tube(hmx, up);
  tube.materials.push_back({binder, binder_rest});
  const double arrival = (tube.split - tube.behind_x) / hmx.c_L, after = 0.15e-3 / estane.c0;
  tube.t_end = arrival + after;
  const TubeResult r = run_tube(tube);
  const double dx = tube.length / tube.cells;
  const double reflected_front = tube.split - hmx.c_L * after, transmitted_front = tube.split + estane.c0 * after;
  const Plateau a = plateau(r, 0, reflected_front + 10 * dx, r.interface_x - 10 * dx);
  const Plateau b = plateau(r, 1, r.interface_x + 10 * dx, transmitted_front - 10 * dx);
  ASSERT_GT(a.n, 5);
  ASSERT_GT(b.n, 5);
  std::printf("elastic wave HMX -> Estane: Z_a %.4e Z_b %.4e, R %.4f T %.4f; measured reflected %.4f transmitted %.4f "
              "(of sigma_i %.4e Pa); velocities %.4f / %.4f m/s (exact %.4f)\n",
              hmx.Z, zb, R, T, (a.sigma - sigma_i) / sigma_i, b.sigma / sigma_i, sigma_i, a.u, b.u, up * (1 - R));
  EXPECT_LT(std::fabs((a.sigma - sigma_i) / (R * sigma_i) - 1), 0.01);
  EXPECT_LT(std::fabs(b.sigma / (T * sigma_i) - 1), 0.01);
}

// Issue 9: the same wave reaching an HMX-void surface. Behind the reflected release the
// surface moves at 2 up (within 1 %, the bound) and the normal traction is zero
// (|sigma_xx| below 1 % of the incident |sigma_i|).
TEST(GhostFluid, FreeSurfaceDoublesTheParticleVelocity) {
  const ElasticHmx hmx;
  const double up = 1, sigma_i = -hmx.Z * up;
  Tube tube = elastic_wave_tube(hmx, up);
  const double arrival = (tube.split - tube.behind_x) / hmx.c_L, after = 0.15e-3 / hmx.c_L;
  tube.t_end = arrival + after;
  const TubeResult r = run_tube(tube);
  const double dx = tube.length / tube.cells;
  const Plateau a = plateau(r, 0, tube.split - hmx.c_L * after + 10 * dx, r.interface_x - 3 * dx);
  ASSERT_GT(a.n, 5);
  std::printf("free surface: velocity %.5f m/s (2 up = %.1f), sigma_xx %.4e Pa (incident %.4e)\n", a.u, 2 * up, a.sigma,
              sigma_i);
  EXPECT_LT(std::fabs(a.u / (2 * up) - 1), 0.01);
  EXPECT_LT(std::fabs(a.sigma), 0.01 * std::fabs(sigma_i));
}

namespace {
// Whether two lines hold the same cells with bit-for-bit equal values.
bool identical(const std::vector<Sample>& a, const std::vector<Sample>& b) {
  if (a.size() != b.size()) return false;
  for (size_t n = 0; n < a.size(); ++n)
    if (a[n].x != b[n].x || a[n].p != b[n].p || a[n].u != b[n].u || a[n].rho != b[n].rho ||
        a[n].material != b[n].material || a[n].sigma_xx != b[n].sigma_xx) {
      std::printf("first difference at x = %.6e: p %.17e / %.17e, u %.17e / %.17e, rho %.17e / %.17e\n", a[n].x, a[n].p, b[n].p, a[n].u, b[n].u, a[n].rho,
                  b[n].rho);
      return false;
    }
  return true;
}
}  // namespace

// Issue 9, "Invariance": the same two-material runs with the patches split over the ranks of
// the run (1 here; 2 under mpi2.physics_tests), held whole by every rank, and cut into 4
// patches instead of 8 give bit-for-bit the same cells. Kernels are pointwise, probes read the
// same cells whichever patch holds them, and the time step is a max: nothing depends on the
// partition. Two cases: the gas-water tube (exact Riemann solves, shortened to 60 us) and the
// elastic wave onto Estane (the acoustic path of a solid, shortened to half its run).
TEST(GhostFluid, RankAndPatchCountsDoNotChangeTheResult) {
  PBX_SKIP_UNDER_ASAN("99 s under ASan; cross.three_phase_run_mpi2 runs a three-phase deck on 2 ranks there");
  const Gas water{1000, 1e9, 4.4, 6e8}, air{50, 1e5, 1.4, 0};
  Tube gas;
  gas.t_end = 6e-5;
  gas.materials = {{gas_model(water), at_rest(gas_model(water), water.rho, water.p)},
                   {gas_model(air), at_rest(gas_model(air), air.rho, air.p)}};
  const ElasticHmx hmx;
  const EosParams estane = testing_helpers::us_up_eos(1190, 1750, 2.2, 1.0);
  Tube wave = elastic_wave_tube(hmx, 1);
  wave.materials.push_back({fluid_model(estane), at_rest(fluid_model(estane), estane.rho0, 0)});
  wave.t_end = (wave.split - wave.behind_x) / hmx.c_L + 0.075e-3 / estane.c0;
  for (const Tube& base : {gas, wave}) {
    const TubeResult split = run_tube(base);
    Tube whole = base;
    whole.distributed = false;
    Tube fewer = whole;
    fewer.patches = 4;
    const TubeResult one = run_tube(whole), four = run_tube(fewer);
    EXPECT_EQ(split.steps, one.steps);
    EXPECT_TRUE(identical(split.line, one.line)) << "the run split over the ranks differs from one rank's";
    EXPECT_TRUE(identical(four.line, one.line)) << "4 patches differ from 8";
  }
}

// What the solver cannot handle, it refuses at construction with a message: too few ghost
// layers, cells that are not square (the ghost band is measured in one spacing), a far state
// outside the EOS's domain (it fills cells every kernel reads).
TEST(GhostFluid, SolverRefusesWhatItCannotHandle) {
  const Gas air{1, 1e5, 1.4, 0};
  const MaterialModel m = gas_model(air);
  auto build = [&](int ghost_layers, double height, const std::vector<Real>& far) {
    MeshSpec spec;
    spec.cells = {48, 6, 1};
    spec.patch_cells = {6, 6, 1};
    spec.hi = {48e-3, height, 1};
    spec.ghost_layers = ghost_layers;
    Mesh mesh(spec, BoundaryConditions(), 0, 1, m.vars);
    GhostFluidSettings settings;
    settings.levelset.band_cells = 8;
    GhostFluidSolver solver(mesh, {{m, far}}, SchemeParams(), settings);
  };
  const std::vector<Real> good = at_rest(m, air.rho, air.p);
  std::vector<Real> negative = good;
  negative[cons::density] = -1;
  EXPECT_NO_THROW(build(gfm_ghost_layers, 6e-3, good));
  EXPECT_THROW(build(3, 6e-3, good), std::invalid_argument);
  EXPECT_THROW(build(gfm_ghost_layers, 12e-3, good), std::invalid_argument);
  EXPECT_THROW(build(gfm_ghost_layers, 6e-3, negative), std::invalid_argument);
}
