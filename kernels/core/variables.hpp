// Named indices of the variables in each state pack. One header so that every kernel and
// every writer agrees on the layout.
#pragma once

namespace pbxshock {

// Conserved hydrodynamic variables: density, momentum (3 components, always stored so that a
// 3D run needs no new layout), total energy per unit volume.
namespace cons {
constexpr int density = 0;
constexpr int mom_x = 1;
constexpr int mom_y = 2;
constexpr int mom_z = 3;
constexpr int energy = 4;
constexpr int count = 5;
constexpr int momentum(int dir) { return mom_x + dir; }
}  // namespace cons

// Derived fields written to output, in this order.
namespace derived {
constexpr int pressure = 0;
constexpr int sound_speed = 1;
constexpr int temperature = 2;
constexpr int count = 3;
}  // namespace derived

constexpr int max_dim = 3;
// ENO3 needs the three cells on each side of a face.
constexpr int eno3_ghosts = 3;

}  // namespace pbxshock
