// Physical boundary conditions of the domain's six sides (SPEC §5).
#pragma once
#include <array>
#include <string>

namespace pbxshock {

enum class BoundaryKind { outflow, reflecting, periodic, piston, free_surface };

struct BoundaryConditions {
  // Sides in order x-, x+, y-, y+, z-, z+.
  std::array<BoundaryKind, 6> kind{BoundaryKind::outflow, BoundaryKind::outflow, BoundaryKind::outflow,
                                   BoundaryKind::outflow, BoundaryKind::outflow, BoundaryKind::outflow};
  // Piston: speed (m/s) of the material driven into the domain through that side.
  std::array<double, 6> piston_speed{0, 0, 0, 0, 0, 0};
  // Piston: the state the material enters with, density (kg/m^3) and specific internal energy
  // (J/kg), the Rankine-Hugoniot state of the shock the piston drives into the initial state
  // (run/piston_inflow.hpp). Density 0: zero gradient from the interior instead.
  std::array<double, 6> inflow_density{0, 0, 0, 0, 0, 0};
  std::array<double, 6> inflow_energy{0, 0, 0, 0, 0, 0};
  bool hugoniot_inflow = true;  // Boundary/piston_inflow
  bool periodic(int dir) const { return kind[2 * dir] == BoundaryKind::periodic; }
  bool any(BoundaryKind k) const {
    for (auto s : kind)
      if (s == k) return true;
    return false;
  }
};

inline const char* side_name(int side) {
  static const char* names[6] = {"x_low", "x_high", "y_low", "y_high", "z_low", "z_high"};
  return names[side];
}

}  // namespace pbxshock
