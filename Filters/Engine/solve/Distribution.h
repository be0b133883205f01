// Distribution: how processes (MPI ranks, RadiosityOptions::distribution) share a solve's
// work. Each computes its own items, in blocks dealt round the processes, then they sum
// what they found: an item not one's own adds 0, so every process ends with exactly the
// values one process alone computes, and takes the same decisions after.
#pragma once

#include "base/RadiosityTypes.h"

#include <cstddef>
#include <vector>

namespace sr
{

/// Whether there are other processes to share with (and a sum to reach them).
inline bool isDistributed(const RadiosityOptions::Distribution& d)
{
  return d.ranks > 1 && static_cast<bool>(d.sum);
}

/// Whether item `k` is this process's: blocks of `block` items dealt in turn.
inline bool isMine(std::size_t k, std::size_t block, const RadiosityOptions::Distribution& d)
{
  return !isDistributed(d) || (k / block) % static_cast<std::size_t>(d.ranks) == static_cast<std::size_t>(d.rank);
}

/// The counters of a solve's visibility, as doubles (exact below 2^53) for a sum across
/// processes, and back.
std::vector<double> packStats(const VisibilityStats& v);
VisibilityStats unpackStats(const std::vector<double>& p);

} // namespace sr
