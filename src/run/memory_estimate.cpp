// The memory estimate, item by item. Counts are doubles: a deck may describe a mesh whose
// byte count overflows every integer type, and the estimate exists to say so.
#include "run/memory_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "amr/flux_correction.hpp"
#include "core/variables.hpp"
#include "flux/transported_variables.hpp"
#include "ghost/ghost_map.hpp"
#include "mesh/replicated_forest.hpp"
#include "output/composite_fields.hpp"
#include "output/derived_fields.hpp"
#include "stress/stress_rate.hpp"

namespace pbxshock {

namespace {

// std::unordered_map's node (libstdc++): the next link, the value and the cached hash; malloc
// adds 8 bytes and rounds to 16. Each node also has about one 8-byte bucket slot.
double hash_node_bytes(double value_bytes) { return std::ceil((8 + value_bytes + 8 + 8) / 16) * 16 + 8; }

// Kokkos' allocation for a View: its span rounded up to 8 bytes (51 ints take 208), and 128
// bytes for an empty one (this Kokkos still makes an allocation record for it; both measured
// by the unit test's allocation callbacks).
double view_bytes(double bytes) { return bytes > 0 ? std::ceil(bytes / 8) * 8 : 128; }

// HydroSolver allocates cell temperatures when conduction or the melt switch needs them
// (needs_temperature in src/solver/hydro_solver.cpp; the unit test catches a divergence).
bool needs_temperature(const MaterialModel& m) { return m.conduction || m.strength.melt.enabled; }

}  // namespace

double MemoryEstimate::per_rank() const {
  double persistent = 0, transient = 0;
  for (const auto& i : items) {
    if (i.transient) transient = std::max(transient, i.bytes);
    else persistent += i.bytes;
  }
  return persistent + transient;
}

double MemoryEstimate::views() const {
  double b = 0;
  for (const auto& i : items)
    if (i.view && !i.transient) b += i.bytes;
  return b;
}

double MemoryEstimate::item(const std::string& what) const {
  for (const auto& i : items)
    if (i.what == what) return i.bytes;
  return 0;
}

double mesh_patches(const MeshSpec& m) {
  double p = 1;
  for (int d = 0; d < m.dim; ++d) p *= double(m.cells[d] / m.patch_cells[d]);
  return p;
}

long patches_of_rank(long total, int nranks, int rank) {
  // gid g belongs to rank floor(g * nranks / total): rank r holds [ceil(r T / n), ceil((r+1) T / n)).
  const auto first = [&](long r) { return (r * total + nranks - 1) / nranks; };
  return first(rank + 1L) - first(rank);
}

MemoryEstimate estimate_memory(const MeshSpec& mesh, const MaterialModel& material, const std::vector<ProbeSpec>& probes,
                               int nranks, double np, const MeshTableSizes* tables) {
  double cells = 1, interior = 1;  // per patch, with ghosts and without
  for (int d = 0; d < 3; ++d) {
    const double n = d < mesh.dim ? mesh.patch_cells[d] : 1;
    const double ng = d < mesh.dim ? (mesh.ghost_layers > 0 ? mesh.ghost_layers : eno3_ghosts) : 0;
    cells *= n + 2 * ng;
    interior *= n;
  }
  const double ghosts = cells - interior, real = sizeof(Real), nvar = material.vars.nvar;
  const double nfields = double(output_fields(material).size());
  MemoryEstimate e;
  e.patches = mesh_patches(mesh);
  e.local_patches = np;
  auto view = [&](const std::string& what, double bytes) { e.items.push_back({what, bytes, true, false}); };
  auto host = [&](const std::string& what, double bytes) { e.items.push_back({what, bytes, false, false}); };
  auto transient = [&](const std::string& what, double bytes, bool is_view) {
    e.items.push_back({what, bytes, is_view, true});
  };

  // HydroSolver: conserved state and its levelset (StatePacks), the RK3 copies u0 and du, and
  // the cell temperatures, conductivities and viscosities; Simulation: the output fields. All over ghosts too.
  view("conserved state", np * nvar * cells * real);
  view("levelset", np * 1 * cells * real);
  view("RK3 stages", 2 * np * nvar * cells * real);
  if (needs_temperature(material)) view("cell temperatures", np * cells * real);
  if (material.reactive) view("patch chemistry substeps", np * sizeof(long));
  if (material.conduction) view("cell conductivities", np * cells * real);
  if (has_variable_viscosity(material)) view("cell viscosities", np * cells * real);
  view("output fields", np * nfields * cells * real);

  // Mesh: the replicated forest (every rank holds every patch's location and its hash entry),
  // this rank's patch list and geometry, and the halo plan (one ghost-map entry per ghost cell).
  host("patch tree", e.patches * (sizeof(LogicalLocation) + hash_node_bytes(sizeof(std::pair<const LogicalLocation, int>))));
  host("patch geometry", np * (sizeof(int) + sizeof(PatchGeometry)));
  view("patch geometry views", view_bytes(np * 3 * real) + view_bytes(np * real));  // dx and the cell volume
  // A uniform mesh copies every ghost cell and prolongs none.
  MeshTableSizes uniform;
  uniform.ghost_entries = long(np * ghosts);
  const MeshTableSizes& t = tables ? *tables : uniform;
  const double entries = double(t.ghost_entries);
  // + piston velocities and inflow states, the prolongation table and its groups, and the
  // coarse buffer (the halo layout's values per cell: this material's with one).
  view("ghost map", view_bytes(entries * ghost_col::count * sizeof(int)) + view_bytes(6 * real) + view_bytes(12 * real) +
                        view_bytes(double(t.prolongations) * prolong_col::count * sizeof(int)) +
                        view_bytes(double(t.prolongation_groups) * sizeof(int)) +
                        view_bytes(double(t.coarse_cells) * nvar * real));
  // The flux correction plan: its entry and send lists (its buffers are allocated only where
  // messages are); with work, the boundary face fluxes of every direction the solver stores.
  view("flux correction plan", view_bytes(double(t.flux_entries) * flux_fix_col::count * sizeof(int)) +
                                   view_bytes(double(t.flux_sends) * flux_send_col::count * sizeof(int)));
  if (t.flux_work()) {
    // (patch, side, transported variable, a, b): a and b the cells across the direction, as
    // boundary_face_fluxes (flux/split_flux_divergence.hpp) shapes them.
    auto n = [&](int d) { return d < mesh.dim ? double(mesh.patch_cells[d]) : 1.0; };
    double faces = 0;
    for (int d = 0; d < mesh.dim; ++d)
      faces += view_bytes(np * 2 * transported_variables(material.vars).count * (d == 0 ? n(1) : n(0)) * (d == 2 ? n(1) : n(2)) * real);
    view("flux correction faces", faces);
  }
  const double remote = nranks > 1 ? entries : 0;  // upper bound
  view("halo buffers", view_bytes(remote * 3 * sizeof(int)) + 2 * view_bytes(remote * nvar * real));
  // While the plan is built: its entry list on the host (vector growth may double it), the
  // patch index, and the remote bookkeeping.
  transient("halo plan construction",
            2 * entries * ghost_col::count * sizeof(int) + e.patches * sizeof(int) + 2 * remote * (sizeof(size_t) + 2 * sizeof(int)),
            false);

  // Line probes: the sampled cells and their values, the point coordinates on the host, and
  // two reduction buffers per sample.
  double probe_views = 0, probe_host = 0, probe_sample = 0;
  for (const auto& p : probes) {
    probe_views += view_bytes(p.points * 4 * sizeof(int)) + view_bytes(p.points * nfields * real);
    probe_host += p.points * (4 * real + sizeof(int));
    probe_sample = std::max(probe_sample, 2 * p.points * nfields * real);
  }
  if (!probes.empty()) {
    view("probes", probe_views);
    host("probe points", probe_host);
    transient("probe sample buffers", probe_sample, false);
  }

  // One output write: the interior of one variable of every local patch, plus host copies of
  // the packs where the packs live in device memory.
  double write = np * interior * real;
  if (!Kokkos::SpaceAccessibility<Kokkos::HostSpace, MemSpace>::accessible) write += np * std::max(nvar, nfields) * cells * real;
  transient("output write buffer", write, false);
  transient("initial-condition corners", np * 3 * real, true);
  return e;
}

MemoryEstimate estimate_run_memory(const RunConfig& c, int nranks, double np, const MeshTableSizes* tables) {
  if (c.materials.empty()) return estimate_memory(c.mesh, c.material, c.output.probes, nranks, np, tables);
  // Several materials: the mesh, halo and probe items of the widest material, then each
  // material's solver and output packs, the levelsets and the composite output.
  const MaterialModel* widest = &c.materials[0].model;
  for (const auto& m : c.materials)
    if (m.model.vars.nvar > widest->vars.nvar) widest = &m.model;
  MemoryEstimate e;
  const char* per_material[] = {"conserved state", "levelset", "RK3 stages", "cell temperatures", "cell conductivities", "cell viscosities",
                                "patch chemistry substeps", "flux correction faces", "output fields"};
  std::vector<std::vector<OutputField>> material_fields;
  for (const auto& m : c.materials) {
    const MemoryEstimate one = estimate_memory(c.mesh, m.model, {}, nranks, np, tables);
    for (const char* what : per_material)
      if (one.item(what) > 0) e.items.push_back({m.name + ": " + what, one.item(what), true, false});
    material_fields.push_back(output_fields(m.model));
  }
  std::vector<std::vector<int>> composite_map;
  const double composite_fields = double(composite_field_list(material_fields, composite_map).size());
  const MemoryEstimate shared = estimate_memory(c.mesh, *widest, c.output.probes, nranks, np, tables);
  e.patches = shared.patches;
  e.local_patches = shared.local_patches;
  for (const auto& item : shared.items) {
    bool solver_item = false;
    for (const char* what : per_material) solver_item = solver_item || item.what == what;
    if (!solver_item) e.items.push_back(item);
  }
  // Levelsets: the field, its stage start, rate and distance estimate per material; one
  // material's velocity; the composite output fields (the union of the materials' fields and
  // the material id) and which material field each one takes.
  const double cells = shared.item("conserved state") / (widest->vars.nvar * sizeof(Real));
  const double nmat = double(c.materials.size()), real = sizeof(Real), id = sizeof(int);
  auto view = [&](const std::string& what, double bytes) { e.items.push_back({what, bytes, true, false}); };
  view("levelsets", 4 * nmat * cells * real);
  view("levelset velocity", c.mesh.dim * cells * real);
  view("composite output fields", (composite_fields + 1) * cells * real);
  view("composite field map", view_bytes(nmat * composite_fields * id));
  // The ghost-fluid solver: the interface laws' state and its copy before the contact closure,
  // the levelsets' copy before it, the debonded field the run writes, and the small tables:
  // every material's piston inflow (12 values) and far state (the widest material's count),
  // the patch lists (near each material and its active ids, near an interface, near a contour
  // twice) and the levelsets' cell-centre origins (3 per patch).
  view("interface laws' state", 2 * cells * real);
  view("levelsets before contact closure", nmat * cells * real);
  view("debonded field", cells * real);
  const double list = view_bytes(np * id);
  view("ghost-fluid tables", nmat * view_bytes(12 * real) + view_bytes(nmat * widest->vars.nvar * real) +
                                 (2 * nmat + 3) * list + view_bytes(np * 3 * real));
  return e;
}

double estimate_total_run_memory(const RunConfig& c, int nranks) {
  const double T = mesh_patches(c.mesh), n = nranks, small = std::floor(T / n), larger = std::fmod(T, n);
  return (n - larger) * estimate_run_memory(c, nranks, small).per_rank() +
         larger * estimate_run_memory(c, nranks, small + 1).per_rank();
}

double estimate_total_memory(const MeshSpec& mesh, const MaterialModel& material, const std::vector<ProbeSpec>& probes,
                             int nranks) {
  // The block partition gives each rank floor(T/n) or ceil(T/n) patches, T mod n of them the larger.
  const double T = mesh_patches(mesh), n = nranks, small = std::floor(T / n), larger = std::fmod(T, n);
  return (n - larger) * estimate_memory(mesh, material, probes, nranks, small).per_rank() +
         larger * estimate_memory(mesh, material, probes, nranks, small + 1).per_rank();
}

std::string byte_text(double bytes) {
  const char* units[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB", "ZB", "YB"};
  int u = 0;
  while (bytes >= 999.5 && u < 8) { bytes /= 1000; ++u; }
  char buf[48];
  if (u == 0) std::snprintf(buf, sizeof(buf), "%.0f B", bytes);
  else std::snprintf(buf, sizeof(buf), bytes < 9.995 ? "%.2f %s" : bytes < 99.95 ? "%.1f %s" : "%.0f %s", bytes, units[u]);
  return buf;
}

}  // namespace pbxshock
