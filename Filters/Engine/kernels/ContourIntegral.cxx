#include "kernels/ContourIntegral.h"

#include "base/ArcTangent.h"
#include "base/ConvexClip.h"
#include "scene/Scene.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <vector>

namespace sr
{
namespace
{

constexpr double Pi = 3.14159265358979323846;

// int_0^L ln sqrt((t - t0)^2 + h2) dt, in closed form: G(L - t0) - G(-t0) for
// G(x) = x ln sqrt(x^2 + h2) - x + h atan(x / h). The two arctangents' difference is
// the angle the edge subtends, one atan2: atan(x1 / h) - atan(x0 / h) lies in (0, pi)
// for x1 > x0, and its tangent is h (x1 - x0) / (h2 + x0 x1).
double lnAlongEdge(double t0, double h2, double L)
{
  auto G = [&](double x) {
    const double r2 = x * x + h2;
    return (r2 > 0 ? 0.5 * x * std::log(r2) : 0.0) - x;
  };
  const double x1 = L - t0, x0 = -t0;
  const double h = std::sqrt(h2);
  const double angle = h > 0 ? h * fastAtan2(h * L, h2 + x0 * x1) : 0.0;
  return G(x1) - G(x0) + angle;
}

// An antiderivative of lnAlongEdge's G: int G(x) dx, for the parallel edges whose inner
// integral runs along a linear argument.
double lnAlongEdgeAntiderivative(double x, double h2)
{
  const double r2 = x * x + h2;
  const double logR2 = r2 > 0 ? std::log(r2) : 0.0;
  const double h = std::sqrt(h2);
  double g = 0.25 * r2 * logR2 - 0.75 * x * x - 0.5 * h2 * logR2;
  if (h > 0)
  {
    g += h * x * std::atan(x / h);
  }
  return g;
}

// 8-point Gauss-Legendre on [0, 1].
constexpr double GaussX[8] = { 0.0198550717512319, 0.1016667612931866, 0.2372337950418355,
  0.4082826787521751, 0.5917173212478249, 0.7627662049581645, 0.8983332387068134,
  0.9801449282487681 };
constexpr double GaussW[8] = { 0.0506142681451881, 0.1111905172266872, 0.1568533229389436,
  0.1813418916891810, 0.1813418916891810, 0.1568533229389436, 0.1111905172266872,
  0.0506142681451881 };

// 9-point Gauss-Kronrod on [0, 1]: the 4-point Gauss-Legendre nodes (the odd indices)
// and five more, exact to degree 13. Solved for with mpmath at 40 digits (the seven even
// moments of [-1, 1], the Gauss nodes fixed); every weight is positive.
constexpr double KronrodX[9] = { 0.011719874631213444, 0.069431844202973712,
  0.17985689125184501, 0.33000947820757187, 0.5, 0.66999052179242813, 0.82014310874815499,
  0.93056815579702629, 0.98828012536878656 };
constexpr double KronrodW[9] = { 0.031488686832736507, 0.085026802667861363,
  0.13339917022614222, 0.16347459480072581, 0.17322149094506818, 0.16347459480072581,
  0.13339917022614222, 0.085026802667861363, 0.031488686832736507 };
// The 4-point Gauss weights, for the same nodes KronrodX[1], [3], [5], [7].
constexpr double Gauss4W[4] = { 0.1739274225687268, 0.3260725774312731, 0.3260725774312731,
  0.1739274225687268 };

struct EdgePair
{
  Vec3 a, u; ///< edge 1: a + s u, s in [0, 1]
  Vec3 c, v; ///< edge 2, v unit
  double lengthV;
  double roundoff; ///< rounding level of inner() (absolute), set by the caller
  mutable int budget = 4000; ///< halvings left: the recursion never runs away

