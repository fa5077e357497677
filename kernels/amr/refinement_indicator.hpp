// The refinement indicator of each patch: how far its cells exceed the deck's refinement
// thresholds (Refinement: density and pressure jumps between neighbouring cells, which mark
// shocks and contacts, and the temperature, which marks reaction fronts). A score above 1
// asks for the finest level; the regrid (src/mesh/refinement_flags.hpp) turns scores into
// flags.
#pragma once
#include "core/patch_shape.hpp"
#include "core/types.hpp"

namespace pbxshock {

// What the criteria read and their thresholds. The density comes from the state pack with its
// ghost cells filled (variable density_var), so that a jump across a patch face counts: an
// initial discontinuity on a patch face would otherwise be seen by neither patch. Pressure and
// temperature come from the output fields (their index in the pack; -1: criterion off), inside
// each patch, and the levelsets inside each patch too. A criterion whose threshold is 0 is off.
struct RefinementCriteria {
  int density_var = -1, pressure_field = -1, temperature_field = -1;
  Real density_jump = 0;   // relative: |rho_a - rho_b| / min(rho_a, rho_b)
  Real pressure_jump = 0;  // Pa: |p_a - p_b|
  Real temperature = 0;    // K: T above it refines
  // K: where the temperature's score is 0. The score (T - reference) / (temperature - reference)
  // is above 1 where T is above the threshold, and below a coarsening fraction f where T is
  // within f of the threshold's excess over the reference. Scored as T / temperature, the
  // ambient 298 K scored 0.37 against a threshold of 800 K, above the default f of 0.25, so no
  // patch ever coarsened (docs/refinement.md).
  Real temperature_reference = 0;
  // The levelsets (patch, component, k, j, i) whose narrow bands must lie on the finest level:
  // a cell where some |phi| < interface_band scores 2 (empty or 0: off). The ghost-fluid
  // method needs every interface there (solver/ghost_fluid_solver.hpp).
  Pack5 levelsets;
  Real interface_band = 0;
};

// Per patch: the largest of indicator / threshold over the criteria that are on (0 when none
// is), over its interior cells: the density jump to each face neighbour of `state` (ghosts
// included: at the domain boundary, the boundary's ghost state), the pressure jump to each
// face neighbour inside the patch in `fields` (patch, field, k, j, i), the temperature.
RealView1 refinement_scores(const PatchShape& shape, const Pack5& state, const Pack5& fields,
                            const RefinementCriteria& criteria);

// The same scores, and where in each patch the hot cells (a score above 1) lie: hot_cells(p,
// 2d) and hot_cells(p, 2d + 1) are the first and last interior index, from 0, of a hot cell
// along axis d (lower > upper when the patch has none). The regrid's buffer measures from
// them (mesh/refinement_flags.hpp).
struct RefinementScores {
  RealView1 score;
  IntView2 hot_cells;  // (patch, 6)
};
RefinementScores refinement_scores_and_hot_cells(const PatchShape& shape, const Pack5& state, const Pack5& fields,
                                                 const RefinementCriteria& criteria);

}  // namespace pbxshock
