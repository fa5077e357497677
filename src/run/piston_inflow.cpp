// Piston inflow states from the Hugoniot of the material's EOS.
#include "run/piston_inflow.hpp"

#include "core/error.hpp"
#include "eos/hugoniot.hpp"
#include "ic/set_initial_state.hpp"
#include "input/param_spec.hpp"
#include "run/materials_parameters.hpp"

namespace pbxshock {

namespace {
// A point just inside the middle of a side: where the state a piston pushes on is read.
void side_middle(const MeshSpec& mesh, int side, Real x[3]) {
  const int d = side / 2;
  for (int c = 0; c < 3; ++c) x[c] = 0.5 * (mesh.lo[c] + mesh.hi[c]);
  const Real inside = 1e-9 * (mesh.hi[d] - mesh.lo[d]);
  x[d] = side % 2 == 0 ? mesh.lo[d] + inside : mesh.hi[d] - inside;
}
}  // namespace

void set_piston_inflow_states(BoundaryConditions& bc, const MaterialModel& m, const InitialCondition& ic,
                              const MeshSpec& mesh, int only_side) {
  for (int side = 0; side < 2 * mesh.dim; ++side) {
    if (bc.kind[side] != BoundaryKind::piston || !bc.hugoniot_inflow) continue;
    if (only_side >= 0 && side != only_side) continue;
    const int d = side / 2;
    const bool low = side % 2 == 0;
    Real x[3];
    side_middle(mesh, side, x);
    const FlowState s = initial_state(ic, x);
    const Real e0 = initial_specific_energy(m, s);
    // The piston's speed relative to the material, into the domain.
    const Real inward = low ? s.u[d] : -s.u[d];
    const Real up = bc.piston_speed[side] - inward;
    if (!(up > 0)) continue;
    const HugoniotState h = hugoniot_state(m.eos, s.rho, e0, up);
    if (!h.found)
      throw InputError(std::string("Boundary/piston_speed: the material's EOS has no shocked state for a piston at ") +
                       number_text(up) + " m/s relative to the initial state at the " + side_name(side) +
                       " side (density " + number_text(s.rho) + " kg/m3); use Boundary/piston_inflow = zero_gradient");
    bc.inflow_density[side] = h.rho;
    bc.inflow_energy[side] = h.e;
  }
}

std::array<int, 6> set_piston_inflow_states(BoundaryConditions& bc, const std::vector<MaterialSetup>& materials,
                                            const ShapeSet& geometry, const MeshSpec& mesh) {
  std::array<int, 6> owner{-1, -1, -1, -1, -1, -1};
  for (int side = 0; side < 2 * mesh.dim; ++side) {
    if (bc.kind[side] != BoundaryKind::piston) continue;
    Real x[3];
    side_middle(mesh, side, x);
    int which = -1;
    for (int m = 0; m < int(materials.size()) && which < 0; ++m)
      if (geometry.program(materials[m].region).inside(x[0], x[1])) which = m;
    if (which < 0)
      throw InputError(std::string("Boundary/") + side_name(side) + ": a piston side in void (no material's region holds "
                       "the middle of that side); a piston needs a material to push");
    owner[side] = which;
    set_piston_inflow_states(bc, materials[which].model, materials[which].initial, mesh, side);
  }
  return owner;
}

}  // namespace pbxshock
