// Deck interface of the physical boundary conditions.
#include "mesh/boundary_parameters.hpp"

#include "core/error.hpp"

namespace pbxshock {

ListSpec boundary_parameters() {
  ListSpec s;
  s.name = "Boundary";
  s.doc = "Boundary condition of each side of the domain. `piston` drives material into the domain with the "
          "speed `piston_speed` normal to that side, in the state `piston_inflow` chooses (the supported shock of SPEC §5). "
          "`free_surface` borders void: zero normal and shear traction, material may leave through it (docs/numerics.md).";
  const std::vector<std::string> kinds{"outflow", "reflecting", "periodic", "piston", "free_surface"};
  for (int side = 0; side < 6; ++side)
    s.choice(side_name(side), "outflow", kinds, std::string("Condition on the ") + side_name(side) + " side.");
  s.real("piston_speed", 0, "m/s", "Speed of the material pushed in through every `piston` side (Up).", 0);
  s.choice("piston_inflow", "rankine_hugoniot", {"rankine_hugoniot", "zero_gradient"},
           "State of the material a piston pushes in. rankine_hugoniot: the shocked state of the initial state next to "
           "that side (its density and internal energy on the EOS's Hugoniot at the piston speed; stresses and mass "
           "fractions from the interior). zero_gradient: density and internal energy copied from the interior, whose "
           "start-up layer enters about 2 % too dense (docs/numerics.md).");
  return s;
}

BoundaryConditions read_boundaries(const Teuchos::ParameterList& p, int dim) {
  BoundaryConditions bc;
  for (int side = 0; side < 6; ++side) {
    const auto k = p.get<std::string>(side_name(side));
    bc.kind[side] = k == "reflecting" ? BoundaryKind::reflecting
                    : k == "periodic" ? BoundaryKind::periodic
                    : k == "piston"   ? BoundaryKind::piston
                    : k == "free_surface" ? BoundaryKind::free_surface
                                      : BoundaryKind::outflow;
    if (bc.kind[side] == BoundaryKind::piston) bc.piston_speed[side] = p.get<double>("piston_speed");
  }
  bc.hugoniot_inflow = p.get<std::string>("piston_inflow") == "rankine_hugoniot";
  for (int d = 0; d < dim; ++d) {
    const bool lo = bc.kind[2 * d] == BoundaryKind::periodic, hi = bc.kind[2 * d + 1] == BoundaryKind::periodic;
    if (lo != hi)
      throw InputError(std::string("Boundary/") + side_name(lo ? 2 * d + 1 : 2 * d) + ": must be periodic because Boundary/" +
                       side_name(lo ? 2 * d : 2 * d + 1) + " is periodic");
  }
  // Unused directions copy the single layer of cells (no ghosts there anyway).
  for (int d = dim; d < 3; ++d) bc.kind[2 * d] = bc.kind[2 * d + 1] = BoundaryKind::outflow;
  return bc;
}

}  // namespace pbxshock
