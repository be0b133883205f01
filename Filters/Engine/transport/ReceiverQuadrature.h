// ReceiverQuadrature: the integral over the integrated side of a pair with blockers (or
// without the exact cut), point by point against the target. Adaptive: each triangle's
// estimate is compared with that of its four halves, and the element whose share of the
// pair's error is largest is split next, until the summed error is within the pair's
// budget (Walton's adaptive scheme, as in View3D). Under the exact cut an element no
// blocker reaches is integrated whole by the contour integral, one that a blocker closes
// is dark without a point (ElementBlockers.h), and the integrated side's first elements
// are cut along where other patches stand on it (ContactLines.h).
#pragma once

#include "base/Vec3.h"
#include "kernels/Sampling.h"
#include "scene/ContactLines.h"
#include "scene/Scene.h"
#include "transport/PairVisibility.h"
#include "transport/PatchPair.h"
#include "transport/SampledFactor.h"
#include "transport/TransportOptions.h"
#include "visibility/ElementBlockers.h"
#include "visibility/ExactVisibility.h"

#include <atomic>
#include <cstddef>
#include <vector>

namespace sr
{

struct PairScratch;

/// One triangle of a pair's adaptive receiver integration: its rule estimates for its
/// four halves, their mean (`fine`), and how far that is from its own coarse estimate.
struct QuadratureElement
{
  Vec3 corners[3];
  double share = 0; ///< of the integrated patch's area
  double part[4] = { 0, 0, 0, 0 };
  double fine = 0;
  double error = 0;
  /// fine - coarse, signed, as `error` scales it: what the rate of convergence is read from.
  double difference = 0;
  /// The observed rate of convergence of the split that made this element: its and its
  /// three siblings' summed differences over their parent's (1 where unknown or no faster
  /// than h: the difference is then the error).
  double rate = 1;
  int depth = 0;
  /// Integrated whole by the contour integral (nothing can hide the target from it):
  /// `fine` is exact to `error`, and splitting would not lower it.
  bool exact = false;
  /// `error` is a bound of light the points missed (boundDarkElement), not a difference.
  bool bounded = false;
  /// The Sampled estimator's emitter cells' error in `fine` (SampledFactor.h): no split
  /// of the element lowers it, so it is reported, not refined on.
  double cellError = 0;
  /// The error reported for `fine` (see Refinement::sum in ReceiverQuadrature.cxx).
  double reportedError() const;
};

/// ReceiverQuadrature's per-thread scratch of one pair: its elements, and the exact
/// cut's per-element blockers.
struct QuadratureScratch
{
  /// The adaptive integration's elements: the first level, then those that may still be
  /// split (a max-heap) and those at the depth limit.
  std::vector<QuadratureElement> first, elements, closed;
  /// The open first elements as they are split together (integrateAdaptively).
  std::vector<QuadratureElement> firstSplit;
  /// The integrated side's triangles, cut along its contact lines (ContactLines.h).
  std::vector<Triangle3> pieces;
  /// Exact cut: the blockers of the element being integrated (ElementBlockers.h), and
  /// the polygon list its receiver points cut (`active`, set by elementView before the
  /// element's points; null: all of the pair's polygons).
  BlockerPolygons elementPolygons;
  const BlockerPolygons* active = nullptr;
  ElementHull hull; ///< the element's hull; its target the pair's, set once per pair
  CellScratch cells; ///< the Sampled estimator's cells at a point
  ClipWorkspace clip; ///< the point-to-polygon cut's fragments
};

class ReceiverQuadrature
{
public:
  /// `depth`: the depth limit in force. `contacts`: per patch, where others stand on it
  /// (empty without the exact cut). `cancelled`: checked between elements.
  ReceiverQuadrature(const Scene& scene, const TransportOptions& options, int depth,
    const std::vector<PatchContacts>& contacts, const PairVisibility& visibility,
    const SampledFactor& sampled, const std::atomic<bool>& cancelled);

  /// F(pair.integrated -> pair.target) and its error, refined within pair.budget. The
  /// pair's visibility is prepared (PairVisibility::prepare) and it is not fully blocked.
  PairFactor integrate(PatchPair& pair, PairScratch& scratch, VisibilityStats& stats) const;

  /// Quadrature elements one pair may use: past it, the pair stops refining and reports
  /// what is left (as at the depth limit), so that no setting runs for hours.
  static constexpr std::size_t MaxElements = 1 << 16;

private:
  using Element = QuadratureElement;
  /// Exact cut only: whether the pair's elements cull its blockers, and their target.
  void prepareElementCulling(PatchPair& pair, QuadratureScratch& scratch) const;
  /// The integrated side's triangles, cut along its contact lines where it has any.
  void cutAlongContactLines(PatchPair& pair, QuadratureScratch& scratch) const;
  /// The first level of elements, one per piece; returns the pair's first estimate.
  double firstElements(const PatchPair& pair, PairScratch& scratch, VisibilityStats& stats) const;
  PairFactor integrateAdaptively(
    const PatchPair& pair, double tolerance, PairScratch& scratch, VisibilityStats& stats) const;
  /// The factor at x; with `cellError`, the Sampled estimator's cells' error there in it
  /// (0 under the other estimators).
  double pointFactor(const PatchPair& pair, const Vec3& x, PairScratch& scratch,
    VisibilityStats& stats, double* cellError = nullptr) const;
  /// The rule's estimate over the triangle; with `cellError`, the rule's sum of its
  /// points' cells' errors in it.
  double ruleEstimate(const PatchPair& pair, const Vec3& a, const Vec3& b, const Vec3& c,
    PairScratch& scratch, VisibilityStats& stats, double* cellError = nullptr) const;
  Element makeElement(const PatchPair& pair, const Vec3& a, const Vec3& b, const Vec3& c,
    double share, double coarse, int depth, ElementView view, PairScratch& scratch,
    VisibilityStats& stats) const;
  /// An element whose points all read dark: its error raised to what its lit corners
  /// may let in (makeElement's all-dark rule).
  void boundDarkElement(const PatchPair& pair, Element& e, PairScratch& scratch,
    VisibilityStats& stats) const;
  /// An element that no blocker can reach (ElementView::Lit), its corners, share and
  /// depth set: its mean factor by the double contour integral, refined to an eighth of
  /// its share of the pair's budget, and marked exact.
  void integrateWhole(const PatchPair& pair, Element& e) const;
  /// The element lies in the patch's plane (the cosine between their normals within 1e-9
  /// of 1): the contour integral then integrates what the points would.
  bool litElementFits(const PatchPair& pair, const Vec3& a, const Vec3& b, const Vec3& c) const;
  /// Exact cut: the pair's blockers that may reach the hull of element abc and the
  /// target (ElementBlockers.h), made the receiver points' `active` list.
  ElementView elementView(const PatchPair& pair, const Vec3& a, const Vec3& b, const Vec3& c,
    PairScratch& scratch) const;
  bool cancelled() const { return Cancelled.load(std::memory_order_relaxed); }

  const Scene& TheScene;
  const FormFactorKernel Kernel;
  const VisibilityEstimator Estimator;
  const bool ExactCut; ///< TransportOptions::exactCut
  const QuadratureRule Rule;
  const int Depth;
  const std::vector<PatchContacts>& Contacts;
  const PairVisibility& Visibility;
  const SampledFactor& Sampled;
  const std::atomic<bool>& Cancelled;
};

} // namespace sr
