// SampledFactor: a receiver point's factor from shadow rays to sample points of the
// target. To its emitter cells, each visible cell counted with its own exact factor
// (cellFactor): the Sampled estimator's. To its disk samples (diskFactor): the Disk
// kernel's.
//
// A cell's one ray says nothing of the rest of the cell: where a shadow's edge crosses
// it, the cell is partly lit but counted whole or not at all, and no refinement of the
// receiver's points lowers that. cellFactor therefore also reports the cells' error at
// the point: a sixth of the factor of each cell two of whose corners touch a cell of the
// other state (the cells along the edge, on both sides of it). A cell the edge crosses
// errs by a quarter of its factor on average, the worst by a half; with both sides
// counted, an eighth would be the average. A sixth is measured: at an eighth, 3 of 27
// single occluded pairs (Accuracy tests) were not covered, and at a quarter the occluded
// pair of bench-accuracy reported 10 times its true error. Blockers smaller than a cell
// that no centre ray meets stay unseen.
#pragma once

#include "kernels/Sampling.h"
#include "scene/Scene.h"
#include "transport/PairVisibility.h"
#include "transport/PatchPair.h"
#include "transport/TransportOptions.h"

#include <vector>

namespace sr
{

/// cellFactor's workspace: each cell's state and factor at the point, and which of the
/// cells' corners touch a visible or a hidden one.
struct CellScratch
{
  std::vector<signed char> state; ///< per cell: -1 facing away, 0 hidden, 1 visible
  std::vector<double> term;       ///< per facing cell: its factor at the point
  std::vector<unsigned char> touch; ///< per corner: 1 a visible cell, 2 a hidden one
};

/// The share of a cell's factor that a cell on a shadow's edge adds to the error.
constexpr double CellEdgeShare = 1.0 / 6;

class SampledFactor
{
public:
  /// The samples of every patch: emitter cells, or disk samples under the Disk kernel
  /// (options.emitterSamples of them).
  SampledFactor(const Scene& scene, const TransportOptions& options, const PairVisibility& visibility);

  /// The factor at point x of the integrated side to the target's visible cells; with
  /// `cellError`, the cells' own error there (see above) in it.
  double cellFactor(const PatchPair& pair, const Vec3& x, VisibilityScratch& scratch,
    VisibilityStats& stats, CellScratch& cells, double* cellError = nullptr) const;
  /// The disk approximation at x, summed over the target's visible samples.
  double diskFactor(const PatchPair& pair, const Vec3& x, VisibilityScratch& scratch,
    VisibilityStats& stats) const;

private:
  /// cellFactor with the rays handed over in packets: each facing cell's state and
  /// factor in `cells`.
  double cellFactorInPackets(const PatchPair& pair, const Vec3& x, VisibilityStats& stats,
    CellScratch& cells) const;
  /// The cells' error at the point from their states and factors (see above).
  double cellEdgeError(int target, CellScratch& cells) const;

  const Scene& TheScene;
  const PairVisibility& Visibility;
  std::vector<std::vector<EmitterCell>> Cells;       ///< per patch (point-to-polygon kernel)
  std::vector<int> CellCorners;                      ///< per patch: its cells' corner ids
  std::vector<std::vector<SamplePoint>> DiskSamples; ///< per patch (Disk kernel)
};

} // namespace sr
