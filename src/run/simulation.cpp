// The time loop. dt is clamped to land exactly on field-dump times and on end_time, and the
// clock is set to those times rather than accumulated, so a restart retraces the same steps.
#include "run/simulation.hpp"

#include <mpi.h>
#include <Teuchos_XMLParameterListHelpers.hpp>

#include <chrono>
#include <cstdio>
#include <iomanip>
#include <limits>
#include <new>
#include <ostream>
#include <sstream>

#include "core/error.hpp"
#include "core/mpi_broadcast.hpp"
#include "ic/set_initial_state.hpp"
#include "io/hdf5_patch_file.hpp"
#include "io/output_directory.hpp"
#include "io/text_file.hpp"
#include "io/xdmf.hpp"
#include "output/derived_fields.hpp"
#include "reduce/reaction_totals.hpp"
#include "reduce/totals.hpp"
#include "run/memory_estimate.hpp"
#include "run/preflight.hpp"

namespace pbxshock {

namespace {
double wall_clock() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

int mpi_rank() { int r; MPI_Comm_rank(MPI_COMM_WORLD, &r); return r; }
int mpi_size() { int n; MPI_Comm_size(MPI_COMM_WORLD, &n); return n; }

std::string numbered(const std::string& stem, long n, const std::string& ext) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%s_%06ld%s", stem.c_str(), n, ext.c_str());
  return buf;
}
}  // namespace

Simulation::Simulation(const RunConfig& config, const Teuchos::ParameterList& deck, std::ostream& log)
    : config_(config), log_(log) {
  // Before anything is allocated or written: a mesh too large for the index types or the
  // memory, a missing checkpoint or an unusable output directory stop here, on every rank.
  config_.output.restart_from = preflight_checks(config_);
  allocate();
  const MaterialModel& mat = config_.material;
  const auto& s = mesh_->shape();

  const bool restart = !config_.output.restart_from.empty();
  if (restart) {
    clock_ = read_checkpoint(config_.output.restart_from, *mesh_, solver_->conserved());
  } else {
    // Patch corners to the device for the initial-condition kernel.
    RealView2 x0("patch_x0", mesh_->num_local(), 3);
    auto h = Kokkos::create_mirror_view(x0);
    for (int lp = 0; lp < mesh_->num_local(); ++lp)
      for (int d = 0; d < 3; ++d) h(lp, d) = mesh_->geometry(lp).x0[d];
    Kokkos::deep_copy(x0, h);
    set_initial_state(config_.initial, mat, s, x0, mesh_->dx(), solver_->conserved());
  }

  if (is_root()) {
    create_output_directory(config_.output.directory);
    std::ostringstream xml;
    Teuchos::writeParameterListToXmlOStream(deck, xml);
    // Teuchos adds an empty <Validators/> element, which the strict deck reader refuses: drop
    // it, so that the defaulted deck runs as it is.
    std::string text = xml.str();
    const std::string validators = "<Validators/>";
    if (const auto at = text.find(validators); at != std::string::npos) {
      const auto newline = text.rfind('\n', at);  // from the end of the line before: the whole line goes
      const auto begin = newline == std::string::npos ? at : newline;
      text.erase(begin, at + validators.size() - begin);
    }
    write_text_file(path("deck_defaulted.xml"), text);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  const long restart_step = restart ? clock_.step : -1;
  history_ = std::make_unique<CsvSeries>(
      path("history.csv"), "step,time,dt,mass,momentum_x,momentum_y,momentum_z,energy,final_gas_mass,max_temperature",
      restart_step, is_root());
  probes_ = std::make_unique<LinePlotProbes>(config_.output.probes, *mesh_, mat, config_.output.directory, restart_step);
}

void Simulation::allocate() {
  // The preflight estimate passed, yet an allocation can still fail (ulimit -v, another
  // process taking the memory meanwhile): end the setup with one message on every rank. The
  // allocations make no MPI calls, so every rank reaches the agreement below.
  const MaterialModel& mat = config_.material;
  std::string failure;
  try {
    mesh_ = std::make_unique<Mesh>(config_.mesh, config_.boundaries, mpi_rank(), mpi_size(), mat.vars);
    solver_ = std::make_unique<HydroSolver>(*mesh_, mat, config_.scheme, config_.time.cfl, config_.time.max_dt);
    const auto& s = mesh_->shape();
    field_list_ = output_fields(mat);
    output_fields_ = Pack5("output_fields", mesh_->num_local(), int(field_list_.size()), s.total(2), s.total(1), s.total(0));
  } catch (const std::exception& e) {
    // std::bad_alloc from the host containers; Kokkos turns its own failed allocation into a
    // std::runtime_error ("Kokkos failed to allocate memory for label ..."). Anything else
    // (an InputError of the mesh) goes on as it is.
    if (!dynamic_cast<const std::bad_alloc*>(&e) && std::string(e.what()).find("failed to allocate memory") == std::string::npos)
      throw;
    const long patches = long(mesh_patches(config_.mesh));
    const double need = estimate_memory(config_.mesh, mat, config_.output.probes, mpi_size(),
                                        double(patches_of_rank(patches, mpi_size(), mpi_rank())))
                            .per_rank();
    failure = "Mesh: out of memory while allocating the run (about " + byte_text(need) +
              " per rank): the process may not have all the node's memory (ulimit -v, a job memory limit)";
  }
  failure = first_rank_text(failure);
  if (!failure.empty()) throw InputError(failure);
}

Simulation::~Simulation() = default;

int Simulation::field_index(const std::string& name) const {
  for (size_t f = 0; f < field_list_.size(); ++f)
    if (field_list_[f].name == name) return int(f);
  return -1;
}

Kokkos::View<Real*****, Layout, Kokkos::HostSpace> Simulation::host_output_fields() {
  compute_output_fields(config_.material, mesh_->shape(), solver_->conserved(), output_fields_);
  return Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), output_fields_);
}

