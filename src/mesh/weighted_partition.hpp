// Splits a list of patches, in Morton order, into contiguous ranges per rank by a weighted
// prefix sum: patch g goes to rank floor(nranks * W_before(g) / W), where W_before(g) is the
// weight of the patches before g and W the total. Every rank's load then lies within one
// patch's weight of W / nranks. With equal weights this is the block partition the uniform
// mesh uses (owner = floor(g * nranks / n)).
#pragma once
#include <vector>

namespace pbxshock {

// Returns nranks + 1 offsets: rank r owns gids [first[r], first[r+1]). Weights must be finite
// and >= 0; all zero counts as all equal. A rank gets no patch only when one patch weighs more
// than a rank's share.
std::vector<int> partition_by_weight(const std::vector<double>& weights, int nranks);

// The rank that owns `gid` under the offsets `first` (the last rank whose range starts at or
// before it).
int owner_of(const std::vector<int>& first, int gid);

}  // namespace pbxshock
