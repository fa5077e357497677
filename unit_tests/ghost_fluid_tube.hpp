// The ghost-fluid tests' 1D tube (test_ghost_fluid.cpp, test_interface_laws.cpp): a line of
// cells on a 2D mesh one patch high, two materials (or one and void) with their own packs and
// levelsets, run by GhostFluidSolver and sampled back as a composite line on every rank; and
// the elastic HMX whose linear-elastic wave states those tests start from.
#pragma once
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/variables.hpp"
#include "ic/set_initial_state.hpp"
#include "solver/ghost_fluid_solver.hpp"
#include "material_fixtures.hpp"

namespace testing_helpers {
using namespace pbxshock;

// The centre of cell i (pack index) of local patch p along x, from its global index, so the
// value does not depend on how the line is cut into patches.
inline double cell_centre(const Mesh& mesh, int p, int i) {
  const auto& g = mesh.geometry(p);
  const long first = std::lround((g.x0[0] - mesh.spec().lo[0]) / g.dx[0]);
  return mesh.spec().lo[0] + (first + i - mesh.shape().ng[0] + 0.5) * g.dx[0];
}

// A cell of the composite solution: the state of the material whose levelset is largest.
struct Sample {
  double x, p, u, rho;
  double material;    // index; -1: void (a double, so a sample is six doubles to gather)
  double sigma_xx;    // normal stress along the tube, tension positive (-p + S_xx)
  double phi[2];      // the first two levelsets (0 with one material)
};
constexpr int sample_doubles = 8;

// gather: the patches are split over the ranks, so every rank's cells are gathered.
inline std::vector<Sample> composite_line(GhostFluidSolver& solver, Mesh& mesh, bool gather) {
  const auto& s = mesh.shape();
  auto phi = Kokkos::create_mirror(solver.levelsets().phi());
  Kokkos::deep_copy(phi, solver.levelsets().phi());
  std::vector<decltype(phi)> u;
  for (int m = 0; m < solver.count(); ++m) {
    u.push_back(Kokkos::create_mirror(solver.conserved(m)));
    Kokkos::deep_copy(u.back(), solver.conserved(m));
  }
  std::vector<Sample> line;
  const int j = s.begin(1) + s.n[1] / 2;
  for (int p = 0; p < mesh.num_local(); ++p)
    for (int i = s.begin(0); i < s.end(0); ++i) {
      int m = 0;
      for (int c = 1; c < solver.count(); ++c)
        if (phi(p, c, 0, j, i) > phi(p, m, 0, j, i)) m = c;
      const double x = cell_centre(mesh, p, i);
      const double phi0 = phi(p, 0, 0, j, i), phi1 = solver.count() > 1 ? phi(p, 1, 0, j, i) : 0.0;
      if (!(phi(p, m, 0, j, i) >= 0)) {
        line.push_back({x, 0, 0, 0, -1, 0, {phi0, phi1}});
        continue;
      }
      Real q[max_flux_variables];
      for (int v = 0; v < solver.material(m).vars.nvar; ++v) q[v] = u[m](p, v, 0, j, i);
      const Primitive w = primitive_from_conserved(flux_model(solver.material(m)), q);
      line.push_back({x, w.p, w.u[0], w.rho, double(m), -w.p + w.S[0], {phi0, phi1}});
    }
  // Every rank's cells, on every rank (plain doubles: a sample is sample_doubles of them).
  static_assert(sizeof(Sample) == sample_doubles * sizeof(double), "Sample is gathered as plain doubles");
  int nranks = 1;
  if (gather) MPI_Comm_size(MPI_COMM_WORLD, &nranks);
  if (nranks == 1) {
    std::sort(line.begin(), line.end(), [](const Sample& a, const Sample& b) { return a.x < b.x; });
    return line;
  }
  const int mine = int(line.size() * sample_doubles);
  std::vector<int> counts(nranks), offsets(nranks, 0);
  MPI_Allgather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  for (int r = 1; r < nranks; ++r) offsets[r] = offsets[r - 1] + counts[r - 1];
  std::vector<Sample> all((offsets.back() + counts.back()) / sample_doubles);
  MPI_Allgatherv(line.data(), mine, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE, MPI_COMM_WORLD);
  std::sort(all.begin(), all.end(), [](const Sample& a, const Sample& b) { return a.x < b.x; });
  return all;
}

// The settings of every tube: CFL 0.5, a levelset band of 8 cells.
inline GhostFluidSettings tube_settings() {
  GhostFluidSettings s;
  s.cfl = 0.5;
  s.levelset.band_cells = 8;
  return s;
}

// A 1D problem on a 2D mesh one patch (6 cells) high and 8 patches long over [0, length]:
// material 0 at x < split - gap/2, material 1 (or void, with one material) beyond
// split + gap/2, void between. Each pack holds its `initial` state (its far state where none
// is given) everywhere, except material 0's state `behind` at x < behind_x.
struct Tube {
  std::vector<GhostFluidMaterial> materials;
  std::vector<std::vector<Real>> initial;
  double length = 1, split = 0.7, gap = 0, t_end = 0;
  GhostFluidSettings settings = tube_settings();
  int cells = 400;
  BoundaryConditions bc;
  std::vector<Real> behind;
  double behind_x = -1;
  bool distributed = true;  // patches split over MPI_COMM_WORLD's ranks; false: every rank holds all
  int patches = 8;          // along x
};

struct TubeResult {
  std::vector<Sample> line;
  double interface_x = 0;
  // Where the first two levelsets cross zero along the line (linear between cells): material
  // 0's last crossing, material 1's first; their difference is the gap (negative: overlap).
  double surface_x[2] = {0, 0};
  long debonded_cells = 0;  // cells on debonded interfaces at the end (every rank's)
  long steps = 0;
  long reinitializations = 0;         // by the steps, whatever caused them
  long travel_reinitializations = 0;  // forced by the interfaces' travel (GhostFluidSolver::step)
  double mass_before[2] = {0, 0}, mass_after[2] = {0, 0};  // per unit cross-section, kg/m^2
};

// Each material's mass per unit cross-section along the line: its density over its cells.
inline void line_masses(const std::vector<Sample>& line, double dx, double* mass) {
  mass[0] = mass[1] = 0;
  for (const auto& c : line)
    if (c.material >= 0) mass[int(c.material)] += c.rho * dx;
}

inline TubeResult run_tube(const Tube& tube) {
  MeshSpec spec;
  spec.dim = 2;
  spec.cells = {tube.cells, 6, 1};
  spec.patch_cells = {tube.cells / tube.patches, 6, 1};
  spec.hi = {tube.length, 6 * tube.length / tube.cells, 1.0};
  spec.ghost_layers = gfm_ghost_layers;
  VarLayout widest = tube.materials[0].model.vars;
  for (const auto& m : tube.materials)
    if (m.model.vars.nvar > widest.nvar) widest = m.model.vars;
  int rank = 0, nranks = 1;
  if (tube.distributed) {
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &nranks);
  }
  Mesh mesh(spec, tube.bc, rank, nranks, widest);
  GhostFluidSolver solver(mesh, tube.materials, SchemeParams(), tube.settings);
  const auto& s = mesh.shape();
  const double band = solver.levelsets().band();
  auto phi = Kokkos::create_mirror(solver.levelsets().phi());
  for (int p = 0; p < mesh.num_local(); ++p)
    for (int j = 0; j < s.total(1); ++j)
      for (int i = 0; i < s.total(0); ++i) {
        const double x = cell_centre(mesh, p, i);
        phi(p, 0, 0, j, i) = std::clamp(tube.split - 0.5 * tube.gap - x, -band, band);
        if (solver.count() > 1) phi(p, 1, 0, j, i) = std::clamp(x - tube.split - 0.5 * tube.gap, -band, band);
      }
  Kokkos::deep_copy(solver.levelsets().phi(), phi);
  for (int m = 0; m < solver.count(); ++m) {
    auto u = Kokkos::create_mirror(solver.conserved(m));
    const auto& far = m < int(tube.initial.size()) ? tube.initial[m] : tube.materials[m].far_state;
    for (int p = 0; p < mesh.num_local(); ++p)
      for (int v = 0; v < int(far.size()); ++v)
        for (int j = 0; j < s.total(1); ++j)
          for (int i = 0; i < s.total(0); ++i) {
            const double x = cell_centre(mesh, p, i);
            u(p, v, 0, j, i) = m == 0 && x < tube.behind_x ? tube.behind[v] : far[v];
          }
    Kokkos::deep_copy(solver.conserved(m), u);
  }
  solver.fill_ghosts();
  TubeResult r;
  const double dx = tube.length / tube.cells;
  line_masses(composite_line(solver, mesh, tube.distributed), dx, r.mass_before);
  double t = 0;
  while (t < tube.t_end) {
    const double dt = std::min(solver.stable_dt(), tube.t_end - t);
    solver.step(dt);
    t += dt;
  }
  r.line = composite_line(solver, mesh, tube.distributed);
  line_masses(r.line, dx, r.mass_after);
  r.steps = solver.steps();
  r.reinitializations = solver.reinitializations();
  r.travel_reinitializations = solver.travel_reinitializations();
  const Pack5 marks("debonded", mesh.num_local(), 1, s.total(2), s.total(1), s.total(0));
  const long mine = solver.mark_debonded_cells(marks);
  r.debonded_cells = mine;
  if (tube.distributed) MPI_Allreduce(&mine, &r.debonded_cells, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
  for (size_t n = 1; n < r.line.size(); ++n)
    if (r.line[n - 1].material == 0 && r.line[n].material != 0) r.interface_x = 0.5 * (r.line[n - 1].x + r.line[n].x);
  auto crossing = [](const Sample& a, const Sample& b, int m) {
    return a.x + (b.x - a.x) * a.phi[m] / (a.phi[m] - b.phi[m]);
  };
  bool first = true;
  for (size_t n = 1; n < r.line.size(); ++n) {
    const Sample &a = r.line[n - 1], &b = r.line[n];
    if (a.phi[0] >= 0 && b.phi[0] < 0) r.surface_x[0] = crossing(a, b, 0);
    if (first && a.phi[1] < 0 && b.phi[1] >= 0) {
      r.surface_x[1] = crossing(a, b, 1);
      first = false;
    }
  }
  return r;
}

// The conserved state at rest with density rho and pressure p.
inline std::vector<Real> at_rest(const MaterialModel& m, double rho, double p) {
  FlowState f;
  f.rho = rho;
  f.p = p;
  std::vector<Real> q(m.vars.nvar, 0.0);
  q[cons::density] = rho;
  q[cons::energy] = rho * initial_specific_energy(m, f);
  return q;
}

// HMX, elastic (G 10 GPa; yield 260 MPa, far above these waves) with its Birch-Murnaghan EOS,
// and the conserved state behind a right-running elastic wave of particle velocity up into it
// at rest: from linear elasticity in uniaxial strain (compression delta = up / c_L),
//   rho = rho0 (1 + delta), p = K delta, S_xx = -4 G delta / 3, S_yy = S_zz = 2 G delta / 3,
// so sigma_xx = -(K + 4G/3) delta = -Z up with Z = rho0 c_L and c_L^2 = K/rho0 + 4G/(3 rho0).
struct ElasticHmx {
  MaterialModel model = testing_helpers::hmx_elastic_plastic();
  double rho0 = 1900, e0 = 0, K = 0, G = 10e9, c_L = 0, Z = 0;
  ElasticHmx() {
    FlowState rest;
    rest.rho = rho0;
    rest.p = 0;
    e0 = initial_specific_energy(model, rest);
    K = rho0 * eos_sound_speed_sq(model.eos, rho0, e0);
    c_L = std::sqrt((K + 4 * G / 3) / rho0);
    Z = rho0 * c_L;
  }
  std::vector<Real> at_rest() const {
    std::vector<Real> q(model.vars.nvar, 0.0);
    q[cons::density] = rho0;
    q[cons::energy] = rho0 * e0;
    return q;
  }
  std::vector<Real> behind_wave(double up) const {
    const double delta = up / c_L, rho = rho0 * (1 + delta), p = K * delta;
    const EosForm f = eos_form(model.eos, rho);
    const double e = (p - f.curve.a) / f.curve.b;
    std::vector<Real> q(model.vars.nvar, 0.0);
    q[cons::density] = rho;
    q[cons::mom_x] = rho * up;
    q[cons::energy] = rho * e + 0.5 * rho * up * up;
    const double s_xx = -4 * G * delta / 3, s_side = 2 * G * delta / 3;
    q[model.vars.stress(0, 0)] = rho * s_xx;
    q[model.vars.stress(0, 1)] = rho * s_side;
    q[model.vars.stress(0, 2)] = rho * s_side;
    return q;
  }
};

// Means of sigma_xx and u over material m's cells with x in (a, b).
struct Plateau {
  double sigma = 0, u = 0, n = 0;
};
inline Plateau plateau(const TubeResult& r, int m, double a, double b) {
  Plateau out;
  for (const auto& c : r.line)
    if (c.material == m && c.x > a && c.x < b) {
      out.sigma += c.sigma_xx;
      out.u += c.u;
      out.n += 1;
    }
  if (out.n > 0) {
    out.sigma /= out.n;
    out.u /= out.n;
  }
  return out;
}

// A tube of 1 mm, 200 cells, with HMX at x < 0.5 mm and the wave of 1 m/s behind x = 0.2 mm.
inline Tube elastic_wave_tube(const ElasticHmx& hmx, double up) {
  Tube tube;
  tube.length = 1e-3;
  tube.split = 0.5e-3;
  tube.behind_x = 0.2e-3;
  tube.cells = 200;
  tube.behind = hmx.behind_wave(up);
  tube.materials = {{hmx.model, hmx.at_rest()}};
  return tube;
}

inline MaterialModel fluid_model(const EosParams& eos) {
  MaterialModel m;
  m.eos = eos;
  m.vars = make_layout(2, 0, false);
  return m;
}

// The acoustic case of an elastic wave of particle velocity up in elastic HMX onto Estane
// without strength (SPEC §2.2's Us-Up EOS; its Maxwell branches would attenuate the wave,
// which the coefficients do not describe, so Z_b = rho0 c0): the incident normal stress and
// the reflection and transmission coefficients R = (Z_b - Z_a)/(Z_a + Z_b), T = 2 Z_b/(Z_a + Z_b).
struct HmxOntoEstane {
  ElasticHmx hmx;
  EosParams estane = testing_helpers::us_up_eos(1190, 1750, 2.2, 1.0);
  MaterialModel binder = fluid_model(estane);
  std::vector<Real> binder_rest = at_rest(binder, estane.rho0, 0);
  double zb = estane.rho0 * std::sqrt(eos_sound_speed_sq(estane, estane.rho0, binder_rest[cons::energy] / estane.rho0));
  double up, sigma_i;
  double R = (zb - hmx.Z) / (hmx.Z + zb), T = 2 * zb / (hmx.Z + zb);
  explicit HmxOntoEstane(double particle_velocity) : up(particle_velocity), sigma_i(-hmx.Z * particle_velocity) {}
};

}  // namespace testing_helpers
