// Everything a run needs, read from a validated deck. Each module declares its sublist
// (`*_parameters()`) and reads it (`read_*`); deck_schema() puts the declarations together.
#pragma once
#include <string>
#include <vector>

#include <Teuchos_ParameterList.hpp>

#include "flux/split_flux_divergence.hpp"
#include "ic/initial_states.hpp"
#include "input/param_spec.hpp"
#include "mesh/boundary.hpp"
#include "material/material.hpp"
#include "mesh/mesh.hpp"

namespace pbxshock {

struct TimeControl {
  double end_time = 0.2;   // s
  long max_steps = 1000000;
  double cfl = 0.5;
  double max_dt = 0;            // s; 0: no limit beyond the stability limits
  double max_wall_seconds = 0;  // 0: no limit
};

struct ProbeSpec {
  std::string name;
  double start[3] = {0, 0, 0}, end[3] = {0, 0, 0};
  int points = 2;
  int every = 1;  // steps
};

struct OutputConfig {
  std::string directory = "output";
  double field_interval = 0;  // s; 0: initial and final fields only
  int history_every = 1;       // steps
  int progress_every = 10;     // steps
  int checkpoint_every = 0;    // steps; 0: only the final checkpoint
  std::string restart_from;    // checkpoint file, "" for a fresh start
  std::vector<ProbeSpec> probes;
};

struct RunConfig {
  TimeControl time;
  SchemeParams scheme;
  MeshSpec mesh;
  BoundaryConditions boundaries;
  MaterialModel material;
  std::string material_summary;  // what the reader derived (lumped branches), for the log
  InitialCondition initial;
  OutputConfig output;
};

ListSpec deck_schema();
// Validates `user` against deck_schema(), returns the defaulted list in `defaulted`.
RunConfig read_run_config(const Teuchos::ParameterList& user, Teuchos::ParameterList* defaulted = nullptr);

// Module declarations and readers (each in its own file next to the module it configures).
ListSpec time_parameters();
TimeControl read_time(const Teuchos::ParameterList& p);
ListSpec numerics_parameters();
SchemeParams read_numerics(const Teuchos::ParameterList& p);
ListSpec mesh_parameters();
MeshSpec read_mesh(const Teuchos::ParameterList& p);
ListSpec boundary_parameters();
BoundaryConditions read_boundaries(const Teuchos::ParameterList& p, int dim);
ListSpec material_parameters();
// dim fixes the stress layout; end_time the Maxwell lumping; summary receives a log line.
MaterialModel read_material(const Teuchos::ParameterList& p, int dim, double end_time, std::string* summary);
ListSpec initial_condition_parameters();
InitialCondition read_initial_condition(const Teuchos::ParameterList& p, const MaterialModel& material, int dim);
ListSpec output_parameters();
OutputConfig read_output(const Teuchos::ParameterList& out, const Teuchos::ParameterList& probes, const MeshSpec& mesh);

}  // namespace pbxshock
