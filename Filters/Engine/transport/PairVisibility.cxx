#include "transport/PairVisibility.h"

#include "shaft/FullyBlocked.h"
#include "shaft/Shaft.h"

#include <algorithm>
#include <cmath>

namespace sr
{

VisibilityRules visibilityRules(VisibilityMode mode)
{
  VisibilityRules rules;
  switch (mode)
  {
    case VisibilityMode::None: rules.occlusion = false; break;
    case VisibilityMode::AllObjects: rules.everyTriangle = true; break;
    case VisibilityMode::Hierarchy: break;
    case VisibilityMode::Shaft: rules.shaftForRays = true; break;
    case VisibilityMode::Embree: rules.embree = true; break;
  }
  return rules;
}

bool triangleBehind(const Scene& scene, const Patch& plane, int t)
{
  const double eps = scene.selfHitOffset();
  for (int c = 0; c < 3; ++c)
  {
    if (dot(plane.normal, scene.vertex(t, c) - plane.centroid) > eps)
    {
      return false;
    }
  }
  return true;
}

PairVisibility::PairVisibility(const Scene& scene, const Bvh& bvh, const TransportOptions& options,
  const IntegratedSide& side)
  : TheScene(scene)
  , Hierarchy(bvh)
  , Side(side)
  , Rules(visibilityRules(options.visibility))
  , ExactCut(options.exactCut())
  , CandidateTreeMin(options.candidateTreeMin)
  , ShadowCacheSize(options.shadowCacheSize)
{
  if (Rules.embree)
  {
    Embree = std::make_shared<const EmbreeVisibility>(scene, 0);
  }
}

void PairVisibility::findSolids()
{
  Convex = findConvexSolids(TheScene, Hierarchy);
}

const std::string& PairVisibility::error() const
{
  static const std::string none;
  return Embree ? Embree->error() : none;
}

bool PairVisibility::occluded(
  const Vec3& from, const Vec3& to, const PatchPair& pair, VisibilityScratch& scratch) const
{
  return occluded(makeShadowSegment(from, pair.from->normal, to, pair.to->normal,
                    TheScene.selfHitOffset(), pair.target, pair.integrated),
    scratch);
}

bool PairVisibility::occluded(const ShadowSegment& s, VisibilityScratch& scratch) const
{
  if (scratch.cast)
  {
    scratch.cast->push_back(s);
  }
  if (Rules.everyTriangle)
  {
    return occludedByAllObjects(TheScene, s);
  }
  if (Rules.embree)
  {
    return Embree->occluded(s);
  }
  if (Rules.shaftForRays)
  {
    return occludedThroughShaft(s, scratch);
  }
  return occludedByHierarchy(TheScene, Hierarchy, s);
}

void PairVisibility::occludedInPackets(const ShadowSegment* segments, int count, bool* blocked) const
{
  Embree->occluded(segments, count, blocked);
}

bool PairVisibility::occludedThroughShaft(const ShadowSegment& s, VisibilityScratch& scratch) const
{
  ShadowCacheScratch& cache = scratch.cache;
  if (cache.deferred.pending)
  {
    if (cache.recent.occludes(TheScene, Hierarchy, s))
    {
      return true;
    }
    walkDeferred(scratch);
  }
  if (cache.answer != ShadowCacheScratch::ShaftAnswer::Rays)
  {
    // The proofs of a walk put off answer it: counted as cast by the caller, not traced.
    --cache.deferred.stats->raysCast;
    return cache.answer == ShadowCacheScratch::ShaftAnswer::AllBlocked;
  }
  // The paper's part 3: the ray through the candidate list. A long list that keeps
  // serving rays gets a hierarchy of its own (the break-even in CandidateHierarchy.h);
  // until then, and for short lists, the flat list in order.
  CandidateHierarchy& tree = scratch.listTree;
  if (!tree.built && static_cast<int>(scratch.list.size()) >= CandidateTreeMin &&
    candidateTreePays(scratch.list.size(), ++tree.raysThroughList))
  {
    buildCandidateHierarchy(scratch.list, tree);
  }
  const bool blocked = tree.built
    ? occludedByCandidateHierarchy(TheScene, Hierarchy, scratch.list, tree, s)
    : occludedByCandidates(TheScene, Hierarchy, scratch.list, s);
  if (blocked)
  {
    rememberBlocker(scratch);
  }
  return blocked;
}

bool PairVisibility::deferWalk(
  const PatchPair& pair, VisibilityScratch& scratch, VisibilityStats& stats) const
{
  // Only where the cache holds something: with nothing recent (a convex room, the first
  // pair of a thread) the walk and its proofs come first, as without the cache, so that
  // a pair the proofs answer casts no ray at all.
  ShadowCacheScratch& cache = scratch.cache;
  if (cache.recent.capacity() != ShadowCacheSize)
  {
    cache.recent.setCapacity(ShadowCacheSize);
  }
  // Nor after a pair the proofs answered: they come in runs (the receivers behind one
  // wall, the empty shafts over open ground), and there the cache would only delay them.
  if (cache.recent.empty() || scratch.cast || cache.recent.lastPairProven())
  {
    return false;
  }
  cache.deferred = { true, pair.target, pair.integrated, &stats };
  return true;
}

void PairVisibility::walkDeferred(VisibilityScratch& scratch) const
{
  ShadowCacheScratch& cache = scratch.cache;
  cache.deferred.pending = false;
  PatchPair pair = patchPair(TheScene, cache.deferred.integrated, cache.deferred.target);
  VisibilityStats& stats = *cache.deferred.stats;
  walkShaft(pair, scratch, stats);
  // The proofs answer every ray, as they would have before the first one (where the pair
  // then cast none): closed, or empty or only touched.
  if (pair.fullyBlocked)
  {
    ++stats.shaftsFullyBlocked;
    cache.answer = ShadowCacheScratch::ShaftAnswer::AllBlocked;
  }
  else if (pair.unblocked)
  {
    cache.answer = ShadowCacheScratch::ShaftAnswer::AllVisible;
  }
}

void PairVisibility::rememberBlocker(VisibilityScratch& scratch) const
{
  const CandidateHierarchy& tree = scratch.listTree;
  const Candidate& c = tree.built ? scratch.list[tree.cached[0]] : scratch.list.front();
  ShadowCacheScratch& cache = scratch.cache;
  Candidate* held = cache.pairBlockers;
  const auto same = [&](const Candidate& h) { return h.kind == c.kind && h.index == c.index; };
  int k = 0;
  while (k < cache.pairBlockerCount && !same(held[k]))
  {
    ++k;
  }
  if (k == 0 && cache.pairBlockerCount > 0)
  {
    return; // the common case: the ray before had the same blocker
  }
  if (k == cache.pairBlockerCount)
  {
    // New: it goes in front, the oldest out.
    cache.pairBlockerCount = std::min(cache.pairBlockerCount + 1, ShadowCacheScratch::PairBlockers);
    k = std::min(k, ShadowCacheScratch::PairBlockers - 1);
    held[k] = c;
  }
  std::rotate(held, held + k, held + k + 1);
}

void PairVisibility::endPair(VisibilityScratch& scratch, VisibilityStats& stats) const
{
  ShadowCacheScratch& cache = scratch.cache;
  if (cache.deferred.pending)
  {
    // Every ray it asked met a recent pair's blocker (or it asked none): no shaft.
    ++stats.pairsAnsweredByShadowCache;
    cache.deferred.pending = false;
    cache.recent.setLastPairProven(false);
    return;
  }
  // The pair's latest blockers go to the cache, the latest at the front. Once a pair, not
  // at every change of blocker: the next pairs gain about as much either way (measured
  // on a replay of rows of a room of 5000 boxes), and the cache is searched four times a
  // pair.
  for (int k = cache.pairBlockerCount - 1; k >= 0; --k)
  {
    cache.recent.remember(cache.pairBlockers[k]);
  }
}

void PairVisibility::startPair(VisibilityScratch& scratch) const
{
  scratch.cache.deferred.pending = false;
  scratch.cache.answer = ShadowCacheScratch::ShaftAnswer::Rays;
  scratch.cache.pairBlockerCount = 0;
  scratch.list.clear();
  scratch.listTree.built = false;
  scratch.listTree.raysThroughList = 0;
  scratch.blockers.clear();
}

void PairVisibility::prepare(PatchPair& pair, VisibilityScratch& scratch, VisibilityStats& stats) const
{
  startPair(scratch);
  if (!Rules.occlusion)
  {
    pair.unblocked = true;
    return;
  }
  if (!ExactCut && !Rules.shaftForRays)
  {
    return; // rays from the root or against everything: no shaft to build
  }
  if (!ExactCut && deferWalk(pair, scratch, stats))
  {
    return;
  }
  walkShaft(pair, scratch, stats);
}

void PairVisibility::walkShaft(PatchPair& pair, VisibilityScratch& scratch, VisibilityStats& stats) const
{
  if (closedByRecentCloser(pair, scratch))
  {
    // Its own walk would list that polygon and gather it whole, and the one-blocker
    // proof would close the shaft with it: the same answer, without the walk.
    pair.fullyBlocked = true;
    ++stats.pairsClosedByRecentBlocker;
    scratch.cache.recent.setLastPairProven(true);
    return;
  }
  walkShaftAndProve(pair, scratch, stats);
  scratch.cache.recent.setLastPairProven(pair.unblocked || pair.fullyBlocked);
}

void PairVisibility::walkShaftAndProve(
  PatchPair& pair, VisibilityScratch& scratch, VisibilityStats& stats) const
{
  bool touchingOnly = shaftBlockers(pair, scratch, stats);
  if (ExactCut && !touchingOnly && !scratch.blockers.empty())
  {
    touchingOnly = dropBlockersOutsidePairHull(pair, scratch);
    stats.shaftsOnlyTouched += touchingOnly ? 1 : 0;
  }
  // Which side to integrate follows from the shaft's blockers in every mode (the naive
  // reference's too), so that the modes integrate the same points.
  if (ExactCut && Side.softerShadowsOnTarget(pair, scratch.blockers))
  {
    std::swap(pair.integrated, pair.target);
    std::swap(pair.from, pair.to);
  }
  if (ExactCut && Rules.everyTriangle)
  {
    everyOtherTriangle(pair, scratch);
  }
  else if (scratch.list.empty() || touchingOnly)
  {
    pair.unblocked = true;
    return;
  }
  else if (!ExactCut && scratch.blockers.empty())
  {
    return; // rays through the candidate list
  }
  pair.unblocked = scratch.blockers.empty();
  gatherAndProve(pair, scratch);
}

void PairVisibility::everyOtherTriangle(const PatchPair& pair, VisibilityScratch& scratch) const
{
  scratch.list.clear();
  scratch.blockers.clear();
  for (int t = 0; t < static_cast<int>(TheScene.triangles().size()); ++t)
  {
    const int patch = TheScene.triangles()[t].patch;
    if (patch != pair.integrated && patch != pair.target)
    {
      scratch.blockers.push_back(t);
    }
  }
}

void PairVisibility::gatherAndProve(PatchPair& pair, VisibilityScratch& scratch) const
{
  // The proofs run wherever the blockers came from the shaft: under the exact cut in
  // every mode but the naive reference (every triangle, unproven), and for rays in Shaft
  // mode.
  const bool gathered = !pair.unblocked && !Rules.everyTriangle && (ExactCut || Rules.shaftForRays);
  const ConvexSolids* convex = Convex.size() > 0 ? &Convex : nullptr;
  if (gathered)
  {
    gatherBlockerPolygons(
      TheScene, scratch.blockers, pair.target, scratch.sorted, scratch.polygons, convex);
    pair.fullyBlocked = closedByOneBlocker(pair, scratch);
    if (pair.fullyBlocked)
    {
      return;
    }
  }
  if (ExactCut)
  {
    // Cutting many small blockers out of the emitter one by one splits it into many
    // fragments (a finely meshed box): past a few dozen polygons, whole patches and
    // planar faces merged, each point takes the union of their shadows instead
    // (ShadowUnion), and the pair refines one level deeper. Only the one-by-one cut
    // reads the blockers' order.
    if (!gathered)
    {
      gatherBlockerPolygons(
      TheScene, scratch.blockers, pair.target, scratch.sorted, scratch.polygons, convex);
    }
    // Every pair leaves out the faces of solids its whole integrated side sees from
    // behind, after the proofs (a solid's back face alone may close a shaft its front
    // faces close only together): the front faces hide all the solid hides, and each
    // point cuts about half the polygons (dropFacesSeenFromBehind). A crowded pair stays
    // crowded, refining as deep: the shadows are as fine. What is left picks the cut
    // (visiblePolygonFactor: one by one up to MaxFragmentCutBlockers). Every point's
    // factor is the same to rounding; the 538-patch box room solves 1.7 times as fast.
    pair.crowded = scratch.polygons.size() > static_cast<std::size_t>(MaxFragmentCutBlockers);
    // The naive reference (every triangle) keeps every face: the modes are checked
    // against it.
    if (!Rules.everyTriangle)
    {
      dropFacesSeenFromBehind(pair, scratch);
    }
    if (scratch.polygons.size() <= static_cast<std::size_t>(MaxFragmentCutBlockers))
    {
      orderLargestFirst(scratch.polygons, pair.from->centroid, scratch.polygonOrder, scratch.spare);
    }
  }
}

namespace
{

// The distinct corners of patch p's triangles, into `out`. A corner already listed is
// not added again (a quad's two triangles share two): the proofs pair every corner of one
// patch with every corner of the other. Past 64 corners only the last 8 are searched, to
// bound the cost.
void distinctCorners(const Scene& scene, const Patch& p, std::vector<Vec3>& out)
{
  out.clear();
  for (int t = p.firstTriangle; t < p.firstTriangle + p.triangleCount; ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      const Vec3& v = scene.vertex(t, c);
      const std::ptrdiff_t size = static_cast<std::ptrdiff_t>(out.size());
      const auto recent = out.end() - (size <= 64 ? size : 8);
      if (std::none_of(recent, out.end(), [&](const Vec3& w) { return w == v; }))
      {
        out.push_back(v);
      }
    }
  }
}

// The axis polygon j lies across, or -1: its normal within 1e-12 of the axis and its
// corners within `flat` of one coordinate there, whose range goes to [low, high].
int axisPlane(const BlockerPolygons& polygons, int j, double flat, double& low, double& high)
{
  const Vec3& normal = polygons.normals[j];
  const int axis = std::fabs(normal.x) >= std::fabs(normal.y) && std::fabs(normal.x) >= std::fabs(normal.z)
    ? 0
    : (std::fabs(normal.y) >= std::fabs(normal.z) ? 1 : 2);
  if (!(std::fabs(normal[axis]) > 1 - 1e-12))
  {
    return -1;
  }
  low = high = polygons.corners[polygons.starts[j]][axis];
  for (int c = polygons.starts[j] + 1; c < polygons.starts[j + 1]; ++c)
  {
    low = std::min(low, polygons.corners[c][axis]);
    high = std::max(high, polygons.corners[c][axis]);
  }
  return high - low <= flat ? axis : -1;
}

// Polygon i (across `axis`, its corners in [low, high] there) and every later polygon
// not yet grouped in the same plane, into the proof's group; returns the group's spread
// about polygon i's first corner.
double planeGroup(const BlockerPolygons& polygons, int i, int axis, double low, double high,
  double flat, ProofScratch& proof)
{
  const double level = polygons.corners[polygons.starts[i]][axis];
  proof.groupCorners.assign(1, &polygons.corners[polygons.starts[i]]);
  proof.groupCounts.assign(1, polygons.starts[i + 1] - polygons.starts[i]);
  double spread = std::max(high - level, level - low);
  for (int j = i + 1; j < polygons.size(); ++j)
  {
    double lowJ = 0, highJ = 0;
    if (!proof.grouped[j] && axisPlane(polygons, j, flat, lowJ, highJ) == axis &&
      lowJ >= level - flat && highJ <= level + flat)
    {
      spread = std::max({ spread, highJ - level, level - lowJ });
      proof.grouped[j] = 1;
      proof.groupCorners.push_back(&polygons.corners[polygons.starts[j]]);
      proof.groupCounts.push_back(polygons.starts[j + 1] - polygons.starts[j]);
    }
  }
  return spread;
}

} // namespace

