// Everything a run needs, read from a validated deck: RunConfig gathers the modules' configs,
// deck_schema() their sublist declarations, read_run_config() validates a deck and reads each
// sublist with its module's reader. Each module declares and reads its own sublist in a
// *_parameters file next to it (src/mesh, src/solver, src/io, src/run); this header only
// aggregates them.
#pragma once
#include <array>
#include <string>
#include <vector>

#include <Teuchos_ParameterList.hpp>

#include "input/param_spec.hpp"
#include "io/output_parameters.hpp"
#include "mesh/boundary_parameters.hpp"
#include "mesh/mesh_parameters.hpp"
#include "mesh/refinement_parameters.hpp"
#include "run/initial_condition_parameters.hpp"
#include "run/materials_parameters.hpp"
#include "run/time_parameters.hpp"
#include "solver/material_parameters.hpp"
#include "solver/numerics_parameters.hpp"

namespace pbxshock {

struct RunConfig {
  TimeControl time;
  SchemeParams scheme;
  MeshSpec mesh;
  RefinementSpec refinement;  // used when mesh.max_level > 0
  BoundaryConditions boundaries;
  MaterialModel material;
  std::string material_summary;  // what the reader derived (lumped branches), for the log
  InitialCondition initial;
  OutputConfig output;
  // A deck with `Materials` (several materials and void): then `material` and `initial` are
  // unused, and `geometry` holds the shapes the materials fill. Empty for a `Material` deck.
  std::vector<MaterialSetup> materials;
  InterfaceTable interfaces;
  LevelsetControl levelsets;
  std::array<int, 6> piston_material{-1, -1, -1, -1, -1, -1};  // the material each piston side pushes
  ShapeSet geometry{{}, "Geometry"};
};

ListSpec deck_schema();
// Validates `user` against deck_schema(), returns the defaulted list in `defaulted`.
RunConfig read_run_config(const Teuchos::ParameterList& user, Teuchos::ParameterList* defaulted = nullptr);

}  // namespace pbxshock
