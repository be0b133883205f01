// TransportProbe: for benchmarks and tests that replay the solver's own shadow rays
// (ScalingBench, EmbreeComparison) or look at what Shaft mode proves. Not for the
// solvers: nothing here is needed to compute a form factor.
#pragma once

#include "transport/Transport.h"

#include <vector>

namespace sr
{

class TransportProbe
{
public:
  explicit TransportProbe(const Transport& transport)
    : T(transport)
  {
  }

  /// The shadow segments pairFormFactor(emitter, receiver) casts, in the order it casts
  /// them (to the transport's pairTolerance). Appends to `out`; the pair's factor is
  /// computed and dropped.
  void shadowSegments(int emitter, int receiver, std::vector<ShadowSegment>& out) const;

  /// What Shaft mode proves about a pair before any ray: its shaft is empty or only
  /// touched (every ray would say visible), closed by one blocker (every ray would say
  /// blocked), or neither (rays are cast). None in any other mode. The pair's candidate
  /// list is left in scratch.visibility.list, its walk counted in `stats`.
  enum class ShaftProof
  {
    None,
    Visible,
    Blocked
  };
  ShaftProof shaftProof(int emitter, int receiver, PairScratch& scratch, VisibilityStats& stats) const;

  /// The blocker polygons the pair's exact cut takes once prepared (a solid's faces that
  /// its integrated side sees from behind left out); 0 where its shaft is empty or closed.
  int cutPolygons(int emitter, int receiver) const;

  /// Shaft mode's answers to one pair's shadow segments (excludeA the target, excludeB
  /// the integrated side, as the solver makes them), the way the solver gets them: the
  /// shaft's proofs where they answer, the recent pairs' blockers (ShadowCache.h) while
  /// they block, else the candidate list. `scratch` carries the recent blockers from
  /// pair to pair.
  void shaftSegmentsBlocked(const std::vector<ShadowSegment>& segments, PairScratch& scratch,
    std::vector<char>& blocked, VisibilityStats& stats) const;

private:
  const Transport& T;
};

} // namespace sr