bool PairVisibility::closedByRecentCloser(const PatchPair& pair, VisibilityScratch& scratch) const
{
  // Where the proofs run at all: the exact cut, blockers from the shaft.
  if (!ExactCut || Rules.everyTriangle || !Rules.occlusion || scratch.recentCloser.empty())
  {
    return false;
  }
  ProofScratch& proof = scratch.proof;
  distinctCorners(TheScene, *pair.from, proof.fromCorners);
  distinctCorners(TheScene, *pair.to, proof.toCorners);
  return blocksEverySegment(scratch.recentCloser.data(), static_cast<int>(scratch.recentCloser.size()),
    proof.fromCorners, pair.from->normal, proof.toCorners, pair.to->normal, TheScene.selfHitOffset());
}

bool PairVisibility::closedByOneBlocker(const PatchPair& pair, VisibilityScratch& scratch) const
{
  // Exact, so every mode may use it: rays in any mode would all be blocked, and the
  // receiver points all dark. The patches' triangle corners bound them, concave or not.
  ProofScratch& proof = scratch.proof;
  distinctCorners(TheScene, *pair.from, proof.fromCorners);
  distinctCorners(TheScene, *pair.to, proof.toCorners);
  const BlockerPolygons& polygons = scratch.polygons;
  for (int b = 0; b < polygons.size(); ++b)
  {
    const int first = polygons.starts[b];
    const int count = polygons.starts[b + 1] - first;
    if (blocksEverySegment(&polygons.corners[first], count, proof.fromCorners,
          pair.from->normal, proof.toCorners, pair.to->normal, TheScene.selfHitOffset()))
    {
      if (b >= polygons.firstFace || count == 3)
      {
        scratch.recentCloser.assign(&polygons.corners[first], &polygons.corners[first] + count);
      }
      return true;
    }
  }
  return closedByCoplanarBlockers(pair, scratch);
}

