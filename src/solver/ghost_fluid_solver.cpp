// Orchestration of a multi-material step: per stage, every material's ghosts are filled (halo
// exchange, ghost-fluid extension, halo exchange), the levelset rates are taken from each
// material's velocity, then each material's stage and the levelsets' stage are combined.
#include "solver/ghost_fluid_solver.hpp"

#include <mpi.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "core/error.hpp"
#include "core/mpi_broadcast.hpp"
#include "gfm/contact_closure.hpp"
#include "gfm/debonded_interface.hpp"
#include "gfm/interface_state_transport.hpp"
#include "levelset/levelset_velocity.hpp"
#include "levelset/material_patches.hpp"
#include "levelset/non_penetration.hpp"
#include "mesh/halo_plan.hpp"

namespace pbxshock {

namespace {
// The levelsets skip far patches in their reinitialization when the materials skip theirs.
LevelsetSettings levelset_settings(const GhostFluidSettings& settings) {
  LevelsetSettings s = settings.levelset;
  s.skip_far_patches = settings.skip_far_patches;
  return s;
}
}  // namespace

GhostFluidSolver::GhostFluidSolver(Mesh& mesh, const std::vector<GhostFluidMaterial>& materials,
                                   const SchemeParams& scheme, const GhostFluidSettings& settings)
    : mesh_(mesh), settings_(settings), levelsets_(mesh, int(materials.size()), levelset_settings(settings)) {
  const PatchShape& s = mesh.shape();
  const int nmat = int(materials.size());
  if (nmat < 1 || nmat > max_materials)
    throw std::invalid_argument("GhostFluidSolver: " + std::to_string(nmat) + " materials (1 to " +
                                std::to_string(max_materials) + " supported)");
  for (int d = 0; d < s.dim; ++d)
    if (s.ng[d] < gfm_ghost_layers || s.n[d] < gfm_ghost_layers)
      throw std::invalid_argument("GhostFluidSolver: patches need " + std::to_string(gfm_ghost_layers) +
                                  " ghost layers and at least as many cells per direction");
  int widest = 0;
  for (const auto& m : materials) widest = std::max(widest, m.model.vars.nvar);
  if (mesh.halo().map.vars.nvar < std::max(widest, nmat))
    throw std::invalid_argument("GhostFluidSolver: the mesh's halo plan holds fewer values per cell than a material");
  device_.count = nmat;
  device_.far_state = RealView2("gfm_far_states", nmat, widest);
  auto far = Kokkos::create_mirror(device_.far_state);
  for (int m = 0; m < nmat; ++m) {
    const auto& mat = materials[m];
    if (int(mat.far_state.size()) != mat.model.vars.nvar)
      throw std::invalid_argument("GhostFluidSolver: material " + std::to_string(m) + "'s far state has " +
                                  std::to_string(mat.far_state.size()) + " values for " +
                                  std::to_string(mat.model.vars.nvar) + " variables");
    solvers_.push_back(std::make_unique<HydroSolver>(mesh, mat.model, scheme, settings.cfl, settings.max_dt));
    if (mat.own_inflow) solvers_.back()->set_piston_inflow(mat.inflow_density, mat.inflow_energy);
    device_.model[m] = flux_model(mat.model);
    device_.u[m] = solvers_.back()->conserved();
    for (int v = 0; v < mat.model.vars.nvar; ++v) far(m, v) = mat.far_state[v];
    // The far state fills cells the flux, the CFL and the levelset velocity read: admissible.
    const Primitive w = primitive_from_conserved(flux_model(mat.model), mat.far_state.data());
    if (!admissible(w, mat.far_state[cons::energy]))
      throw std::invalid_argument("GhostFluidSolver: material " + std::to_string(m) +
                                  "'s far state is outside its EOS's domain");
  }
  Kokkos::deep_copy(device_.far_state, far);
  // One spacing: the ghost band and probes are measured in it, and a band of 3.5 of the smaller
  // spacing would leave ENO3 stencils along a coarser direction reading far states. On a
  // refined mesh it is the finest level's: every interface lies there (check_interface_levels).
  const double h = mesh.finest_spacing();
  double h_max = 0;
  for (int d = 0; d < s.dim; ++d) h_max = std::max(h_max, mesh.finest_spacing(d));
  if (h_max > h * (1 + 1e-12))
    throw std::invalid_argument("GhostFluidSolver: cells must be square (cubes in 3D): spacings from " +
                                std::to_string(h) + " to " + std::to_string(h_max) + " m");
  spacing_ = h;
  band_.depth = (eno3_ghosts + 0.5) * h;
  band_.probe_distance = 1.5 * h;
  if (levelsets_.band() < band_.depth + band_.probe_distance)
    throw std::invalid_argument("GhostFluidSolver: the levelset band must reach past the ghost band and its probes (" +
                                std::to_string((band_.depth + band_.probe_distance) / h) + " cells)");
  velocity_ = Pack5("gfm_levelset_velocity", mesh.num_local(), s.dim, s.total(2), s.total(1), s.total(0));
  interface_patches_ = IntView1("gfm_patch_near_interfaces", mesh.num_local());
  for (int m = 0; m < nmat; ++m) {
    near_.push_back(IntView1("gfm_patch_near_material", mesh.num_local()));
    active_ids_.push_back(IntView1("gfm_active_patches", mesh.num_local()));
  }
  set_interface_laws(settings, h);
}

void GhostFluidSolver::set_interface_laws(const GhostFluidSettings& settings, double h) {
  const int nmat = count();
  for (int pair = 0; pair < max_material_pairs; ++pair) {
    laws_.bonded[pair] = true;
    laws_.cohesive_strength[pair] = 0;
  }
  std::vector<bool> given(max_material_pairs, false);
  for (const auto& law : settings.interfaces) {
    if (law.a < 0 || law.b < 0 || law.a >= nmat || law.b >= nmat || law.a == law.b)
      throw std::invalid_argument("GhostFluidSolver: interface between materials " + std::to_string(law.a) + " and " +
                                  std::to_string(law.b) + " of " + std::to_string(nmat));
    if (!(law.cohesive_strength >= 0))
      throw std::invalid_argument("GhostFluidSolver: negative cohesive strength");
    const int pair = material_pair(law.a, law.b);
    if (given[pair]) throw std::invalid_argument("GhostFluidSolver: a pair of materials given twice");
    given[pair] = true;
    laws_.bonded[pair] = law.bonded;
    laws_.cohesive_strength[pair] = law.cohesive_strength;
  }
  if (!(settings.contact_gap_cells > 0) || settings.contact_gap_cells > band_.probe_distance / h)
    throw std::invalid_argument("GhostFluidSolver: contact_gap_cells must be in (0, " +
                                std::to_string(band_.probe_distance / h) + "]");
  laws_.contact_gap = settings.contact_gap_cells * h;
  Real start = 0;
  for (int a = 0; a < nmat; ++a)
    for (int b = a + 1; b < nmat; ++b) {
      const int pair = material_pair(a, b);
      if (laws_.bonded[pair]) any_bond_ = true;
      else start = with_pair_unbonded(start, pair);
    }
  const PatchShape& s = mesh_.shape();
  laws_.state = Pack5("gfm_interface_state", mesh_.num_local(), 1, s.total(2), s.total(1), s.total(0));
  Kokkos::deep_copy(laws_.state, start);
  state_before_ = Pack5("gfm_interface_state_before", mesh_.num_local(), 1, s.total(2), s.total(1), s.total(0));
  phi_before_ = Pack5("gfm_levelsets_before_closure", mesh_.num_local(), nmat, s.total(2), s.total(1), s.total(0));
}

long GhostFluidSolver::mark_debonded_cells(const Pack5& out) const {
  return pbxshock::mark_debonded_cells(mesh_.shape(), mesh_.dx(), levelsets_.phi(), count(), laws_, interface_reach(), out);
}

void GhostFluidSolver::fill_ghosts() {
  // Each material's halos on its active patches only, after the first fill: a far patch's are
  // read by nothing (its cells are all deeper than the ghost band, which the extension sets to
  // the far state without probing), and a patch that turns active holds no cell of the band
  // yet (the selection's reach has two cells to spare), so its stale halos feed only cells the
  // next extension overwrites.
  // The first exchange fills every layer where the extension's probes read them (up to
  // gfm_ghost_layers out, from the patches that hold a ghost band: interface_patches_) and the
  // stencil layers elsewhere; the second only the stencil layers the stage reads. The deeper
  // ones are read by the next extension's probes alone, after the next first exchange.
  const bool every_patch = !ghosts_current_;
  const IntView1 deep = settings_.skip_far_patches ? interface_patches_ : IntView1();
  levelsets_.fill_ghosts();
  for (auto& solver : solvers_) solver->fill_ghosts(solver->conserved(), every_patch, GhostLayers::all, deep);
  for (int m = 0; m < count(); ++m)
    extend_ghost_states(mesh_.shape(), mesh_.dx(), levelsets_.phi(), device_, m, band_, laws_);
  for (auto& solver : solvers_) solver->fill_ghosts(solver->conserved(), every_patch, GhostLayers::stencil);
  ghosts_current_ = true;
}

double GhostFluidSolver::stable_dt() {
  // The active patches hold every cell that counts (phi >= -depth, inside their reach); the
  // step selects the same ones again from the same levelsets.
  select_active_patches();
  double dt = 1e300;
  for (int m = 0; m < count(); ++m) {
    MaterialCells cells;
    cells.phi = levelsets_.phi();
    cells.component = m;
    cells.ghost_depth = band_.depth;
    cells.patches = solvers_[m]->active_patches();
    dt = std::min(dt, solvers_[m]->stable_dt(cells));
  }
  return dt;
}

// After the levelsets moved: the bond state follows the interfaces, touching surfaces become
// contacts, and overlaps are clipped (the gap closure first, so a closed gap is a clean
// mid-surface before the clip compares the levelsets).
void GhostFluidSolver::close_interfaces() {
  const PatchShape& s = mesh_.shape();
  const Real reach = interface_reach();
  if (any_bond_) {
    exchange_bit_flags(mesh_.halo(), laws_.state);
    Kokkos::deep_copy(state_before_, laws_.state);
    carry_interface_state(s, mesh_.dx(), levelsets_.phi(), count(), laws_, reach, state_before_);
  }
  if (count() > 1) {
    Kokkos::deep_copy(phi_before_, levelsets_.phi());
    close_contact_gaps(s, mesh_.dx(), device_, laws_, reach, phi_before_, levelsets_.phi());
  }
  clip_overlapping_levelsets(s, levelsets_.phi());
}

void GhostFluidSolver::select_active_patches() {
  const bool refined = mesh_.tree().max_level() > 0;
  if (!settings_.skip_far_patches && !refined) return;
  // A cell a stage must update is real or becomes real within the step: within the ghost
  // band (whose cells the extension rewrites anyway) and two cells for the interface's motion
  // in one step (under half a cell at CFL 0.5) and a contact closure (half the gap).
  const Real reach = band_.depth + 2 * spacing_;
  for (int m = 0; m < count() && settings_.skip_far_patches; ++m) {
    mark_patches_near_material(mesh_.shape(), levelsets_.phi(), m, reach, near_[m]);
    solvers_[m]->set_active_patches(patch_set_from_flags(near_[m], active_ids_[m]));
  }
  // A ghost cell that probes (-depth <= phi_m < 0 at a fill) lay within two cells of that at
  // the step's start, for the same reasons; its probes read up to gfm_ghost_layers out, so only
  // its patch needs the deeper ghost layers.
  mark_patches_near_interfaces(mesh_.shape(), levelsets_.phi(), reach, 2 * spacing_, interface_patches_);
}

void GhostFluidSolver::check_interface_levels() const {
  // The ghost band, its probes and the contact gap are measured in the finest cells: a patch
  // that may hold a ghost band must be on the finest level. The levelset-band criterion keeps
  // every narrow band there, with a buffer of one patch (Simulation::regrid_flags); an
  // interface that outruns it between regrids stops the run here rather than be coupled on
  // coarser cells.
  auto near = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), interface_patches_);
  std::string where;
  for (int p = 0; p < mesh_.num_local() && where.empty(); ++p) {
    const int gid = mesh_.local_gids()[p];
    const int level = mesh_.tree().leaf(gid).level;
    if (near(p) && level < mesh_.tree().max_level())
      where = "patch " + std::to_string(gid) + " (level " + std::to_string(level) + " of " +
              std::to_string(mesh_.tree().max_level()) + ")";
  }
  int root;
  const std::string text = first_rank_text(where, &root);
  if (!text.empty())
    throw CollectiveRunError("an interface came within the ghost band of " + text +
                             ", coarser than the finest level: regrid more often (Refinement/regrid_every) or "
                             "widen the levelset band (Levelsets/band_cells)");
}

