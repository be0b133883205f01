#include "transport/ReceiverQuadrature.h"

#include "kernels/ContourIntegral.h"
#include "transport/PairScratch.h"
#include "visibility/Silhouette.h"

#include <algorithm>
#include <cmath>

namespace sr
{
namespace
{

// A point factor at or below this counts as dark for the all-dark rule of makeElement.
// The cone cuts leave rounding slivers where two blockers' cones meet, and they are tiny:
// of the Cornell box's dark points 97% read exactly 0, nearly all the others below
// 1e-16, and about one in 4000 between 1e-16 and 1e-10. Read as lit, a sliver kept
// its element out of the rule, so whether the rule applied turned on the order of the
// cuts: cut in another order, the rho 0.9 furnace's worst error went from 6.1e-4 to
// 7.1e-4. Counting more points dark only adds error estimate.
constexpr double DarkFactor = 1e-13;

// Midpoint subdivision of triangle abc: three corner triangles and the middle one.
void quarters(const Vec3& a, const Vec3& b, const Vec3& c, Vec3 (&child)[4][3])
{
  const Vec3 ab = (a + b) * 0.5, bc = (b + c) * 0.5, ca = (c + a) * 0.5;
  const Vec3 table[4][3] = { { a, ab, ca }, { ab, b, bc }, { ca, bc, c }, { ab, bc, ca } };
  std::copy(&table[0][0], &table[0][0] + 12, &child[0][0]);
}

// The adaptive integration's elements: `open` a max-heap on each element's share of the
// error, those at the depth limit (or exact) in `closed`, whose error is `locked`:
// nothing done elsewhere lowers it. `total` is the summed error of both.
struct Refinement
{
  std::vector<QuadratureElement>& open;
  std::vector<QuadratureElement>& closed;
  int limit;
  double total = 0, locked = 0;

