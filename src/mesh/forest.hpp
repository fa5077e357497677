// The Forest interface: the adaptive tree of patches (a quadtree in 2D, an octree in 3D, on a
// grid of root patches), seen as a list of leaves in Morton order whose indices are the
// patches' global ids. The mesh, the ghost map and the load balancer ask it only what is
// declared here, so that a distributed tree (p4est) could replace the replicated one
// (mesh/replicated_forest.hpp) if patch counts ever outgrow replication.
#pragma once
#include <array>
#include <vector>

#include "mesh/logical_location.hpp"

namespace pbxshock {

// What became of the leaves in one adapt() call: for each new leaf, where its data comes
// from in the old leaf list.
enum class LeafOrigin { kept, refined, coarsened };
struct LeafSource {
  LeafOrigin origin = LeafOrigin::kept;
  // kept: the old gid of the same leaf; refined: the old gid of its parent; coarsened: the old
  // gid of its first child (the 2^dim children are consecutive old gids).
  int old_gid = 0;
};

class Forest {
 public:
  virtual ~Forest() = default;

  virtual int dim() const = 0;
  virtual int max_level() const = 0;
  // Patches per direction on `level`'s grid (root patches times 2^level; 1 beyond dim).
  virtual std::array<long, 3> patches_at_level(int level) const = 0;
  // Leaves; global ids are 0 .. size()-1 in Morton order.
  virtual int size() const = 0;
  virtual const LogicalLocation& leaf(int gid) const = 0;
  // gid of the leaf at exactly `loc`, or -1.
  virtual int find(const LogicalLocation& loc) const = 0;
  // The leaves that touch leaf `gid` across offset (ox, oy, oz) in {-1, 0, 1}^3 (a face, an
  // edge or a corner), in gid order: one leaf of the same or a coarser level, or the finer
  // leaves that touch it. Empty at a non-periodic domain boundary.
  virtual std::vector<int> neighbours(int gid, std::array<int, 3> offset) const = 0;
  // Refines (flag +1), keeps (0) or coarsens (-1) each leaf, one level at most, and returns
  // where each new leaf comes from. A family is coarsened only when all its children are
  // leaves flagged -1. Leaves are refined further, and coarsenings withdrawn, as 2:1 balance
  // across faces, edges and corners requires; the result depends only on the flags, so every
  // rank that passes the same flags gets the same tree.
  virtual std::vector<LeafSource> adapt(const std::vector<int>& flags) = 0;
};

}  // namespace pbxshock
