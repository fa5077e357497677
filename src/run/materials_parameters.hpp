// Deck interface of several materials on one mesh (issue 9): the `Materials` list of named
// materials, each a composition exactly like `Material` plus the Geometry shape it starts in
// and its own `Initial Condition`, and the `Interfaces` table of material pairs (bonded with a
// cohesive strength, or never bonded). Void is where no material's shape is.
#pragma once
#include <string>
#include <vector>

#include <Teuchos_ParameterList.hpp>

#include "geometry/shape_set.hpp"
#include "ic/initial_states.hpp"
#include "input/param_spec.hpp"
#include "material/material.hpp"

namespace pbxshock {

struct MaterialSetup {
  std::string name;
  MaterialModel model;
  std::string summary;  // what the material reader derived (lumped branches), for the log
  std::string region;   // the Geometry shape the material fills at t = 0 (its levelset > 0 inside)
  InitialCondition initial;
};

enum class BondKind { bonded, unbonded };

// One unordered material pair, a < b (indices into the materials list).
struct InterfaceSpec {
  int a = 0, b = 0;
  BondKind bond = BondKind::bonded;
  double cohesive_strength = 0;  // Pa; a bonded point debonds when the normal tension exceeds it
};

// Every pair of materials, with the deck's entries and the default (bonded, no cohesion) for
// the pairs it does not list.
struct InterfaceTable {
  std::vector<InterfaceSpec> pairs;
  const InterfaceSpec& between(int a, int b) const;
};

// The levelsets' transport and reinitialization (used with Materials only).
struct LevelsetControl {
  double band_cells = 8;      // narrow band half-width, cells
  int reinit_interval = 5;    // at most this many steps between reinitializations; 0: no schedule
  int reinit_iterations = 10; // pseudo-time steps per reinitialization
  double reinit_cfl = 0.3;    // pseudo-time step / cell size
  double contact_gap_cells = 0.5;  // surfaces closer than this touch
  bool skip_far_patches = true;    // update a material only where its levelset reaches
};

ListSpec materials_parameters();
ListSpec interfaces_parameters();
ListSpec levelset_parameters();
LevelsetControl read_levelset_control(const Teuchos::ParameterList& p);

// The validated `Materials` list (InputError naming the material and parameter otherwise).
std::vector<MaterialSetup> read_materials(const Teuchos::ParameterList& materials, const ShapeSet& geometry, int dim,
                                          double end_time);
InterfaceTable read_interfaces(const Teuchos::ParameterList& interfaces, const std::vector<MaterialSetup>& materials);

}  // namespace pbxshock
