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
