// The time loop. dt is clamped to land exactly on field-dump times and on end_time, and the
// clock is set to those times rather than accumulated, so a restart retraces the same steps.
#include "run/simulation.hpp"

#include <mpi.h>
#include <Teuchos_XMLParameterListHelpers.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iomanip>
#include <limits>
#include <new>
#include <ostream>
#include <sstream>

#include "core/error.hpp"
#include "core/mpi_broadcast.hpp"
#include "core/variables.hpp"
#include "io/hdf5_patch_file.hpp"
#include "io/output_directory.hpp"
#include "io/run_plots.hpp"
#include "io/text_file.hpp"
#include "io/xdmf.hpp"
#include "amr/refinement_indicator.hpp"
#include "mesh/flux_correction_plan.hpp"
#include "mesh/halo_plan.hpp"
#include "mesh/patch_costs.hpp"
#include "mesh/refinement_flags.hpp"
#include "mesh/regrid.hpp"
#include "mesh/weighted_partition.hpp"
#include "run/memory_estimate.hpp"
#include "run/multi_material_run.hpp"
#include "run/preflight.hpp"
#include "run/single_material_run.hpp"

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

  const bool restart = !config_.output.restart_from.empty();
  if (restart) {
    clock_ = read_checkpoint(config_.output.restart_from, *mesh_, model_->checkpoint_fields());
    model_->restarted(clock_);
  } else {
    model_->set_initial_state();
    refine_initial_mesh();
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
  std::string columns = "step,time,dt";
  for (const auto& c : model_->history_columns()) columns += "," + c;
  history_ = std::make_unique<CsvSeries>(path("history.csv"), columns, restart_step, is_root());
  probes_ = std::make_unique<LinePlotProbes>(config_.output.probes, *mesh_, model_->field_list(), config_.output.directory,
                                             restart_step);
}

void Simulation::allocate() {
  // The preflight estimate passed, yet an allocation can still fail (ulimit -v, another
  // process taking the memory meanwhile): end the setup with one message on every rank. The
  // allocations make no MPI calls, so every rank reaches the agreement below.
  std::string failure;
  try {
    ReplicatedForest tree = initial_tree();
    const std::vector<int> partition = restart_partition(tree.size());
    mesh_ = std::make_unique<Mesh>(config_.mesh, config_.boundaries, mpi_rank(), mpi_size(), halo_layout(config_),
                                   std::move(tree), partition);
    model_ = make_model(*mesh_);
  } catch (const std::exception& e) {
    // std::bad_alloc from the host containers; Kokkos turns its own failed allocation into a
    // std::runtime_error ("Kokkos failed to allocate memory for label ..."). Anything else
    // (an InputError of the mesh) goes on as it is.
    if (!dynamic_cast<const std::bad_alloc*>(&e) && std::string(e.what()).find("failed to allocate memory") == std::string::npos)
      throw;
    const long patches = long(mesh_patches(config_.mesh));
    const double need = estimate_run_memory(config_, mpi_size(), double(patches_of_rank(patches, mpi_size(), mpi_rank())))
                            .per_rank();
    failure = "Mesh: out of memory while allocating the run (about " + byte_text(need) +
              " per rank): the process may not have all the node's memory (ulimit -v, a job memory limit)";
  }
  failure = first_rank_text(failure);
  if (!failure.empty()) throw InputError(failure);
}

ReplicatedForest Simulation::initial_tree() const {
  ReplicatedForest tree = root_forest(config_.mesh, config_.boundaries);
  const std::string& from = config_.output.restart_from;
  if (from.empty()) return tree;
  // A restart continues on the checkpoint's tree (refined or not; the rank count may differ).
  try {
    tree.set_leaf_list(read_patch_locations(from));
  } catch (const std::invalid_argument& e) {
    throw InputError("Output/restart_from: the patches of \"" + from + "\" do not form a tree of this deck's mesh (" +
                     e.what() + "); restart with the deck that wrote it (Mesh and its max_level as they were)");
  }
  return tree;
}

std::vector<int> Simulation::restart_partition(int patches) const {
  // A refined run partitions its patches by their measured cost at every regrid; a restart
  // does so from the costs its checkpoint stored, as the run it continues had them. Without
  // them (one rank, no refinement, a checkpoint older than 2026-12-25): the block partition.
  const std::string& from = config_.output.restart_from;
  if (from.empty() || config_.mesh.max_level == 0 || mpi_size() == 1) return {};
  const std::vector<double> costs = read_patch_costs(from);
  if (int(costs.size()) != patches) return {};
  return partition_by_weight(costs, mpi_size());
}

