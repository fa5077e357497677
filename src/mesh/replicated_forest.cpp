// The replicated forest: construction, Morton ordering, neighbour search across levels and
// 2:1-balanced adaptation (mesh/replicated_forest.hpp).
#include "mesh/replicated_forest.hpp"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace pbxshock {

ReplicatedForest::ReplicatedForest(int dim, std::array<long, 3> root_patches, std::array<bool, 3> periodic,
                                   int max_level)
    : dim_(dim), max_level_(max_level), root_(root_patches), periodic_(periodic) {
  if (dim < 1 || dim > 3) throw std::invalid_argument("ReplicatedForest: dim must be 1, 2 or 3");
  if (max_level < 0) throw std::invalid_argument("ReplicatedForest: max_level must be >= 0");
  for (int d = dim; d < 3; ++d) root_[d] = 1, periodic_[d] = false;
  for (int d = 0; d < dim; ++d)
    if (root_[d] < 1 || (root_[d] << max_level) > (1L << morton_bits_per_axis))
      throw std::invalid_argument("ReplicatedForest: " + std::to_string(root_[d]) + " root patches refined " +
                                  std::to_string(max_level) + " times do not fit a Morton key along axis " +
                                  std::to_string(d));
  std::vector<LogicalLocation> leaves;
  leaves.reserve(std::size_t(root_[0] * root_[1] * root_[2]));
  for (long z = 0; z < root_[2]; ++z)
    for (long y = 0; y < root_[1]; ++y)
      for (long x = 0; x < root_[0]; ++x) {
        LogicalLocation l;
        l.lx = {x, y, z};
        leaves.push_back(l);
      }
  set_leaves(std::move(leaves));
}

std::size_t ReplicatedForest::LocationHash::operator()(const LogicalLocation& l) const {
  std::size_t h = std::size_t(l.level);
  for (long c : l.lx) h = h * 0x9E3779B97F4A7C15ull + std::size_t(c);
  return h;
}

void ReplicatedForest::set_leaves(std::vector<LogicalLocation> leaves) {
  const int finest = max_level_;
  std::stable_sort(leaves.begin(), leaves.end(), [finest](const LogicalLocation& a, const LogicalLocation& b) {
    return morton_key(a, finest) < morton_key(b, finest);
  });
  leaves_ = std::move(leaves);
  index_.clear();
  index_.reserve(leaves_.size());
  for (int g = 0; g < size(); ++g) index_[leaves_[g]] = g;
}

void ReplicatedForest::set_leaf_list(std::vector<LogicalLocation> leaves) {
  // Finest-level cells of the root grid, which the leaves must cover exactly.
  const int finest = max_level_;
  const std::uint64_t per_root = std::uint64_t(1) << (dim_ * finest);
  const std::uint64_t domain = std::uint64_t(root_[0] * root_[1] * root_[2]) * per_root;
  std::uint64_t covered = 0;
  for (const auto& l : leaves) {
    if (l.level < 0 || l.level > max_level_)
      throw std::invalid_argument("ReplicatedForest: a leaf on level " + std::to_string(l.level) + " beyond 0.." +
                                  std::to_string(max_level_));
    const auto n = patches_at_level(l.level);
    for (int d = 0; d < 3; ++d)
      if (l.lx[d] < 0 || l.lx[d] >= n[d])
        throw std::invalid_argument("ReplicatedForest: a leaf outside the domain on level " + std::to_string(l.level));
    covered += std::uint64_t(1) << (dim_ * (finest - l.level));
  }
  set_leaves(std::move(leaves));
  // Sorted by key, each leaf's block of finest-level keys must end before the next one starts
  // (a leaf's descendants are one contiguous key range); with the covered volume equal to the
  // domain's, the leaves then tile it.
  for (int g = 0; g + 1 < size(); ++g) {
    const std::uint64_t end = morton_key(leaves_[g], finest) + (std::uint64_t(1) << (dim_ * (finest - leaves_[g].level)));
    if (end > morton_key(leaves_[g + 1], finest))
      throw std::invalid_argument("ReplicatedForest: leaves " + std::to_string(g) + " and " + std::to_string(g + 1) +
                                  " overlap");
  }
  if (covered != domain) throw std::invalid_argument("ReplicatedForest: the leaves do not cover the domain");
  if (!is_balanced()) throw std::invalid_argument("ReplicatedForest: the leaves are not 2:1 balanced");
}

std::array<long, 3> ReplicatedForest::patches_at_level(int level) const {
  std::array<long, 3> n = root_;
  for (int d = 0; d < dim_; ++d) n[d] <<= level;
  return n;
}

int ReplicatedForest::find(const LogicalLocation& loc) const {
  const auto it = index_.find(loc);
  return it == index_.end() ? -1 : it->second;
}

bool ReplicatedForest::shifted(const LogicalLocation& loc, const std::array<int, 3>& offset,
                               LogicalLocation* out) const {
  const auto n = patches_at_level(loc.level);
  *out = loc;
  for (int d = 0; d < 3; ++d) {
    if (offset[d] == 0) continue;
    if (d >= dim_) return false;
    long c = loc.lx[d] + offset[d];
    if (c < 0 || c >= n[d]) {
      if (!periodic_[d]) return false;
      c = (c + n[d]) % n[d];
    }
    out->lx[d] = c;
  }
  return true;
}

void ReplicatedForest::collect_touching(const LogicalLocation& loc, const std::array<int, 3>& offset,
                                        std::vector<int>* out) const {
  if (loc.level >= max_level_) return;
  for (int c = 0; c < (1 << dim_); ++c) {
    // Along an axis of the offset only the children on the side facing the patch touch it.
    bool touches = true;
    for (int d = 0; d < dim_; ++d) {
      const int bit = (c >> d) & 1;
      if ((offset[d] == 1 && bit == 1) || (offset[d] == -1 && bit == 0)) touches = false;
    }
    if (!touches) continue;
    const LogicalLocation k = child_of(loc, c);
    const int g = find(k);
    if (g >= 0) out->push_back(g);
    else collect_touching(k, offset, out);
  }
}

