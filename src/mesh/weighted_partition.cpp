// The weighted prefix-sum partition of patches over ranks (mesh/weighted_partition.hpp).
#include "mesh/weighted_partition.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pbxshock {

std::vector<int> partition_by_weight(const std::vector<double>& weights, int nranks) {
  if (nranks < 1) throw std::invalid_argument("partition_by_weight: nranks must be >= 1");
  double total = 0;
  for (std::size_t g = 0; g < weights.size(); ++g) {
    if (!std::isfinite(weights[g]) || weights[g] < 0)
      throw std::invalid_argument("partition_by_weight: weight of patch " + std::to_string(g) + " is " +
                                  std::to_string(weights[g]));
    total += weights[g];
  }
  const bool uniform = total == 0;
  if (uniform) total = double(weights.size());
  std::vector<int> first(nranks + 1, int(weights.size()));
  first[0] = 0;
  double before = 0;
  int rank = 0;
  for (std::size_t g = 0; g < weights.size(); ++g) {
    const int owner = std::min(nranks - 1, int(std::floor(nranks * before / total)));
    while (rank < owner) first[++rank] = int(g);
    before += uniform ? 1.0 : weights[g];
  }
  return first;
}

int owner_of(const std::vector<int>& first, int gid) {
  return int(std::upper_bound(first.begin(), first.end() - 1, gid) - first.begin()) - 1;
}

}  // namespace pbxshock