std::unique_ptr<RunModel> Simulation::make_model(Mesh& mesh) const {
  if (config_.materials.empty()) return std::make_unique<SingleMaterialRun>(config_, mesh);
  return std::make_unique<MultiMaterialRun>(config_, mesh);
}

std::vector<int> Simulation::regrid_flags() {  // every patch's, by gid
  const RefinementSpec& r = config_.refinement;
  RefinementCriteria c;
  if (r.density_jump > 0) c.density_var = cons::density, c.density_jump = r.density_jump;
  if (r.pressure_jump > 0) c.pressure_field = field_index("pressure"), c.pressure_jump = r.pressure_jump;
  if (r.temperature > 0) {
    c.temperature_field = field_index("temperature");
    c.temperature = r.temperature;
    c.temperature_reference = r.temperature_reference;
  }
  model_->compute_output_fields();
  const RefinementInputs in = model_->refinement_inputs();
  if (c.density_var >= 0) c.density_var = in.density_var;
  c.levelsets = in.levelsets;
  c.interface_band = in.interface_band;
  const RefinementScores scores =
      refinement_scores_and_hot_cells(mesh_->shape(), in.density, model_->output_field_pack(), c);
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), scores.score);
  std::vector<double> local(h.data(), h.data() + h.extent(0));
  auto hc = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), scores.hot_cells);
  std::vector<int> hot_cells(hc.extent(0) * 6);
  for (std::size_t p = 0; p < hc.extent(0); ++p)
    for (int b = 0; b < 6; ++b) hot_cells[6 * p + b] = hc(p, b);
  return refinement_flags(*mesh_, local, r, hot_cells);
}

bool Simulation::regrid_mesh(bool carry_state) {
  const std::vector<int> all_flags = regrid_flags();
  // Flags the forest would withdraw (a family not all agreeing to coarsen) change nothing: try
  // them on a copy of the tree first, the same on every rank.
  ReplicatedForest trial = mesh_->replicated_tree();
  const std::vector<LeafSource> sources = trial.adapt(all_flags);
  bool changes = false;
  for (const LeafSource& source : sources) changes = changes || source.origin != LeafOrigin::kept;
  // The new leaves weighed by their measured cost (chemistry makes reacting patches dearer).
  // Equal costs give the block partition, the one a mesh built anew has (and a restart builds):
  // the Mesh constructor partitions by equal weights too.
  const std::vector<double> costs =
      adapted_costs(sources, gather_by_gid(*mesh_, model_->patch_costs(steps_on_model_)), trial.dim());
  const std::vector<int> balanced = partition_by_weight(costs, mpi_size());
  // With the tree unchanged, the patches move only when the current partition has drifted
  // from its share by more than the tolerance: a balanced mesh keeps its solver and views.
  if (!changes && !load_drifted(balanced, costs)) return false;
  // A regrid that would not fit in memory stops the run here, with the state of this step
  // kept in a checkpoint, rather than ending in the kernel's OOM killer mid-regrid.
  if (const std::string memory = regrid_memory_text(trial, balanced, carry_state); !memory.empty()) {
    std::string where;
    if (carry_state) {
      const std::string checkpoint = numbered("checkpoint", clock_.step, ".h5");
      write_checkpoint_now(checkpoint);
      where = "; the state of step " + std::to_string(clock_.step) + " is in " + path(checkpoint);
    }
    throw CollectiveRunError(memory + where);
  }
  last_patch_costs_ = costs;
  std::vector<int> flags;
  for (int g : mesh_->local_gids()) flags.push_back(all_flags[g]);
  std::vector<CarriedPack> state = carry_state ? model_->regrid_state() : std::vector<CarriedPack>();
  std::vector<RegridPack> packs;
  for (auto& carried : state) packs.push_back({&carried.pack, carried.slope, carried.ghosts});
  RegridResult result = regrid(*mesh_, flags, packs, balanced);
  // The model holds the old mesh by reference: it goes first. The new one is built on the new
  // mesh, as a restart from a checkpoint of this step builds it.
  earlier_models_reinitializations_ += model_->reinitializations();
  model_.reset();
  mesh_ = std::move(result.mesh);
  model_ = make_model(*mesh_);
  steps_on_model_ = 0;
  if (carry_state) model_->adopt_regridded_state(state, clock_.step);
  if (probes_) probes_->relocate(*mesh_);
  return true;
}

