// A patch's logical location in the tree of patches: its level and its integer position on
// that level's patch grid (root patches per direction times 2^level). With the Morton (Z)
// key of a location, the order that the forest of patches keeps its leaves in.
#pragma once
#include <array>
#include <cstdint>

namespace pbxshock {

struct LogicalLocation {
  int level = 0;
  std::array<long, 3> lx{0, 0, 0};
  bool operator==(const LogicalLocation& o) const { return level == o.level && lx == o.lx; }
  bool operator!=(const LogicalLocation& o) const { return !(*this == o); }
};

// Bits of one coordinate that a Morton key holds: 3 x 21 bits fill 63 bits in 3D; 2D and 1D
// use the same width so one key type serves every dimension.
constexpr int morton_bits_per_axis = 21;

// The Morton key of `loc`'s lower corner on the grid of level `finest` (>= loc.level): the
// bits of x, y and z interleaved, x lowest. Sorting leaves by it gives the depth-first order
// of the tree with children in Z order, and keeps every subtree a contiguous range.
inline std::uint64_t morton_key(const LogicalLocation& loc, int finest) {
  std::uint64_t key = 0;
  const int shift = finest - loc.level;
  for (int d = 0; d < 3; ++d) {
    const std::uint64_t c = std::uint64_t(loc.lx[d]) << shift;
    for (int b = 0; b < morton_bits_per_axis; ++b) key |= ((c >> b) & 1u) << (3 * b + d);
  }
  return key;
}

inline LogicalLocation parent_of(const LogicalLocation& loc) {
  LogicalLocation p;
  p.level = loc.level - 1;
  for (int d = 0; d < 3; ++d) p.lx[d] = loc.lx[d] >> 1;
  return p;
}

// Child `c` (bit d of c is the child's offset along axis d) of `loc`; in `dim` dimensions the
// bits of the axes beyond dim must be 0.
inline LogicalLocation child_of(const LogicalLocation& loc, int c) {
  LogicalLocation k;
  k.level = loc.level + 1;
  for (int d = 0; d < 3; ++d) k.lx[d] = 2 * loc.lx[d] + ((c >> d) & 1);
  return k;
}

}  // namespace pbxshock
