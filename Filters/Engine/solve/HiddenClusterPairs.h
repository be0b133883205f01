// HiddenClusterPairs: blocks of pairs that cannot see each other, settled before any of
// their pairs is visited. Over the hierarchical solve's cluster tree, pairs of clusters
// are taken from the root down; where the shaft between two clusters' boxes is closed by
// one blocker or one convex solid (ClusterShaftProof.h), no member of one sees any point
// of any member of the other, and every one of their pairs has the factor 0, exactly, as
// its own integral would have found. A building between two streets hides one street's
// patches from the other's in one proof instead of one proof a pair.
//
// The walk down stops where it cannot pay: a block of fewer than `minimumPairs` pairs is
// left to the pairs themselves, and so is one whose shaft holds nothing (every pair sees
// the other, or faces away) or whose members all face away (each pair's facing test is
// cheaper than a shaft). Deterministic: the same blocks on any thread count.
#pragma once

#include "scene/ClusterTree.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace sr
{

class Executor;
class Scene;

struct HiddenClusterStats
{
  std::int64_t tried = 0;  ///< pairs of clusters (or patches) the proof was tried on
  std::int64_t blocks = 0; ///< of those, proven closed (the sample's left out)
  std::int64_t pairs = 0;  ///< unordered patch pairs the closed ones hold
  /// The share of the sample of facing patch pairs the proof closed one by one.
  double sampleClosedShare = 0;
};

class HiddenClusterPairs
{
public:
  /// Blocks of at least this many pairs are tried.
  static constexpr std::int64_t DefaultMinimumPairs = 1;
  /// The walk runs where the proof closes at least this share of a sample of facing pairs.
  static constexpr double MinimumSampleShare = 0.1;

  /// Finds the hidden blocks of `scene`, the proofs in parallel on `executor`, while the
  /// calling thread calls `poll` (parallelForPolling; may be empty). Once `cancelled`
  /// (may be empty) says so, the walks stop: the blocks found so far stay valid.
  HiddenClusterPairs(const Scene& scene, const Executor& executor,
    const std::function<void()>& poll = {}, const std::function<bool()>& cancelled = {},
    std::int64_t minimumPairs = DefaultMinimumPairs);

  /// Sets hidden[j] = stamp for every patch j the blocks prove `patch` cannot see
  /// (`hidden` holds one entry per patch; a new stamp a row clears the last row's marks).
  void markHidden(int patch, std::vector<unsigned>& hidden, unsigned stamp) const;

  const HiddenClusterStats& stats() const { return Stats; }

private:
  ClusterTree Tree;
  /// Per cluster node: the nodes whose members none of its members sees.
  std::vector<std::vector<int>> HiddenFrom;
  HiddenClusterStats Stats;
};

} // namespace sr
