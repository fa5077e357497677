// The deck schema as a whole, and the one entry point that validates and reads a deck.
#include "run/run_config.hpp"

#include "core/error.hpp"
#include "geometry/geometry_parameters.hpp"
#include "input/validate.hpp"
#include "run/piston_inflow.hpp"

namespace pbxshock {

ListSpec deck_schema() {
  ListSpec s;
  s.name = "pbxshock";
  s.doc = "A pbxshock input deck.";
  s.sublist(time_parameters())
      .sublist(numerics_parameters())
      .sublist(mesh_parameters())
      .sublist(boundary_parameters())
      .sublist(material_parameters())
      .sublist(initial_condition_parameters())
      .sublist(geometry_parameters())
      .sublist(materials_parameters())
      .sublist(interfaces_parameters());
  const ListSpec out = output_parameters();
  for (const auto& sub : out.sublists) s.sublist(sub);  // Output and Probes
  return s;
}

RunConfig read_run_config(const Teuchos::ParameterList& user, Teuchos::ParameterList* defaulted) {
  const Teuchos::ParameterList p = validate_and_default(user, deck_schema());
  RunConfig c;
  c.time = read_time(p.sublist("Time"));
  c.scheme = read_numerics(p.sublist("Numerics"));
  c.mesh = read_mesh(p.sublist("Mesh"));
  c.boundaries = read_boundaries(p.sublist("Boundary"), c.mesh.dim);
  c.geometry = read_geometry(p.sublist("Geometry"));
  const bool several = p.sublist("Materials").numParams() > 0;
  if (several) {
    if (user.isSublist("Material"))
      throw InputError("Material: give either Material (one material filling the domain) or Materials (several), not both");
    if (user.isSublist("Initial Condition"))
      throw InputError("Initial Condition: with Materials, each material has its own (Materials/<name>/Initial Condition)");
    c.materials = read_materials(p.sublist("Materials"), c.geometry, c.mesh.dim, c.time.end_time);
    c.interfaces = read_interfaces(p.sublist("Interfaces"), c.materials);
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
