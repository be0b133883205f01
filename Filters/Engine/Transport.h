// Transport: form factors with visibility between patches. For one emitter it computes,
// for every receiver patch j, F(j -> emitter): the area average over j's sample points of
// the point-to-emitter form factor times the fraction of unblocked shadow rays.
#pragma once

#include "Bvh.h"
#include "CandidateList.h"
#include "Radiosity.h"
#include "Sampling.h"

#include <vector>

namespace sr
{

class Executor;

class Transport
{
public:
  Transport(const Scene& scene, const RadiosityOptions& options);

  /// row[j] = F(j -> emitter) for every patch j (0 for j == emitter). Receivers run in
  /// parallel; each writes only its own entry, so the row is the same on any thread count.
  void formFactorsTo(int emitter, std::vector<float>& row, VisibilityStats& stats,
    const Executor& executor) const;

  /// F(receiver -> emitter) for one pair; `scratch` holds the pair's candidate list. In
  /// Shaft mode the list is refined from `clusterList` (a list valid for a cluster of
  /// receivers holding this one) or, when null, built from the hierarchy's root.
  double pairFormFactor(int emitter, int receiver, CandidateList& scratch,
    VisibilityStats& stats, const CandidateList* clusterList = nullptr) const;

  const Bvh& hierarchy() const { return Hierarchy; }

private:
  bool backFacing(int emitter, int receiver) const;
  bool behindEmitter(int emitter, const Box& box) const;
  void shootThroughClusters(int emitter, std::vector<float>& row, VisibilityStats& stats,
    const Executor& executor) const;
  void visitCluster(int emitter, int node, const CandidateList& parent, std::vector<float>& row,
    VisibilityStats& stats) const;
  void countBackFacing(int emitter, int node, VisibilityStats& stats) const;
  bool occluded(const Vec3& from, const Vec3& to, int emitter, int receiver,
    CandidateList& list) const;

  const Scene& TheScene;
  RadiosityOptions Options;
  Bvh Hierarchy;
  /// Receiver clusters: a hierarchy over the patches' boxes. One shaft from the emitter to
  /// a cluster yields a candidate list that its sub-shafts refine instead of walking the
  /// whole scene again (the paper's "sub-shafts" future work).
  Bvh Clusters;
  std::vector<int> ClusterTasks; ///< cluster nodes handed out as parallel tasks
  std::vector<std::vector<SamplePoint>> ReceiverPoints; ///< per patch
  std::vector<std::vector<SamplePoint>> EmitterPoints;  ///< per patch
};

} // namespace sr
