#include "transport/Transport.h"

#include "base/Executor.h"
#include "kernels/ContourIntegral.h"
#include "kernels/FormFactor.h"
#include "shaft/FullyBlocked.h"
#include "visibility/ShadowRay.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>

namespace sr
{
namespace
{

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// True when triangle t lies wholly on or behind the plane of `plane` (within the scene's
// self-hit offset): it can neither see nor hide anything in front of that patch.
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

} // namespace

/// One unordered pair as integrated: points of `integrated` against patch `target`.
struct Transport::Pair
{
  int integrated = -1;
  int target = -1;
  const Patch* from = nullptr; ///< the integrated side
  const Patch* to = nullptr;   ///< the target side
  bool unblocked = false;      ///< empty shaft (or no visibility): exact without blockers
  bool sampled = false;        ///< too many blockers to cut out: rays to emitter cells
  bool fullyBlocked = false;   ///< one blocker crosses every segment: the factor is 0
  bool culled = false;         ///< exact cut: each element cuts only its own blockers
  bool cut = false;            ///< its first elements cut along contact lines
};

Transport::Transport(const Scene& scene, const RadiosityOptions& options)
  : TheScene(scene)
  , Options(options)
  , Rule(quadratureRule(options.receiverSamples))
{
  Hierarchy.build(scene);
  if (options.visibility == VisibilityMode::Embree)
  {
    Embree = std::make_shared<const EmbreeVisibility>(scene, 0);
  }
  PairTolerance = pairTolerance(scene, options.targetError);
  const bool exactCut = options.kernel == FormFactorKernel::PointToPolygon &&
    options.estimator == VisibilityEstimator::Exact;
  Depth = options.maxSubdivision > 0 ? options.maxSubdivision
                                     : automaticDepth(scene, options.targetError, exactCut);
  if (exactCut && options.visibility != VisibilityMode::None)
  {
    Contacts = findContacts(scene, Hierarchy);
  }
  const int n = static_cast<int>(scene.patches().size());
  if (options.kernel == FormFactorKernel::Disk)
  {
    DiskSamples.resize(n);
    for (int p = 0; p < n; ++p)
    {
      DiskSamples[p] = emitterSamples(scene, p, options.emitterSamples);
    }
  }
  else
  {
    Cells.resize(n);
    for (int p = 0; p < n; ++p)
    {
      Cells[p] = emitterCells(scene, p, options.emitterSamples);
    }
  }
}

const std::string& Transport::error() const
{
  static const std::string none;
  return Embree ? Embree->error() : none;
}

double Transport::pairTolerance(const Scene& scene, double targetError)
{
  // A relative error t on every form factor moves a radiosity by up to t / (1 - rho):
  // in a closed white scene every row's error adds up in the same direction.
  return targetError * std::clamp(1.0 - scene.maxReflectance(), 1e-2, 1.0);
}

int Transport::automaticDepth(const Scene& scene, double targetError, bool exactCut)
{
  // A stiff scene multiplies every row's error by up to 1 / (1 - rho): the cluttered
  // white furnace at rho 0.99 came within 2.3e-3 of 1 / (1 - rho) at depth 3 and 4.8e-4
  // at depth 4 (twice the time), while at rho 0.9 depth 3 already gave 7e-4 (6.1e-4
  // since the side choice).
  if (scene.maxReflectance() > 0.95)
  {
    return 4;
  }
  // Where each pair may err by about 2e-4 of its factor or more (the default target with
  // rho up to 0.8), one level fewer holds the target, in half the time: the same furnace
  // at depth 2 gave 3.7e-4 at rho 0.5 and 6.5e-4 at 0.8, but 9.7e-4 at 0.85 (tolerance
  // 1.5e-4), too near. The threshold lies between the two. Only for the exact cut, where
  // it was measured: rays to emitter cells and the disk kernel keep 3.
  return exactCut && pairTolerance(scene, targetError) >= 1.75e-4 ? 2 : 3;
}

int Transport::integratedSide(int a, int b) const
{
  const double areaA = TheScene.patches()[a].area, areaB = TheScene.patches()[b].area;
  if (areaA != areaB)
  {
    return areaA < areaB ? a : b;
  }
  return std::min(a, b);
}

bool Transport::backFacing(const Scene& scene, int a, int b)
{
  // Back-facing (or coplanar) when one patch lies wholly on or behind the other's plane:
  // then no point of one sees the front of the other and no energy moves. The corners
  // tested are the patch's own vertices: a tilted patch's box sticks out of its plane.
  auto behind = [&](const Patch& plane, const Patch& other) {
    for (int t = other.firstTriangle; t < other.firstTriangle + other.triangleCount; ++t)
    {
      if (!triangleBehind(scene, plane, t))
      {
        return false;
      }
    }
    return true;
  };
  const Patch& pa = scene.patches()[a];
  const Patch& pb = scene.patches()[b];
  return behind(pa, pb) || behind(pb, pa);
}

bool Transport::occluded(
  const Vec3& from, const Vec3& to, const Pair& pair, PairScratch& scratch) const
{
  return occluded(makeShadowSegment(from, pair.from->normal, to, pair.to->normal,
                    TheScene.selfHitOffset(), pair.target, pair.integrated),
    scratch);
}

bool Transport::occluded(const ShadowSegment& s, PairScratch& scratch) const
{
  if (scratch.cast)
  {
    scratch.cast->push_back(s);
  }
  switch (Options.visibility)
  {
    case VisibilityMode::AllObjects: return occludedByAllObjects(TheScene, s);
    case VisibilityMode::Hierarchy: return occludedByHierarchy(TheScene, Hierarchy, s);
    case VisibilityMode::Embree: return Embree->occluded(s);
    default:
      return occludedThroughShaft(s, scratch);
  }
}

bool Transport::occludedThroughShaft(const ShadowSegment& s, PairScratch& scratch) const
{
  if (scratch.deferred.pending)
  {
    if (scratch.recent.occludes(TheScene, Hierarchy, s))
    {
      return true;
    }
    walkDeferred(scratch);
  }
  if (scratch.answer != PairScratch::ShaftAnswer::Rays)
  {
    // The proofs of a walk put off answer it: counted as cast by the caller, not traced.
    --scratch.deferred.stats->raysCast;
    return scratch.answer == PairScratch::ShaftAnswer::AllBlocked;
  }
  // A long list that keeps serving rays gets a hierarchy of its own (the break-even in
  // CandidateHierarchy.h); until then, and for short lists, the flat list in order.
  CandidateHierarchy& tree = scratch.listTree;
  if (!tree.built && static_cast<int>(scratch.list.size()) >= Options.candidateTreeMin &&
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

bool Transport::deferWalk(const Pair& pair, PairScratch& scratch, VisibilityStats& stats) const
{
  // Only where the cache holds something: with nothing recent (a convex room, the first
  // pair of a thread) the walk and its proofs come first, as without the cache, so that
  // a pair the proofs answer casts no ray at all.
  if (scratch.recent.capacity() != Options.shadowCacheSize)
  {
    scratch.recent.setCapacity(Options.shadowCacheSize);
  }
  // Nor after a pair the proofs answered: they come in runs (the receivers behind one
  // wall, the empty shafts over open ground), and there the cache would only delay them.
  if (scratch.recent.empty() || scratch.cast || scratch.recent.lastPairProven())
  {
    return false;
  }
  scratch.deferred = { true, pair.target, pair.integrated, &stats };
  return true;
}

void Transport::walkDeferred(PairScratch& scratch) const
{
  scratch.deferred.pending = false;
  Pair pair;
  pair.target = scratch.deferred.target;
  pair.integrated = scratch.deferred.integrated;
  pair.to = &TheScene.patches()[pair.target];
  pair.from = &TheScene.patches()[pair.integrated];
  VisibilityStats& stats = *scratch.deferred.stats;
  walkShaft(pair, scratch, stats, false);
  // The proofs answer every ray, as they would have before the first one (where the pair
  // then cast none): closed, or empty or only touched.
  if (pair.fullyBlocked)
  {
    ++stats.shaftsFullyBlocked;
    scratch.answer = PairScratch::ShaftAnswer::AllBlocked;
  }
  else if (pair.unblocked)
  {
    scratch.answer = PairScratch::ShaftAnswer::AllVisible;
  }
}

void Transport::rememberBlocker(PairScratch& scratch) const
{
  const CandidateHierarchy& tree = scratch.listTree;
  const Candidate& c = tree.built ? scratch.list[tree.cached[0]] : scratch.list.front();
  Candidate* held = scratch.pairBlockers;
  const auto same = [&](const Candidate& h) { return h.kind == c.kind && h.index == c.index; };
  int k = 0;
  while (k < scratch.pairBlockerCount && !same(held[k]))
  {
    ++k;
  }
  if (k == 0 && scratch.pairBlockerCount > 0)
  {
    return; // the common case: the ray before had the same blocker
  }
  if (k == scratch.pairBlockerCount)
  {
    // New: it goes in front, the oldest out.
    scratch.pairBlockerCount = std::min(scratch.pairBlockerCount + 1, PairScratch::PairBlockers);
    k = std::min(k, PairScratch::PairBlockers - 1);
    held[k] = c;
  }
  std::rotate(held, held + k, held + k + 1);
}

void Transport::endPair(PairScratch& scratch, VisibilityStats& stats) const
{
  if (scratch.deferred.pending)
  {
    // Every ray it asked met a recent pair's blocker (or it asked none): no shaft.
    ++stats.pairsAnsweredByShadowCache;
    scratch.deferred.pending = false;
    scratch.recent.setLastPairProven(false);
    return;
  }
  // The pair's latest blockers go to the cache, the latest at the front. Once a pair, not
  // at every change of blocker: the next pairs gain about as much either way (measured
  // on a replay of the 5000-box rows), and the cache is searched four times a pair.
  for (int k = scratch.pairBlockerCount - 1; k >= 0; --k)
  {
    scratch.recent.remember(scratch.pairBlockers[k]);
  }
}

void Transport::prepareBlockers(Pair& pair, PairScratch& scratch, VisibilityStats& stats) const
{
  scratch.deferred.pending = false;
  scratch.answer = PairScratch::ShaftAnswer::Rays;
  scratch.pairBlockerCount = 0;
  scratch.list.clear();
  scratch.listTree.built = false;
  scratch.listTree.raysThroughList = 0;
  scratch.blockers.clear();
  const bool exact = Options.kernel == FormFactorKernel::PointToPolygon &&
    Options.estimator == VisibilityEstimator::Exact;
  if (Options.visibility == VisibilityMode::None)
  {
    pair.unblocked = true;
    return;
  }
  if (!exact && Options.visibility != VisibilityMode::Shaft)
  {
    return; // rays from the root or against everything: no shaft to build
  }
  if (!exact && deferWalk(pair, scratch, stats))
  {
    return;
  }
  walkShaft(pair, scratch, stats, exact);
}

void Transport::walkShaft(Pair& pair, PairScratch& scratch, VisibilityStats& stats, bool exact) const
{
  walkShaftAndProve(pair, scratch, stats, exact);
  scratch.recent.setLastPairProven(pair.unblocked || pair.fullyBlocked);
}

void Transport::walkShaftAndProve(Pair& pair, PairScratch& scratch, VisibilityStats& stats, bool exact) const
{
  bool touchingOnly = shaftBlockers(pair, scratch, stats, exact);
  if (exact && !touchingOnly && !scratch.blockers.empty())
  {
    touchingOnly = dropBlockersOutsidePairHull(pair, scratch);
    stats.shaftsOnlyTouched += touchingOnly ? 1 : 0;
  }
  // Which side to integrate follows from the shaft's blockers in every mode (the naive
  // reference's too), so that the modes integrate the same points.
  if (exact && softerShadowsOnTarget(pair, scratch.blockers))
  {
    std::swap(pair.integrated, pair.target);
    std::swap(pair.from, pair.to);
  }
  if (exact && Options.visibility == VisibilityMode::AllObjects)
  {
    // The naive reference: every other triangle is a blocker.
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
  else if (scratch.list.empty() || touchingOnly)
  {
    pair.unblocked = true;
    return;
  }
  else if (!exact && scratch.blockers.empty())
  {
    return; // rays through the candidate list
  }
  pair.unblocked = scratch.blockers.empty();
  const bool gathered = !pair.unblocked && Options.visibility != VisibilityMode::AllObjects &&
    (exact || Options.visibility == VisibilityMode::Shaft);
  if (gathered)
  {
    gatherBlockerPolygons(TheScene, scratch.blockers, pair.target, scratch.sorted, scratch.polygons);
    pair.fullyBlocked = closedByOneBlocker(pair, scratch);
    if (pair.fullyBlocked)
    {
      return;
    }
  }
  if (exact)
  {
    // Cutting many small blockers out of the emitter splits it into many fragments (a
    // finely meshed box): past a few dozen polygons, rays to emitter cells are cheaper.
    // Counted in polygons, whole patches merged: counted in triangles, a furnace's long
    // diagonal shafts fell to 4 rays a point and lost their light (2e-3 of a row).
    if (!gathered)
    {
      gatherBlockerPolygons(TheScene, scratch.blockers, pair.target, scratch.sorted, scratch.polygons);
    }
    pair.sampled = scratch.polygons.size() > MaxExactBlockers;
    if (!pair.sampled)
    {
      orderLargestFirst(scratch.polygons, pair.from->centroid, scratch.polygonOrder, scratch.spare);
    }
  }
}

bool Transport::closedByOneBlocker(const Pair& pair, PairScratch& scratch) const
{
  // Exact, so every mode may use it: rays in any mode would all be blocked, and the
  // receiver points all dark. The patches' triangle corners bound them, concave or not.
  // A corner already listed is not added again (a quad's two triangles share two): the
  // tests pair every corner of one patch with every corner of the other. Past 64 corners
  // only the last 8 are searched, to bound the cost.
  auto corners = [&](const Patch& p, std::vector<Vec3>& out) {
    out.clear();
    for (int t = p.firstTriangle; t < p.firstTriangle + p.triangleCount; ++t)
    {
      for (int c = 0; c < 3; ++c)
      {
        const Vec3& v = TheScene.vertex(t, c);
        const std::ptrdiff_t size = static_cast<std::ptrdiff_t>(out.size());
        const auto recent = out.end() - (size <= 64 ? size : 8);
        if (std::none_of(recent, out.end(), [&](const Vec3& w) { return w == v; }))
        {
          out.push_back(v);
        }
      }
    }
  };
  corners(*pair.from, scratch.fromCorners);
  corners(*pair.to, scratch.toCorners);
  const BlockerPolygons& polygons = scratch.polygons;
  for (int b = 0; b < polygons.size(); ++b)
  {
    const int first = polygons.starts[b];
    if (blocksEverySegment(&polygons.corners[first], polygons.starts[b + 1] - first,
          scratch.fromCorners, pair.from->normal, scratch.toCorners, pair.to->normal,
          TheScene.selfHitOffset()))
    {
      return true;
    }
  }
  return closedByCoplanarBlockers(pair, scratch);
}

bool Transport::closedByCoplanarBlockers(const Pair& pair, PairScratch& scratch) const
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
  // The axis polygon j lies across, or -1; its corners' coordinate range there.
  auto axisPlane = [&](int j, double& low, double& high) {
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
  };
  std::vector<char>& grouped = scratch.grouped;
  grouped.assign(static_cast<std::size_t>(n), 0);
  std::vector<const Vec3*>& members = scratch.groupCorners;
  std::vector<int>& counts = scratch.groupCounts;
  for (int i = 0; i < n; ++i)
  {
    double low = 0, high = 0;
    const int axis = grouped[i] ? -1 : axisPlane(i, low, high);
    if (axis < 0)
    {
      continue;
    }
    const double level = polygons.corners[polygons.starts[i]][axis];
    members.assign(1, &polygons.corners[polygons.starts[i]]);
    counts.assign(1, polygons.starts[i + 1] - polygons.starts[i]);
    double spread = std::max(high - level, level - low);
    for (int j = i + 1; j < n; ++j)
    {
      double lowJ = 0, highJ = 0;
      if (!grouped[j] && axisPlane(j, lowJ, highJ) == axis && lowJ >= level - flat && highJ <= level + flat)
      {
        spread = std::max({ spread, highJ - level, level - lowJ });
        grouped[j] = 1;
        members.push_back(&polygons.corners[polygons.starts[j]]);
        counts.push_back(polygons.starts[j + 1] - polygons.starts[j]);
      }
    }
    Vec3 normal;
    normal[axis] = 1;
    if (members.size() >= 2 &&
      coplanarBlockersCloseEverySegment(members, counts, normal, spread, scratch.fromCorners,
        pair.from->normal, scratch.toCorners, pair.to->normal, TheScene.selfHitOffset()))
    {
      return true;
    }
  }
  return false;
}

bool Transport::shaftBlockers(
  const Pair& pair, PairScratch& scratch, VisibilityStats& stats, bool exact) const
{
  // The shaft always runs from the target (emitter side) to the integrated side, so a
  // pair gets the same list whichever direction asked for it.
  const Shaft shaft = formPatchShaft(*pair.to, *pair.from, TheScene.selfHitOffset());
  // Rays alone need no list of triangles: overlapping leaves stay closed.
  stats.walkNodes += exact
    ? buildCandidateList(shaft, Hierarchy, TheScene, pair.target, pair.integrated, scratch.list)
    : buildRayCandidateList(shaft, Hierarchy, pair.target, pair.integrated, scratch.list);
  ++stats.shaftsBuilt;
  if (!exact && !standsForAnyTriangle(shaft, Hierarchy, scratch.list))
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
  // entry here, so lists of up to 64 triangles are tried: measured, that proves more
  // shafts closed by one blocker (19 against 5 in a 5000-box row) at no visible cost.
  if (!exact && scratch.list.size() > MaxTouchingProof)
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

bool Transport::dropBlockersOutsidePairHull(const Pair& pair, PairScratch& scratch) const
{
  // The shaft is a hull of the two patches' boxes; the segments between the patches fill
  // the tighter hull of the patches themselves. A triangle that a plane keeps from that
  // hull cannot block, in any mode: a non-planar wall's neighbours (the Cornell box's
  // twisted red wall, whose every triangle bends by a few hundredths of a millimetre)
  // touch it only along shared edges. Left in, they made a fifth of the Cornell box's
  // pairs integrate adaptively instead of exactly by the contour integral, and, touching
  // the target, made its shadows look the sharper when the integrated side was chosen.
  // Long lists are left alone: they hold real blockers anyway, and in the room of 5000
  // boxes (463 candidates a shaft) the cut cost 8% of the Exact rows and dropped nothing
  // that changed a point.
  // A patch of many triangles and no outline lists every corner once per triangle and
  // every diagonal as an edge: its hull costs milliseconds (review: 61 ms a pair for two
  // 64-corner stars) for a few box axes. Such pairs keep their list.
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
  setElementTarget(TheScene, pair.target, scratch.hull);
  formPairHull(TheScene, pair.integrated, scratch.hull);
  const double margin = TheScene.selfHitOffset();
  std::size_t kept = 0;
  for (const int t : scratch.blockers)
  {
    const Vec3 corners[3] = { TheScene.vertex(t, 0), TheScene.vertex(t, 1), TheScene.vertex(t, 2) };
    if (!outsideHull(scratch.hull, corners, 3, margin))
    {
      scratch.blockers[kept++] = t;
    }
  }
  scratch.blockers.resize(kept);
  return kept == 0;
}

bool Transport::bothPatchesOnOneSide(const Pair& pair, int t) const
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

void Transport::dropTouchingBlockers(
  const Pair& pair, const Shaft& shaft, std::vector<int>& blockers) const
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

double Transport::pointFactor(
  const Pair& pair, const Vec3& x, PairScratch& scratch, VisibilityStats& stats) const
{
  ++stats.pointEvaluations;
  const Vec3& n = pair.from->normal;
  const Patch& e = *pair.to;
  if (Options.kernel == FormFactorKernel::Disk)
  {
    // The disk approximation (an approximation: it converges to the disk kernel's value).
    double f = 0;
    for (const SamplePoint& q : DiskSamples[pair.target])
    {
      const double term = diskFormFactor(x, n, q.position, e.normal, e.area * q.weight);
      if (term > 0 && (pair.unblocked || (++stats.raysCast, !occluded(x, q.position, pair, scratch))))
      {
        f += term;
      }
    }
    return f;
  }
  if (Options.estimator == VisibilityEstimator::Sampled)
  {
    return sampledFactor(pair, x, scratch, stats);
  }
  if (pair.unblocked)
  {
    return pointToPatch(TheScene, pair.target, x, n);
  }
  if (pair.sampled)
  {
    return sampledFactor(pair, x, scratch, stats);
  }
  return visiblePointToPatch(TheScene, pair.target, x, n,
    scratch.active ? *scratch.active : scratch.polygons, TheScene.selfHitOffset(), scratch.clip);
}

double Transport::sampledFactor(
  const Pair& pair, const Vec3& x, PairScratch& scratch, VisibilityStats& stats) const
{
  // Each visible cell counts with its own exact factor: consistent as cells shrink.
  if (Embree && !pair.unblocked && !scratch.cast)
  {
    return sampledFactorInPackets(pair, x, scratch, stats);
  }
  const Vec3& n = pair.from->normal;
  const Patch& e = *pair.to;
  double f = 0;
  for (const EmitterCell& cell : Cells[pair.target])
  {
    const double term = pointToTriangle(x, n, cell.a, cell.b, cell.c, e.normal);
    if (term > 0 && (pair.unblocked || (++stats.raysCast, !occluded(x, cell.centre, pair, scratch))))
    {
      f += term;
    }
  }
  return f;
}

double Transport::sampledFactorInPackets(
  const Pair& pair, const Vec3& x, PairScratch& scratch, VisibilityStats& stats) const
{
  // The same sum as sampledFactor, in the same order, with one receiver point's rays
  // handed to Embree 16 at a time (its packets are about twice as fast as single rays).
  constexpr int P = EmbreeVisibility::PacketSize;
  const Vec3& n = pair.from->normal;
  const Patch& e = *pair.to;
  ShadowSegment segments[P];
  double terms[P];
  bool blocked[P];
  int count = 0;
  double f = 0;
  auto flush = [&] {
    Embree->occluded(segments, count, blocked);
    for (int k = 0; k < count; ++k)
    {
      f += blocked[k] ? 0.0 : terms[k];
    }
    stats.raysCast += count;
    count = 0;
  };
  for (const EmitterCell& cell : Cells[pair.target])
  {
    const double term = pointToTriangle(x, n, cell.a, cell.b, cell.c, e.normal);
    if (term > 0)
    {
      segments[count] = makeShadowSegment(x, n, cell.centre, e.normal, TheScene.selfHitOffset(),
        pair.target, pair.integrated);
      terms[count++] = term;
      if (count == P)
      {
        flush();
      }
    }
  }
  if (count > 0)
  {
    flush();
  }
  return f;
}

double Transport::ruleEstimate(const Pair& pair, const Vec3& a, const Vec3& b, const Vec3& c,
  PairScratch& scratch, VisibilityStats& stats) const
{
  double sum = 0;
  for (int k = 0; k < Rule.count; ++k)
  {
    const double* w = Rule.points[k];
    sum += w[3] * pointFactor(pair, a * w[0] + b * w[1] + c * w[2], scratch, stats);
  }
  return sum;
}

namespace
{

// A point factor at or below this counts as dark for the all-dark rule of makeElement.
// The cone cuts leave rounding slivers where two blockers' cones meet, and they are tiny:
// of the Cornell box's 307 580 dark points (ninth session), 298 893 read exactly 0 and
// 8 687 below 1e-16, while 4 lay between 1e-16 and 1e-13 and 80 between 1e-13 and 1e-10.
// Read as lit, a sliver kept its element out of the rule, so whether the rule applied
// turned on the order of the cuts: cut in another order, the rho 0.9 furnace's worst
// error went from 6.1e-4 to 7.1e-4. Counting more points dark only adds error estimate.
constexpr double DarkFactor = 1e-13;

// Midpoint subdivision of triangle abc: three corner triangles and the middle one.
void quarters(const Vec3& a, const Vec3& b, const Vec3& c, Vec3 (&child)[4][3])
{
  const Vec3 ab = (a + b) * 0.5, bc = (b + c) * 0.5, ca = (c + a) * 0.5;
  const Vec3 table[4][3] = { { a, ab, ca }, { ab, b, bc }, { ca, bc, c }, { ab, bc, ca } };
  std::copy(&table[0][0], &table[0][0] + 12, &child[0][0]);
}

} // namespace

ElementView Transport::elementView(const Pair& pair, const Vec3& a, const Vec3& b,
  const Vec3& c, PairScratch& scratch) const
{
  if (!pair.culled)
  {
    scratch.active = nullptr;
    return ElementView::Partial;
  }
  const Vec3 triangle[3] = { a, b, c };
  formElementHull(triangle, pair.from->normal, scratch.hull);
  scratch.active = &scratch.elementPolygons;
  return cullBlockers(scratch.hull, scratch.polygons, TheScene.selfHitOffset(), scratch.elementPolygons);
}

Transport::Element Transport::makeElement(const Pair& pair, const Vec3& a, const Vec3& b,
  const Vec3& c, double share, double coarse, int depth, ElementView view, PairScratch& scratch,
  VisibilityStats& stats) const
{
  // The four halves (midpoint subdivision), each with its own rule estimate; their mean
  // is the finer estimate, and its difference from `coarse` its error estimate. Taken
  // whole where blockers are (a shadow's edge converges like h); with no visibility at
  // all the integrand is smooth and, as by Richardson for an error falling with h^2 or
  // faster, a third of it is kept.
  Element e;
  e.corners[0] = a;
  e.corners[1] = b;
  e.corners[2] = c;
  e.share = share;
  e.depth = depth;
  // The exact cut (elementView): a dark element is 0 without a point, as its points
  // would all give exactly 0; the others' points cut only the element's own blockers.
  // Measured on the Cornell box: culling again for each quarter cost more than it saved.
  if (view == ElementView::Dark)
  {
    ++stats.elementsDark;
    e.error = std::fabs(coarse);
    return e;
  }
  if (view == ElementView::Lit && litElementFits(pair, a, b, c))
  {
    ++stats.elementsLit;
    integrateWhole(pair, e);
    return e;
  }
  Vec3 child[4][3];
  quarters(a, b, c, child);
  for (int k = 0; k < 4; ++k)
  {
    e.part[k] = ruleEstimate(pair, child[k][0], child[k][1], child[k][2], scratch, stats);
    e.fine += 0.25 * e.part[k];
  }
  // The rules may not depend on what the visibility mode knows (an empty shaft), or the
  // modes would integrate different points: only "no visibility at all" counts as smooth.
  const bool smooth = Options.visibility == VisibilityMode::None;
  e.error = std::fabs(e.fine - coarse) / (smooth ? 3.0 : 1.0);
  if (std::fabs(coarse) <= DarkFactor && std::fabs(e.fine) <= DarkFactor)
  {
    // All fifteen points in the dark: the element may still reach past the umbra's edge
    // between them (its points are all inside it), and the light there would never be
    // seen. A convex blocker's umbra is convex, so where the corners are dark too the
    // element is dark. A lit corner lets light in only outside the hull of the dark
    // points and corners (the umbra holds that hull): an error of up to the lit corners'
    // factor over that share of the element, which sends it to refinement. Without this
    // a blocker 0.1 above a receiver converged to a factor 2.5e-4 short, whatever the
    // depth, with an estimate of a tenth of that. (The whole corner factor, as before,
    // overstated the Cornell box's contact shadows under its blocks 100 to 300 times.)
    // Both rules take the lit corners' factor as the brightest of the element's light,
    // and a convex umbra; several blockers can leave a slit of light between their
    // umbras that misses every point, but it is then narrower than the points' spacing
    // (a twelfth of the element), less than the share left outside for a lit corner
    // (at least a sixth).
    const Vec3* corners[3] = { &a, &b, &c };
    // Read from inside where the elements were cut along contact lines (Sampling.h).
    const Vec3 centroid = (a + b + c) / 3.0;
    const double inset = pair.cut ? CornerInset : 0.0;
    bool dark[3];
    double lit = 0;
    for (int k = 0; k < 3; ++k)
    {
      const double f = pointFactor(pair, insetCorner(*corners[k], centroid, inset), scratch, stats);
      dark[k] = !(f > DarkFactor);
      lit = std::max(lit, f);
    }
    if (lit > 0)
    {
      e.error = std::max(e.error, lit * shareOutsideDarkHull(Rule, dark, inset));
    }
  }
  return e;
}

bool Transport::litElementFits(const Pair& pair, const Vec3& a, const Vec3& b, const Vec3& c) const
{
  const Vec3 n = cross(b - a, c - a);
  const double len = length(n);
  return len > 0 && std::fabs(dot(n, pair.from->normal)) / len > 1 - 1e-9;
}

void Transport::integrateWhole(const Pair& pair, Element& e) const
{
  // Every point of the element sees the whole target: its mean factor is the element's
  // area factor over its area, which the double contour integral gives exactly, where
  // points would have kept an error (the factor varies across the element) and split
  // it on. The tolerance follows contourFactor's: an eighth of the element's share of
  // the pair's, set from a first guess at its centroid and checked against the result.
  e.exact = true;
  const Vec3 &a = e.corners[0], &b = e.corners[1], &c = e.corners[2];
  // The contour integral takes the triangle's own plane and winding; the points take
  // the patch's normal. Wound the patch's way round here (the fan of a self-intersecting
  // outline may not be); where its plane is not the patch's (a warped quad), the caller
  // integrates points instead (litElementFits).
  const Vec3 n = cross(b - a, c - a);
  const bool reversed = dot(n, pair.from->normal) < 0;
  const Vec3 triangle[3] = { a, reversed ? c : b, reversed ? b : c };
  const double area = 0.5 * length(n);
  if (!(area > 0))
  {
    return;
  }
  auto tolerance = [&](double factor) {
    return 0.125 * area * (0.5 * PairTolerance * std::fabs(factor) + pairFloor(pair));
  };
  const double guess = pointToPatch(TheScene, pair.target, (a + b + c) / 3.0, pair.from->normal);
  ContourResult r =
    unoccludedTriangleFactor(TheScene, triangle, pair.from->normal, pair.target, &Cancelled, tolerance(guess));
  const double needed = tolerance(r.areaFactor / area);
  if (r.error > needed)
  {
    r = unoccludedTriangleFactor(TheScene, triangle, pair.from->normal, pair.target, &Cancelled, needed);
  }
  e.fine = r.areaFactor / area;
  e.error = r.error / area;
}

PairFactor Transport::integrateAdaptively(const Pair& pair, double tolerance,
  PairScratch& scratch, VisibilityStats& stats) const
{
  // Global adaptive quadrature: the element whose share of the pair's error is largest is
  // split next, until the summed error is below the tolerance. Near a shadow's edge a
  // straddled element keeps an error of the order of the jump whatever its size, so a
  // per-element criterion would drive every such element to the depth limit; summed,
  // those errors shrink with the elements' shares, and the budget goes where it pays.
  // Rays to emitter cells make the integrand a step function at the cells' scale, which
  // refinement chases in vain: the Exact estimator's sampled pairs (too many blockers)
  // stop at the first level, for speed; their error estimate still counts the steps.
  // A Sampled solve asked for by the user refines like any other.
  const bool smooth = Options.visibility == VisibilityMode::None;
  const int limit = pair.sampled && !smooth ? 1 : Depth;
  // `open` is a max-heap on each element's share of the error; elements at the depth
  // limit go to `closed`, and their error is `locked`: nothing done elsewhere lowers it.
  std::vector<Element>& open = scratch.elements;
  std::vector<Element>& closed = scratch.closed;
  open.clear();
  closed.clear();
  const auto smaller = [](const Element& a, const Element& b) {
    return a.share * a.error < b.share * b.error;
  };
  double total = 0, locked = 0;
  auto place = [&](const Element& e) {
    total += e.share * e.error;
    if (e.depth >= limit || e.exact)
    {
      locked += e.share * e.error;
      closed.push_back(e);
    }
    else
    {
      open.push_back(e);
      std::push_heap(open.begin(), open.end(), smaller);
    }
  };
  for (const Element& e : scratch.first)
  {
    place(e);
  }
  // Stop once what refinement can still remove is within the tolerance, or at the element
  // budget (a deep maxSubdivision on a hard pair would otherwise run for hours).
  bool split = false;
  while (total > tolerance && total - locked > tolerance && !open.empty() &&
    open.size() + closed.size() < MaxElements && !cancelled())
  {
    split = true;
    std::pop_heap(open.begin(), open.end(), smaller);
    const Element e = open.back();
    open.pop_back();
    total -= e.share * e.error;
    Vec3 child[4][3];
    quarters(e.corners[0], e.corners[1], e.corners[2], child);
    for (int k = 0; k < 4; ++k)
    {
      const ElementView view = elementView(pair, child[k][0], child[k][1], child[k][2], scratch);
      place(makeElement(pair, child[k][0], child[k][1], child[k][2], 0.25 * e.share, e.part[k],
        e.depth + 1, view, scratch, stats));
    }
  }
  // Unresolved at the depth limit: the two estimates may both miss part of a feature (a
  // shadow edge, a slit of light under a box), so their difference is no longer a fair
  // measure. Four times it, the safe side (checked on the cluttered furnace). Sampled
  // pairs, stopped early by design, keep their plain difference.
  if (split)
  {
    ++stats.pairsSubdivided;
  }
  const bool unresolved = total > tolerance && !pair.sampled;
  if (unresolved)
  {
    ++stats.pairsAtDepthLimit;
  }
  const bool overBudget = open.size() + closed.size() >= MaxElements;
  PairFactor f;
  for (const std::vector<Element>* set : { &open, &closed })
  {
    for (const Element& e : *set)
    {
      f.value += e.share * e.fine;
      const bool atLimit = !e.exact && (e.depth >= limit || overBudget);
      f.error += e.share * e.error * (unresolved && atLimit ? 4.0 : 1.0);
    }
  }
  return f;
}

namespace
{

// A lower bound on the distance from triangle t to patch p: the larger of the gap
// between their boxes and the gap between the triangle and the patch's plane (zero when
// the triangle reaches through it).
double boxGapToPatch(const Scene& scene, int t, const Patch& p)
{
  Box box;
  double lo = 1e300, hi = -1e300;
  for (int c = 0; c < 3; ++c)
  {
    const Vec3& v = scene.vertex(t, c);
    box.expand(v);
    const double h = dot(p.normal, v - p.centroid);
    lo = std::min(lo, h);
    hi = std::max(hi, h);
  }
  const double plane = lo > 0 ? lo : (hi < 0 ? -hi : 0.0);
  const Vec3 apart = vmax(vmax(p.box.lo - box.hi, box.lo - p.box.hi), Vec3(0, 0, 0));
  return std::max(plane, length(apart));
}

// The gap between two convex point sets along `axis` (any length), if larger than
// `best`; else `best`.
double widerGap(const Vec3& axis, const Vec3* a, int na, const Vec3* b, int nb, double best)
{
  double aLo = 1e300, aHi = -1e300, bLo = 1e300, bHi = -1e300;
  for (int k = 0; k < na; ++k)
  {
    const double d = dot(axis, a[k]);
    aLo = std::min(aLo, d);
    aHi = std::max(aHi, d);
  }
  for (int k = 0; k < nb; ++k)
  {
    const double d = dot(axis, b[k]);
    bLo = std::min(bLo, d);
    bHi = std::max(bHi, d);
  }
  const double gap = std::max(aLo - bHi, bLo - aHi);
  if (!(gap > 0))
  {
    return best;
  }
  const double len2 = dot(axis, axis);
  return gap * gap > best * best * len2 ? gap / std::sqrt(len2) : best;
}

// The same bound, tightened by more separating directions where the patch is one convex
// polygon: the triangle's plane, and the crosses of either's edges with the other's
// edges and plane. Every direction's gap bounds the distance from below; these find it
// between two polygons but for corner to corner. A block standing 6 mm beside a floor
// patch's corner had a box gap of 0, and its shadow counted as a contact on the floor.
double gapToPatch(const Scene& scene, int t, int patch)
{
  const Patch& p = scene.patches()[patch];
  double best = boxGapToPatch(scene, t, p);
  int count = 0;
  const Vec3* outline = scene.outline(patch, count);
  if (!outline || best > scene.selfHitOffset())
  {
    // Apart already (beyond the offset that gaps are floored at: rounding leaves about
    // 1e-16 where a turned scene's block stands beside the patch), or no single polygon
    // to take edges from.
    return best;
  }
  const Vec3 tri[3] = { scene.vertex(t, 0), scene.vertex(t, 1), scene.vertex(t, 2) };
  const Vec3 normal = cross(tri[1] - tri[0], tri[2] - tri[0]);
  best = widerGap(normal, tri, 3, outline, count, best);
  for (int i = 0; i < 3; ++i)
  {
    const Vec3 edge = tri[(i + 1) % 3] - tri[i];
    best = widerGap(cross(p.normal, edge), tri, 3, outline, count, best);
    for (int j = 0; j < count; ++j)
    {
      const Vec3 other = outline[(j + 1) % count] - outline[j];
      best = widerGap(cross(edge, other), tri, 3, outline, count, best);
      if (i == 0)
      {
        best = widerGap(cross(normal, other), tri, 3, outline, count, best);
      }
    }
  }
  return best;
}

} // namespace

bool Transport::softerShadowsOnTarget(const Pair& pair, const std::vector<int>& blockers) const
{
  // A blocker at distance d_s from side s and d_o from the other throws a penumbra on s
  // about size(o) d_s / d_o wide: it is this width, against s's own size, that the
  // receiver quadrature must resolve. A box resting 0.01 above a floor patch makes the
  // floor's shadows a hundred times sharper than the ceiling's, and the floor's points
  // missed the slit of light under it (a furnace row 2e-3 off, its estimate 1e-6). The
  // area rule stands unless the other side's sharpest shadow is four times softer.
  if (blockers.empty())
  {
    return false;
  }
  // Gaps below the self-hit offset (a blocker standing on a patch) count as that offset:
  // it follows the scene's size, so the ratios do not depend on the units.
  const double floor = TheScene.selfHitOffset();
  const bool cuts = !Contacts.empty();
  double onFrom = 1e300, onTo = 1e300;
  for (const int t : blockers)
  {
    const double dFrom = std::max(gapToPatch(TheScene, t, pair.integrated), floor);
    const double dTo = std::max(gapToPatch(TheScene, t, pair.target), floor);
    // A patch standing on a side meets it along contact lines, which the side's first
    // elements are cut along (ContactLines.h): its shadow there is resolved, not sharp.
    // (A pair of more than MaxExactBlockers polygons integrates with rays, uncut; its
    // count is known only once gathered, after this choice. Counting blocker triangles
    // instead kept every block of the Cornell box, whose faces are 9 to 25 patches each,
    // and sent its floor pairs back to the ceiling: 4.4e-4 worst instead of 1.3e-4.)
    const int patch = TheScene.triangles()[t].patch;
    if (!cuts || !Contacts[pair.integrated].standsOnIt(patch))
    {
      onFrom = std::min(onFrom, dFrom / dTo);
    }
    if (!cuts || !Contacts[pair.target].standsOnIt(patch))
    {
      onTo = std::min(onTo, dTo / dFrom);
    }
  }
  const double sizes = std::sqrt(pair.to->area / pair.from->area);
  return onTo / sizes > 4.0 * onFrom * sizes;
}

double Transport::pairFloor(const Pair& pair) const
{
  // A radiosity moves with its row's error, not with each entry's: letting every pair
  // err by (t / 2)(|F| + 1 / n) keeps a row's sum of errors below t (its factors sum to
  // at most 1), while the many small pairs of a fine mesh stop early. A pair with an
  // emitter keeps the relative criterion: the light it sends dominates what it lights.
  for (int c = 0; c < TheScene.channels(); ++c)
  {
    if (pair.from->emission[c] > 0 || pair.to->emission[c] > 0)
    {
      return 0;
    }
  }
  return 0.5 * PairTolerance / static_cast<double>(TheScene.patches().size());
}

PairFactor Transport::pairFormFactor(
  int emitter, int receiver, PairScratch& scratch, VisibilityStats& stats) const
{
  if (emitter == receiver || cancelled())
  {
    return {};
  }
  ++stats.pairs;
  if (backFacing(TheScene, emitter, receiver))
  {
    ++stats.backFacingPairs;
    return {};
  }
  Pair pair = makePair(emitter, receiver);
  const Clock::time_point start = Clock::now();
  prepareBlockers(pair, scratch, stats);
  if (pair.fullyBlocked)
  {
    ++stats.shaftsFullyBlocked;
    if (Options.visibility != VisibilityMode::None)
    {
      stats.seconds += secondsSince(start);
    }
    return {};
  }
  if (pair.unblocked && Options.kernel == FormFactorKernel::PointToPolygon &&
    Options.estimator == VisibilityEstimator::Exact)
  {
    // Nothing in between: the double contour integral, exact for touching and near pairs.
    ++stats.contourPairs;
    const ContourResult c = contourFactor(pair);
    if (Options.visibility != VisibilityMode::None)
    {
      stats.seconds += secondsSince(start);
    }
    const double area = TheScene.patches()[receiver].area;
    return { c.areaFactor / area, c.error / area };
  }

  prepareElementCulling(pair, scratch);
  // First estimate per triangle of the integrated side (the mean of the point factor
  // over it), then the adaptive refinement. Errors are in units of a triangle's mean, so
  // a tolerance kept the same for every triangle and every child bounds the pair's.
  const Patch& from = *pair.from;
  const int count = from.triangleCount;
  double estimate = 0;
  std::vector<Element>& first = scratch.first;
  first.clear();
  // Where something stands on the integrated side, its triangles are cut along the
  // contact lines first: no element then straddles the jump at a footprint's edge.
  std::vector<Triangle3>& pieces = scratch.pieces;
  pieces.clear();
  const std::vector<ContactLine>* lines =
    pair.culled && !Contacts.empty() ? &Contacts[pair.integrated].lines : nullptr;
  for (int t = 0; t < count; ++t)
  {
    const int id = from.firstTriangle + t;
    const Vec3 &a = TheScene.vertex(id, 0), &b = TheScene.vertex(id, 1), &c = TheScene.vertex(id, 2);
    if (lines && !lines->empty() && cutAlongContacts(a, b, c, *lines, pieces))
    {
      pair.cut = true;
    }
    else
    {
      pieces.push_back({ a, b, c });
    }
  }
  for (std::size_t t = 0; t < pieces.size() && !cancelled(); ++t)
  {
    const Vec3 &a = pieces[t][0], &b = pieces[t][1], &c = pieces[t][2];
    const ElementView view = elementView(pair, a, b, c, scratch);
    // A dark triangle needs no first estimate, nor a lit one that makeElement integrates
    // whole.
    const bool whole = view == ElementView::Dark || (view == ElementView::Lit && litElementFits(pair, a, b, c));
    const double mean = whole ? 0.0 : ruleEstimate(pair, a, b, c, scratch, stats);
    const double share = 0.5 * length(cross(b - a, c - a)) / from.area;
    first.push_back(makeElement(pair, a, b, c, share, mean, 1, view, scratch, stats));
    estimate += share * (first.back().exact ? first.back().fine : mean);
  }
  const double tolerance = PairTolerance * std::fabs(estimate) * 0.5 + pairFloor(pair);
  const PairFactor f = integrateAdaptively(pair, tolerance, scratch, stats);
  endPair(scratch, stats);
  if (Options.visibility != VisibilityMode::None)
  {
    stats.seconds += secondsSince(start);
  }
  if (pair.sampled)
  {
    ++stats.sampledPairs;
  }
  if (pair.integrated == receiver)
  {
    return f;
  }
  // Reciprocity: F(receiver -> emitter) = A_e F(emitter -> receiver) / A_r.
  const double scale = TheScene.patches()[emitter].area / TheScene.patches()[receiver].area;
  return { f.value * scale, f.error * scale };
}

void Transport::prepareElementCulling(Pair& pair, PairScratch& scratch) const
{
  // Only the exact cut has blockers to cull; a pair without any is exact already.
  pair.culled = Options.kernel == FormFactorKernel::PointToPolygon &&
    Options.estimator == VisibilityEstimator::Exact && !pair.unblocked && !pair.sampled &&
    Options.visibility != VisibilityMode::None;
  if (pair.culled)
  {
    setElementTarget(TheScene, pair.target, scratch.hull);
  }
}

ContourResult Transport::contourFactor(const Pair& pair) const
{
  // The contour integral's outer quadrature need only be as fine as the pair may err: an
  // eighth of the pair's tolerance (in A F), set from a first guess of the factor (at
  // the integrated side's centroid) and checked against the result. Refined to rounding
  // level it cost a third of a Cornell box solve.
  const double area = pair.from->area;
  auto tolerance = [&](double factor) {
    return 0.125 * area * (0.5 * PairTolerance * std::fabs(factor) + pairFloor(pair));
  };
  const double guess = pointToPatch(TheScene, pair.target, pair.from->centroid, pair.from->normal);
  ContourResult c =
    unoccludedAreaFactor(TheScene, pair.integrated, pair.target, &Cancelled, tolerance(guess));
  const double needed = tolerance(c.areaFactor / area);
  if (c.error > needed)
  {
    c = unoccludedAreaFactor(TheScene, pair.integrated, pair.target, &Cancelled, needed);
  }
  return c;
}

Transport::Pair Transport::makePair(int emitter, int receiver) const
{
  Pair pair;
  pair.integrated = integratedSide(emitter, receiver);
  pair.target = pair.integrated == emitter ? receiver : emitter;
  pair.from = &TheScene.patches()[pair.integrated];
  pair.to = &TheScene.patches()[pair.target];
  return pair;
}

Transport::ShaftProof Transport::shaftProof(
  int emitter, int receiver, PairScratch& scratch, VisibilityStats& stats) const
{
  if (Options.visibility != VisibilityMode::Shaft || emitter == receiver ||
    backFacing(TheScene, emitter, receiver))
  {
    return ShaftProof::None;
  }
  Pair pair = makePair(emitter, receiver);
  prepareBlockers(pair, scratch, stats);
  if (scratch.deferred.pending)
  {
    walkDeferred(scratch);
    return scratch.answer == PairScratch::ShaftAnswer::AllBlocked ? ShaftProof::Blocked
      : scratch.answer == PairScratch::ShaftAnswer::AllVisible    ? ShaftProof::Visible
                                                                  : ShaftProof::None;
  }
  if (pair.fullyBlocked)
  {
    ++stats.shaftsFullyBlocked; // as pairFormFactor and walkDeferred count it
    return ShaftProof::Blocked;
  }
  return pair.unblocked ? ShaftProof::Visible : ShaftProof::None;
}

void Transport::shaftSegmentsBlocked(const std::vector<ShadowSegment>& segments,
  PairScratch& scratch, std::vector<char>& blocked, VisibilityStats& stats) const
{
  blocked.assign(segments.size(), 0);
  if (segments.empty())
  {
    return;
  }
  // As pairFormFactor asks them: the pair's blockers prepared (the walk put off while
  // recent blockers answer), then each segment in turn.
  Pair pair;
  const int target = segments.front().excludeA, integrated = segments.front().excludeB;
  pair.target = target;
  pair.integrated = integrated;
  pair.to = &TheScene.patches()[target];
  pair.from = &TheScene.patches()[integrated];
  prepareBlockers(pair, scratch, stats);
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
      blocked[k] = occluded(segments[k], scratch) ? 1 : 0;
    }
  }
  endPair(scratch, stats);
}

std::function<void()> Transport::abortPoll(const ProgressCallback& progress, double fraction) const
{
  if (!progress)
  {
    return {};
  }
  return [this, &progress, fraction] {
    if (!cancelled() && !progress(fraction))
    {
      cancel();
    }
  };
}

void Transport::formFactorsTo(int emitter, std::vector<float>& row, std::vector<float>& error,
  VisibilityStats& stats, const Executor& executor, const ProgressCallback& progress,
  double fraction) const
{
  const std::size_t n = TheScene.patches().size();
  row.assign(n, 0.0f);
  error.assign(n, 0.0f);
  std::mutex merge;
  parallelForPolling(executor, n, [&](std::size_t begin, std::size_t end) {
    VisibilityStats local;
    PairScratch scratch;
    for (std::size_t j = begin; j < end && !cancelled(); ++j)
    {
      const PairFactor f = pairFormFactor(emitter, static_cast<int>(j), scratch, local);
      row[j] = static_cast<float>(f.value);
      error[j] = static_cast<float>(f.error);
    }
    std::lock_guard<std::mutex> lock(merge);
    stats.add(local);
  }, abortPoll(progress, fraction));
}

void Transport::shadowSegments(int emitter, int receiver, std::vector<ShadowSegment>& out) const
{
  PairScratch scratch;
  scratch.cast = &out;
  VisibilityStats stats;
  pairFormFactor(emitter, receiver, scratch, stats);
}

} // namespace sr