std::string Simulation::regrid_memory_text(const ReplicatedForest& tree, const std::vector<int>& partition,
                                           bool running) const {
  // The old solver is dropped before the new one is built, but the carried state (a copy of
  // every conserved pack, on the new mesh) lives through both: the growth is the new
  // estimate, plus that copy, less what this rank holds now. Both with their meshes' own
  // halo and flux-correction tables: the new ones counted on the new tree.
  const int r = mpi_rank();
  const int new_patches = tree.size();
  const MeshTableSizes held_tables = mesh_->table_sizes();
  MeshTableSizes new_tables;
  count_halo_tables(tree, partition, mesh_->shape(), mesh_->boundaries(), r, new_tables);
  count_flux_correction_tables(tree, partition, mesh_->shape(), r, new_tables);
  const double now = estimate_run_memory(config_, mpi_size(), double(mesh_->num_local()), &held_tables).per_rank();
  const MemoryEstimate next = estimate_run_memory(config_, mpi_size(), double(partition[r + 1] - partition[r]), &new_tables);
  double carried = 0;
  const std::string state = "conserved state";
  for (const MemoryItem& item : next.items)
    if (item.what.size() >= state.size() && item.what.compare(item.what.size() - state.size(), state.size(), state) == 0)
      carried += item.bytes;
  int ranks_on_node = 1, node_rank = 0;
  const std::vector<double> node = sum_over_node({next.per_rank() + carried - now, now}, &ranks_on_node, &node_rank);
  const double growth = node[0], held = node[1];
  std::string text;
  if (node_rank == 0) {
    // What the node has left now; a PBX_MEMORY_LIMIT caps the run's whole use, so what the run
    // already holds counts against it.
    AvailableMemory have = available_memory();
    const double cap = memory_cap();
    if (cap > 0 && cap - held < have.bytes) {
      have.bytes = std::max(0.0, cap - held);
      have.source = "PBX_MEMORY_LIMIT less the " + byte_text(held) + " the run holds";
    }
    text = regrid_memory_problem(running ? clock_.step : -1, mesh_->tree().size(), new_patches, growth, ranks_on_node,
                                 have);
  }
  return first_rank_text(text);
}

void Simulation::refine_initial_mesh() {
  // Each regrid refines one level at most: refine, set the initial state again on the finer
  // cells (exact, not prolonged), until nothing changes or max_level is reached everywhere.
  for (int round = 0; round < config_.mesh.max_level; ++round) {
    if (!regrid_mesh(false)) break;
    model_->set_initial_state();
  }
}

bool Simulation::load_drifted(const std::vector<int>& balanced, const std::vector<double>& costs) const {
  if (balanced == mesh_->partition()) return false;
  const auto& now = mesh_->partition();
  double total = 0, worst = 0;
  for (double c : costs) total += c;
  for (size_t r = 0; r + 1 < now.size(); ++r) {
    double load = 0;
    for (int g = now[r]; g < now[r + 1]; ++g) load += costs[g];
    worst = std::max(worst, load);
  }
  const double share = total / double(now.size() - 1);
  return worst > (1.0 + load_drift_tolerance) * share;
}

std::string Simulation::reinitialization_text(const ReinitializationCount& c) {
  return "levelsets reinitialized " + std::to_string(c.total) + " times, " + std::to_string(c.forced) +
         " forced by the interfaces' travel";
}

std::string Simulation::regrid_share(const RunSummary& s) const {
  std::ostringstream text;
  text << regrid_checks_ << " regrid checks took " << std::fixed << std::setprecision(2) << s.regrid_seconds << " s ("
       << std::setprecision(1) << (s.wall_seconds > 0 ? 100.0 * s.regrid_seconds / s.wall_seconds : 0.0) << " %), "
       << regrids_ << " rebuilt the mesh (a new tree or a new partition)";
  return text.str();
}

std::string Simulation::patches_per_level() const {
  std::vector<long> count(mesh_->tree().max_level() + 1, 0);
  for (int g = 0; g < mesh_->tree().size(); ++g) ++count[mesh_->tree().leaf(g).level];
  std::string text;
  for (size_t l = 0; l < count.size(); ++l) text += (l ? "/" : "") + std::to_string(count[l]);
  return text;
}

