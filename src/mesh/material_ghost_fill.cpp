// One material's ghost fill (mesh/material_ghost_fill.hpp): the halo exchange in its layout
// and with its inflow states, then the free-surface release with its EOS.
#include "mesh/material_ghost_fill.hpp"

#include "core/scoped_assignment.hpp"
#include "ghost/free_surface_ghosts.hpp"
#include "mesh/halo_plan.hpp"

namespace pbxshock {

MaterialGhostFill material_ghost_fill(const Mesh& mesh, const FluxModel& model) {
  MaterialGhostFill rule;
  rule.model = model;
  rule.free_surfaces = mesh.boundaries().any(BoundaryKind::free_surface);
  return rule;
}

void fill_material_ghosts(HaloPlan& plan, const Pack5& u, const MaterialGhostFill& rule, const IntView1& only_patches,
                          GhostLayers layers, const IntView1& deep_patches) {
  {
    // The material's inflow states for this exchange; the mesh's are put back after it, even
    // when it throws (the plan is shared).
    const ScopedAssignment inflow(plan.map.side_inflow, rule.side_inflow.data() ? rule.side_inflow : plan.map.side_inflow);
    exchange_halos(plan, u, rule.model.vars, only_patches, layers, deep_patches);
  }
  if (rule.free_surfaces) apply_free_surface_ghosts(plan.map, rule.model, u, layers);
}

}  // namespace pbxshock
