// ShadowRay: answers "is the segment from a receiver sample point to an emitter sample
// blocked?" three ways that must agree bit for bit: against every object, by traversal
// from the hierarchy's root, and against a shaft's candidate list (paper part 3).
#pragma once

#include "base/Vec3.h"
#include "shaft/CandidateList.h"

namespace sr
{

class Bvh;
class Scene;
struct CandidateHierarchy;

/// A shadow ray: the open segment origin + t * dir for t in (tMin, tMax). The reference
/// patches' own triangles are never tested (a planar patch cannot shadow itself).
struct ShadowSegment
{
  Vec3 origin;
  Vec3 dir; ///< target - origin (not normalized)
  double tMin = 0;
  double tMax = 1;
  int excludeA = -1; ///< patch id
  int excludeB = -1; ///< patch id
};

/// Builds the segment between two surface points, shortened at both ends by the scene's
/// self-hit offset so that neither the start nor the end surface (nor a neighbour touching
/// it) counts as a blocker.
ShadowSegment makeShadowSegment(const Vec3& from, const Vec3& to, double selfHitOffset,
  int excludeA, int excludeB);

/// The segment between a point on a receiver (unit front normal `fromNormal`) and a point
/// on an emitter (`toNormal`), trimmed to the part at least `selfHitOffset` in front of
/// both surfaces' planes. Nothing lying within half that offset of either plane can then
/// be hit, in any mode, which is what lets a shaft drop coplanar neighbours exactly.
ShadowSegment makeShadowSegment(const Vec3& from, const Vec3& fromNormal, const Vec3& to,
  const Vec3& toNormal, double selfHitOffset, int excludeA, int excludeB);

/// The naive reference: tests every triangle of the scene.
bool occludedByAllObjects(const Scene& scene, const ShadowSegment& s);

/// Traditional ray casting: traversal from the root of the hierarchy.
bool occludedByHierarchy(const Scene& scene, const Bvh& bvh, const ShadowSegment& s);

/// Part 3 of the paper: tests the candidate list in order, descending into closed nodes,
/// stopping at the first hit. The blocker is moved to the front of `list` (those before
/// it shift back by one): that is the shadow cache (Haines & Greenberg 1986), so the next
/// ray of the shaft tests it first, and the blockers before it soon after. A wall of many
/// quads blocks neighbouring rays with one quad after another: moved to the front rather
/// than swapped there, the recent ones stay near the front (5-10% faster per query in the
/// partitioned room and on the open ground, measured).
bool occludedByCandidates(
  const Scene& scene, const Bvh& bvh, CandidateList& list, const ShadowSegment& s);

/// Part 3 through a hierarchy over the candidate list (CandidateHierarchy.h): the cached
/// blocker first, then an any-hit walk of the small tree, closed nodes descending into
/// the scene's hierarchy. The same answer as occludedByCandidates, bit for bit.
bool occludedByCandidateHierarchy(const Scene& scene, const Bvh& bvh, const CandidateList& list,
  CandidateHierarchy& hierarchy, const ShadowSegment& s);

} // namespace sr
