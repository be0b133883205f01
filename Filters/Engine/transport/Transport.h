// Transport: form factors with visibility between patches, each with an error estimate.
//
// One integral per unordered pair: one patch (the *integrated side*) is integrated
// point by point against the exact visible factor of the other, and the other direction
// follows by reciprocity, A_i F_ij = A_j F_ji, which therefore holds exactly. The
// integrated side is the smaller patch, unless the pair's blockers throw shadows four
// times softer on the other (a box resting just above a floor: integrate the ceiling).
// The integral over the integrated side is adaptive: each triangle's estimate is compared
// with that of its four halves, and refined where the two disagree by more than the
// pair's share of the target error (Walton's adaptive scheme, as in View3D).
#pragma once

#include "base/RadiosityTypes.h"
#include "kernels/ContourIntegral.h"
#include "kernels/Sampling.h"
#include "scene/Bvh.h"
#include "scene/ContactLines.h"
#include "scene/Scene.h"
#include "shaft/CandidateHierarchy.h"
#include "shaft/CandidateList.h"
#include "visibility/ElementBlockers.h"
#include "visibility/EmbreeVisibility.h"
#include "visibility/ExactVisibility.h"
#include "visibility/ShadowCache.h"
#include "visibility/ShadowRay.h"

#include <atomic>
#include <memory>
#include <string>
#include <vector>

namespace sr
{

class Executor;

/// A form factor and the estimate of its absolute error.
struct PairFactor
{
  double value = 0;
  double error = 0;
};

/// Per-thread scratch of one pair: its candidate list, the blockers expanded from it,
/// and the clipping workspace.
/// One triangle of a pair's adaptive receiver integration: its rule estimates for its
/// four halves, their mean (`fine`), and how far that is from its own coarse estimate.
struct QuadratureElement
{
  Vec3 corners[3];
  double share = 0; ///< of the integrated patch's area
  double part[4] = { 0, 0, 0, 0 };
  double fine = 0;
  double error = 0;
  int depth = 0;
  /// Integrated whole by the contour integral (nothing can hide the target from it):
  /// `fine` is exact to `error`, and splitting would not lower it.
  bool exact = false;
};

struct PairScratch
{
  CandidateList list;
  CandidateHierarchy listTree;    ///< over `list` when it is long and rays will be cast
  std::vector<int> blockers;      ///< triangle ids
  BlockerPolygons polygons;        ///< the same, whole convex patches merged
  /// orderLargestFirst's scratch, for reordering `polygons`.
  BlockerPolygons spare;
  std::vector<std::pair<double, int>> polygonOrder;
  /// Exact cut: the blockers of the element being integrated (ElementBlockers.h), and
  /// the polygon list its receiver points cut (`active`, set by elementView before the
  /// element's points; null: all of `polygons`).
  BlockerPolygons elementPolygons;
  const BlockerPolygons* active = nullptr;
  ElementHull hull; ///< its target the pair's, set once per pair
  std::vector<int> sorted;
  std::vector<Vec3> fromCorners, toCorners; ///< the pair's triangle corners
  /// closedByCoplanarBlockers: which polygons have a plane group, and the current group.
  std::vector<char> grouped;
  std::vector<const Vec3*> groupCorners;
  std::vector<int> groupCounts;
  ClipWorkspace clip;
  /// The adaptive integration's elements: the first level, then those that may still be
  /// split (a max-heap) and those at the depth limit.
  std::vector<QuadratureElement> first, elements, closed;
  /// The integrated side's triangles, cut along its contact lines (ContactLines.h).
  std::vector<Triangle3> pieces;
  /// When set, every shadow segment the pair casts is appended here (see shadowSegments).
  std::vector<ShadowSegment>* cast = nullptr;
  /// Shaft mode, rays only: blockers of the latest pairs of this scratch's run of
  /// receivers (one chunk of a parallel loop; ShadowCache.h).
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

class Transport
{
public:
  Transport(const Scene& scene, const RadiosityOptions& options);

  /// Empty unless the transport cannot work (VisibilityMode::Embree without a scene).
  const std::string& error() const;

  /// row[j] = F(j -> emitter) and error[j] its error estimate, for every patch j (0 for
  /// j == emitter). Receivers run in parallel; each writes only its own entries, so the
  /// row is the same on any thread count. With `progress`, the calling thread asks it
  /// (at `fraction`) several times a second whether to go on, and cancels when told not.
  void formFactorsTo(int emitter, std::vector<float>& row, std::vector<float>& error,
    VisibilityStats& stats, const Executor& executor, const ProgressCallback& progress = {},
    double fraction = 0) const;

