// SampledFactor: a receiver point's factor from shadow rays to sample points of the
// target. To its emitter cells, each visible cell counted with its own exact factor
// (cellFactor): the Sampled estimator's. To its disk samples (diskFactor): the Disk
// kernel's. And the exact cut's for a crowded pair (past PairVisibility::MaxExactBlockers
// blocker polygons, where cutting them all out at once would cost too much): the
// emitter's cells refined where blockers are, each cell cut exactly against only the
// blockers that reach it (crowdedFactor).
#pragma once

#include "kernels/Sampling.h"
#include "scene/Scene.h"
#include "transport/PairVisibility.h"
#include "transport/PatchPair.h"
#include "transport/TransportOptions.h"

#include <vector>

namespace sr
{

/// crowdedFactor's per-thread scratch: the blockers of the cell at each level.
struct CellScratch
{
  std::vector<BlockerPolygons> levels;
};

class SampledFactor
{
public:
  /// The samples of every patch: emitter cells, or disk samples under the Disk kernel
  /// (options.emitterSamples of them).
  SampledFactor(const Scene& scene, const TransportOptions& options, const PairVisibility& visibility);

  /// The factor at point x of the integrated side to the target's visible cells.
  double cellFactor(const PatchPair& pair, const Vec3& x, VisibilityScratch& scratch,
    VisibilityStats& stats) const;
  /// The disk approximation at x, summed over the target's visible samples.
  double diskFactor(const PatchPair& pair, const Vec3& x, VisibilityScratch& scratch,
    VisibilityStats& stats) const;

  /// The exact visible factor at x of a crowded pair's target (pair.sampled), `blockers`
  /// the pair's: each emitter cell keeps the blockers that reach it as seen from x; one
  /// none reaches counts whole, one that a few reach is cut exactly against them, one with more
  /// reaching it is split into four (midpoint subdivision). No rays: the sum is the cut's
  /// exact factor, to rounding.
  double crowdedFactor(const PatchPair& pair, const Vec3& x, const BlockerPolygons& blockers,
    CellScratch& cells, ClipWorkspace& clip) const;

  /// Blocker polygons a crowded pair's cell is cut against whole; a cell with more is split.
  static constexpr int CellBlockers = 16;
  /// Levels of splitting below the emitter cells; a cell there is cut whatever its blockers.
  static constexpr int MaxCellLevels = 6;

private:
  double crowdedCell(const PatchPair& pair, const Vec3& x, const Vec3& a, const Vec3& b,
    const Vec3& c, int level, const BlockerPolygons& parent, CellScratch& cells,
    ClipWorkspace& clip) const;
  /// cellFactor with the rays handed over in packets.
  double cellFactorInPackets(const PatchPair& pair, const Vec3& x, VisibilityStats& stats) const;

  const Scene& TheScene;
  const PairVisibility& Visibility;
  std::vector<std::vector<EmitterCell>> Cells;       ///< per patch (point-to-polygon kernel)
  std::vector<std::vector<SamplePoint>> DiskSamples; ///< per patch (Disk kernel)
};

} // namespace sr