Simulation::~Simulation() = default;

int Simulation::field_index(const std::string& name) const { return field_index_of(model_->field_list(), name); }

HydroSolver& Simulation::solver() {
  auto* single = dynamic_cast<SingleMaterialRun*>(model_.get());
  if (!single) throw std::logic_error("Simulation::solver(): a Materials deck has one solver per material");
  return single->solver();
}

Kokkos::View<Real*****, Layout, Kokkos::HostSpace> Simulation::host_output_fields() {
  model_->compute_output_fields();
  auto h = Kokkos::create_mirror(Kokkos::HostSpace(), model_->output_field_pack());
  Kokkos::deep_copy(h, model_->output_field_pack());
  return h;
}

void Simulation::write_fields(bool scheduled) {
  std::vector<PackField> fields;
  std::vector<std::string> names;
  for (auto& field : model_->compute_output_fields()) {
    const std::string& name = field.name;
    // Zero in 1D/2D runs (a material's velocity_z, hmx_velocity_z too).
    const auto ends_with = [&](const std::string& tail) {
      return name.size() >= tail.size() && name.compare(name.size() - tail.size(), tail.size(), tail) == 0;
    };
    if (ends_with("velocity_z") && mesh_->shape().dim < 3) continue;
    if (ends_with("velocity_y") && mesh_->shape().dim < 2) continue;
    names.push_back(name);
    fields.push_back(std::move(field));
  }
  if (mesh_->tree().max_level() > 0) {
    // Each cell's refinement level, for ParaView (a dump-time pack of one variable).
    const auto& sh = mesh_->shape();
    Pack5 level("level_field", mesh_->num_local(), 1, sh.total(2), sh.total(1), sh.total(0));
    auto h = Kokkos::create_mirror_view(level);
    for (int lp = 0; lp < mesh_->num_local(); ++lp) {
      const Real value = Real(mesh_->tree().leaf(mesh_->local_gids()[lp]).level);
      for (int k = 0; k < sh.total(2); ++k)
        for (int j = 0; j < sh.total(1); ++j)
          for (int i = 0; i < sh.total(0); ++i) h(lp, 0, k, j, i) = value;
    }
    Kokkos::deep_copy(level, h);
    names.push_back("level");
    fields.push_back({"level", level, 0});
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
  const std::vector<double> values = model_->history_values();
  if (!is_root()) return;
  auto& out = history_->row();
  out << clock_.step << "," << clock_.time << "," << dt;
  for (double v : values) out << "," << v;
  out << "\n";
  history_->flush();
}

void Simulation::write_checkpoint_now(const std::string& name) {
  model_->record_model_clock(clock_);
  write_checkpoint(path(name), *mesh_, model_->checkpoint_fields(), clock_, model_->patch_costs(steps_on_model_));
}

void Simulation::sample_probes() {
  probes_->sample(clock_.step, clock_.time,
                  [this](const IntView2& cells, const RealView2& values) { model_->sample_cells(cells, values); });
}

void Simulation::progress_line(double dt, double wall_now) {
  if (!is_root()) return;
  const double wall = wall_now - progress_last_wall_;
  const double rate = wall > 0 ? double(cell_updates_ - progress_last_updates_) / wall : 0;
  const double sim_rate = wall > 0 ? (clock_.time - progress_last_time_) / wall : 0;
  const double eta = sim_rate > 0 ? (config_.time.end_time - clock_.time) / sim_rate : 0;
  log_ << "step " << std::setw(7) << clock_.step << "  t " << std::scientific << std::setprecision(4) << clock_.time
       << " s  dt " << dt << " s  " << std::setprecision(2) << rate << " cell-updates/s"
       << (mesh_->tree().max_level() > 0 ? "  patches per level " + patches_per_level() : std::string()) << "  ETA "
       << std::fixed
       << std::setprecision(1) << eta << " s" << std::defaultfloat << std::endl;
  progress_last_updates_ = cell_updates_;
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
         << mesh_->shape().n[0] << "x" << mesh_->shape().n[1] << "x" << mesh_->shape().n[2]
         << (mesh_->tree().max_level() > 0 ? " (per level " + patches_per_level() + ", regrid every " +
                                                 std::to_string(config_.refinement.regrid_every) + " steps)"
                                           : std::string())
         << ", " << mpi_size()
         << " rank(s), " << ExecSpace::name() << " with concurrency " << ExecSpace().concurrency()
         << (restart ? ", restarted at step " + std::to_string(clock_.step) : std::string()) << std::endl;
  if (is_root() && !config_.material_summary.empty()) log_ << "pbxshock: " << config_.material_summary << std::endl;
  if (is_root())
    for (const auto& m : config_.materials)
      log_ << "pbxshock: material " << m.name << " fills " << m.region << (m.summary.empty() ? "" : "; " + m.summary)
           << std::endl;
  if (!restart) {
    write_fields();
    write_history_row(0.0);
    sample_probes();
  }
  const double start = wall_clock();
  progress_last_wall_ = start;
  progress_last_time_ = clock_.time;
  const long first_step = clock_.step;
  cell_updates_ = 0;
  progress_last_updates_ = 0;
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
      dt = model_->stable_dt();
      double target = tc.end_time;
      if (clock_.next_field_time < target) target = clock_.next_field_time;
      const bool lands = clock_.time + dt >= target;
      if (lands) dt = target - clock_.time;
      model_->step(dt);
      clock_.time = lands ? target : clock_.time + dt;
    } catch (const CollectiveRunError& e) {
      // Keep the evidence: the failing state goes out as one more field dump.
      const long index = clock_.field_index;
      write_fields(false);
      throw CollectiveRunError(std::string(e.what()) + " at step " + std::to_string(clock_.step) + ", t = " +
                               number_text(clock_.time) + " s; that state is in " + path(numbered("fields", index, ".xmf")));
    }
    ++clock_.step;
    ++steps_on_model_;
    cell_updates_ += double(mesh_->global_cells());
    // Before this step's outputs: a checkpoint of this step then holds the regridded mesh, and
    // a restart from it goes on as this run does.
    if (config_.mesh.max_level > 0 && clock_.step % config_.refinement.regrid_every == 0) {
      const double regrid_start = wall_clock();
      if (regrid_mesh(true)) ++regrids_;
      ++regrid_checks_;
      summary.regrid_seconds += wall_clock() - regrid_start;
    }
    fields_current = false;
    if (clock_.time >= clock_.next_field_time && clock_.time < tc.end_time) { write_fields(); fields_current = true; }
    if (clock_.step % oc.history_every == 0) write_history_row(dt);
    sample_probes();
    if (oc.checkpoint_every > 0 && clock_.step % oc.checkpoint_every == 0)
      write_checkpoint_now(numbered("checkpoint", clock_.step, ".h5"));
    if (clock_.step % oc.progress_every == 0) progress_line(dt, wall_clock());
  }
  if (!fields_current) write_fields(false);
  if (clock_.step % oc.history_every != 0) write_history_row(dt);
  write_checkpoint_now(numbered("checkpoint", clock_.step, ".h5"));
  summary.steps = clock_.step - first_step;
  summary.wall_seconds = wall_clock() - start;
  summary.cell_updates_per_second = summary.wall_seconds > 0 ? cell_updates_ / summary.wall_seconds : 0;
  summary.cell_updates = cell_updates_;
  summary.reinitializations = earlier_models_reinitializations_;
  summary.reinitializations += model_->reinitializations();
  if (is_root())
    log_ << "pbxshock: " << summary.stop_reason << " at t = " << std::setprecision(6) << clock_.time << " s after " << clock_.step << " steps ("
         << summary.steps << " in this run"
         << (config_.mesh.max_level > 0 ? "; " + regrid_share(summary) : std::string())
         << (config_.materials.empty() ? std::string() : "; " + reinitialization_text(summary.reinitializations))
         << ") in " << std::fixed << std::setprecision(2) << summary.wall_seconds << " s, "
         << std::scientific << summary.cell_updates_per_second << " cell-updates/s" << std::defaultfloat
         << "\npbxshock: outputs in " << oc.directory << "/ (fields_*.h5 + .xmf, history.csv, "
         << (oc.probes.empty() ? "" : "probe_*.csv, ") << "checkpoint_" << std::setw(6) << std::setfill('0') << clock_.step
         << std::setfill(' ') << ".h5, deck_defaulted.xml)" << std::endl;
  if (oc.plots && is_root()) plot_run(oc.directory, oc.maps, log_);
  return summary;
}

}  // namespace pbxshock