void Simulation::write_fields(bool scheduled) {
  compute_output_fields(config_.material, mesh_->shape(), solver_->conserved(), output_fields_);
  std::vector<PackField> fields;
  std::vector<std::string> names;
  for (int f = 0; f < int(field_list_.size()); ++f) {
    const std::string& name = field_list_[f].name;
    if (name == "velocity_z" && mesh_->shape().dim < 3) continue;  // zero in 1D/2D runs
    if (name == "velocity_y" && mesh_->shape().dim < 2) continue;
    fields.push_back({name, output_fields_, f});
    names.push_back(name);
  }
  const std::string h5 = numbered("fields", clock_.field_index, ".h5");
  try {
    write_patch_file(path(h5), *mesh_, fields, {{"time", clock_.time}, {"step", double(clock_.step)}});
  } catch (const RunError&) {
    if (is_root()) std::remove(path(h5).c_str());  // unreadable anyway; frees the space a full disk needs
    throw;
  }
  if (is_root()) write_xdmf(path(numbered("fields", clock_.field_index, ".xmf")), h5, *mesh_, names, clock_.time);
  ++clock_.field_index;
  // Only a scheduled dump sets the next one: an extra dump (the last of a run stopped early by
  // max_steps or max_wall_seconds, a failing state's) leaves the schedule as it was, so that a
  // run continued from its checkpoint lands on the same dump times, hence takes the same steps.
  if (scheduled)
    clock_.next_field_time = config_.output.field_interval > 0 ? clock_.time + config_.output.field_interval
                                                               : std::numeric_limits<double>::infinity();
}

void Simulation::write_history_row(double dt) {
  ConservedTotals local = conserved_totals(mesh_->shape(), solver_->conserved(), mesh_->cell_volume()), total{};
  MPI_Reduce(local.data(), total.data(), int(total.size()), MPI_DOUBLE, MPI_SUM, 0, MPI_COMM_WORLD);
  const ReactionTotals r = reaction_totals(config_.material, mesh_->shape(), solver_->conserved(), mesh_->cell_volume());
  double final_gas = 0, max_T = 0;
  MPI_Reduce(&r.final_gas_mass, &final_gas, 1, MPI_DOUBLE, MPI_SUM, 0, MPI_COMM_WORLD);
  MPI_Reduce(&r.max_temperature, &max_T, 1, MPI_DOUBLE, MPI_MAX, 0, MPI_COMM_WORLD);
  if (!is_root()) return;
  auto& out = history_->row();
  out << clock_.step << "," << clock_.time << "," << dt;
  for (double v : total) out << "," << v;
  out << "," << final_gas << "," << max_T << "\n";
  history_->flush();
}

void Simulation::write_checkpoint_now(const std::string& name) {
  write_checkpoint(path(name), *mesh_, solver_->conserved(), clock_);
}

void Simulation::progress_line(double dt, double wall_now) {
  if (!is_root()) return;
  const double wall = wall_now - progress_last_wall_;
  const long steps = clock_.step - progress_last_step_;
  const double rate = wall > 0 ? double(mesh_->global_cells()) * steps / wall : 0;
  const double sim_rate = wall > 0 ? (clock_.time - progress_last_time_) / wall : 0;
  const double eta = sim_rate > 0 ? (config_.time.end_time - clock_.time) / sim_rate : 0;
  log_ << "step " << std::setw(7) << clock_.step << "  t " << std::scientific << std::setprecision(4) << clock_.time
       << " s  dt " << dt << " s  " << std::setprecision(2) << rate << " cell-updates/s  ETA " << std::fixed
       << std::setprecision(1) << eta << " s" << std::defaultfloat << std::endl;
  progress_last_step_ = clock_.step;
  progress_last_wall_ = wall_now;
  progress_last_time_ = clock_.time;
}