bool PairVisibility::closedByCoplanarBlockers(const PatchPair& pair, VisibilityScratch& scratch) const
{
  // Blockers in one plane, taken together: a wall built of several boxes or faces (each
  // convex, none closing the shaft alone). Grouped by planes across an axis (walls along
  // the axes, as most models build them): every corner of every member within 1e-12 of
  // the scene's size of one coordinate there; that spread, a mesh's rounding, goes to the
  // proof, which allows for it. Tilted walls are left to the single-blocker proof.
  const BlockerPolygons& polygons = scratch.polygons;
  const int n = polygons.size();
  if (n < 2 || n > MaxCoplanarProof)
  {
    return false;
  }
  const double flat = 1e-12 * length(TheScene.bounds().diagonal());
  ProofScratch& proof = scratch.proof;
  proof.grouped.assign(static_cast<std::size_t>(n), 0);
  for (int i = 0; i < n; ++i)
  {
    double low = 0, high = 0;
    const int axis = proof.grouped[i] ? -1 : axisPlane(polygons, i, flat, low, high);
    if (axis < 0)
    {
      continue;
    }
    const double spread = planeGroup(polygons, i, axis, low, high, flat, proof);
    Vec3 normal;
    normal[axis] = 1;
    if (proof.groupCorners.size() >= 2 &&
      coplanarBlockersCloseEverySegment(proof.groupCorners, proof.groupCounts, normal, spread,
        proof.fromCorners, pair.from->normal, proof.toCorners, pair.to->normal,
        TheScene.selfHitOffset()))
    {
      return true;
    }
  }
  return false;
}

