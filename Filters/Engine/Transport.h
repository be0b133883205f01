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

  /// F(receiver -> emitter) for one pair; `scratch` holds the pair's candidate list.
  double pairFormFactor(
    int emitter, int receiver, CandidateList& scratch, VisibilityStats& stats) const;

  const Bvh& hierarchy() const { return Hierarchy; }

private:
  bool backFacing(int emitter, int receiver) const;
  bool occluded(const Vec3& from, const Vec3& to, int emitter, int receiver,
    CandidateList& list) const;

  const Scene& TheScene;
  RadiosityOptions Options;
  Bvh Hierarchy;
  std::vector<std::vector<SamplePoint>> ReceiverPoints; ///< per patch
  std::vector<std::vector<SamplePoint>> EmitterPoints;  ///< per patch
};

} // namespace sr
