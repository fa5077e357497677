// The replicated Forest, in the way AthenaK and Parthenon keep theirs: every rank holds the
// whole sorted leaf list (Morton order, gid = index) and a hash from location to gid. A few
// hundred bytes per patch, so replication is cheap up to ~10^5 patches.
#pragma once
#include <unordered_map>

#include "mesh/forest.hpp"

namespace pbxshock {

class ReplicatedForest : public Forest {
 public:
  // root_patches: patches per direction on level 0 (1 beyond dim); max_level: the deepest
  // level a leaf may reach (0 = no refinement).
  ReplicatedForest(int dim, std::array<long, 3> root_patches, std::array<bool, 3> periodic, int max_level);

  int dim() const override { return dim_; }
  int max_level() const override { return max_level_; }
  std::array<long, 3> patches_at_level(int level) const override;
  int size() const override { return int(leaves_.size()); }
  const LogicalLocation& leaf(int gid) const override { return leaves_[gid]; }
  int find(const LogicalLocation& loc) const override;
  std::vector<int> neighbours(int gid, std::array<int, 3> offset) const override;
  std::vector<LeafSource> adapt(const std::vector<int>& flags) override;

  // True when every pair of touching leaves (faces, edges, corners) differs by <= 1 level.
  bool is_balanced() const;
  // Replaces the leaves by `leaves` in any order (a checkpoint's tree, io/checkpoint.hpp).
  // Throws std::invalid_argument unless they tile the domain, without overlap, on levels
  // 0 .. max_level, 2:1 balanced.
  void set_leaf_list(std::vector<LogicalLocation> leaves);

 private:
  struct LocationHash {
    std::size_t operator()(const LogicalLocation& l) const;
  };
  // `loc` + offset on loc's level, wrapped where periodic; false when it leaves the domain.
  bool shifted(const LogicalLocation& loc, const std::array<int, 3>& offset, LogicalLocation* out) const;
  // Collects the leaves at or below `loc` that touch the side of `loc` facing -offset.
  void collect_touching(const LogicalLocation& loc, const std::array<int, 3>& offset, std::vector<int>* out) const;
  // Sorts `leaves` into Morton order and rebuilds the hash.
  void set_leaves(std::vector<LogicalLocation> leaves);

  int dim_;
  int max_level_;
  std::array<long, 3> root_;
  std::array<bool, 3> periodic_;
  std::vector<LogicalLocation> leaves_;
  std::unordered_map<LogicalLocation, int, LocationHash> index_;
};

}  // namespace pbxshock
