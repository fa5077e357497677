// Deck interface of adaptive refinement: the Refinement sublist (regrid interval, criteria
// and their thresholds, a static box), read into a RefinementSpec. How deep the tree may go
// is Mesh/max_level (MeshSpec::max_level); without it none of this applies.
#pragma once
#include <array>

#include <Teuchos_ParameterList.hpp>

#include "input/param_spec.hpp"
#include "mesh/mesh.hpp"

namespace pbxshock {

struct RefinementSpec {
  int regrid_every = 5;         // steps between regrids
  double density_jump = 0.1;    // relative jump between neighbouring cells (0: off)
  double pressure_jump = 0;     // Pa (0: off)
  double temperature = 0;       // K (0: off)
  double temperature_reference = 298.15;  // K: where the temperature's score is 0
  double coarsen_fraction = 0.25;  // a patch is released below this fraction of every threshold
  int buffer_cells = 0;         // buffer around hot cells, in cells (0: one whole patch)
  bool has_box = false;         // a static region kept on the finest level
  std::array<double, 3> box_lo{0, 0, 0}, box_hi{0, 0, 0};  // m
};

ListSpec refinement_parameters();
// Validates the criteria against the mesh (at least one criterion or the box when the mesh
// may refine, unless interfaces_refine: a Materials deck, whose levelset bands always refine;
// the box inside the domain) and a buffer in cells against how far a front moves between
// regrids (cfl cells per step, at most).
RefinementSpec read_refinement(const Teuchos::ParameterList& p, const MeshSpec& mesh, bool interfaces_refine = false,
                               double cfl = 0);

}  // namespace pbxshock