  /// An abort: every pair in flight stops at its next check (between quadrature elements,
  /// between triangle pairs of a contour integral) and returns a meaningless value, which
  /// the caller, seeing cancelled(), drops. Any thread may call it.
  void cancel() const { Cancelled.store(true, std::memory_order_relaxed); }
  bool cancelled() const { return Cancelled.load(std::memory_order_relaxed); }
  /// The calling thread's poll while a loop of pairs runs (parallelForPolling): asks
  /// `progress` at `fraction`, and cancels when it says stop.
  std::function<void()> abortPoll(const ProgressCallback& progress, double fraction) const;

  /// F(receiver -> emitter) for one pair, with its error estimate.
  PairFactor pairFormFactor(
    int emitter, int receiver, PairScratch& scratch, VisibilityStats& stats) const;

  /// The shadow segments pairFormFactor(emitter, receiver) casts, in the order it casts
  /// them: the solver's own rays, for benchmarks that replay them (EmbreeComparison).
  /// Appends to `out`; the pair's factor is computed and dropped.
  void shadowSegments(int emitter, int receiver, std::vector<ShadowSegment>& out) const;

  /// What Shaft mode proves about a pair before any ray: its shaft is empty or only
  /// touched (every ray would say visible), closed by one blocker (every ray would say
  /// blocked), or neither (rays are cast). For benchmarks that replay the solver's rays
  /// (ScalingBench), so that Shaft there skips what the product skips. The pair's
  /// candidate list is left in scratch.list, its walk counted in `stats`.
  enum class ShaftProof
  {
    None,
    Visible,
    Blocked
  };
  ShaftProof shaftProof(int emitter, int receiver, PairScratch& scratch, VisibilityStats& stats) const;

  /// Shaft mode's answers to one pair's shadow segments (excludeA the target, excludeB
  /// the integrated side, as the solver makes them), the way the solver gets them: the
  /// shaft's proofs where they answer, the recent pairs' blockers (ShadowCache.h) while
  /// they block, else the candidate list. For benchmarks that replay the solver's rays
  /// (ScalingBench); `scratch` carries the recent blockers from pair to pair.
  void shaftSegmentsBlocked(const std::vector<ShadowSegment>& segments, PairScratch& scratch,
    std::vector<char>& blocked, VisibilityStats& stats) const;

  /// The patch of the pair whose area is integrated when nothing blocks (the smaller;
  /// the lower id on ties). A blocked pair may take the other (softerShadowsOnTarget).
  int integratedSide(int a, int b) const;

  /// The depth limit maxSubdivision = 0 stands for: 4 where the reflectance passes 0.95
  /// (a stiff scene multiplies each row's error by up to 1 / (1 - rho)), else, for the
  /// exact cut (`exactCut`: the Exact estimator with the point-to-polygon kernel), 2
  /// where the pair tolerance is at least 1.75e-4 (the default target error 1e-3 with
  /// the reflectance up to 0.825), else 3.
  static int automaticDepth(const Scene& scene, double targetError, bool exactCut = true);

  /// The relative error each pair's integral is refined to for `targetError`:
  /// targetError (1 - max reflectance), that factor kept in [0.01, 1].
  static double pairTolerance(const Scene& scene, double targetError);

  /// Relative error each pair's integral is refined to.
  double pairTolerance() const { return PairTolerance; }

  /// True when neither patch faces the other (one lies wholly on or behind the other's
  /// plane): then no energy moves between them. The one facing test of the engine.
  static bool backFacing(const Scene& scene, int a, int b);