bool PairVisibility::shaftBlockers(
  const PatchPair& pair, VisibilityScratch& scratch, VisibilityStats& stats) const
{
  // The paper's part 1. The shaft always runs from the target (emitter side) to the
  // integrated side, so a pair gets the same list whichever direction asked for it.
  const Shaft shaft = formPatchShaft(*pair.to, *pair.from, TheScene.selfHitOffset());
  // Part 2. Rays alone need no list of triangles: overlapping leaves stay closed.
  stats.walkNodes += ExactCut
    ? buildCandidateList(shaft, Hierarchy, TheScene, pair.target, pair.integrated, scratch.list)
    : buildRayCandidateList(shaft, Hierarchy, pair.target, pair.integrated, scratch.list);
  ++stats.shaftsBuilt;
  if (!ExactCut && !standsForAnyTriangle(shaft, Hierarchy, scratch.list))
  {
    scratch.list.clear(); // closed leaves whose triangles all lie outside: empty
  }
  stats.candidates += static_cast<std::int64_t>(scratch.list.size());
  if (scratch.list.empty())
  {
    ++stats.shaftsEmpty;
    return false;
  }
  // Rays only (no exact cut): a long list is never all neighbours touching the hull, and
  // expanding it would cost more than the rays it might save. A closed leaf counts as one
  // entry here, so lists of up to 64 triangles are tried: that proves more shafts closed
  // by one blocker in a crowded room, at no measurable cost.
  if (!ExactCut && scratch.list.size() > MaxTouchingProof)
  {
    return false;
  }
  appendListTriangles(shaft, Hierarchy, scratch.list, scratch.blockers);
  dropTouchingBlockers(pair, shaft, scratch.blockers);
  if (scratch.blockers.empty())
  {
    // Only neighbours touching the shaft's hull: no ray can be blocked, in any mode (a
    // convex enclosure casts none). The rays' answers would all be "visible" anyway, so
    // the radiosity stays bit for bit that of the other modes.
    ++stats.shaftsOnlyTouched;
    return true;
  }
  return false;
}

