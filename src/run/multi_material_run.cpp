// Several materials on one mesh: setup from the deck (packs, levelsets, far states), the
// composite outputs and per-material diagnostics.
#include "run/multi_material_run.hpp"

#include <mpi.h>

#include <stdexcept>

#include "core/error.hpp"
#include "geometry/composite_boundary.hpp"
#include "geometry/device_shape.hpp"
#include "ic/set_initial_state.hpp"
#include "levelset/non_penetration.hpp"
#include "mesh/halo_plan.hpp"
#include "mesh/cell_centres_of.hpp"
#include "mesh/patch_costs.hpp"
#include "reduce/reaction_totals.hpp"
#include "reduce/totals.hpp"
#include "reduce/void_volume.hpp"

namespace pbxshock {

namespace {

// The state a material's cells far outside it hold: its initial state (the first of a
// region-wise condition) brought to rest, because the levelset band beyond the ghost band
// moves with the velocity those cells carry.
std::vector<Real> far_state(const MaterialSetup& m) {
  FlowState s = m.initial.state[0];
  for (double& u : s.u) u = 0;
  std::vector<Real> q(m.model.vars.nvar);
  initial_conserved(m.model, s, q.data());
  return q;
}

}  // namespace

VarLayout halo_layout(const RunConfig& config) {
  if (config.materials.empty()) return config.material.vars;
  VarLayout widest = config.materials[0].model.vars;
  for (const auto& m : config.materials)
    if (m.model.vars.nvar > widest.nvar) widest = m.model.vars;
  return widest;
}

MultiMaterialRun::MultiMaterialRun(const RunConfig& config, Mesh& mesh) : config_(config), mesh_(mesh) {
  std::vector<GhostFluidMaterial> materials;
  for (int m = 0; m < int(config.materials.size()); ++m) {
    GhostFluidMaterial g{config.materials[m].model, far_state(config.materials[m])};
    // A piston pushes its own material's shocked state; the other packs extend their far
    // state there (zero gradient), in their own EOS.
    g.own_inflow = true;
    for (int side = 0; side < 6; ++side)
      if (config.piston_material[side] == m) {
        g.inflow_density[side] = config.boundaries.inflow_density[side];
        g.inflow_energy[side] = config.boundaries.inflow_energy[side];
      }
    materials.push_back(g);
  }
  GhostFluidSettings settings;
  settings.cfl = config.time.cfl;
  settings.max_dt = config.time.max_dt;
  settings.levelset.band_cells = config.levelsets.band_cells;
  settings.levelset.reinit_cfl = config.levelsets.reinit_cfl;
  settings.levelset.reinit_iterations = config.levelsets.reinit_iterations;
  settings.reinit_interval = config.levelsets.reinit_interval;
  settings.contact_gap_cells = config.levelsets.contact_gap_cells;
  settings.skip_far_patches = config.levelsets.skip_far_patches;
  for (const auto& pair : config.interfaces.pairs)
    settings.interfaces.push_back({pair.a, pair.b, pair.bond == BondKind::bonded, pair.cohesive_strength});
  try {
    solver_ = std::make_unique<GhostFluidSolver>(mesh, materials, config.scheme, settings);
  } catch (const std::invalid_argument& e) {
    // The deck reader checks the mesh; what is left is a material's own state.
    throw InputError(std::string("Materials: ") + e.what());
  }

  const int nmat = solver_->count();
  for (int m = 0; m < nmat; ++m) material_fields_.push_back(output_fields(config.materials[m].model));
  std::vector<std::vector<int>> map;
  field_list_ = composite_field_list(material_fields_, map);
  const int ncomposite = int(field_list_.size());
  field_list_.push_back({"material", ""});
  composite_map_ = IntView2("composite_field_map", nmat, ncomposite);
  auto hmap = Kokkos::create_mirror(composite_map_);
  for (int m = 0; m < nmat; ++m)
    for (int c = 0; c < ncomposite; ++c) hmap(m, c) = map[m][c];
  Kokkos::deep_copy(composite_map_, hmap);

  const auto& s = mesh.shape();
  per_material_.count = nmat;
  for (int m = 0; m < nmat; ++m)
    per_material_.fields[m] = Pack5(config.materials[m].name + "_output_fields", mesh.num_local(),
                                    int(material_fields_[m].size()), s.total(2), s.total(1), s.total(0));
  composite_ = Pack5("output_fields", mesh.num_local(), int(field_list_.size()), s.total(2), s.total(1), s.total(0));
  debonded_ = Pack5("debonded", mesh.num_local(), 1, s.total(2), s.total(1), s.total(0));
}

void MultiMaterialRun::set_initial_state() {
  const CellCentres centres = cell_centres_of(mesh_);
  const MeshSpec& spec = mesh_.spec();
  const Real lo[2] = {Real(spec.lo[0]), Real(spec.lo[1])}, hi[2] = {Real(spec.hi[0]), Real(spec.hi[1])};
  auto& levelsets = solver_->levelsets();
  for (int m = 0; m < solver_->count(); ++m) {
    const MaterialSetup& mat = config_.materials[m];
    pbxshock::set_initial_state(mat.initial, mat.model, mesh_.shape(), centres, solver_->conserved(m));
    levelsets.fill(m, to_device(shape_levelset(config_.geometry, mat.region, lo, hi)));
  }
  // The material listed first keeps an overlap; the cut levelsets become signed distances again.
  subtract_earlier_levelsets(mesh_.shape(), levelsets.phi());
  levelsets.fill_ghosts();
  levelsets.reinitialize_all();
  solver_->fill_ghosts();
}

std::vector<PackField> MultiMaterialRun::compute_output_fields() {
  const int nmat = solver_->count();
  for (int m = 0; m < nmat; ++m)
    pbxshock::compute_output_fields(solver_->material(m), mesh_.shape(), solver_->conserved(m), per_material_.fields[m]);
  const int id_field = int(field_list_.size()) - 1;
  compose_output_fields(mesh_.shape(), solver_->levelsets().phi(), per_material_, composite_map_, composite_, id_field,
                        config_.output.material_fields);
  std::vector<PackField> out;
  for (int f = 0; f < int(field_list_.size()); ++f) out.push_back({field_list_[f].name, composite_, f});
  for (int m = 0; m < nmat; ++m) out.push_back({"levelset_" + config_.materials[m].name, solver_->levelsets().phi(), m});
  solver_->mark_debonded_cells(debonded_);
  out.push_back({"debonded", debonded_, 0});
  if (config_.output.material_fields)
    for (int m = 0; m < nmat; ++m)
      for (int f = 0; f < int(material_fields_[m].size()); ++f)
        out.push_back({config_.materials[m].name + "_" + material_fields_[m][f].name, per_material_.fields[m], f});
  return out;
}

void MultiMaterialRun::sample_cells(const IntView2& cells, const RealView2& values) {
  const int nmat = solver_->count();
  std::vector<RealView2> each(nmat);
  for (int m = 0; m < nmat; ++m) {
    each[m] = RealView2("probe_material_values", cells.extent(0), material_fields_[m].size());
    gather_output_fields(solver_->material(m), solver_->conserved(m), cells, each[m]);
  }
  compose_sampled_fields(solver_->levelsets().phi(), nmat, cells, each.data(), composite_map_, values);
}

std::vector<std::string> MultiMaterialRun::history_columns() const {
  std::vector<std::string> c = common_history_columns();
  for (const auto& m : config_.materials) c.push_back("mass_" + m.name);
  c.push_back("debonded_length");
  c.push_back("void_volume");
  for (const auto& h : hotspot_history_columns(config_.output.hotspot_temperatures)) c.push_back(h);
  return c;
}

std::vector<double> MultiMaterialRun::history_values() {
  // Each material over its own cells: the sums are the composite state's totals.
  const int nmat = solver_->count();
  const Pack5 phi = solver_->levelsets().phi();
  const std::vector<double>& hot_T = config_.output.hotspot_temperatures;
  const HotspotThresholds hot = hotspot_thresholds(hot_T);
  // Sums: the conserved totals, F, each material's mass, the void volume, the hotspot volumes.
  const int at_mass = cons::count + 1, at_void = at_mass + nmat, at_hot = at_void + 1;
  std::vector<double> local(at_hot + hot_T.size(), 0.0), total(local.size(), 0.0);
  double local_max_T = 0, max_T = 0;
  for (int m = 0; m < nmat; ++m) {
    const ConservedTotals t = conserved_totals(mesh_.shape(), solver_->conserved(m), mesh_.cell_volume(), phi, m);
    for (int v = 0; v < cons::count; ++v) local[v] += t[v];
    local[at_mass + m] = t[cons::density];
    const ReactionTotals r =
        reaction_totals(solver_->material(m), mesh_.shape(), solver_->conserved(m), mesh_.cell_volume(), hot, phi, m);
    local[cons::count] += r.final_gas_mass;  // F(t): rho Y4 over the reactive materials
    local_max_T = std::max(local_max_T, double(r.max_temperature));
    for (int n = 0; n < int(hot_T.size()); ++n) local[at_hot + n] += r.hot_volume[n];
  }
  // The cell-wide ramp of the void fraction in the finest cells, where the interfaces lie.
  const Real h = Real(mesh_.finest_spacing());
  local[at_void] = void_volume(mesh_.shape(), phi, mesh_.cell_volume(), h);
  MPI_Reduce(local.data(), total.data(), int(total.size()), MPI_DOUBLE, MPI_SUM, 0, MPI_COMM_WORLD);
  MPI_Reduce(&local_max_T, &max_T, 1, MPI_DOUBLE, MPI_MAX, 0, MPI_COMM_WORLD);
  // Cells within half a cell of a debonded mid-surface, times the spacing: a length in 2D.
  long local_debonded = solver_->mark_debonded_cells(debonded_), debonded = 0;
  MPI_Reduce(&local_debonded, &debonded, 1, MPI_LONG, MPI_SUM, 0, MPI_COMM_WORLD);
  std::vector<double> v(total.begin(), total.begin() + at_mass);
  v.push_back(max_T);
  v.insert(v.end(), total.begin() + at_mass, total.begin() + at_void);
  v.push_back(double(debonded) * h);
  v.insert(v.end(), total.begin() + at_void, total.end());
  return v;
}

std::vector<PackField> MultiMaterialRun::checkpoint_fields() {
  std::vector<PackField> f;
  for (int m = 0; m < solver_->count(); ++m) {
    const std::string& name = config_.materials[m].name;
    for (auto& field : conserved_checkpoint_fields(solver_->conserved(m), name + "_")) f.push_back(field);
    f.push_back({"levelset_" + name, solver_->levelsets().phi(), m});
  }
  f.push_back({"interface_state", solver_->interface_state(), 0});
  return f;
}

void MultiMaterialRun::record_model_clock(RunClock& clock) const {
  clock.interface_travel = solver_->interface_travel();
  clock.steps_since_reinitialization = solver_->steps_since_reinitialization();
}

void MultiMaterialRun::restarted(const RunClock& clock) {
  // The checkpoint holds interior cells: halos and ghost bands are rebuilt from them exactly as
  // the step that wrote it rebuilt them, and the reinitialization's clock continues. A
  // checkpoint written before it kept the steps since the last reinitialization comes from a
  // run whose schedule counted from step 0 (the count is not used without a schedule).
  solver_->set_steps(clock.step);
  const int interval = config_.levelsets.reinit_interval;
  const long since = clock.steps_since_reinitialization >= 0 ? clock.steps_since_reinitialization
                     : interval > 0                          ? clock.step % interval
                                                             : clock.step;
  solver_->set_reinitialization_clock(clock.interface_travel, since);
  solver_->levelsets().fill_ghosts();
  solver_->fill_ghosts();
}

std::vector<CarriedPack> MultiMaterialRun::regrid_state() {
  std::vector<CarriedPack> packs;
  for (int m = 0; m < solver_->count(); ++m) packs.push_back({solver_->conserved(m), ProlongationSlope::limited, solver_->material_solver(m).ghost_fill()});
  packs.push_back({solver_->levelsets().phi(), ProlongationSlope::central});
  packs.push_back({solver_->interface_state(), ProlongationSlope::bit_flags});
  return packs;
}

void MultiMaterialRun::adopt_regridded_state(const std::vector<CarriedPack>& state, long steps) {
  const int nmat = solver_->count();
  if (int(state.size()) != nmat + 2)
    throw std::logic_error("MultiMaterialRun::adopt_regridded_state: every material's pack, the levelsets, the bond state");
  // Same shapes: each spans this mesh's local patches.
  for (int m = 0; m < nmat; ++m) Kokkos::deep_copy(solver_->conserved(m), state[m].pack);
  Kokkos::deep_copy(solver_->levelsets().phi(), state[nmat].pack);
  Kokkos::deep_copy(solver_->interface_state(), state[nmat + 1].pack);
  // The prolonged levelsets are smooth but not signed distances: reinitialized (the contours
  // held; the solver is new, so its reinitialization clock starts at 0), then the ghost bands
  // rebuilt.
  solver_->set_steps(steps);
  solver_->levelsets().fill_ghosts();
  solver_->levelsets().reinitialize_all();
  solver_->fill_ghosts();
}

RefinementInputs MultiMaterialRun::refinement_inputs() {
  // The composite density (each cell its material's; compute_output_fields has run), with
  // ghost cells, so that a jump across a patch face counts.
  const int density_field = field_index_of(field_list_, "density");
  const auto& s = mesh_.shape();
  if (!density_.data()) density_ = Pack5("refinement_density", mesh_.num_local(), 1, s.total(2), s.total(1), s.total(0));
  Kokkos::deep_copy(Kokkos::subview(density_, Kokkos::ALL, 0, Kokkos::ALL, Kokkos::ALL, Kokkos::ALL),
                    Kokkos::subview(composite_, Kokkos::ALL, density_field, Kokkos::ALL, Kokkos::ALL, Kokkos::ALL));
  exchange_halos(mesh_.halo(), density_);
  RefinementInputs in;
  in.density = density_;
  in.density_var = 0;
  in.levelsets = solver_->levelsets().phi();
  // Inside the band by half a finest cell: a clamped cell's value can come back from the
  // advection or a regrid an ulp inside the band's edge, and such a cell holds no interface.
  in.interface_band = solver_->levelsets().band() - Real(0.5 * mesh_.finest_spacing());
  return in;
}

std::vector<double> MultiMaterialRun::patch_costs(long steps) const {
  std::vector<double> costs(mesh_.num_local(), 0.0);
  const long cells = mesh_.shape().interior_cells();
  for (int m = 0; m < solver_->count(); ++m) {
    const std::vector<int> active = solver_->active_patch_flags(m);
    const std::vector<long> substeps = solver_->material_solver(m).patch_chemistry_substeps();  // empty without chemistry
    for (int p = 0; p < mesh_.num_local(); ++p)
      if (active[p]) costs[p] += patch_cost(cells, substeps.empty() ? 0 : substeps[p], steps);
  }
  return costs;
}

}  // namespace pbxshock
