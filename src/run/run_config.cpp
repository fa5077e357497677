// The deck schema as a whole, and the one entry point that validates and reads a deck.
#include "run/run_config.hpp"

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
      .sublist(initial_condition_parameters());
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
  c.material = read_material(p.sublist("Material"), c.mesh.dim, c.time.end_time, &c.material_summary);
  c.initial = read_initial_condition(p.sublist("Initial Condition"), c.material, c.mesh.dim);
  set_piston_inflow_states(c.boundaries, c.material, c.initial, c.mesh);
  c.output = read_output(p.sublist("Output"), p.sublist("Probes"), c.mesh);
  if (defaulted) *defaulted = p;
  return c;
}

}  // namespace pbxshock