std::vector<int> GhostFluidSolver::active_patch_flags(int m) const {
  const PatchSet& set = solvers_[m]->active_patches();
  std::vector<int> flags(mesh_.num_local(), 1);
  if (set.all()) return flags;
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), set.flags);
  for (int p = 0; p < mesh_.num_local(); ++p) flags[p] = h(p) != 0;
  return flags;
}

int GhostFluidSolver::active_patch_count(int m) const {
  const PatchSet& set = solvers_[m]->active_patches();
  return set.all() ? mesh_.num_local() : set.count;
}

void GhostFluidSolver::step(double dt) {
  // Chemistry in each material's own cells only (its ghost band is rebuilt before it is read).
  bool reacts = false;
  for (int m = 0; m < count(); ++m) {
    solvers_[m]->react(0.5 * dt, levelsets_.phi(), m);
    reacts = reacts || solvers_[m]->material().reactive;
  }
  select_active_patches();
  // Once per step, here rather than in select_active_patches: stable_dt selected the same
  // patches from the same levelsets.
  if (mesh_.tree().max_level() > 0) check_interface_levels();
  double local_speed = 0, speed = 0;
  for (int stage = 0; stage < 3; ++stage) {
    // The ghosts of the last step's end are still current unless chemistry changed the state.
    if (stage > 0 || reacts || !ghosts_current_) fill_ghosts();
    for (int m = 0; m < count(); ++m) {
      material_velocity(mesh_.shape(), conserved(m), velocity_);
      levelsets_.stage_rate(m, velocity_);
      local_speed = std::max(local_speed, double(max_band_speed(mesh_.shape(), levelsets_.phi(), m, velocity_, levelsets_.band())));
    }
    for (auto& solver : solvers_) solver->stage(stage, dt);
    levelsets_.stage_combine(stage, dt);
  }
  levelsets_.end_step();
  close_interfaces();
  ++steps_;
  // The band beyond a material's ghost band holds its far state at rest, so those levelset
  // cells keep their values while the interface comes towards them. Once it has come half a
  // cell (the ghost band's 3.5 cells less ENO3's reach of 3), a cell outside the band could lie
  // within an ENO3 stencil of a real cell, and after 3.5 cells the contour would stall on it
  // and open a void gap. A reinitialization makes the band signed distances again. The travel
  // is bounded by the largest speed in the bands (all ranks) over the step; it reinitializes
  // when the next step, as long as this one, would pass the limit.
  MPI_Allreduce(&local_speed, &speed, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  const double step_travel = speed * dt / spacing_;
  travel_cells_ += step_travel;
  // The schedule counts from the last reinitialization, whatever caused it: counted from the
  // run's step, it followed a forced one by a step or two (void_collapse.xml: 128 of its 128).
  ++steps_since_reinit_;
  const bool scheduled = settings_.reinit_interval > 0 && steps_since_reinit_ >= settings_.reinit_interval;
  const bool travelled = travel_cells_ + step_travel > travel_limit_cells();
  if (scheduled || travelled) {
    ++reinits_;
    if (!scheduled) ++travel_reinits_;
    levelsets_.reinitialize_all();
    travel_cells_ = 0;
    steps_since_reinit_ = 0;
  }
  for (int m = 0; m < count(); ++m) solvers_[m]->react(0.5 * dt, levelsets_.phi(), m);
  // Current ghost bands (and levelset halos, after the clipping) for the next time step's
  // bound and for anyone reading the state.
  fill_ghosts();
}

}  // namespace pbxshock
