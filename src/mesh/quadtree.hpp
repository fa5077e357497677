// The quadtree (octree in 3D) of fixed-size patches: logical locations, levels, neighbour
// tables and patch ownership across MPI ranks. It is replicated on every rank (it is small)
// so each rank can derive every exchange list without asking the others.
// In this version every leaf sits on the root level; refinement will add levels without
// changing this interface.
#pragma once
#include <array>
#include <map>
#include <vector>

#include "mesh/logical_location.hpp"

namespace pbxshock {

// Offsets (-1, 0, 1)^3 flattened as (oz+1)*9 + (oy+1)*3 + (ox+1); index 13 is the patch itself.
constexpr int neighbour_slots = 27;
inline int neighbour_slot(int ox, int oy, int oz) { return (oz + 1) * 9 + (oy + 1) * 3 + (ox + 1); }

struct PatchNode {
  LogicalLocation loc;
  int owner = 0;                                 // MPI rank
  std::array<int, neighbour_slots> neighbour{};  // gid, or -1 at a non-periodic boundary
};

class Quadtree {
 public:
  // root_patches: patches per direction on the root level; periodic: per direction.
  Quadtree(int dim, std::array<long, 3> root_patches, std::array<bool, 3> periodic, int nranks);

  int dim() const { return dim_; }
  int size() const { return int(nodes_.size()); }
  const PatchNode& node(int gid) const { return nodes_[gid]; }
  std::array<long, 3> patches_at_level(int level) const;
  // gid of the leaf at `loc`, or -1 if none.
  int find(const LogicalLocation& loc) const;
  // The gids this rank owns, in gid order.
  std::vector<int> owned_by(int rank) const;

 private:
  void build_neighbour_tables();
  int dim_;
  std::array<long, 3> root_;
  std::array<bool, 3> periodic_;
  std::vector<PatchNode> nodes_;
  std::map<LogicalLocation, int> index_;
};

}  // namespace pbxshock
