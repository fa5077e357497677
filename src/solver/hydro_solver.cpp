// Orchestration of one step. Every RK stage: fill ghosts (MPI + ghost map), add the flux
// divergence of each direction in use, the stress sources and conduction, combine with the
// step's initial state, and apply the stress constraints (plane strain, radial return, melt).
#include "solver/hydro_solver.hpp"

#include <mpi.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "chemistry/chemistry_step.hpp"
#include "core/error.hpp"
#include "core/mpi_broadcast.hpp"
#include "core/variables.hpp"
#include "flux/material_flux.hpp"
#include "flux/transported_variables.hpp"
#include "mesh/flux_correction_plan.hpp"
#include "mesh/halo_plan.hpp"
#include "mesh/material_ghost_fill.hpp"
#include "reduce/cfl.hpp"
#include "stress/stress_rate.hpp"
#include "stress/stress_update.hpp"
#include "thermal/conduction.hpp"
#include "update/rk3_stage.hpp"

namespace pbxshock {

namespace {
bool needs_temperature(const MaterialModel& m) { return m.conduction || m.strength.melt.enabled; }

// first_rank_text, with the rank named in the message when there are several.
std::string first_rank_report(const std::string& text, int* root_out) {
  const std::string found = first_rank_text(text, root_out);
  int nranks;
  MPI_Comm_size(MPI_COMM_WORLD, &nranks);
  if (found.empty() || nranks == 1) return found;
  return found + " (found on rank " + std::to_string(*root_out) + ")";
}
}  // namespace

HydroSolver::HydroSolver(Mesh& mesh, const MaterialModel& material, const SchemeParams& scheme, double cfl, double max_dt)
    : mesh_(mesh), material_(material), scheme_(scheme), cfl_(cfl), max_dt_(max_dt) {
  const int np = mesh.num_local(), nvar = material.vars.nvar;
  const auto& s = mesh.shape();
  state_ = allocate_state(np, 1, nvar, s);
  const auto noinit = [](const char* n) { return Kokkos::ViewAllocateWithoutInitializing(n); };
  u0_ = Pack5(noinit("rk3_u0"), np, nvar, s.total(2), s.total(1), s.total(0));
  du_ = Pack5("rk3_du",  // zeroed: rk3_combine streams over its ghosts too
              np, nvar, s.total(2), s.total(1), s.total(0));
  if (needs_temperature(material)) temperature_ = Pack4("cell_temperature", np, s.total(2), s.total(1), s.total(0));
  if (material.conduction) conductivity_ = Pack4("cell_conductivity", np, s.total(2), s.total(1), s.total(0));
  if (has_variable_viscosity(material))
    viscosity_ = Pack4("cell_viscosity", np, s.total(2), s.total(1), s.total(0));
  if (material.reactive) patch_substeps_ = PatchSubstepView("patch_chemistry_substeps", np);
  if (mesh.flux_correction().has_work())
    for (int d = 0; d < s.dim; ++d) boundary_faces_.dir[d] = boundary_face_fluxes(material, s, d, np);
  const BoundaryConditions& bc = mesh.boundaries();
  inflow_rate_ = piston_inflow_rate(bc.inflow_density, bc.inflow_energy);
  ghost_fill_ = material_ghost_fill(mesh, flux_model(material));
}

double HydroSolver::piston_inflow_rate(const std::array<double, 6>& density, const std::array<double, 6>& energy) const {
  const BoundaryConditions& bc = mesh_.boundaries();
  const auto& s = mesh_.shape();
  double fastest = 0;
  for (int side = 0; side < 2 * s.dim; ++side) {
    if (bc.kind[side] != BoundaryKind::piston || !bc.hugoniot_inflow || !(density[side] > 0)) continue;
    const int d = side / 2;
    const double rho = density[side], up = bc.piston_speed[side];
    Real q[max_flux_variables] = {};
    q[cons::density] = rho;
    q[cons::momentum(d)] = rho * up;
    q[cons::energy] = rho * energy[side] + 0.5 * rho * up * up;
    const Primitive w = primitive_from_conserved(flux_model(material_), q);  // the kernels' own c^2 (c_L for solids)
    // As the CFL kernel (reduce/cfl.hpp): sum_d (|u_d| + c_L) / dx_d.
    double rate = 0;
    for (int e = 0; e < s.dim; ++e) {
      // The finest level's spacing: a piston face may be refined to it (a uniform mesh: the root's).
      rate += ((e == d ? up : 0.0) + std::sqrt(std::max(w.c2, 0.0))) / mesh_.finest_spacing(e);
    }
    fastest = std::max(fastest, rate);
  }
  return fastest;
}

void HydroSolver::set_piston_inflow(const std::array<double, 6>& density, const std::array<double, 6>& energy) {
  RealView1 own_inflow("material_piston_inflow", 12);
  auto h = Kokkos::create_mirror(own_inflow);
  const BoundaryConditions& bc = mesh_.boundaries();
  for (int side = 0; side < 6; ++side) {
    const bool set = bc.kind[side] == BoundaryKind::piston && bc.hugoniot_inflow;
    h(2 * side) = set ? density[side] : 0.0;
    h(2 * side + 1) = set ? energy[side] : 0.0;
  }
  Kokkos::deep_copy(own_inflow, h);
  ghost_fill_.side_inflow = own_inflow;
  inflow_rate_ = piston_inflow_rate(density, energy);
}

void HydroSolver::fill_ghosts(const Pack5& u, bool every_patch, GhostLayers layers, const IntView1& deep_patches) {
  // Only the active patches' ghosts: no kernel reads the others' (their cells are all beyond
  // the material's ghost band, where nothing is computed from neighbours).
  fill_material_ghosts(mesh_.halo(), u, ghost_fill_, every_patch || active_.all() ? IntView1() : active_.flags, layers,
                       every_patch ? IntView1() : deep_patches);
}

double HydroSolver::stable_dt(const MaterialCells& cells) {
  double local = max_signal_rate(material_, mesh_.shape(), conserved(), mesh_.dx(), cells), rate = 0;
  MPI_Allreduce(&local, &rate, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  if (rate >= bad_state_rate) report_bad_state(cells);
  rate = std::max(rate, inflow_rate_);
  // One material among several may have no cells left (or none yet): it bounds nothing.
  if (!(rate > 0) && cells.component >= 0) return std::numeric_limits<double>::infinity();
  if (!(rate > 0)) throw RunError("stable_dt: the state has no signal speed (zero sound speed everywhere)");
  double dt = cfl_ / rate;
  // Explicit Maxwell relaxation: dt <= tau keeps -S/tau well inside RK3's stability interval.
  for (int b = 0; b < material_.strength.n_branches; ++b)
    if (material_.strength.inv_tau[b] > 0) dt = std::min(dt, 1.0 / material_.strength.inv_tau[b]);
  if (max_dt_ > 0) dt = std::min(dt, max_dt_);
  return dt;
}

void HydroSolver::compute_rate(const Pack5& u, double dt) {
  const auto& s = mesh_.shape();
  // Every TVD-RK3 stage is a forward-Euler step of size dt (Shu-Osher form): the positivity
  // limiter bounds the fluxes for that step.
  // On a refined mesh the sweeps also store the patches' boundary face fluxes, and the
  // coarse cells at coarse-fine faces then take the fine fluxes (amr/flux_correction.hpp).
  // A material updated on part of the patches (one among several, solver/ghost_fluid_solver.hpp)
  // stores the faces of its active patches only; a coarse cell beside an inactive fine patch
  // then takes stale fine fluxes. Such a cell lies beyond the material's ghost band for the
  // whole step (the inactive patch's cells are all deeper than the band and two cells; the
  // coarse cell's centre is 1.5 fine cells from them, and the interface moves under one cell
  // in a step), so it is never a real cell, and the next ghost fill gives it the far state.
  FluxCorrectionPlan& correction = mesh_.flux_correction();
  add_flux_divergence<0>(material_, scheme_, s, u, mesh_.dx(), du_, false, dt, active_, boundary_faces_.dir[0]);
  if (s.dim > 1) add_flux_divergence<1>(material_, scheme_, s, u, mesh_.dx(), du_, true, dt, active_, boundary_faces_.dir[1]);
  if (s.dim > 2) add_flux_divergence<2>(material_, scheme_, s, u, mesh_.dx(), du_, true, dt, active_, boundary_faces_.dir[2]);
  if (needs_temperature(material_)) compute_temperature(material_, s, u, temperature_, conductivity_, active_);
  if (viscosity_.data()) compute_cell_viscosity(material_, s, u, temperature_, viscosity_, active_);
  // The viscous tractions and heat fluxes join the stored boundary faces, so that the
  // correction replaces every part of a coarse face's flux.
  const DiffusiveFaceStore faces = correction.has_work() ? DiffusiveFaceStore(boundary_faces_, s) : DiffusiveFaceStore();
  add_stress_rate(material_, s, u, temperature_, viscosity_, mesh_.dx(), du_, active_, faces);
  add_conduction(material_, s, temperature_, conductivity_, mesh_.dx(), du_, active_, faces);
  correct_coarse_fine_fluxes(correction, boundary_faces_, transported_variables(material_.vars), s, mesh_.dx(), du_);
}

void HydroSolver::step(double dt) {
  const Pack5 u = conserved();
  chemistry_substeps_ = 0;
  react(0.5 * dt);
  for (int s = 0; s < 3; ++s) {
    fill_ghosts(u);
    stage(s, dt);
  }
  react(0.5 * dt);
}

void HydroSolver::stage(int s, double dt) {
  const Pack5 u = conserved();
  compute_rate(u, dt);
  if (s == 0) rk3_first_stage(dt, u, du_, u0_, active_);  // also saves the step's initial state in u0_
  else rk3_combine(rk3_stage_weights[s], dt, u0_, du_, u, active_);
  apply_stress_constraints(material_, mesh_.shape(), u, active_);
}

void HydroSolver::react(double dt, const Pack5& phi, int material) {
  if (!material_.reactive) return;
  const ChemistryStepReport r = pbxshock::react(material_, mesh_.shape(), conserved(), dt, phi, material, patch_substeps_);
  long failed = r.failed_cells, any = 0;
  MPI_Allreduce(&failed, &any, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
  chemistry_substeps_ = std::max(chemistry_substeps_, r.most_substeps);
  if (any > 0) report_chemistry_failure(r, dt);
}

std::vector<long> HydroSolver::patch_chemistry_substeps() const {
  std::vector<long> out(patch_substeps_.extent(0));
  Kokkos::deep_copy(Kokkos::View<long*, Kokkos::HostSpace, Kokkos::MemoryUnmanaged>(out.data(), out.size()), patch_substeps_);
  return out;
}

std::string HydroSolver::cell_location(int p, int k, int j, int i) const {
  const auto& s = mesh_.shape();
  const auto& g = mesh_.geometry(p);
  std::ostringstream o;
  o << "patch " << mesh_.local_gids()[p] << " cell (" << i - s.ng[0] << "," << j - s.ng[1] << "," << k - s.ng[2]
    << ") at x=(" << g.centre(0, i - s.ng[0]) << ", " << g.centre(1, j - s.ng[1]) << ") m";
  return o.str();
}

void HydroSolver::report_chemistry_failure(const ChemistryStepReport& r, double dt) {
  // The failed cell was left as it was before the half step: integrate it again on the host
  // (the same function) to say how far it got.
  std::ostringstream msg;
  if (r.first_failed >= 0) {
    const Pack5 u = conserved();
    auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), u);
    const long nk = long(h.extent(2)), nj = long(h.extent(3)), ni = long(h.extent(4));
    long f = r.first_failed;
    const int i = int(f % ni); f /= ni;
    const int j = int(f % nj); f /= nj;
    const int k = int(f % nk); f /= nk;
    const int p = int(f);
    Real q[max_flux_variables];
    for (int v = 0; v < material_.vars.nvar; ++v) q[v] = h(p, v, k, j, i);
    const Primitive w = primitive_from_conserved(flux_model(material_), q);
    Real Y[tarver_species];
    cell_mass_fractions(material_.vars, q, Y);
    const double T = material_temperature(material_, w.rho, w.e, Y);
    Real e_th = w.e - eos_cold_energy(material_.eos, w.rho);
    Real Yr[tarver_species] = {Y[0], Y[1], Y[2], Y[3]};
    const ChemistryResult res = integrate_chemistry(material_.tarver, material_.thermal, material_.chemistry, Yr, e_th, dt,
                                                      frozen_temperature(material_.tarver, dt));
    msg << "chemistry did not converge in " << cell_location(p, k, j, i) << ": " << res.substeps + res.rejected << " RKF45 substeps (limit "
        << material_.chemistry.max_substeps << ") reached " << res.t_reached << " s of a " << dt
        << " s half step; state before it: T " << T << " K, density " << w.rho << " kg/m3, Y = (" << Y[0] << ", " << Y[1]
        << ", " << Y[2] << ", " << Y[3] << ")";
  }
  int root;
  const std::string text = first_rank_report(msg.str(), &root);
  throw CollectiveRunError(text.empty() ? "chemistry did not converge" : text);
}

void HydroSolver::report_bad_state(const MaterialCells& cells) {
  // Find this rank's first bad cell on the host and say where it is; every rank reports its own.
  const Pack5 u = conserved();
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), u);
  const bool masked = cells.component >= 0;
  auto phi = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), masked ? cells.phi : Pack5());
  const auto& s = mesh_.shape();
  std::ostringstream msg;
  for (int p = 0; p < mesh_.num_local() && msg.str().empty(); ++p)
    for (int k = s.begin(2); k < s.end(2) && msg.str().empty(); ++k)
      for (int j = s.begin(1); j < s.end(1) && msg.str().empty(); ++j)
        for (int i = s.begin(0); i < s.end(0); ++i) {
          if (masked && !(phi(p, cells.component, k, j, i) >= 0)) continue;  // not this material's cell
          Real q[max_flux_variables];
          for (int v = 0; v < material_.vars.nvar; ++v) q[v] = h(p, v, k, j, i);
          const Primitive w = primitive_from_conserved(flux_model(material_), q);  // the kernels' own formula
          if (admissible(w, q[cons::energy])) continue;
          msg << "non-physical state in " << cell_location(p, k, j, i) << ": density " << w.rho << " kg/m3, pressure "
              << w.p << " Pa, c^2 " << w.c2 << " m2/s2";
          break;
        }
  // Every rank is here (the check was an Allreduce): the lowest rank that found a bad cell
  // tells the others, and all throw the same error.
  int root;
  const std::string text = first_rank_report(msg.str(), &root);
  if (root < 0)  // the kernel flagged a rate the host scan does not reproduce
    throw CollectiveRunError("non-physical state found by the time-step check (signal speed beyond 1e300 1/s)");
  throw CollectiveRunError(text);
}

}  // namespace pbxshock