RunSummary Simulation::run() {
  try {
    return run_steps();
  } catch (const std::bad_alloc&) {
    // Without this the user would read "std::bad_alloc" and nothing else.
    throw RunError("out of memory at step " + std::to_string(clock_.step) + " (t = " + number_text(clock_.time) +
                   " s), after the setup; another process may have taken the node's memory");
  }
}

RunSummary Simulation::run_steps() {
  const auto& tc = config_.time;
  const auto& oc = config_.output;
  const bool restart = !oc.restart_from.empty();
  if (is_root())
    log_ << "pbxshock: " << mesh_->global_cells() << " cells in " << mesh_->tree().size() << " patches of "
         << mesh_->shape().n[0] << "x" << mesh_->shape().n[1] << "x" << mesh_->shape().n[2] << ", " << mpi_size()
         << " rank(s), " << ExecSpace::name() << " with concurrency " << ExecSpace().concurrency()
         << (restart ? ", restarted at step " + std::to_string(clock_.step) : std::string()) << std::endl;
  if (is_root() && !config_.material_summary.empty()) log_ << "pbxshock: " << config_.material_summary << std::endl;
  if (!restart) {
    write_fields();
    write_history_row(0.0);
    probes_->sample(0, 0.0, solver_->conserved());
  }
  const double start = wall_clock();
  progress_last_wall_ = start;
  progress_last_step_ = clock_.step;
  progress_last_time_ = clock_.time;
  const long first_step = clock_.step;
  RunSummary summary;
  summary.stop_reason = "reached end_time";
  double dt = 0;
  bool fields_current = false;
  while (clock_.time < tc.end_time) {
    if (clock_.step >= tc.max_steps) { summary.stop_reason = "reached max_steps"; break; }
    if (tc.max_wall_seconds > 0) {
      // Every rank must agree on stopping: rank 0's clock decides.
      int stop = wall_clock() - start > tc.max_wall_seconds;
      MPI_Bcast(&stop, 1, MPI_INT, 0, MPI_COMM_WORLD);
      if (stop) { summary.stop_reason = "reached max_wall_seconds"; break; }
    }
    try {
      dt = solver_->stable_dt();
      double target = tc.end_time;
      if (clock_.next_field_time < target) target = clock_.next_field_time;
      const bool lands = clock_.time + dt >= target;
      if (lands) dt = target - clock_.time;
      solver_->step(dt);
      clock_.time = lands ? target : clock_.time + dt;
    } catch (const CollectiveRunError& e) {
      // Keep the evidence: the failing state goes out as one more field dump.
      const long index = clock_.field_index;
      write_fields(false);
      throw CollectiveRunError(std::string(e.what()) + " at step " + std::to_string(clock_.step) + ", t = " +
                               number_text(clock_.time) + " s; that state is in " + path(numbered("fields", index, ".xmf")));
    }
    ++clock_.step;
    fields_current = false;
    if (clock_.time >= clock_.next_field_time && clock_.time < tc.end_time) { write_fields(); fields_current = true; }
    if (clock_.step % oc.history_every == 0) write_history_row(dt);
    probes_->sample(clock_.step, clock_.time, solver_->conserved());
    if (oc.checkpoint_every > 0 && clock_.step % oc.checkpoint_every == 0)
      write_checkpoint_now(numbered("checkpoint", clock_.step, ".h5"));
    if (clock_.step % oc.progress_every == 0) progress_line(dt, wall_clock());
  }
  if (!fields_current) write_fields(false);
  if (clock_.step % oc.history_every != 0) write_history_row(dt);
  write_checkpoint_now(numbered("checkpoint", clock_.step, ".h5"));
  summary.steps = clock_.step - first_step;
  summary.wall_seconds = wall_clock() - start;
  summary.cell_updates_per_second =
      summary.wall_seconds > 0 ? double(mesh_->global_cells()) * summary.steps / summary.wall_seconds : 0;
  if (is_root())
    log_ << "pbxshock: " << summary.stop_reason << " at t = " << std::setprecision(6) << clock_.time << " s after " << clock_.step << " steps ("
         << summary.steps << " in this run) in " << std::fixed << std::setprecision(2) << summary.wall_seconds << " s, "
         << std::scientific << summary.cell_updates_per_second << " cell-updates/s" << std::defaultfloat
         << "\npbxshock: outputs in " << oc.directory << "/ (fields_*.h5 + .xmf, history.csv, "
         << (oc.probes.empty() ? "" : "probe_*.csv, ") << "checkpoint_" << std::setw(6) << std::setfill('0') << clock_.step
         << std::setfill(' ') << ".h5, deck_defaulted.xml)" << std::endl;
  return summary;
}

}  // namespace pbxshock