std::vector<int> ReplicatedForest::neighbours(int gid, std::array<int, 3> offset) const {
  LogicalLocation n;
  if (!shifted(leaves_[gid], offset, &n)) return {};
  const int same = find(n);
  if (same >= 0) return {same};
  for (LogicalLocation a = n; a.level > 0;) {
    a = parent_of(a);
    const int coarser = find(a);
    if (coarser >= 0) return {coarser};
  }
  std::vector<int> finer;
  collect_touching(n, offset, &finer);
  std::sort(finer.begin(), finer.end());
  return finer;
}

namespace {

// Every offset in {-1, 0, 1}^dim but the patch itself.
std::vector<std::array<int, 3>> touching_offsets(int dim) {
  std::vector<std::array<int, 3>> offsets;
  const int span[3] = {1, dim >= 2 ? 1 : 0, dim >= 3 ? 1 : 0};
  for (int oz = -span[2]; oz <= span[2]; ++oz)
    for (int oy = -span[1]; oy <= span[1]; ++oy)
      for (int ox = -span[0]; ox <= span[0]; ++ox)
        if (ox != 0 || oy != 0 || oz != 0) offsets.push_back({ox, oy, oz});
  return offsets;
}

}  // namespace

bool ReplicatedForest::is_balanced() const {
  const auto offsets = touching_offsets(dim_);
  for (int g = 0; g < size(); ++g)
    for (const auto& o : offsets)
      for (int h : neighbours(g, o))
        if (std::abs(leaves_[g].level - leaves_[h].level) > 1) return false;
  return true;
}

std::vector<LeafSource> ReplicatedForest::adapt(const std::vector<int>& flags) {
  if (int(flags.size()) != size())
    throw std::invalid_argument("ReplicatedForest::adapt: " + std::to_string(flags.size()) + " flags for " +
                                std::to_string(size()) + " leaves");
  const int n = size();
  const int nchild = 1 << dim_;
  // The first gid of leaf g's family when all 2^dim siblings are leaves (then they are
  // consecutive in Morton order), else -1.
  auto family_start = [&](int g) {
    const LogicalLocation& l = leaves_[g];
    if (l.level == 0) return -1;
    const LogicalLocation p = parent_of(l);
    const int first = find(child_of(p, 0));
    if (first < 0 || first + nchild > n) return -1;
    for (int c = 0; c < nchild; ++c)
      if (leaves_[first + c] != child_of(p, c)) return -1;
    return first;
  };

  std::vector<int> target(n);
  for (int g = 0; g < n; ++g) {
    const int level = leaves_[g].level;
    const int want = level + std::clamp(flags[g], -1, 1);
    target[g] = (want < 0 || want > max_level_) ? level : want;
  }
  // A family coarsens only when every child asks for it.
  std::vector<int> coarsen_ok(n, 0);
  for (int g = 0; g < n; ++g) {
    if (target[g] >= leaves_[g].level) continue;
    const int first = family_start(g);
    bool all = first >= 0;
    for (int c = 0; all && c < nchild; ++c) all = target[first + c] < leaves_[first + c].level;
    coarsen_ok[g] = all;
  }
  for (int g = 0; g < n; ++g)
    if (target[g] < leaves_[g].level && !coarsen_ok[g]) target[g] = leaves_[g].level;

  // 2:1 balance: raise the coarser side of every touching pair whose targets differ by more
  // than one level, until none is left. Raising only ever goes up, so the fixed point is the
  // least one above the flags, whatever the order of the sweep: the result depends on the
  // flags alone.
  const auto offsets = touching_offsets(dim_);
  bool changed = true;
  while (changed) {
    changed = false;
    for (int g = 0; g < n; ++g)
      for (const auto& o : offsets)
        for (int h : neighbours(g, o)) {
          if (target[h] >= target[g] - 1) continue;
          changed = true;
          if (target[h] < leaves_[h].level) {
            const int first = family_start(h);  // withdraw the whole family's coarsening
            for (int c = 0; c < nchild; ++c) target[first + c] = leaves_[first + c].level;
          } else if (target[h] == leaves_[h].level && target[h] < max_level_) {
            target[h] += 1;
          } else {
            throw std::logic_error("ReplicatedForest::adapt: the tree was not 2:1 balanced before adapting");
          }
        }
  }

  std::vector<LogicalLocation> leaves;
  std::vector<LeafSource> sources;
  for (int g = 0; g < n; ++g) {
    const LogicalLocation& l = leaves_[g];
    if (target[g] == l.level) {
      leaves.push_back(l);
      sources.push_back({LeafOrigin::kept, g});
    } else if (target[g] > l.level) {
      for (int c = 0; c < nchild; ++c) {
        leaves.push_back(child_of(l, c));
        sources.push_back({LeafOrigin::refined, g});
      }
    } else if (family_start(g) == g) {
      leaves.push_back(parent_of(l));
      sources.push_back({LeafOrigin::coarsened, g});
    }
  }
  // Refining and coarsening keep Morton order (a family's keys are one contiguous range that
  // starts at its first child's key), so the list built in old gid order is sorted already.
  for (std::size_t i = 1; i < leaves.size(); ++i)
    if (!(morton_key(leaves[i - 1], max_level_) < morton_key(leaves[i], max_level_)))
      throw std::logic_error("ReplicatedForest::adapt: new leaves out of Morton order");
  set_leaves(std::move(leaves));
  return sources;
}

}  // namespace pbxshock
