// One material's ghost fill (mesh/material_ghost_fill.hpp): the halo exchange in its layout
// and with its inflow states, then the free-surface release with its EOS.
#include "mesh/material_ghost_fill.hpp"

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
  // The mesh's inflow is put back even when the exchange throws (the plan is shared).
  struct RestoreInflow {
    GhostMap& map;
    RealView1 inflow;
    ~RestoreInflow() { map.side_inflow = inflow; }
  } restore{plan.map, plan.map.side_inflow};
  if (rule.side_inflow.data()) plan.map.side_inflow = rule.side_inflow;
  exchange_halos(plan, u, rule.model.vars, only_patches, layers, deep_patches);
  plan.map.side_inflow = restore.inflow;
  if (rule.free_surfaces) apply_free_surface_ghosts(plan.map, rule.model, u, layers);
}

}  // namespace pbxshock