  static bool smaller(const QuadratureElement& a, const QuadratureElement& b)
  {
    return a.share * a.error < b.share * b.error;
  }
  void place(const QuadratureElement& e)
  {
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
  }
  QuadratureElement takeLargest()
  {
    std::pop_heap(open.begin(), open.end(), smaller);
    const QuadratureElement e = open.back();
    open.pop_back();
    total -= e.share * e.error;
    return e;
  }
  std::size_t size() const { return open.size() + closed.size(); }
  // The pair's factor and error: each element's reported error (its last difference,
  // shrunk by the observed rate of convergence), at the depth limit as anywhere.
  PairFactor sum() const
  {
    PairFactor f;
    for (const std::vector<QuadratureElement>* set : { &open, &closed })
    {
      for (const QuadratureElement& e : *set)
      {
        f.value += e.share * e.fine;
        f.error += e.share * (e.reportedError() + e.cellError);
      }
    }
    return f;
  }
};

// The rate a split converged at: the four quarters' summed signed differences over
// their parent's, 1 where the parent's is 0.
double convergenceRate(const QuadratureElement& parent, const QuadratureElement (&quarter)[4])
{
  double after = 0;
  for (const QuadratureElement& q : quarter)
  {
    after += q.share * q.difference;
  }
  const double before = parent.share * parent.difference;
  return before != 0 ? std::fabs(after / before) : 1.0;
}

} // namespace

// An element's difference is the error of the coarser rule more than of its own finer
// estimate. Where the split that made it converged at an observed rate r (differences
// falling r-fold a level, as a geometric series), what the finer estimate still misses is
// the rest of that series, d r / (1 - r): Richardson's extrapolation with the order read
// from the element's own refinement. No faster than h (r >= 1/2) or unknown (a first
// element, whose difference stands alone) keeps the difference whole; the rate counts no
// faster than h^2 (1/4), the rate of the 3-point rule where the visible factor has kinks
// (a penumbra's edges), as a lucky cancellation of the quarters' differences reads a
// rate the rule does not attain. Bounds (dark hulls) and exact elements report their
// error as is.
// Measured against converged runs' stored matrices (the Cornell box, a 40-box room), the
// differences alone summed to 6.8 and 9.1 times the true errors, shrunk by the rate to
// 4.2 and 5.7; the refinement itself still follows the differences.
double QuadratureElement::reportedError() const
{
  if (exact || bounded || !(rate < 0.5))
  {
    return error;
  }
  const double r = std::max(rate, 0.25);
  return error * r / (1 - r);
}

ReceiverQuadrature::ReceiverQuadrature(const Scene& scene, const TransportOptions& options,
  int depth, const std::vector<PatchContacts>& contacts, const PairVisibility& visibility,
  const SampledFactor& sampled, const std::atomic<bool>& cancelled)
  : TheScene(scene)
  , Kernel(options.kernel)
  , Estimator(options.estimator)
  , ExactCut(options.exactCut())
  , Rule(quadratureRule(options.receiverSamples))
  , Depth(depth)
  , Contacts(contacts)
  , Visibility(visibility)
  , Sampled(sampled)
  , Cancelled(cancelled)
{
}

PairFactor ReceiverQuadrature::integrate(PatchPair& pair, PairScratch& scratch, VisibilityStats& stats) const
{
  prepareElementCulling(pair, scratch.quadrature);
  // First estimate per triangle of the integrated side (the mean of the point factor
  // over it), then the adaptive refinement. Errors are in units of a triangle's mean, so
  // a tolerance kept the same for every triangle and every child bounds the pair's.
  cutAlongContactLines(pair, scratch.quadrature);
  const double estimate = firstElements(pair, scratch, stats);
  const double tolerance = pair.budget.relative * std::fabs(estimate) * 0.5 + pair.budget.floor;
  return integrateAdaptively(pair, tolerance, scratch, stats);
}

void ReceiverQuadrature::prepareElementCulling(PatchPair& pair, QuadratureScratch& scratch) const
{
  // Only the exact cut has blockers to cull; a pair without any is exact already.
  pair.culled = ExactCut && !pair.unblocked && Visibility.occludes();
  if (pair.culled)
  {
    setElementTarget(TheScene, pair.target, scratch.hull);
  }
}

void ReceiverQuadrature::cutAlongContactLines(PatchPair& pair, QuadratureScratch& scratch) const
{
  // Where something stands on the integrated side, its triangles are cut along the
  // contact lines first: no element then straddles the jump at a footprint's edge.
  const Patch& from = *pair.from;
  std::vector<Triangle3>& pieces = scratch.pieces;
  pieces.clear();
  const std::vector<ContactLine>* lines =
    pair.culled && !Contacts.empty() ? &Contacts[pair.integrated].lines : nullptr;
  for (int t = 0; t < from.triangleCount; ++t)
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
}

double ReceiverQuadrature::firstElements(
  const PatchPair& pair, PairScratch& scratch, VisibilityStats& stats) const
{
  const std::vector<Triangle3>& pieces = scratch.quadrature.pieces;
  std::vector<Element>& first = scratch.quadrature.first;
  first.clear();
  double estimate = 0;
  for (std::size_t t = 0; t < pieces.size() && !cancelled(); ++t)
  {
    const Vec3 &a = pieces[t][0], &b = pieces[t][1], &c = pieces[t][2];
    const ElementView view = elementView(pair, a, b, c, scratch);
    // A dark triangle needs no first estimate, nor a lit one that makeElement integrates
    // whole.
    const bool whole = view == ElementView::Dark || (view == ElementView::Lit && litElementFits(pair, a, b, c));
    const double mean = whole ? 0.0 : ruleEstimate(pair, a, b, c, scratch, stats);
    const double share = 0.5 * length(cross(b - a, c - a)) / pair.from->area;
    first.push_back(makeElement(pair, a, b, c, share, mean, 1, view, scratch, stats));
    estimate += share * (first.back().exact ? first.back().fine : mean);
  }
  return estimate;
}

PairFactor ReceiverQuadrature::integrateAdaptively(const PatchPair& pair, double tolerance,
  PairScratch& scratch, VisibilityStats& stats) const
{
  // Global adaptive quadrature: the element whose share of the pair's error is largest is
  // split next, until the summed error is below the tolerance. Near a shadow's edge a
  // straddled element keeps an error of the order of the jump whatever its size, so a
  // per-element criterion would drive every such element to the depth limit; summed,
  // those errors shrink with the elements' shares, and the budget goes where it pays.
  // A crowded pair goes one level deeper: its many small shadows are finer than those
  // the automatic depth was measured on (a receiver under 6 x 6 boxes is off by 6.4e-3
  // at the default target's depth, 5.7e-4 one level deeper: CrowdedPairs tests).
  Refinement r{ scratch.quadrature.elements, scratch.quadrature.closed, pair.crowded ? Depth + 1 : Depth };
  r.open.clear();
  r.closed.clear();
  for (const Element& e : scratch.quadrature.first)
  {
    r.place(e);
  }
  // Stop once what refinement can still remove is within the tolerance, or at the element
  // budget (a deep maxSubdivision on a hard pair would otherwise run for hours).
  bool split = false;
  const bool exactPoints = Kernel == FormFactorKernel::PointToPolygon &&
    Estimator == VisibilityEstimator::Exact;
  const auto splitElement = [&](const Element& e) {
    Vec3 child[4][3];
    quarters(e.corners[0], e.corners[1], e.corners[2], child);
    Element quarter[4];
    for (int k = 0; k < 4; ++k)
    {
      const ElementView view = elementView(pair, child[k][0], child[k][1], child[k][2], scratch);
      quarter[k] = makeElement(pair, child[k][0], child[k][1], child[k][2], 0.25 * e.share,
        e.part[k], e.depth + 1, view, scratch, stats);
    }
    // Without visibility the differences are already a third (makeElement); sampled
    // visibility (rays to emitter cells, disks) is noise no rate can be read from.
    const double rate = Visibility.occludes() && exactPoints ? convergenceRate(e, quarter) : 1.0;
    for (Element& q : quarter)
    {
      q.rate = rate;
      r.place(q);
    }
  };
  // A first element's difference is a single sample of its error: its coarse rule and its
  // quarters' can agree by chance while both are off (a shadow's corner singularity where
  // a blocker touches the integrated side), and the pair then stops on the other first
  // elements' budget with the worst one unseen. Once a shadowed pair must refine at all,
  // every first element splits, so that each error read comes from two levels.
  if (r.total > tolerance && r.total - r.locked > tolerance && Visibility.occludes() &&
    exactPoints && !pair.unblocked)
  {
    std::vector<Element>& firsts = scratch.quadrature.firstSplit;
    firsts.clear();
    while (!r.open.empty())
    {
      firsts.push_back(r.takeLargest());
    }
    for (const Element& e : firsts)
    {
      split = true;
      splitElement(e);
    }
  }
  while (r.total > tolerance && r.total - r.locked > tolerance && !r.open.empty() &&
    r.size() < MaxElements && !cancelled())
  {
    split = true;
    splitElement(r.takeLargest());
  }
  if (split)
  {
    ++stats.pairsSubdivided;
  }
  // Unresolved at the depth limit (or the element budget): short of its target, counted.
  // Else the Sampled estimator's cells may still keep it there: no depth lowers theirs.
  const PairFactor f = r.sum();
  if (r.total > tolerance)
  {
    ++stats.pairsAtDepthLimit;
  }
  else if (f.error > tolerance)
  {
    ++stats.pairsShortOnCells;
  }
  return f;
}

double ReceiverQuadrature::pointFactor(const PatchPair& pair, const Vec3& x, PairScratch& scratch,
  VisibilityStats& stats, double* cellError) const
{
  ++stats.pointEvaluations;
  if (Kernel == FormFactorKernel::Disk)
  {
    return Sampled.diskFactor(pair, x, scratch.visibility, stats);
  }
  if (Estimator == VisibilityEstimator::Sampled)
  {
    return Sampled.cellFactor(pair, x, scratch.visibility, stats, scratch.quadrature.cells, cellError);
  }
  if (pair.unblocked)
  {
    return pointToPatch(TheScene, pair.target, x, pair.from->normal);
  }
  const QuadratureScratch& q = scratch.quadrature;
  return visiblePointToPatch(TheScene, pair.target, x, pair.from->normal,
    q.active ? *q.active : scratch.visibility.polygons, TheScene.selfHitOffset(), scratch.quadrature.clip);
}

double ReceiverQuadrature::ruleEstimate(const PatchPair& pair, const Vec3& a, const Vec3& b,
  const Vec3& c, PairScratch& scratch, VisibilityStats& stats, double* cellError) const
{
  double sum = 0, cells = 0;
  for (int k = 0; k < Rule.count; ++k)
  {
    const double* w = Rule.points[k];
    double here = 0;
    sum += w[3] * pointFactor(pair, a * w[0] + b * w[1] + c * w[2], scratch, stats, cellError ? &here : nullptr);
    cells += w[3] * here;
  }
  if (cellError)
  {
    *cellError = cells;
  }
  return sum;
}

ElementView ReceiverQuadrature::elementView(const PatchPair& pair, const Vec3& a, const Vec3& b,
  const Vec3& c, PairScratch& scratch) const
{
  QuadratureScratch& q = scratch.quadrature;
  if (!pair.culled)
  {
    q.active = nullptr;
    return ElementView::Partial;
  }
  const Vec3 triangle[3] = { a, b, c };
  formElementHull(triangle, pair.from->normal, q.hull);
  q.active = &q.elementPolygons;
  return cullBlockers(q.hull, scratch.visibility.polygons, TheScene.selfHitOffset(), q.elementPolygons);
}

ReceiverQuadrature::Element ReceiverQuadrature::makeElement(const PatchPair& pair, const Vec3& a,
  const Vec3& b, const Vec3& c, double share, double coarse, int depth, ElementView view,
  PairScratch& scratch, VisibilityStats& stats) const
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
  // Every point below lies in the element: the silhouettes' scans read the solids' planes
  // against its corners once (Silhouette.h).
  struct InRegion
  {
    SilhouetteScratch& s;
    ~InRegion() { leaveRegion(s); }
  } inRegion{ scratch.quadrature.clip.silhouetteScratch };
  enterRegion(inRegion.s, a, b, c);
  // The exact cut (elementView): a dark element is 0 without a point, as its points
  // would all give exactly 0; the others' points cut only the element's own blockers.
  // Culling again for each quarter costs more than it saves (the Cornell box).
  if (view == ElementView::Dark)
  {
    ++stats.elementsDark;
    e.error = std::fabs(coarse);
    e.difference = -coarse;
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
    double cells = 0;
    e.part[k] = ruleEstimate(pair, child[k][0], child[k][1], child[k][2], scratch, stats, &cells);
    e.fine += 0.25 * e.part[k];
    e.cellError += 0.25 * cells;
  }
  // The rules may not depend on what the visibility mode knows (an empty shaft), or the
  // modes would integrate different points: only "no visibility at all" counts as smooth.
  const bool smooth = !Visibility.occludes();
  e.difference = (e.fine - coarse) / (smooth ? 3.0 : 1.0);
  e.error = std::fabs(e.difference);
  if (std::fabs(coarse) <= DarkFactor && std::fabs(e.fine) <= DarkFactor)
  {
    boundDarkElement(pair, e, scratch, stats);
  }
  return e;
}

