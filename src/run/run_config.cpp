// The deck schema as a whole, and the one entry point that validates and reads a deck.
#include "run/run_config.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "geometry/geometry_parameters.hpp"
#include "input/validate.hpp"
#include "run/piston_inflow.hpp"
#include "solver/ghost_fluid_solver.hpp"

namespace pbxshock {

ListSpec deck_schema() {
  ListSpec s;
  s.name = "pbxshock";
  s.doc = "A pbxshock input deck.";
  s.sublist(time_parameters())
      .sublist(numerics_parameters())
      .sublist(mesh_parameters())
      .sublist(refinement_parameters())
      .sublist(boundary_parameters())
      .sublist(material_parameters())
      .sublist(initial_condition_parameters())
      .sublist(geometry_parameters())
      .sublist(materials_parameters())
      .sublist(interfaces_parameters())
      .sublist(levelset_parameters());
  const ListSpec out = output_parameters();
  for (const auto& sub : out.sublists) s.sublist(sub);  // Output and Probes
  return s;
}

namespace {

// What the ghost-fluid solver needs of the mesh, as deck errors.
void check_multi_material_mesh(const MeshSpec& m) {
  if (m.dim != 2)
    throw InputError("Mesh/dimensions: " + std::to_string(m.dim) + "; Materials run in 2D only in this version (the "
                     "geometry's shapes are 2D)");
  const double h0 = (m.hi[0] - m.lo[0]) / double(m.cells[0]), h1 = (m.hi[1] - m.lo[1]) / double(m.cells[1]);
  if (std::fabs(h0 - h1) > 1e-9 * std::max(h0, h1))
    throw InputError("Mesh: cells of " + number_text(h0) + " x " + number_text(h1) +
                     " m; with Materials the cells must be square (the ghost band is measured in one spacing)");
  for (int d = 0; d < m.dim; ++d)
    if (m.patch_cells[d] < gfm_ghost_layers)
      throw InputError(std::string("Mesh/patch_cells_") + "xyz"[d] + ": " + std::to_string(m.patch_cells[d]) +
                       "; with Materials a patch needs at least " + std::to_string(gfm_ghost_layers) +
                       " cells per direction (the ghost-fluid method fills 6 ghost layers)");
}

}  // namespace

RunConfig read_run_config(const Teuchos::ParameterList& user, Teuchos::ParameterList* defaulted) {
  const Teuchos::ParameterList p = validate_and_default(user, deck_schema());
  RunConfig c;
  c.time = read_time(p.sublist("Time"));
  c.scheme = read_numerics(p.sublist("Numerics"));
  c.mesh = read_mesh(p.sublist("Mesh"));
  const bool several = p.sublist("Materials").numParams() > 0;
  c.refinement = read_refinement(p.sublist("Refinement"), c.mesh, several, c.time.cfl);
  c.boundaries = read_boundaries(p.sublist("Boundary"), c.mesh.dim);
  c.geometry = read_geometry(p.sublist("Geometry"));
  if (several) {
    if (user.isSublist("Material"))
      throw InputError("Material: give either Material (one material filling the domain) or Materials (several), not both");
    if (user.isSublist("Initial Condition"))
      throw InputError("Initial Condition: with Materials, each material has its own (Materials/<name>/Initial Condition)");
    c.materials = read_materials(p.sublist("Materials"), c.geometry, c.mesh.dim, c.time.end_time);
    c.interfaces = read_interfaces(p.sublist("Interfaces"), c.materials);
    c.levelsets = read_levelset_control(p.sublist("Levelsets"));
    check_multi_material_mesh(c.mesh);
    c.mesh.ghost_layers = gfm_ghost_layers;
    c.piston_material = set_piston_inflow_states(c.boundaries, c.materials, c.geometry, c.mesh);
  } else {
    if (p.sublist("Interfaces").numParams() > 0)
      throw InputError("Interfaces: pairs given, but the deck has no Materials to pair");
    if (!c.geometry.shapes().empty())
      throw InputError("Geometry: shapes given, but only Materials fill shapes (this deck has one Material filling the domain)");
    c.material = read_material(p.sublist("Material"), c.mesh.dim, c.time.end_time, &c.material_summary);
    c.initial = read_initial_condition(p.sublist("Initial Condition"), c.material, c.mesh.dim);
    set_piston_inflow_states(c.boundaries, c.material, c.initial, c.mesh);
  }
  c.output = read_output(p.sublist("Output"), p.sublist("Probes"), c.mesh);
  if (defaulted) *defaulted = p;
  return c;
}

}  // namespace pbxshock
