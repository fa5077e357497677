// Quadtree construction, neighbour tables and the block partition of patches over ranks.
#include "mesh/quadtree.hpp"

namespace pbxshock {

Quadtree::Quadtree(int dim, std::array<long, 3> root_patches, std::array<bool, 3> periodic, int nranks)
    : dim_(dim), root_(root_patches), periodic_(periodic) {
  for (int d = dim; d < 3; ++d) root_[d] = 1;
  // Leaves in x-fastest order; contiguous gid ranges go to each rank so neighbours mostly share
  // a rank. (A space-filling-curve order replaces this when levels are added.)
  const long total = root_[0] * root_[1] * root_[2];
  nodes_.reserve(total);
  for (long z = 0; z < root_[2]; ++z)
    for (long y = 0; y < root_[1]; ++y)
      for (long x = 0; x < root_[0]; ++x) {
        PatchNode n;
        n.loc.level = 0;
        n.loc.lx = {x, y, z};
        n.owner = int((long(nodes_.size()) * nranks) / total);
        index_[n.loc] = int(nodes_.size());
        nodes_.push_back(n);
      }
  build_neighbour_tables();
}

std::array<long, 3> Quadtree::patches_at_level(int level) const {
  std::array<long, 3> n = root_;
  for (int d = 0; d < dim_; ++d) n[d] <<= level;
  return n;
}

int Quadtree::find(const LogicalLocation& loc) const {
  const auto it = index_.find(loc);
  return it == index_.end() ? -1 : it->second;
}

std::vector<int> Quadtree::owned_by(int rank) const {
  std::vector<int> gids;
  for (int g = 0; g < size(); ++g)
    if (nodes_[g].owner == rank) gids.push_back(g);
  return gids;
}

void Quadtree::build_neighbour_tables() {
  for (auto& node : nodes_) {
    const auto n = patches_at_level(node.loc.level);
    for (int oz = -1; oz <= 1; ++oz)
      for (int oy = -1; oy <= 1; ++oy)
        for (int ox = -1; ox <= 1; ++ox) {
          const int o[3] = {ox, oy, oz};
          LogicalLocation l = node.loc;
          bool exists = true;
          for (int d = 0; d < 3; ++d) {
            if (d >= dim_ && o[d] != 0) exists = false;
            l.lx[d] += o[d];
            if (l.lx[d] < 0 || l.lx[d] >= n[d]) {
              if (periodic_[d]) l.lx[d] = (l.lx[d] + n[d]) % n[d];
              else exists = false;
            }
          }
          node.neighbour[neighbour_slot(ox, oy, oz)] = exists ? find(l) : -1;
        }
  }
}

}  // namespace pbxshock
