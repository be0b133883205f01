// HiddenClusterPairs: blocks of pairs that cannot see each other, settled before any of
// their pairs is visited. Over the hierarchical solve's cluster tree, every pair of
// patches lies under one pair of sibling clusters; from each such pair a walk goes down,
// splitting the larger side. Where one blocker or one convex solid crosses every segment
// between two clusters' boxes (boxesSeparated, ClusterShaftProof.h), no member of one
// sees any point of any member of the other, and every one of their pairs has the factor
// 0, exactly, as its own integral finds. A building between two streets hides one
// street's patches from the other's in one proof instead of one a pair.
//
// The blockers tried are those the segment between the two boxes' centres meets (what
// crosses every segment crosses that one), from a hierarchy of the scene's blockers: a
// convex solid one item, else a merged planar face, else a patch. The walk stops at a
// block whose members all face away (each pair's facing test is cheaper), and goes down
// to single pairs, where the solids close pairs no one face does. Where a fixed sample of
// facing pairs says the proof rarely closes one (a room of small boxes), there is no walk
// at all. Deterministic: the same blocks on any thread count.
#pragma once

#include "base/RadiosityTypes.h"
#include "scene/ClusterTree.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

namespace sr
{

class Executor;
class Scene;
class Transport;

struct HiddenClusterStats
{
  std::int64_t tried = 0;  ///< pairs of clusters (or patches) the proof was tried on
  /// Of those, by this process: the sample and the largest blocks, then its share of the
  /// walks (all of them on a single process).
  std::int64_t triedHere = 0;
  std::int64_t blocks = 0; ///< of those, proven closed (the sample's left out)
  std::int64_t pairs = 0;  ///< unordered patch pairs the closed ones hold
  /// The share of the sample of facing patch pairs the proof closed one by one.
  double sampleClosedShare = 0;
};

class HiddenClusterPairs
{
public:
  /// The walk runs where the proof closes at least this share of a sample of facing pairs.
  static constexpr double MinimumSampleShare = 0.1;

  /// Finds the hidden blocks of `scene`, the proofs in parallel on `executor`, while the
  /// calling thread calls `poll` (parallelForPolling; may be empty). Once `cancelled`
  /// (may be empty) says so, the walks stop: the blocks found so far stay valid. With a
  /// `distribution` of several processes, each walks its share of the walks and their
  /// blocks are summed (two calls of its `sum` on every process, cancelled or not, where
  /// the sample lets the walk run; none on any where it does not): every process ends
  /// with the same blocks as one alone.
  HiddenClusterPairs(const Scene& scene, const Executor& executor,
    const std::function<void()>& poll = {}, const std::function<bool()>& cancelled = {},
    const RadiosityOptions::Distribution* distribution = nullptr);

  /// Sets hidden[j] = stamp for every patch j the blocks prove `patch` cannot see
  /// (`hidden` holds one entry per patch; a new stamp a row clears the last row's marks).
  void markHidden(int patch, std::vector<unsigned>& hidden, unsigned stamp) const;

  const HiddenClusterStats& stats() const { return Stats; }

private:
  void shareBlocks(const RadiosityOptions::Distribution& d,
    const std::vector<std::vector<std::pair<int, int>>>& found,
    const std::vector<HiddenClusterStats>& perTask);

  ClusterTree Tree;
  /// Per cluster node: the nodes whose members none of its members sees.
  std::vector<std::vector<int>> HiddenFrom;
  HiddenClusterStats Stats;
};

/// Blocks of pairs a cluster shaft proves dark, settled before any row: the paper's shafts
/// where they pay most. In Shaft mode under the exact cut only: the other modes are the
/// measure of Shaft mode pair by pair, and the Sampled estimator's rays, trimmed at their
/// ends, let a little light past a blocker that touches a patch, which the exact cut and
/// the proof do not. Null elsewhere, or once the transport is cancelled.
/// `distribution` shares the walk among processes (HiddenClusterPairs).
std::unique_ptr<HiddenClusterPairs> findHiddenBlocks(const Scene& scene, const Transport& transport,
  const RadiosityOptions& options, const Executor& executor, const ProgressCallback& progress,
  const RadiosityOptions::Distribution* distribution = nullptr);

} // namespace sr
