// TransportOptions: the options Transport reads, and nothing of the solver's. Made from
// a solve's RadiosityOptions by transportOptions(); a second solver (hierarchical) can
// make its own.
#pragma once

#include "base/RadiosityTypes.h"

namespace sr
{

struct TransportOptions
{
  /// How shadow rays are answered and which pairs walk a shaft (PairVisibility.h).
  VisibilityMode visibility = VisibilityMode::Shaft;
  VisibilityEstimator estimator = VisibilityEstimator::Exact;
  FormFactorKernel kernel = FormFactorKernel::PointToPolygon;
  int emitterSamples = 4;  ///< emitter cells (Sampled) or disk samples (Disk) per patch
  int receiverSamples = 3; ///< the quadrature rule's points per receiver triangle
  /// Sets the pair tolerance (Transport::pairTolerance) and the automatic depth limit.
  double targetError = 1e-3;
  int maxSubdivision = 0;    ///< the quadrature's depth limit; 0 = Transport::automaticDepth
  int candidateTreeMin = 16; ///< Shaft mode: lists this long may get their own hierarchy
  int shadowCacheSize = 128; ///< Shaft mode, rays only: recent blockers kept (0: none)

  /// The exact cut: the Exact estimator with the point-to-polygon kernel, where a pair's
  /// blockers are cut out of the target exactly and no ray is cast. Every other setting
  /// casts rays only.
  bool exactCut() const
  {
    return kernel == FormFactorKernel::PointToPolygon && estimator == VisibilityEstimator::Exact;
  }
};

/// The transport options of a solve: its fields of the same names.
inline TransportOptions transportOptions(const RadiosityOptions& options)
{
  TransportOptions t;
  t.visibility = options.visibility;
  t.estimator = options.estimator;
  t.kernel = options.kernel;
  t.emitterSamples = options.emitterSamples;
  t.receiverSamples = options.receiverSamples;
  t.targetError = options.targetError;
  t.maxSubdivision = options.maxSubdivision;
  t.candidateTreeMin = options.candidateTreeMin;
  t.shadowCacheSize = options.shadowCacheSize;
  return t;
}

} // namespace sr