bool PairVisibility::dropBlockersOutsidePairHull(const PatchPair& pair, VisibilityScratch& scratch) const
{
  // The shaft is a hull of the two patches' boxes; the segments between the patches fill
  // the tighter hull of the patches themselves. A triangle that a plane keeps from that
  // hull cannot block, in any mode: a non-planar wall's neighbours (the Cornell box's
  // twisted red wall, whose every triangle bends by a few hundredths of a millimetre)
  // touch it only along shared edges. Left in, they would send many of the Cornell box's
  // pairs to the adaptive integration instead of the exact contour integral, and,
  // touching the target, make its shadows look the sharper when the integrated side is
  // chosen. Long lists are left alone: they hold real blockers anyway, and in a room of
  // 5000 boxes the cut costs 8% of the Exact rows and changes no point.
  // A patch of many triangles and no outline lists every corner once per triangle and
  // every diagonal as an edge: its hull costs milliseconds a pair (two 64-corner stars)
  // for a few box axes. Such pairs keep their list.
  if (scratch.blockers.size() > MaxPairHullCull)
  {
    return false;
  }
  int corners = 0;
  for (const int patch : { pair.integrated, pair.target })
  {
    if (!TheScene.outline(patch, corners) &&
      TheScene.patches()[patch].triangleCount > MaxPairHullTriangles)
    {
      return false;
    }
  }
  setElementTarget(TheScene, pair.target, scratch.pairHull);
  formPairHull(TheScene, pair.integrated, scratch.pairHull);
  const double margin = TheScene.selfHitOffset();
  std::size_t kept = 0;
  for (const int t : scratch.blockers)
  {
    const Vec3 corners[3] = { TheScene.vertex(t, 0), TheScene.vertex(t, 1), TheScene.vertex(t, 2) };
    if (!outsideHull(scratch.pairHull, corners, 3, margin))
    {
      scratch.blockers[kept++] = t;
    }
  }
  scratch.blockers.resize(kept);
  return kept == 0;
}

