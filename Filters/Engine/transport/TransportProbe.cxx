#include "transport/TransportProbe.h"

namespace sr
{

void TransportProbe::shadowSegments(int emitter, int receiver, std::vector<ShadowSegment>& out) const
{
  PairScratch scratch;
  scratch.visibility.cast = &out;
  VisibilityStats stats;
  T.pairFormFactor(emitter, receiver, T.pairTolerance(), scratch, stats);
}

TransportProbe::ShaftProof TransportProbe::shaftProof(
  int emitter, int receiver, PairScratch& scratch, VisibilityStats& stats) const
{
  const PairVisibility& visibility = T.Visibility;
  if (!visibility.Rules.shaftForRays || emitter == receiver ||
    Transport::backFacing(T.TheScene, emitter, receiver))
  {
    return ShaftProof::None;
  }
  PatchPair pair = T.Side.pair(emitter, receiver);
  visibility.prepare(pair, scratch.visibility, stats);
  const ShadowCacheScratch& cache = scratch.visibility.cache;
  if (cache.deferred.pending)
  {
    visibility.walkDeferred(scratch.visibility);
    return cache.answer == ShadowCacheScratch::ShaftAnswer::AllBlocked ? ShaftProof::Blocked
      : cache.answer == ShadowCacheScratch::ShaftAnswer::AllVisible    ? ShaftProof::Visible
                                                                        : ShaftProof::None;
  }
  if (pair.fullyBlocked)
  {
    ++stats.shaftsFullyBlocked; // as pairFormFactor and walkDeferred count it
    return ShaftProof::Blocked;
  }
  return pair.unblocked ? ShaftProof::Visible : ShaftProof::None;
}

int TransportProbe::cutPolygons(int emitter, int receiver) const
{
  PairScratch scratch;
  VisibilityStats stats;
  PatchPair pair = T.Side.pair(emitter, receiver);
  T.Visibility.prepare(pair, scratch.visibility, stats);
  return pair.unblocked || pair.fullyBlocked ? 0 : static_cast<int>(scratch.visibility.polygons.size());
}

void TransportProbe::shaftSegmentsBlocked(const std::vector<ShadowSegment>& segments,
  PairScratch& scratch, std::vector<char>& blocked, VisibilityStats& stats) const
{
  blocked.assign(segments.size(), 0);
  if (segments.empty())
  {
    return;
  }
  // As pairFormFactor asks them: the pair's blockers prepared (the walk put off while
  // recent blockers answer), then each segment in turn.
  const PairVisibility& visibility = T.Visibility;
  PatchPair pair = patchPair(T.TheScene, segments.front().excludeB, segments.front().excludeA);
  visibility.prepare(pair, scratch.visibility, stats);
  if (pair.fullyBlocked)
  {
    ++stats.shaftsFullyBlocked;
    blocked.assign(segments.size(), 1);
    return;
  }
  for (std::size_t k = 0; k < segments.size(); ++k)
  {
    if (!pair.unblocked)
    {
      ++stats.raysCast;
      blocked[k] = visibility.occluded(segments[k], scratch.visibility) ? 1 : 0;
    }
  }
  visibility.endPair(scratch.visibility, stats);
}

} // namespace sr