  double inner(double s) const
  {
    const Vec3 w = a + u * s - c;
    const double t0 = dot(w, v);
    // The distance off the edge's line from its own components, not |w|^2 - t0^2: for
    // collinear edges that difference is rounding noise, and h atan(x / h) amplifies it.
    const Vec3 off = w - v * t0;
    return lnAlongEdge(t0, dot(off, off), lengthV);
  }
  double gauss(double s0, double s1) const
  {
    double sum = 0;
    for (int k = 0; k < 8; ++k)
    {
      sum += GaussW[k] * inner(s0 + (s1 - s0) * GaussX[k]);
    }
    return sum * (s1 - s0);
  }
  // The whole edge by the 9-point Kronrod rule, and by the 4-point Gauss rule inside it
  // (`coarse`): nine evaluations for the pair that took twelve as 8-point and 4-point
  // Gauss rules.
  double kronrod(double& coarse) const
  {
    double sum = 0;
    coarse = 0;
    for (int k = 0; k < 9; ++k)
    {
      const double value = inner(KronrodX[k]);
      sum += KronrodW[k] * value;
      if (k % 2 == 1)
      {
        coarse += Gauss4W[k / 2] * value;
      }
    }
    return sum;
  }
  // The whole edge by the Kronrod rule, checked against its 4-point Gauss rule where the
  // edges are far apart (`far`: at least a quarter of the longer one between their
  // boxes). There the integrand is smooth and the coarse rule errs by orders more than
  // the fine one, so their difference bounds the fine rule's error: accepted at 9
  // evaluations where a first halving took 24 (99% of the Cornell box's edge pairs).
  // Closer, the two rules' errors can nearly match (an endpoint 0.01 from the other
  // edge: accepted values 5x their tolerance off, found by review), and the bisection
  // below decides from the start, from the 8-point rule.
  double integrate(double tol, bool far, double& error) const
  {
    if (far)
    {
      double coarse = 0;
      const double whole = kronrod(coarse);
      const double diff = std::fabs(whole - coarse);
      if (diff <= tol)
      {
        error += diff;
        return whole;
      }
      return adaptive(0, 1, whole, tol, 0, error);
    }
    return adaptive(0, 1, gauss(0, 1), tol, 0, error);
  }
  // Adaptive bisection: a halving that changes the estimate by more than `tol` is split
  // again. A log singularity (edges that touch) needs a few dozen levels at most.
  double adaptive(double s0, double s1, double whole, double tol, int depth, double& error) const
  {
    const double mid = 0.5 * (s0 + s1);
    const double left = gauss(s0, mid), right = gauss(mid, s1);
    const double diff = std::fabs(left + right - whole);
    // Also stop at rounding level (no halving can do better) and when the budget is spent;
    // what is left over stays in the error estimate.
    if (diff <= tol || diff <= roundoff * (s1 - s0) || depth >= 40 || --budget <= 0)
    {
      error += diff;
      return left + right;
    }
    return adaptive(s0, mid, left, 0.5 * tol, depth + 1, error) +
      adaptive(mid, s1, right, 0.5 * tol, depth + 1, error);
  }
};


// A patch as convex polygons relative to an origin: its outline where it has one (the
// diagonal between its triangles would be integrated twice, only to cancel), else its
// triangles, each with its own normal. A triangle repeated (a polygon that winds over its
// own corners again and again, as a fuzzer's 3,600 triangles over 6 distinct ones) is
// kept once with how many times it comes (`weights`): every one of its terms is the same.
struct PatchPolygons
{
  std::vector<std::array<Vec3, 8>> corners;
  std::vector<int> counts;
  std::vector<Vec3> normals;
  std::vector<double> weights;