bool PairVisibility::bothPatchesOnOneSide(const PatchPair& pair, int t) const
{
  const Vec3 &a = TheScene.vertex(t, 0), &b = TheScene.vertex(t, 1), &c = TheScene.vertex(t, 2);
  const Vec3 n = cross(b - a, c - a);
  const double scale = length(n);
  if (!(scale > 0))
  {
    return false;
  }
  // Signed distances times |n|; on the plane within the self-hit offset counts as both.
  const double eps = TheScene.selfHitOffset() * scale;
  bool above = false, below = false;
  for (const Patch* p : { pair.from, pair.to })
  {
    for (int k = p->firstTriangle; k < p->firstTriangle + p->triangleCount; ++k)
    {
      for (int corner = 0; corner < 3; ++corner)
      {
        const double h = dot(n, TheScene.vertex(k, corner) - a);
        above = above || h > eps;
        below = below || h < -eps;
      }
    }
    if (above && below)
    {
      return false;
    }
  }
  return true;
}

void PairVisibility::dropTouchingBlockers(
  const PatchPair& pair, const Shaft& shaft, std::vector<int>& blockers) const
{
  // Touching a shaft is not blocking it. The segments between the two patches fill their
  // convex hull, which lies inside every plane of the shaft and inside its extent box;
  // a triangle wholly on or outside one of those planes (a neighbour on an adjacent
  // wall, a box side standing on a patch) cannot enter it. Proven per triangle, exactly;
  // the shaft's own tests keep such triangles, being widened for rounding.
  const double eps = TheScene.selfHitOffset();
  auto outsidePlane = [&](int t, const Vec3& normal, double d) {
    for (int c = 0; c < 3; ++c)
    {
      if (dot(normal, TheScene.vertex(t, c)) + d < -eps)
      {
        return false;
      }
    }
    return true;
  };
  std::size_t kept = 0;
  for (const int t : blockers)
  {
    // Behind or on either patch's own plane.
    bool drop = triangleBehind(TheScene, *pair.from, t) || triangleBehind(TheScene, *pair.to, t);
    // On or outside a joining plane.
    for (int k = 0; k < shaft.joiningPlaneCount && !drop; ++k)
    {
      drop = outsidePlane(t, shaft.planes[k].normal, shaft.planes[k].d);
    }
    // On or outside a face of the extent box.
    for (int axis = 0; axis < 3 && !drop; ++axis)
    {
      Vec3 n;
      n[axis] = 1;
      drop = outsidePlane(t, n, -shaft.extent.hi[axis]) || outsidePlane(t, -n, shaft.extent.lo[axis]);
    }
    // Both patches on one side of its own plane: a box's side that both see edge-on or
    // from outside, which the shaft's planes cannot tell from one standing in between.
    drop = drop || bothPatchesOnOneSide(pair, t);
    if (!drop)
    {
      blockers[kept++] = t;
    }
  }
  blockers.resize(kept);
}

