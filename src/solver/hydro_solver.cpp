// Orchestration of one TVD-RK3 step. Every stage: fill ghosts (MPI + ghost map), add the flux
// divergence of each direction in use, combine with the step's initial state.
#include "solver/hydro_solver.hpp"

#include <mpi.h>

#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "core/mpi_broadcast.hpp"
#include "core/variables.hpp"
#include "flux/euler_flux.hpp"
#include "mesh/halo_plan.hpp"
#include "reduce/cfl.hpp"
#include "update/rk3_stage.hpp"

namespace pbxshock {

HydroSolver::HydroSolver(Mesh& mesh, const EosParams& eos, const SchemeParams& scheme, double cfl)
    : mesh_(mesh), eos_(eos), scheme_(scheme), cfl_(cfl) {
  const int np = mesh.num_local();
  const auto& s = mesh.shape();
  state_ = allocate_state(np, 1, cons::count, s);
  const auto noinit = [](const char* n) { return Kokkos::ViewAllocateWithoutInitializing(n); };
  u0_ = Pack5(noinit("rk3_u0"), np, cons::count, s.total(2), s.total(1), s.total(0));
  du_ = Pack5("rk3_du",  // zeroed: rk3_combine streams over its ghosts too
               np, cons::count, s.total(2), s.total(1), s.total(0));
}

void HydroSolver::fill_ghosts(const Pack5& u) { exchange_halos(mesh_.halo(), u); }

double HydroSolver::stable_dt() {
  double local = max_signal_rate(eos_, mesh_.shape(), conserved(), mesh_.dx()), rate = 0;
  MPI_Allreduce(&local, &rate, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  if (rate >= bad_state_rate) report_bad_state();
  if (!(rate > 0)) throw RunError("stable_dt: the state has no signal speed (zero sound speed everywhere)");
  return cfl_ / rate;
}

void HydroSolver::compute_rate(const Pack5& u) {
  const auto& s = mesh_.shape();
  fill_ghosts(u);
  add_flux_divergence<0>(eos_, scheme_, s, u, mesh_.dx(), du_, false);
  if (s.dim > 1) add_flux_divergence<1>(eos_, scheme_, s, u, mesh_.dx(), du_, true);
  if (s.dim > 2) add_flux_divergence<2>(eos_, scheme_, s, u, mesh_.dx(), du_, true);
}

void HydroSolver::step(double dt) {
  const Pack5 u = conserved();
  Kokkos::deep_copy(u0_, u);
  for (int stage = 0; stage < 3; ++stage) {
    compute_rate(u);
    rk3_combine(rk3_stage_weights[stage], dt, u0_, du_, u);
  }
}

void HydroSolver::report_bad_state() {
  // Find this rank's first bad cell on the host and say where it is; every rank reports its own.
  const Pack5 u = conserved();
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), u);
  const auto& s = mesh_.shape();
  std::ostringstream msg;
  for (int p = 0; p < mesh_.num_local() && msg.str().empty(); ++p)
    for (int k = s.begin(2); k < s.end(2) && msg.str().empty(); ++k)
      for (int j = s.begin(1); j < s.end(1) && msg.str().empty(); ++j)
        for (int i = s.begin(0); i < s.end(0); ++i) {
          Real q[cons::count];
          for (int v = 0; v < cons::count; ++v) q[v] = h(p, v, k, j, i);
          const Primitive w = primitive_from_conserved(eos_, q);  // the kernels' own formula
          if (admissible(w, q[cons::energy])) continue;
          const double rho = w.rho, pr = w.p, c2 = w.c2;
          const auto& g = mesh_.geometry(p);
          msg << "non-physical state in patch " << mesh_.local_gids()[p] << " cell (" << i - s.ng[0] << ","
              << j - s.ng[1] << "," << k - s.ng[2] << ") at x=(" << g.x0[0] + (i - s.ng[0] + 0.5) * g.dx[0] << ", "
              << g.x0[1] + (j - s.ng[1] + 0.5) * g.dx[1] << ") m: density " << rho << " kg/m3, pressure " << pr
              << " Pa, c^2 " << c2 << " m2/s2";
          break;
        }
  // Every rank is here (the check was an Allreduce): the lowest rank that found a bad cell
  // tells the others, and all throw the same error.
  int rank, nranks;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &nranks);
  int mine = msg.str().empty() ? nranks : rank, root = nranks;
  MPI_Allreduce(&mine, &root, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  std::string text = msg.str();
  if (root == nranks)  // the kernel flagged a rate the host scan does not reproduce
    throw CollectiveRunError("non-physical state found by the time-step check (signal speed beyond 1e300 1/s)");
  broadcast_string(text, root);
  throw CollectiveRunError(text + (nranks > 1 ? " (found on rank " + std::to_string(root) + ")" : std::string()));
}

}  // namespace pbxshock
