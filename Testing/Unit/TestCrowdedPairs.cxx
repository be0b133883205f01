// Crowded pairs (more blocker polygons than the one-by-one cut takes,
// MaxFragmentCutBlockers: cut by the union of their shadows) against references that
// share no code with the engine: a finely faceted convex blocker, whose shadow from each receiver point is the
// convex hull of its projected corners (Lambert's formula over the emitter minus that
// hull, written here), and many small boxes, against the engine's own exact cut on the
// same scene split so finely that no pair is crowded (a converged run of the engine,
// labelled as such). Both take the area-weighted factor of the receiver at the default
// TargetError and at 1e-4, and check that the reported error covers the true one.
#include "scene/Scene.h"
#include "scene/SceneLibrary.h"
#include "transport/PairScratch.h"
#include "transport/PairVisibility.h"
#include "transport/Transport.h"
#include "UnitTestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace
{

using sr::Vec3;

struct P2
{
  double x, y;
};

// The receiver (patch 0, z = 0, facing up) and the emitter (patch 1, z = 1, facing down).
void appendSquares(sr::SceneInput& in, int split)
{
  const double e[1] = { 1 }, r[1] = { 0.5 }, dark[1] = { 0 };
  sr::appendGrid(in, { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, split, split, dark, r);
  sr::appendGrid(in, { 0, 0, 1 }, { 0, 1, 1 }, { 1, 1, 1 }, { 1, 0, 1 }, split, split, e, r);
}

int addPoint(sr::SceneInput& in, const Vec3& p)
{
  in.points.push_back(p);
  return static_cast<int>(in.points.size()) - 1;
}

void addPolygon(sr::SceneInput& in, std::vector<std::int64_t> ids)
{
  in.polygons.push_back(std::move(ids));
  in.emission.push_back(0);
  in.reflectance.push_back(0.5);
}

// A faceted ellipsoid (latitude-longitude quads, which an affine image of a sphere keeps
// planar, and triangle caps): a closed convex polyhedron of `rings` x `sectors` faces
// whose faces no plane merges. Its corners are appended to `corners`. With `triangles`,
// each quad is two triangles, as a mesher writes a sphere.
void appendEllipsoid(sr::SceneInput& in, const Vec3& c, const Vec3& axes, int rings, int sectors,
  std::vector<Vec3>& corners, bool triangles = false)
{
  const double pi = std::acos(-1.0);
  auto at = [&](double theta, double phi) {
    return Vec3{ c.x + axes.x * std::sin(theta) * std::cos(phi), c.y + axes.y * std::sin(theta) * std::sin(phi),
      c.z + axes.z * std::cos(theta) };
  };
  const int top = addPoint(in, at(0, 0));
  corners.push_back(in.points.back());
  std::vector<std::vector<int>> ring(rings - 1, std::vector<int>(sectors));
  for (int i = 1; i < rings; ++i)
  {
    for (int j = 0; j < sectors; ++j)
    {
      ring[i - 1][j] = addPoint(in, at(pi * i / rings, 2 * pi * j / sectors));
      corners.push_back(in.points.back());
    }
  }
  const int bottom = addPoint(in, at(pi, 0));
  corners.push_back(in.points.back());
  for (int j = 0; j < sectors; ++j)
  {
    const int k = (j + 1) % sectors;
    addPolygon(in, { top, ring[0][j], ring[0][k] });
    for (int i = 0; i + 1 < rings - 1; ++i)
    {
      if (triangles)
      {
        addPolygon(in, { ring[i][j], ring[i + 1][j], ring[i + 1][k] });
        addPolygon(in, { ring[i][j], ring[i + 1][k], ring[i][k] });
      }
      else
      {
        addPolygon(in, { ring[i][j], ring[i + 1][j], ring[i + 1][k], ring[i][k] });
      }
    }
    addPolygon(in, { bottom, ring[rings - 2][k], ring[rings - 2][j] });
  }
}

// An axis-aligned box, its faces outward.
void appendBox(sr::SceneInput& in, const Vec3& lo, const Vec3& hi)
{
  int v[8];
  for (int k = 0; k < 8; ++k)
  {
    v[k] = addPoint(in, { k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z });
  }
  const int faces[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 },
    { 0, 4, 6, 2 }, { 1, 3, 7, 5 } };
  for (const auto& f : faces)
  {
    addPolygon(in, { v[f[0]], v[f[1]], v[f[2]], v[f[3]] });
  }
}

// Six by six boxes at mid-height: 216 blocker polygons.
void appendBoxes(sr::SceneInput& in)
{
  for (int i = 0; i < 6; ++i)
  {
    for (int j = 0; j < 6; ++j)
    {
      const double x = (i + 0.5) / 6, y = (j + 0.5) / 6, s = 0.045 + 0.005 * ((i + 2 * j) % 3);
      appendBox(in, { x - s, y - s, 0.42 + 0.01 * (i % 2) }, { x + s, y + s, 0.55 + 0.01 * (j % 3) });
    }
  }
}

// Lambert's formula: the factor from a point with normal +z to a polygon of corners
// relative to the point.
double lambert(const std::vector<Vec3>& q)
{
  const double pi = std::acos(-1.0);
  double s = 0;
  for (std::size_t i = 0; i < q.size(); ++i)
  {
    const Vec3& a = q[i];
    const Vec3& b = q[(i + 1) % q.size()];
    const Vec3 g = cross(a, b);
    const double len = length(g);
    if (len > 0)
    {
      s += g.z / len * std::atan2(len, dot(a, b));
    }
  }
  return std::fabs(s) / (2 * pi);
}

double cross2(const P2& o, const P2& a, const P2& b)
{
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// Andrew's monotone chain, counter-clockwise.
std::vector<P2> hull(std::vector<P2> p)
{
  std::sort(p.begin(), p.end(), [](const P2& a, const P2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  std::vector<P2> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
  {
    while (k >= 2 && cross2(h[k - 2], h[k - 1], p[i]) <= 0)
      --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i)
  {
    while (k >= t && cross2(h[k - 2], h[k - 1], p[i - 1]) <= 0)
      --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

// The polygon clipped to the unit square.
std::vector<P2> clipToUnitSquare(std::vector<P2> poly)
{
  for (int side = 0; side < 4; ++side)
  {
    auto inside = [&](const P2& p) {
      return side == 0 ? p.x >= 0 : side == 1 ? p.x <= 1 : side == 2 ? p.y >= 0 : p.y <= 1;
    };
    auto cut = [&](const P2& a, const P2& b) {
      const double t = side == 0 ? (0 - a.x) / (b.x - a.x) : side == 1 ? (1 - a.x) / (b.x - a.x)
        : side == 2 ? (0 - a.y) / (b.y - a.y) : (1 - a.y) / (b.y - a.y);
      return P2{ a.x + t * (b.x - a.x), a.y + t * (b.y - a.y) };
    };
    std::vector<P2> out;
    for (std::size_t i = 0; i < poly.size(); ++i)
    {
      const P2& a = poly[i];
      const P2& b = poly[(i + 1) % poly.size()];
      if (inside(a))
      {
        out.push_back(a);
        if (!inside(b))
          out.push_back(cut(a, b));
      }
      else if (inside(b))
      {
        out.push_back(cut(a, b));
      }
    }
    poly.swap(out);
  }
  return poly;
}

// The convex blocker's visible factor from a point of either square towards the other:
// the other square less the hull of the blocker's corners projected onto its plane.
double hullReferenceAt(const Vec3& x, const std::vector<Vec3>& corners)
{
  const double plane = x.z < 0.5 ? 1.0 : 0.0;
  std::vector<P2> projected(corners.size());
  for (std::size_t k = 0; k < corners.size(); ++k)
  {
    const Vec3 d = corners[k] - x;
    const double t = (plane - x.z) / d.z;
    projected[k] = { x.x + d.x * t, x.y + d.y * t };
  }
  auto relative = [&](const std::vector<P2>& poly) {
    std::vector<Vec3> q;
    for (const P2& p : poly)
      q.push_back({ p.x - x.x, p.y - x.y, plane - x.z });
    return q;
  };
  const std::vector<P2> square{ { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
  const std::vector<P2> shadow = clipToUnitSquare(hull(projected));
  return lambert(relative(square)) - (shadow.size() >= 3 ? lambert(relative(shadow)) : 0.0);
}

// The reference of the faceted blocker: at each receiver point the visible emitter is
// the unit square at z = 1 less the hull of the blocker's corners projected from the
// point, integrated over the receiver by the midpoint rule on n x n points.
double convexBlockerReference(const std::vector<Vec3>& corners, int n)
{
  double sum = 0;
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      sum += hullReferenceAt({ (i + 0.5) / n, (j + 0.5) / n, 0 }, corners);
    }
  }
  return sum / (double(n) * n);
}

// The mean of hullReferenceAt over triangle abc: the centroid rule on its m x m
// sub-triangles.
double hullReferenceMean(const Vec3& a, const Vec3& b, const Vec3& c, const std::vector<Vec3>& corners, int m)
{
  auto at = [&](double u, double v) { return a + (b - a) * (u / m) + (c - a) * (v / m); };
  double sum = 0;
  for (int i = 0; i < m; ++i)
  {
    for (int j = 0; i + j < m; ++j)
    {
      sum += hullReferenceAt((at(i, j) + at(i + 1, j) + at(i, j + 1)) * (1.0 / 3), corners);
      if (i + j + 1 < m)
      {
        sum += hullReferenceAt((at(i + 1, j) + at(i + 1, j + 1) + at(i, j + 1)) * (1.0 / 3), corners);
      }
    }
  }
  return sum / (double(m) * m);
}

struct Measured
{
  double value, error;
  std::int64_t crowdedPairs, rays;
};

// F(receiver -> emitter) of the pair (0, 1) as the transport integrates it.
Measured crowdedFactor(const sr::Scene& scene, double targetError)
{
  sr::RadiosityOptions options;
  options.targetError = targetError;
  const sr::Transport transport(scene, sr::transportOptions(options));
  sr::PairScratch scratch;
  sr::VisibilityStats stats;
  const sr::PairFactor f = transport.pairFormFactor(1, 0, transport.pairTolerance(), scratch, stats);
  return { f.value, f.error, stats.crowdedPairs, stats.raysCast };
}

void expectWithin(const char* what, const Measured& m, double reference, double noise, double relative)
{
  const double trueError = std::fabs(m.value - reference);
  std::printf("%s: factor %.9f reference %.9f (noise %.1e) true error %.2e (%.2e relative) "
              "reported %.2e rays %lld\n",
    what, m.value, reference, noise, trueError, trueError / reference, m.error, static_cast<long long>(m.rays));
  EXPECT_EQ(m.crowdedPairs, 1) << what << ": the pair is not crowded";
  EXPECT_EQ(m.rays, 0) << what << ": the exact cut casts no ray";
  EXPECT_LT(trueError, relative * reference) << what;
  EXPECT_GE(m.error + noise, trueError) << what << ": the reported error does not cover the true one";
}

// The reference of the boxes: the engine's own exact cut (labelled as such: it shares the
// cut's code, not the crowded pairs'), on the same boxes between the squares split 4 x 4,
// so that each pair's shaft holds few of them and none is crowded, each pair converged
// far below the target (TargetError 1e-6, depth 8). Two minutes: recorded here, and
// recomputed by the disabled test below.
constexpr double BoxesReference = 0.075800336;
constexpr double BoxesReferenceError = 1.54e-6;

// A convex blocker with corners `corners` between the squares of `in`: the receiver's
// factor at the default target and at 1e-4 against Lambert less the projected hull, the
// midpoint rule's own error taken from two resolutions (it falls like h^2).
void expectWithinTheHullReference(const std::string& what, const sr::SceneInput& in,
  const std::vector<Vec3>& corners)
{
  const sr::Scene scene = srtest::buildScene(in);
  const double coarse = convexBlockerReference(corners, 200);
  const double reference = convexBlockerReference(corners, 400);
  const double noise = std::fabs(reference - coarse) / 3;
  ASSERT_LT(noise, 2e-5 * reference);
  expectWithin((what + ", default target").c_str(), crowdedFactor(scene, 1e-3), reference, noise, 1e-3);
  expectWithin((what + ", target 1e-4").c_str(), crowdedFactor(scene, 1e-4), reference, noise, 2e-4);
}

// At the default target, element by element: the summed reported errors of the pair's
// elements against the sum of their true errors' magnitudes. The pair's own estimate
// is 2 to 20 times its true error, because the elements' errors partly cancel in the
// pair's sum, which no estimate read from magnitudes sees (docs/how-it-works.md, "What
// did not pay"); element by element it should be a bound within a few times. Measured:
// 2.08, 1.97 and 3.59 on the three blockers (the reference on 40 x 40 sub-triangles an
// element; on 128 x 128, 2.2, 2.0 and 3.6).
void expectElementsWithinAFewTimesTheirErrors(const std::string& what, const sr::SceneInput& in,
  const std::vector<Vec3>& corners)
{
  const sr::Scene scene = srtest::buildScene(in);
  sr::RadiosityOptions options;
  const sr::Transport transport(scene, sr::transportOptions(options));
  sr::PairScratch scratch;
  sr::VisibilityStats stats;
  transport.pairFormFactor(1, 0, transport.pairTolerance(), scratch, stats);
  double reported = 0, trueErrors = 0, difference = 0;
  int elements = 0;
  for (const auto* set : { &scratch.quadrature.elements, &scratch.quadrature.closed })
  {
    for (const sr::QuadratureElement& e : *set)
    {
      const double mean = hullReferenceMean(e.corners[0], e.corners[1], e.corners[2], corners, 40);
      reported += e.share * e.reportedError();
      trueErrors += e.share * std::fabs(e.fine - mean);
      difference += e.share * (e.fine - mean);
      ++elements;
    }
  }
  std::printf("%s: %d elements, reported %.2e, their true errors %.2e in magnitude, %.2e signed: %.2f times\n",
    what.c_str(), elements, reported, trueErrors, difference, reported / trueErrors);
  ASSERT_GT(elements, 4) << what << ": the pair was not refined";
  EXPECT_GE(reported, trueErrors) << what << ": the elements' estimates do not cover their errors";
  EXPECT_LE(reported, 5 * trueErrors) << what;
}

sr::SceneInput boxesBetweenSquares(int split)
{
  sr::SceneInput in;
  appendSquares(in, split);
  appendBoxes(in);
  return in;
}

} // namespace

TEST(CrowdedPairs, FacetedConvexBlockerAgainstItsProjectedHull)
{
  sr::SceneInput in;
  appendSquares(in, 1);
  std::vector<Vec3> corners;
  appendEllipsoid(in, { 0.5, 0.47, 0.5 }, { 0.3, 0.24, 0.12 }, 14, 48, corners);
  expectWithinTheHullReference("faceted blocker", in, corners);
  expectElementsWithinAFewTimesTheirErrors("faceted blocker", in, corners);
}

// A curved blocker tessellated into triangles no plane merges: a geodesic ellipsoid of
// 1,280 triangles, every one a blocker polygon of its own.
TEST(CrowdedPairs, TessellatedEllipsoidAgainstItsProjectedHull)
{
  sr::SceneInput in;
  appendSquares(in, 1);
  const std::size_t first = in.points.size();
  srtest::appendGeodesicSphere(in, 3, { 0.52, 0.48, 0.5 }, { 0.28, 0.22, 0.11 }, false);
  in.emission.resize(in.polygons.size(), 0.0);
  in.reflectance.resize(in.polygons.size(), 0.5);
  ASSERT_EQ(srtest::buildScene(in).patches().size(), 2u + 1280u); // no two merged
  const std::vector<Vec3> corners(in.points.begin() + first, in.points.end());
  expectWithinTheHullReference("tessellated ellipsoid", in, corners);
  expectElementsWithinAFewTimesTheirErrors("tessellated ellipsoid", in, corners);
}

// A sphere-like blocker as a mesher writes it: 1,920 triangles (31 rings of 32 sectors,
// each quad two triangles), an ellipsoid so that it is no sphere.
TEST(CrowdedPairs, TriangulatedEllipsoidOf1920TrianglesAgainstItsProjectedHull)
{
  sr::SceneInput in;
  appendSquares(in, 1);
  std::vector<Vec3> corners;
  appendEllipsoid(in, { 0.49, 0.52, 0.5 }, { 0.29, 0.25, 0.13 }, 31, 32, corners, true);
  ASSERT_EQ(in.polygons.size(), 2u + 1920u);
  expectWithinTheHullReference("triangulated ellipsoid", in, corners);
  expectElementsWithinAFewTimesTheirErrors("triangulated ellipsoid", in, corners);
}

TEST(CrowdedPairs, DISABLED_ManySmallBoxesReferenceFromTheSplitScene)
{
  const int split = 4;
  const sr::Scene splitScene = srtest::buildScene(boxesBetweenSquares(split));
  sr::RadiosityOptions options;
  options.targetError = 1e-6;
  options.maxSubdivision = 8;
  const sr::Transport transport(splitScene, sr::transportOptions(options));
  sr::PairScratch scratch;
  sr::VisibilityStats stats;
  const int cells = split * split;
  double reference = 0, referenceError = 0;
  for (int i = 0; i < cells; ++i)
  {
    for (int k = 0; k < cells; ++k)
    {
      const sr::PairFactor f = transport.pairFormFactor(cells + k, i, transport.pairTolerance(), scratch, stats);
      reference += f.value / cells;
      referenceError += f.error / cells;
    }
  }
  EXPECT_EQ(stats.crowdedPairs, 0) << "the reference has crowded pairs";
  std::printf("boxes reference: exact cut over %d pairs: %.9f, reported error %.2e\n", cells * cells,
    reference, referenceError);
  EXPECT_NEAR(reference, BoxesReference, BoxesReferenceError);
}

TEST(CrowdedPairs, ManySmallBoxesAgainstTheExactCutOfASplitScene)
{
  const sr::Scene scene = srtest::buildScene(boxesBetweenSquares(1));
  expectWithin("small boxes, default target", crowdedFactor(scene, 1e-3), BoxesReference, BoxesReferenceError, 1e-3);
  expectWithin("small boxes, target 1e-4", crowdedFactor(scene, 1e-4), BoxesReference, BoxesReferenceError, 2e-4);
}