void PairVisibility::dropFacesSeenFromBehind(const PatchPair& pair, VisibilityScratch& scratch) const
{
  const ClosedSolids& solids = TheScene.closedSolids();
  BlockerPolygons& polygons = scratch.polygons;
  if ((solids.size() == 0 && Convex.size() == 0) || polygons.size() == 0)
  {
    return;
  }
  const double offset = TheScene.selfHitOffset();
  const Box from = pair.from->box.padded(offset), to = pair.to->box.padded(offset);
  // The proofs are done with their workspace: its corners serve here.
  std::vector<Vec3>& side = scratch.proof.fromCorners;
  std::vector<Vec3>& target = scratch.proof.toCorners;
  distinctCorners(TheScene, *pair.from, side);
  target.clear();
  std::vector<int>& outside = scratch.proof.outsideSolids;
  std::vector<int>& notOutside = scratch.proof.notOutsideSolids;
  outside.clear();
  notOutside.clear();
  // Both patches outside the convex solid and on its floor's side, found once a pair.
  auto outsideConvex = [&](int s) {
    if (std::find(outside.begin(), outside.end(), s) != outside.end())
    {
      return true;
    }
    if (std::find(notOutside.begin(), notOutside.end(), s) != notOutside.end())
    {
      return false;
    }
    if (target.empty())
    {
      distinctCorners(TheScene, *pair.to, target);
    }
    const ConvexSolid& solid = Convex.solids[s];
    const bool ok = outsideAndOnTheFloorSide(solid, side.data(), int(side.size()), offset) &&
      outsideAndOnTheFloorSide(solid, target.data(), int(target.size()), offset);
    (ok ? outside : notOutside).push_back(s);
    return ok;
  };
  auto seenFromBehind = [&](int b) {
    const int solid = polygons.solids[b];
    if (solid >= 0 ? solids.boxes[solid].overlaps(from) || solids.boxes[solid].overlaps(to)
                   : polygons.convex[b] < 0 || !outsideConvex(polygons.convex[b]))
    {
      return false;
    }
    // Every corner of the integrated side strictly behind the face's plane: so is all of
    // it, and every point integrated on it.
    const Vec3& normal = polygons.normals[b];
    const Vec3& on = polygons.corners[polygons.starts[b]];
    return std::all_of(side.begin(), side.end(),
      [&](const Vec3& x) { return dot(normal, x - on) < -offset; });
  };
  BlockerPolygons& kept = scratch.spare;
  kept.clear();
  for (int b = 0; b < polygons.size(); ++b)
  {
    if (!seenFromBehind(b))
    {
      kept.add(polygons, b);
    }
  }
  if (kept.size() < polygons.size())
  {
    std::swap(polygons, kept);
  }
}

} // namespace sr
