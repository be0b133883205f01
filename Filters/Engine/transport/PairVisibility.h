// PairVisibility: what lies between the two patches of one pair, and the answers to its
// shadow rays. The paper's three parts, in the order a pair takes them:
//   1. the shaft between the two patches (formPatchShaft, shaft/Shaft.h),
//   2. its candidate list (buildCandidateList / buildRayCandidateList, CandidateList.h),
//   3. shadow rays through the list (occludedByCandidates, visibility/ShadowRay.h),
// with the proofs that answer every ray of a pair at once (its shaft empty, only touched,
// closed by one blocker or by coplanar ones: FullyBlocked.h), the blockers the exact cut
// cuts out, and, in Shaft mode, the shadow cache of the latest pairs' blockers
// (ShadowCache.h), which may put a pair's walk off until a ray it does not block.
//
// The visibility mode is read here alone, once (VisibilityRules): the other pieces ask
// what it decides (occludes(), answersInPackets()), not which mode is on.
#pragma once

#include "base/Vec3.h"
#include "scene/Bvh.h"
#include "scene/ConvexSolids.h"
#include "scene/Scene.h"
#include "shaft/CandidateHierarchy.h"
#include "shaft/CandidateList.h"
#include "transport/IntegratedSide.h"
#include "transport/PatchPair.h"
#include "transport/TransportOptions.h"
#include "visibility/ElementBlockers.h"
#include "visibility/EmbreeVisibility.h"
#include "visibility/ExactVisibility.h"
#include "visibility/ShadowCache.h"
#include "visibility/ShadowRay.h"

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace sr
{

/// The proofs' workspace (closedByOneBlocker, closedByCoplanarBlockers).
struct ProofScratch
{
  std::vector<Vec3> fromCorners, toCorners; ///< the pair's triangle corners
  /// dropFacesSeenFromBehind: convex solids both patches lie outside, on the floor side
  /// of (first), and those they do not (second), as found for the pair.
  std::vector<int> outsideSolids, notOutsideSolids;
  std::vector<char> grouped;                ///< polygons already in a plane's group
  std::vector<const Vec3*> groupCorners;    ///< the current group's polygons...
  std::vector<int> groupCounts;             ///< ...and their corner counts
};

/// Shaft mode, rays only: the shadow cache a run of pairs carries (one chunk of a
/// parallel loop's receivers), and the pair's walk while it is put off.
struct ShadowCacheScratch
{
  /// Blockers of the latest pairs of this run (ShadowCache.h).
  RowShadowCache recent;
  /// The pair's walk, put off until a ray the recent blockers do not block: its patches
  /// and where its counts go (`pending` false: walked, or no walk to put off).
  struct DeferredWalk
  {
    bool pending = false;
    int target = -1, integrated = -1;
    VisibilityStats* stats = nullptr;
  } deferred;
  /// What the shaft says of every ray once walked: cast them through the list, or the
  /// proofs' answer for all (a walk put off still integrates, and asks each ray).
  enum class ShaftAnswer
  {
    Rays,
    AllVisible,
    AllBlocked
  } answer = ShaftAnswer::Rays;
  /// The pair's latest distinct blockers from its list, the latest first: what it hands
  /// to `recent` at its end.
  static constexpr int PairBlockers = 4;
  Candidate pairBlockers[PairBlockers];
  int pairBlockerCount = 0;
};

/// PairVisibility's per-thread scratch of one pair: its list, its blockers, the proofs'
/// and the shadow cache's state.
struct VisibilityScratch
{
  CandidateList list;          ///< the pair's candidate list
  CandidateHierarchy listTree; ///< over `list` when it is long and rays will be cast
  std::vector<int> blockers;   ///< the list's triangles that may block (ids)
  BlockerPolygons polygons;    ///< the same, whole convex patches merged
  /// gatherBlockerPolygons' and orderLargestFirst's workspace, for `polygons`.
  std::vector<int> sorted;
  BlockerPolygons spare;
  std::vector<std::pair<double, int>> polygonOrder;
  ElementHull pairHull; ///< the hull of the pair's two patches (dropBlockersOutsidePairHull)
  ProofScratch proof;
  /// The last polygon that closed a pair's shaft alone, where every pair it closes
  /// gathers it as it is (a merged face or a triangle; a patch's outline is gathered
  /// only where all its triangles are candidates): the next pair tries it before its
  /// walk. Pairs in a row come in runs behind one wall.
  std::vector<Vec3> recentCloser;
  ShadowCacheScratch cache;
  /// When set, every shadow segment the pair casts is appended here (TransportProbe).
  std::vector<ShadowSegment>* cast = nullptr;

  /// Forgets what earlier pairs left (the recent closer, the shadow cache): what follows
  /// then counts and costs the same on whichever thread, after whichever pairs, it runs.
  void forgetEarlierPairs()
  {
    recentCloser.clear();
    cache.recent.clear();
  }
};

/// What the visibility mode decides, read from it in one switch (visibilityRules).
struct VisibilityRules
{
  bool occlusion = true;      ///< false under None: every pair fully visible
  bool shaftForRays = false;  ///< Shaft: rays-only pairs walk the shaft too (list, proofs, cache)
  bool everyTriangle = false; ///< AllObjects: every triangle is tested or cut, unproven
  bool embree = false;        ///< Embree answers the rays, one at a time or in packets
};
VisibilityRules visibilityRules(VisibilityMode mode);

/// True when triangle t lies wholly on or behind the plane of `plane` (within the scene's
/// self-hit offset): it can neither see nor hide anything in front of that patch.
bool triangleBehind(const Scene& scene, const Patch& plane, int t);

class PairVisibility
{
public:
  /// `side` chooses the integrated side once the shaft's blockers are known.
  PairVisibility(const Scene& scene, const Bvh& bvh, const TransportOptions& options,
    const IntegratedSide& side);

  /// Empty unless the mode cannot work (VisibilityMode::Embree without Embree).
  const std::string& error() const;

  /// The exact cut: finds the scene's convex solids (buildings open at the floor among
  /// them) through the hierarchy, once it is built, so that every pair's cut leaves out
  /// their faces seen from behind as it does closed solids'.
  void findSolids();

  /// Anything can block (false under VisibilityMode::None): where nothing can, every
  /// pair is fully visible, no time is counted as visibility's, and the integrand is
  /// smooth.
  bool occludes() const { return Rules.occlusion; }
  /// Rays may go to occludedInPackets: Embree answers them, and no probe records them.
  bool answersInPackets(const VisibilityScratch& scratch) const
  {
    return Rules.embree && !scratch.cast;
  }

  /// Before the pair's first ray: its shaft, candidate list, blockers and proofs (or,
  /// in Shaft mode with rays only, its walk put off). Sets the pair's `unblocked`,
  /// `fullyBlocked` and `sampled`, and may swap its sides (softerShadowsOnTarget).
  void prepare(PatchPair& pair, VisibilityScratch& scratch, VisibilityStats& stats) const;

  /// Whether the segment from `from` (on the integrated side) to `to` (on the target) is
  /// blocked. The caller counts the ray.
  bool occluded(const Vec3& from, const Vec3& to, const PatchPair& pair,
    VisibilityScratch& scratch) const;
  bool occluded(const ShadowSegment& s, VisibilityScratch& scratch) const;
  /// Embree's packets: blocked[k] for segments[k], k < count <= PacketSize.
  void occludedInPackets(const ShadowSegment* segments, int count, bool* blocked) const;

  /// A pair's last word to the shadow cache: its own latest blockers, or that it needed
  /// no shaft. Called once its rays are all cast.
  void endPair(VisibilityScratch& scratch, VisibilityStats& stats) const;

private:
  friend class TransportProbe;

  void startPair(VisibilityScratch& scratch) const;
  /// Puts a rays-only pair's walk off while recent blockers may answer its rays; true
  /// when put off (ShadowCache.h).
  bool deferWalk(const PatchPair& pair, VisibilityScratch& scratch, VisibilityStats& stats) const;
  /// Walks the pair put off, for a ray the recent blockers did not block.
  void walkDeferred(VisibilityScratch& scratch) const;
  /// The shaft's walk and proofs; tells the shadow cache whether they answered the pair.
  void walkShaft(PatchPair& pair, VisibilityScratch& scratch, VisibilityStats& stats) const;
  void walkShaftAndProve(PatchPair& pair, VisibilityScratch& scratch, VisibilityStats& stats) const;
  /// The naive reference's blockers: every triangle of neither patch.
  void everyOtherTriangle(const PatchPair& pair, VisibilityScratch& scratch) const;
  /// A pair with blockers: gathered into polygons, proven closed, or (exact cut) marked
  /// crowded, else ordered for the cut.
  void gatherAndProve(PatchPair& pair, VisibilityScratch& scratch) const;
  /// Leaves out the blocker polygons that bound a solid and face away from the whole
  /// integrated side: a front face of the same solid cuts every segment they would. For a
  /// closed solid (ClosedSolids.h) where neither patch reaches into its box; for a convex
  /// one, open at its floor or not (ConvexSolids.h), where both patches lie outside it
  /// and on its floor's side (outsideAndOnTheFloorSide).
  void dropFacesSeenFromBehind(const PatchPair& pair, VisibilityScratch& scratch) const;
  bool occludedThroughShaft(const ShadowSegment& s, VisibilityScratch& scratch) const;
  /// The list's blocker of the latest ray, into the pair's latest blockers.
  void rememberBlocker(VisibilityScratch& scratch) const;
  /// The shaft's candidate list and, unless a rays-only list is long, its triangles less
  /// those that only touch the hull; true when there were candidates and all only touched.
  bool shaftBlockers(const PatchPair& pair, VisibilityScratch& scratch, VisibilityStats& stats) const;
  void dropTouchingBlockers(const PatchPair& pair, const Shaft& shaft, std::vector<int>& blockers) const;
  /// Both patches of the pair on one side of triangle t's plane (or on it): t cannot
  /// cross a segment between them.
  bool bothPatchesOnOneSide(const PatchPair& pair, int t) const;
  /// Drops the blockers that a plane keeps from the hull of the pair's two patches; true
  /// when none is left.
  bool dropBlockersOutsidePairHull(const PatchPair& pair, VisibilityScratch& scratch) const;
  /// One of the gathered blocker polygons crosses every segment of the pair, or several
  /// in one plane do together (FullyBlocked.h).
  bool closedByOneBlocker(const PatchPair& pair, VisibilityScratch& scratch) const;
  /// The one-blocker proof with the last polygon that closed a pair (recentCloser).
  bool closedByRecentCloser(const PatchPair& pair, VisibilityScratch& scratch) const;
  bool closedByCoplanarBlockers(const PatchPair& pair, VisibilityScratch& scratch) const;

  /// Blocker polygons past which no plane's group is tried (closedByCoplanarBlockers).
  static constexpr int MaxCoplanarProof = 64;
  /// Candidates past which rays-only pairs skip the touching-is-not-blocking proof.
  static constexpr std::size_t MaxTouchingProof = 32;
  /// Longest blocker list (triangles) cut by the pair's hull (dropBlockersOutsidePairHull).
  static constexpr std::size_t MaxPairHullCull = 2 * MaxFragmentCutBlockers;
  /// Patches without an outline and with more triangles skip that cut.
  static constexpr int MaxPairHullTriangles = 8;

  const Scene& TheScene;
  const Bvh& Hierarchy;
  const IntegratedSide& Side;
  const VisibilityRules Rules;
  const bool ExactCut;         ///< TransportOptions::exactCut
  const int CandidateTreeMin;  ///< TransportOptions::candidateTreeMin
  const int ShadowCacheSize;   ///< TransportOptions::shadowCacheSize
  std::shared_ptr<const EmbreeVisibility> Embree; ///< Rules.embree only
  ConvexSolids Convex; ///< findSolids: empty until then
};

} // namespace sr