void ReceiverQuadrature::boundDarkElement(
  const PatchPair& pair, Element& e, PairScratch& scratch, VisibilityStats& stats) const
{
  // All fifteen points in the dark: the element may still reach past the umbra's edge
  // between them (its points are all inside it), and the light there would never be
  // seen. A convex blocker's umbra is convex, so where the corners are dark too the
  // element is dark. A lit corner lets light in only outside the hull of the dark
  // points and corners (the umbra holds that hull): an error of up to the lit corners'
  // factor over that share of the element, which sends it to refinement. Without this
  // a blocker 0.1 above a receiver converges to a factor 2.5e-4 short, whatever the
  // depth, with an estimate of a tenth of that. (The whole corner factor overstates the
  // Cornell box's contact shadows under its blocks 100 to 300 times.)
  // Both rules take the lit corners' factor as the brightest of the element's light,
  // and a convex umbra; several blockers can leave a slit of light between their
  // umbras that misses every point, but it is then narrower than the points' spacing
  // (a twelfth of the element), less than the share left outside for a lit corner
  // (at least a sixth).
  const Vec3 &a = e.corners[0], &b = e.corners[1], &c = e.corners[2];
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
  const double outside = lit * shareOutsideDarkHull(Rule, dark, inset);
  if (outside > e.error)
  {
    e.error = outside;
    e.bounded = true;
  }
}

bool ReceiverQuadrature::litElementFits(
  const PatchPair& pair, const Vec3& a, const Vec3& b, const Vec3& c) const
{
  const Vec3 n = cross(b - a, c - a);
  const double len = length(n);
  return len > 0 && std::fabs(dot(n, pair.from->normal)) / len > 1 - 1e-9;
}

void ReceiverQuadrature::integrateWhole(const PatchPair& pair, Element& e) const
{
  // Every point of the element sees the whole target: its mean factor is the element's
  // area factor over its area, which the double contour integral gives exactly, where
  // points would have kept an error (the factor varies across the element) and split
  // it on. The tolerance follows Transport's contourFactor: an eighth of the element's
  // share of the pair's budget, set from a first guess at its centroid and checked
  // against the result.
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
  const PairErrorBudget& budget = pair.budget;
  auto tolerance = [&](double factor) {
    return 0.125 * area * (0.5 * budget.relative * std::fabs(factor) + budget.floor);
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

} // namespace sr
