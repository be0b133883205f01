// SampledFactor: a receiver point's factor from shadow rays to sample points of the
// target. To its emitter cells, each visible cell counted with its own exact factor
// (cellFactor): the Sampled estimator's. To its disk samples (diskFactor): the Disk
// kernel's.
#pragma once

#include "kernels/Sampling.h"
#include "scene/Scene.h"
#include "transport/PairVisibility.h"
#include "transport/PatchPair.h"
#include "transport/TransportOptions.h"

#include <vector>

namespace sr
{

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

private:
  /// cellFactor with the rays handed over in packets.
  double cellFactorInPackets(const PatchPair& pair, const Vec3& x, VisibilityStats& stats) const;

  const Scene& TheScene;
  const PairVisibility& Visibility;
  std::vector<std::vector<EmitterCell>> Cells;       ///< per patch (point-to-polygon kernel)
  std::vector<std::vector<SamplePoint>> DiskSamples; ///< per patch (Disk kernel)
};

} // namespace sr