  PatchPolygons() = default;
  PatchPolygons(const Scene& scene, int patch, const Vec3& origin)
  {
    const Patch& p = scene.patches()[patch];
    int count = 0;
    if (const Vec3* outline = scene.outline(patch, count))
    {
      corners.resize(1);
      for (int c = 0; c < count; ++c)
      {
        corners[0][c] = outline[c] - origin;
      }
      counts.push_back(count);
      normals.push_back(p.normal);
      weights.push_back(1);
      return;
    }
    // Only many triangles are worth looking for repeats in.
    const bool repeats = p.triangleCount > 8;
    std::map<std::array<double, 9>, std::size_t> seen;
    for (int t = p.firstTriangle; t < p.firstTriangle + p.triangleCount; ++t)
    {
      if (repeats)
      {
        const Vec3 &a = scene.vertex(t, 0), &b = scene.vertex(t, 1), &c = scene.vertex(t, 2);
        const auto found = seen.emplace(
          std::array<double, 9>{ a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z }, corners.size());
        if (!found.second)
        {
          weights[found.first->second] += 1;
          continue;
        }
      }
      std::array<Vec3, 8> tri;
      for (int c = 0; c < 3; ++c)
      {
        tri[c] = scene.vertex(t, c) - origin;
      }
      corners.push_back(tri);
      counts.push_back(3);
      normals.push_back(normalize(cross(tri[1] - tri[0], tri[2] - tri[0])));
      weights.push_back(1);
    }
  }
};

// Sum over the edge pairs of two convex polygons (each in front of the other) of
// cos * double line integral of ln r; the adaptive error goes to `error`. Each edge
// pair's term may err by `share` (absolute, in the units of the sum), or by its rounding
// level where that is larger.
double edgePairsSum(const Vec3* polyA, int countA, const Vec3* polyB, int countB, double share,
  double& error, const std::atomic<bool>* cancel = nullptr)
{
  double sum = 0;
  for (int i = 0; i < countA; ++i)
  {
    if (cancel && cancel->load(std::memory_order_relaxed))
    {
      break; // an abort: the sum is meaningless now
    }
    const Vec3 p0 = polyA[i], u = polyA[(i + 1) % countA] - p0;
    const double lu = length(u);
    for (int j = 0; j < countB && lu > 0; ++j)
    {
      const Vec3 q0 = polyB[j], v = polyB[(j + 1) % countB] - q0;
      const double lv = length(v);
      const double cosine = lv > 0 ? dot(u, v) / (lu * lv) : 0;
      if (std::fabs(cosine) < 1e-15)
      {
        continue; // perpendicular edges contribute nothing
      }
      const double reach = length(q0 - p0) + lu + lv;
      const Vec3 unitV = v / lv;
      if (length(cross(u, unitV)) <= 1e-12 * lu && reach <= 20 * (lu + lv))
      {
        // Parallel (a wall's edge and the next wall's, both sides of a shared edge): the
        // inner integral's argument moves linearly along u, so the outer one is closed
        // too. Exact where the adaptive rule would chase the log singularity of a shared
        // edge for thousands of halvings. Near pairs only: far apart, the four terms
        // cancel to the digits the sum needs, and Gauss-Legendre converges at once.
        const Vec3 w = p0 - q0;
        const double tau = dot(w, unitV), sigma = dot(u, unitV);
        const Vec3 off = w - unitV * tau;
        const double h2 = dot(off, off);
        const double terms[4] = { lnAlongEdgeAntiderivative(lv - tau, h2),
          -lnAlongEdgeAntiderivative(lv - tau - sigma, h2), -lnAlongEdgeAntiderivative(-tau, h2),
          lnAlongEdgeAntiderivative(-tau - sigma, h2) };
        const double integral = (terms[0] + terms[1] + terms[2] + terms[3]) / sigma * lu;
        const double size = std::fabs(terms[0]) + std::fabs(terms[1]) + std::fabs(terms[2]) +
          std::fabs(terms[3]);
        sum += cosine * integral;
        error += 64 * std::numeric_limits<double>::epsilon() * size / std::fabs(sigma) * lu;
        continue;
      }
      // inner() differences two closed-form terms of size about lv (2 + |ln R|).
      const double roundoff = 1e-13 * lv * (2 + std::fabs(std::log(reach * reach)));
      const EdgePair e{ p0, u, q0, unitV, lv, roundoff };
      const double tol = std::max(
        1e-11 * lv * (2 + std::fabs(std::log(reach * reach))), share / (std::fabs(cosine) * lu));
      double edgeError = 0;
      // The boxes' gap bounds the edges' distance from below.
      const Vec3 q1 = q0 + v, p1 = p0 + u;
      const Vec3 gap = vmax(vmax(vmin(q0, q1) - vmax(p0, p1), vmin(p0, p1) - vmax(q0, q1)), Vec3());
      const bool far = length(gap) >= 0.25 * std::max(lu, lv);
      const double integral = e.integrate(tol, far, edgeError) * lu;
      sum += cosine * integral;
      error += std::fabs(cosine) * edgeError * lu;
    }
  }
  return sum;
}

// A_a F(a -> b) for the polygons of a and b (relative to the same origin), with the
// tolerance shared out evenly over every edge pair.
ContourResult areaFactorBetween(const PatchPolygons& polysA, const PatchPolygons& polysB,
  const std::atomic<bool>* cancel, double tolerance)
{
  ContourResult result;
  double sum = 0, error = 0;
  // The tolerance shared out evenly over every edge pair, in the units of the edge sums
  // (2 pi A_a F). Clipping adds at most one corner to each polygon.
  // Repeated triangles count as often as they come, as if each were integrated.
  double edgePairs = 0;
  for (std::size_t i = 0; i < polysA.counts.size(); ++i)
  {
    for (std::size_t j = 0; j < polysB.counts.size(); ++j)
    {
      edgePairs += polysA.weights[i] * polysB.weights[j] * (polysA.counts[i] + 1) * (polysB.counts[j] + 1);
    }
  }
  const double share = 2 * Pi * std::max(tolerance, 0.0) / std::max(edgePairs, 1.0);
  for (std::size_t i = 0; i < polysA.counts.size(); ++i)
  {
    const Vec3& normalA = polysA.normals[i];
    const Vec3* cornersA = polysA.corners[i].data();
    if (cancel && cancel->load(std::memory_order_relaxed))
    {
      break;
    }
    for (std::size_t j = 0; j < polysB.counts.size(); ++j)
    {
      // Each clipped to the front of the other: what lies behind sees nothing.
      const Vec3& normalB = polysB.normals[j];
      const Vec3* cornersB = polysB.corners[j].data();
      Vec3 clippedA[8], clippedB[8];
      const int countA = clipConvexPolygon(
        cornersA, polysA.counts[i], normalB, -dot(normalB, cornersB[0]), clippedA, 8);
      const int countB = clipConvexPolygon(
        cornersB, polysB.counts[j], normalA, -dot(normalA, cornersA[0]), clippedB, 8);
      const double times = polysA.weights[i] * polysB.weights[j];
      if (countA > 0 && countB > 0 && times == 1)
      {
        sum += edgePairsSum(clippedA, countA, clippedB, countB, share, error);
      }
      else if (countA > 0 && countB > 0)
      {
        double once = 0;
        sum += times * edgePairsSum(clippedA, countA, clippedB, countB, share, once);
        error += times * once;
      }
    }
  }
  result.areaFactor = sum / (2 * Pi);
  result.error = error / (2 * Pi);
  return result;
}

// A patch's boundary as one polygon relative to `origin` (Scene::boundary: where the
// patch has no convex outline); empty where it has none.
std::vector<Vec3> boundaryPolygon(const Scene& scene, int patch, const Vec3& origin)
{
  int count = 0;
  const Vec3* ring = scene.boundary(patch, count);
  std::vector<Vec3> out(static_cast<std::size_t>(count));
  for (int c = 0; c < count; ++c)
  {
    out[std::size_t(c)] = ring[c] - origin;
  }
  return out;
}

// A patch as one polygon relative to `origin` where it is one: its boundary, else its
// convex outline, else its one triangle; empty where it is several triangles.
std::vector<Vec3> wholePolygon(const Scene& scene, int patch, const Vec3& origin)
{
  std::vector<Vec3> out = boundaryPolygon(scene, patch, origin);
  if (!out.empty())
  {
    return out;
  }
  int count = 0;
  const Patch& p = scene.patches()[patch];
  if (const Vec3* outline = scene.outline(patch, count))
  {
    for (int c = 0; c < count; ++c)
    {
      out.push_back(outline[c] - origin);
    }
  }
  else if (p.triangleCount == 1)
  {
    for (int c = 0; c < 3; ++c)
    {
      out.push_back(scene.vertex(p.firstTriangle, c) - origin);
    }
  }
  return out;
}

// Every corner of `a` on or in front of the plane of `b` (normal nb) and the other way
// round: then the clipping of each to the front of the other keeps everything.
bool inFrontOfEachOther(const Vec3* a, int ca, const Vec3& na, const Vec3* b, int cb, const Vec3& nb)
{
  for (int k = 0; k < ca; ++k)
  {
    if (!(dot(nb, a[k] - b[0]) >= 0))
    {
      return false;
    }
  }
  for (int k = 0; k < cb; ++k)
  {
    if (!(dot(na, b[k] - a[0]) >= 0))
    {
      return false;
    }
  }
  return true;
}

// The double contour integral over two whole polygons that need no clipping: by Stokes
// over their boundaries only, however many triangles tile them (their shared edges would
// cancel), each edge pair's share of the tolerance as areaFactorBetween gives it.
ContourResult areaFactorOfBoundaries(const Vec3* a, int ca, const Vec3* b, int cb,
  const std::atomic<bool>* cancel, double tolerance)
{
  const double share = 2 * Pi * std::max(tolerance, 0.0) / std::max(double(ca) * cb, 1.0);
  ContourResult result;
  double error = 0;
  result.areaFactor = edgePairsSum(a, ca, b, cb, share, error, cancel) / (2 * Pi);
  result.error = error / (2 * Pi);
  return result;
}

} // namespace

ContourResult unoccludedAreaFactor(
  const Scene& scene, int a, int b, const std::atomic<bool>* cancel, double tolerance)
{
  const Patch& pa = scene.patches()[a];
  const Patch& pb = scene.patches()[b];
  // Coordinates relative to one corner of a: far from the origin, differences of
  // absolute coordinates would cost the digits the logarithms need.
  const Vec3 origin = scene.vertex(pa.firstTriangle, 0);
  // A patch that is one simple polygon but not convex (its triangles many, or its outline
  // concave) is integrated over its boundary where neither needs clipping: a zig-zag of
  // 2,400 corners against another is 2,400 x 2,400 edge pairs, not nine times as many.
  int count = 0;
  if (scene.boundary(a, count) || scene.boundary(b, count))
  {
    const std::vector<Vec3> wholeA = wholePolygon(scene, a, origin);
    const std::vector<Vec3> wholeB = wholePolygon(scene, b, origin);
    const int ca = int(wholeA.size()), cb = int(wholeB.size());
    if (ca >= 3 && cb >= 3 &&
      inFrontOfEachOther(wholeA.data(), ca, pa.normal, wholeB.data(), cb, pb.normal))
    {
      return areaFactorOfBoundaries(wholeA.data(), ca, wholeB.data(), cb, cancel, tolerance);
    }
  }
  const PatchPolygons polysA(scene, a, origin), polysB(scene, b, origin);
  return areaFactorBetween(polysA, polysB, cancel, tolerance);
}

ContourResult unoccludedTriangleFactor(const Scene& scene, const Vec3 (&triangle)[3],
  const Vec3& normal, int b, const std::atomic<bool>* cancel, double tolerance)
{
  const Vec3& origin = triangle[0];
  PatchPolygons polysA;
  polysA.corners.resize(1);
  for (int c = 0; c < 3; ++c)
  {
    polysA.corners[0][c] = triangle[c] - origin;
  }
  polysA.counts.push_back(3);
  polysA.normals.push_back(normal);
  polysA.weights.push_back(1);
  const std::vector<Vec3> boundaryB = boundaryPolygon(scene, b, origin);
  if (!boundaryB.empty() &&
    inFrontOfEachOther(polysA.corners[0].data(), 3, normal, boundaryB.data(),
      int(boundaryB.size()), scene.patches()[b].normal))
  {
    return areaFactorOfBoundaries(polysA.corners[0].data(), 3, boundaryB.data(),
      int(boundaryB.size()), cancel, tolerance);
  }
  const PatchPolygons polysB(scene, b, origin);
  return areaFactorBetween(polysA, polysB, cancel, tolerance);
}

} // namespace sr