  /// Quadrature elements one pair may use: past it, the pair stops refining and reports
  /// what is left four times (as at the depth limit), so that no setting runs for hours.
  static constexpr std::size_t MaxElements = 1 << 16;

private:
  struct Pair;
  using Element = QuadratureElement;
  double pointFactor(const Pair& pair, const Vec3& x, PairScratch& scratch,
    VisibilityStats& stats) const;
  Element makeElement(const Pair& pair, const Vec3& a, const Vec3& b, const Vec3& c,
    double share, double coarse, int depth, ElementView view, PairScratch& scratch,
    VisibilityStats& stats) const;
  /// An element that no blocker can reach (ElementView::Lit), its corners, share and
  /// depth set: its mean factor by the double contour integral, refined to an eighth of
  /// its share of the pair's tolerance, and marked exact.
  void integrateWhole(const Pair& pair, Element& e) const;
  /// The element lies in the patch's plane (the cosine between their normals within 1e-9
  /// of 1): the contour integral then integrates what the points would.
  bool litElementFits(const Pair& pair, const Vec3& a, const Vec3& b, const Vec3& c) const;
  PairFactor integrateAdaptively(
    const Pair& pair, double tolerance, PairScratch& scratch, VisibilityStats& stats) const;
  double sampledFactor(const Pair& pair, const Vec3& x, PairScratch& scratch,
    VisibilityStats& stats) const;
  double ruleEstimate(const Pair& pair, const Vec3& a, const Vec3& b, const Vec3& c,
    PairScratch& scratch, VisibilityStats& stats) const;
  bool occluded(const Vec3& from, const Vec3& to, const Pair& pair, PairScratch& scratch) const;
  bool occluded(const ShadowSegment& s, PairScratch& scratch) const;
  bool occludedThroughShaft(const ShadowSegment& s, PairScratch& scratch) const;
  double sampledFactorInPackets(const Pair& pair, const Vec3& x, PairScratch& scratch,
    VisibilityStats& stats) const;
  /// The pair before its blockers are known: the integrated side by area (integratedSide).
  Pair makePair(int emitter, int receiver) const;
  void prepareBlockers(Pair& pair, PairScratch& scratch, VisibilityStats& stats) const;
  /// The shaft's walk and proofs (prepareBlockers past its early answers).
  void walkShaft(Pair& pair, PairScratch& scratch, VisibilityStats& stats, bool exact) const;
  void walkShaftAndProve(Pair& pair, PairScratch& scratch, VisibilityStats& stats, bool exact) const;
  /// Puts a rays-only pair's walk off while recent blockers may answer its rays; true
  /// when put off (ShadowCache.h).
  bool deferWalk(const Pair& pair, PairScratch& scratch, VisibilityStats& stats) const;
  /// Walks the pair put off, for a ray the recent blockers did not block.
  void walkDeferred(PairScratch& scratch) const;
  /// The list's blocker of the latest ray, into the pair's latest blockers.
  void rememberBlocker(PairScratch& scratch) const;
  /// A pair's last word to the recent blockers: its own latest ones, or that it needed
  /// no shaft.
  void endPair(PairScratch& scratch, VisibilityStats& stats) const;
  /// The shaft's candidate list and, unless a rays-only list is long, its triangles less
  /// those that only touch the hull; true when there were candidates and all only touched.
  bool shaftBlockers(const Pair& pair, PairScratch& scratch, VisibilityStats& stats, bool exact) const;
  void dropTouchingBlockers(const Pair& pair, const Shaft& shaft, std::vector<int>& blockers) const;
  double pairFloor(const Pair& pair) const;
  /// The unoccluded pair's contour integral, refined as far as the pair's tolerance asks.
  ContourResult contourFactor(const Pair& pair) const;
  /// Exact cut: the pair's blockers that may reach the hull of element abc and the
  /// target (ElementBlockers.h), made the receiver points' `active` list.
  ElementView elementView(const Pair& pair, const Vec3& a, const Vec3& b, const Vec3& c,
    PairScratch& scratch) const;
  void prepareElementCulling(Pair& pair, PairScratch& scratch) const;
  /// Both patches of the pair on one side of triangle t's plane (or on it): t cannot
  /// cross a segment between them.
  bool bothPatchesOnOneSide(const Pair& pair, int t) const;
  /// Drops the blockers that a plane keeps from the hull of the pair's two patches; true
  /// when none is left.
  bool dropBlockersOutsidePairHull(const Pair& pair, PairScratch& scratch) const;
  /// One of the gathered blocker polygons crosses every segment of the pair, or several
  /// in one plane do together (FullyBlocked.h).
  bool closedByOneBlocker(const Pair& pair, PairScratch& scratch) const;
  bool closedByCoplanarBlockers(const Pair& pair, PairScratch& scratch) const;
  bool softerShadowsOnTarget(const Pair& pair, const std::vector<int>& blockers) const;

  static constexpr int MaxExactBlockers = 48; ///< blocker polygons
  /// Blocker polygons past which no plane's group is tried (closedByCoplanarBlockers).
  static constexpr int MaxCoplanarProof = 64;
  /// Candidates past which rays-only pairs skip the touching-is-not-blocking proof.
  static constexpr std::size_t MaxTouchingProof = 32;
  /// Longest blocker list (triangles) cut by the pair's hull (dropBlockersOutsidePairHull).
  static constexpr std::size_t MaxPairHullCull = 2 * MaxExactBlockers;
  /// Patches without an outline and with more triangles skip that cut.
  static constexpr int MaxPairHullTriangles = 8;

  const Scene& TheScene;
  RadiosityOptions Options;
  Bvh Hierarchy;
  QuadratureRule Rule;
  double PairTolerance = 1e-3;
  /// Per patch, where others stand on it (exact cut only; empty otherwise).
  std::vector<PatchContacts> Contacts;
  int Depth = 3; ///< the depth limit in force (maxSubdivision, or automaticDepth)
  std::vector<std::vector<EmitterCell>> Cells;         ///< per patch (Sampled estimator)
  std::vector<std::vector<SamplePoint>> DiskSamples;   ///< per patch (Disk kernel)
  std::shared_ptr<const EmbreeVisibility> Embree;      ///< VisibilityMode::Embree only
  mutable std::atomic<bool> Cancelled{ false };
};

} // namespace sr
