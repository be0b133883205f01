// Scene input: bad input is refused with a message and leaves the scene empty;
// degenerate cells are skipped with their reason; concave polygons are triangulated into
// exactly their own area with one winding. (The solver's refusals: TestSolver.cxx.)
#include "base/Executor.h"
#include "Radiosity.h"
#include "scene/Scene.h"
#include "scene/SceneLibrary.h"
#include "UnitTestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace
{

using sr::Vec3;

constexpr double Pi = 3.14159265358979323846;

using srtest::goodInput;

void expectRefused(const sr::SceneInput& in, const char* what)
{
  sr::Scene scene;
  std::string error;
  // A scene that held something before must come back empty.
  ASSERT_TRUE(scene.build(goodInput(), error)) << error;
  ASSERT_FALSE(scene.patches().empty());
  error.clear();
  EXPECT_FALSE(scene.build(in, error)) << what;
  EXPECT_FALSE(error.empty()) << what << ": no message";
  EXPECT_TRUE(scene.patches().empty()) << what;
  EXPECT_TRUE(scene.triangles().empty()) << what;
  EXPECT_TRUE(scene.points().empty()) << what;
  EXPECT_TRUE(scene.skipped().empty()) << what;
  std::cout << "  " << what << ": \"" << error << "\"\n";
}

} // namespace

TEST(SceneInput, GoodInputBuilds)
{
  sr::Scene scene;
  std::string error;
  ASSERT_TRUE(scene.build(goodInput(), error)) << error;
  ASSERT_EQ(scene.patches().size(), 2u);
  EXPECT_TRUE(scene.skipped().empty());
  EXPECT_NEAR(sr::length(scene.patches()[0].normal - Vec3{ 0, 0, 1 }), 0, 1e-15);
  EXPECT_NEAR(sr::length(scene.patches()[1].normal - Vec3{ 0, 0, -1 }), 0, 1e-15);
  EXPECT_DOUBLE_EQ(scene.patches()[0].area, 1);
  EXPECT_EQ(scene.patches()[0].emission[0], 1);
  EXPECT_EQ(scene.patches()[1].reflectance[0], 0.5);
  EXPECT_GT(scene.selfHitOffset(), 0);
  EXPECT_LT(scene.selfHitOffset(), 1e-6);
}

TEST(SceneInput, BadInputIsRefusedWithAMessage)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  {
    sr::SceneInput in = goodInput();
    in.points[2].y = nan;
    expectRefused(in, "NaN point");
  }
  {
    sr::SceneInput in = goodInput();
    in.points.push_back({ 0, inf, 0 }); // not even used by a polygon
    expectRefused(in, "infinite unused point");
  }
  {
    sr::SceneInput in = goodInput();
    in.reflectance[1] = 1.0;
    expectRefused(in, "reflectance 1.0");
  }
  {
    sr::SceneInput in = goodInput();
    in.reflectance[0] = -0.1;
    expectRefused(in, "reflectance -0.1");
  }
  {
    sr::SceneInput in = goodInput();
    in.reflectance[0] = nan;
    expectRefused(in, "reflectance NaN");
  }
  {
    sr::SceneInput in = goodInput();
    in.emission[1] = -1e-3;
    expectRefused(in, "negative emission");
  }
  {
    sr::SceneInput in = goodInput();
    in.emission[0] = nan;
    expectRefused(in, "NaN emission");
  }
  {
    sr::SceneInput in = goodInput();
    in.emission[0] = inf;
    expectRefused(in, "infinite emission");
  }
  {
    sr::SceneInput in = goodInput();
    in.emission.pop_back();
    expectRefused(in, "too few emission values");
  }
  {
    sr::SceneInput in = goodInput();
    in.reflectance.push_back(0.5);
    expectRefused(in, "too many reflectance values");
  }
  {
    sr::SceneInput in = goodInput();
    in.channels = 3; // but one value per polygon
    expectRefused(in, "RGB with grey values");
  }
  {
    sr::SceneInput in = goodInput();
    in.channels = 2;
    in.emission = { 1, 1, 0, 0 };
    in.reflectance = { 0.5, 0.5, 0.5, 0.5 };
    expectRefused(in, "two channels");
  }
  {
    sr::SceneInput in = goodInput();
    in.polygons[1][2] = static_cast<std::int64_t>(in.points.size());
    expectRefused(in, "point id one past the end");
  }
  {
    sr::SceneInput in = goodInput();
    in.polygons[0][0] = -1;
    expectRefused(in, "negative point id");
  }
}

TEST(SceneInput, RgbRadiometryPerChannel)
{
  sr::SceneInput in = goodInput();
  in.channels = 3;
  in.emission = { 1, 2, 3, 0, 0, 0 };
  in.reflectance = { 0.1, 0.2, 0.3, 0.4, 0.5, 0.6 };
  sr::Scene scene;
  std::string error;
  ASSERT_TRUE(scene.build(in, error)) << error;
  EXPECT_EQ(scene.channels(), 3);
  EXPECT_EQ(scene.patches()[0].emission[2], 3);
  EXPECT_EQ(scene.patches()[1].reflectance[1], 0.5);
}

TEST(SceneInput, DegenerateCellsAreSkippedWithTheirReason)
{
  sr::SceneInput in = goodInput();
  const auto add = [&](const std::vector<Vec3>& pts) {
    std::vector<std::int64_t> ids;
    for (const Vec3& p : pts)
    {
      ids.push_back(static_cast<std::int64_t>(in.points.size()));
      in.points.push_back(p);
    }
    in.polygons.push_back(ids);
    in.emission.push_back(0);
    in.reflectance.push_back(0.3);
  };
  add({ { 2, 2, 2 }, { 2, 2, 2 }, { 2, 2, 2 } });                           // 2: one point thrice
  add({ { 0, 0, 0 }, { 1, 1, 1 }, { 3, 3, 3 } });                           // 3: collinear
  add({ { 0, 0, 5 }, { 1, 0, 5 }, { 2, 0, 5 }, { 3, 0, 5 }, { 1.5, 0, 5 } }); // 4: collinear
  add({ { 0, 0, 0 }, { 1, 0, 0 } });                                        // 5: two points
  add({});                                                                  // 6: none
  add({ { 0, 0, 2 }, { 1, 0, 2 }, { 1, 0, 2 }, { 0, 0, 2 } });              // 7: a doubled edge
  // 8: a thin but real sliver, far from the origin: kept.
  add({ { 1e5, 0, 0 }, { 1e5 + 1, 0, 0 }, { 1e5 + 0.5, 1e-6, 0 } });
  // 9: an ordinary triangle after the bad ones keeps its place.
  add({ { 0, 0, 3 }, { 1, 0, 3 }, { 0, 1, 3 } });
  sr::Scene scene;
  std::string error;
  ASSERT_TRUE(scene.build(in, error)) << error;
  const std::vector<sr::SkippedCell>& skipped = scene.skipped();
  auto reasonOf = [&](int cell) {
    for (const sr::SkippedCell& s : skipped)
    {
      if (s.inputCell == cell)
      {
        return static_cast<int>(s.reason);
      }
    }
    return -1;
  };
  EXPECT_EQ(skipped.size(), 6u);
  EXPECT_EQ(reasonOf(2), static_cast<int>(sr::SkipReason::ZeroArea));
  EXPECT_EQ(reasonOf(3), static_cast<int>(sr::SkipReason::ZeroArea));
  EXPECT_EQ(reasonOf(4), static_cast<int>(sr::SkipReason::ZeroArea));
  EXPECT_EQ(reasonOf(5), static_cast<int>(sr::SkipReason::TooFewPoints));
  EXPECT_EQ(reasonOf(6), static_cast<int>(sr::SkipReason::TooFewPoints));
  EXPECT_EQ(reasonOf(7), static_cast<int>(sr::SkipReason::ZeroArea));
  EXPECT_EQ(reasonOf(8), -1);
  EXPECT_EQ(reasonOf(9), -1);
  ASSERT_EQ(scene.patches().size(), 4u);
  const std::vector<int>& patchOf = scene.patchOfCell();
  ASSERT_EQ(patchOf.size(), in.polygons.size());
  EXPECT_EQ(patchOf[0], 0);
  EXPECT_EQ(patchOf[1], 1);
  for (int cell = 2; cell <= 7; ++cell)
  {
    EXPECT_EQ(patchOf[cell], -1) << cell;
  }
  EXPECT_EQ(patchOf[8], 2);
  EXPECT_EQ(patchOf[9], 3);
  EXPECT_EQ(scene.patches()[2].inputCell, 8);
  EXPECT_NEAR(scene.patches()[2].area, 0.5e-6, 1e-12);
  EXPECT_EQ(scene.patches()[3].inputCell, 9);
  // Every triangle belongs to a real patch.
  for (const sr::Triangle& t : scene.triangles())
  {
    ASSERT_GE(t.patch, 0);
    ASSERT_LT(t.patch, 4);
  }
}

TEST(SceneInput, SceneWithOnlyDegenerateCellsBuildsButDoesNotSolve)
{
  sr::SceneInput in;
  in.points = { { 0, 0, 0 }, { 1, 1, 1 }, { 2, 2, 2 } };
  in.polygons = { { 0, 1, 2 } };
  in.emission = { 1 };
  in.reflectance = { 0.5 };
  sr::Scene scene;
  std::string error;
  ASSERT_TRUE(scene.build(in, error)) << error;
  EXPECT_TRUE(scene.patches().empty());
  sr::Executor executor;
  const sr::RadiosityResult r = sr::solveRadiosity(scene, sr::RadiosityOptions{}, executor);
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.error.empty());
}

// --- Triangulation of concave polygons ------------------------------------------------
namespace
{

using P2 = std::array<double, 2>;

double shoelace(const std::vector<P2>& p)
{
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
  {
    const P2& u = p[i];
    const P2& v = p[(i + 1) % p.size()];
    a += u[0] * v[1] - v[0] * u[1];
  }
  return a / 2;
}

P2 centroid2(const std::vector<P2>& p)
{
  double cx = 0, cy = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
  {
    const P2& u = p[i];
    const P2& v = p[(i + 1) % p.size()];
    const double c = u[0] * v[1] - v[0] * u[1];
    cx += (u[0] + v[0]) * c;
    cy += (u[1] + v[1]) * c;
  }
  const double a6 = 6 * shoelace(p);
  return { cx / a6, cy / a6 };
}

// Even-odd rule.
bool insidePolygon(const std::vector<P2>& p, const P2& q)
{
  bool in = false;
  for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++)
  {
    if ((p[i][1] > q[1]) != (p[j][1] > q[1]) &&
      q[0] < (p[j][0] - p[i][0]) * (q[1] - p[i][1]) / (p[j][1] - p[i][1]) + p[i][0])
    {
      in = !in;
    }
  }
  return in;
}

double distanceToSegment(const P2& q, const P2& a, const P2& b)
{
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((q[0] - a[0]) * dx + (q[1] - a[1]) * dy) / len2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(q[0] - a[0] - t * dx, q[1] - a[1] - t * dy);
}

double cross2(const P2& o, const P2& a, const P2& b)
{
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

bool strictlyInTriangle(const P2& q, const P2& a, const P2& b, const P2& c)
{
  const double d1 = cross2(a, b, q), d2 = cross2(b, c, q), d3 = cross2(c, a, q);
  return (d1 > 0 && d2 > 0 && d3 > 0) || (d1 < 0 && d2 < 0 && d3 < 0);
}

struct Frame
{
  Vec3 origin, u, v; // orthonormal u, v: the polygon's plane; u x v its normal
  Vec3 at(const P2& p) const { return origin + u * p[0] + v * p[1]; }
};

std::vector<Frame> frames()
{
  std::vector<Frame> out;
  out.push_back({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } });   // z = 0, facing +z
  out.push_back({ { 3, -2, 7 }, { 0, 1, 0 }, { 1, 0, 0 } });  // facing -z
  out.push_back({ { 1, 1, 1 }, { 0, 0, 1 }, { 1, 0, 0 } });   // facing +y
  const Vec3 a = sr::normalize(Vec3{ 1, 2, -0.5 });
  const Vec3 b = sr::normalize(sr::cross(a, Vec3{ 0.3, -1, 2 }));
  out.push_back({ { -40, 12.5, 3 }, a, b });                  // oblique
  out.push_back({ { 1e4, -2e4, 5e3 }, b, a });                // oblique, far, flipped
  return out;
}

struct NamedPolygon
{
  std::string name;
  std::vector<P2> points;
};

std::vector<NamedPolygon> concavePolygons()
{
  std::vector<NamedPolygon> out;
  out.push_back({ "L", { { 0, 0 }, { 2, 0 }, { 2, 1 }, { 1, 1 }, { 1, 2 }, { 0, 2 } } });
  std::vector<P2> star;
  for (int k = 0; k < 10; ++k)
  {
    const double r = k % 2 ? 0.38 : 1.0, a = Pi / 2 + k * Pi / 5;
    star.push_back({ r * std::cos(a), r * std::sin(a) });
  }
  out.push_back({ "star", star });
  out.push_back({ "comb", { { 0, 0 }, { 5, 0 }, { 5, 3 }, { 4, 3 }, { 4, 1 }, { 3, 1 }, { 3, 3 }, { 2, 3 },
                            { 2, 1 }, { 1, 1 }, { 1, 3 }, { 0, 3 } } });
  out.push_back({ "C", { { 0, 0 }, { 3, 0 }, { 3, 0.5 }, { 0.5, 0.5 }, { 0.5, 2.5 }, { 3, 2.5 }, { 3, 3 },
                         { 0, 3 } } });
  // A square with a point in the middle of each side (flat corners).
  out.push_back({ "square with midpoints", { { 0, 0 }, { 0.5, 0 }, { 1, 0 }, { 1, 0.5 }, { 1, 1 }, { 0.5, 1 },
                                             { 0, 1 }, { 0, 0.5 } } });
  // An arrow: a reflex vertex that an ear's triangle nearly touches.
  out.push_back({ "arrow", { { 0, 0 }, { 2, 1 }, { 0, 2 }, { 0.5, 1 } } });
  // Random star-shaped polygons: concave, simple.
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> u(0, 1);
  for (int k = 0; k < 80; ++k)
  {
    const int n = 5 + static_cast<int>(u(rng) * 30);
    std::vector<double> angles;
    for (int i = 0; i < n; ++i)
    {
      angles.push_back(2 * Pi * u(rng));
    }
    std::sort(angles.begin(), angles.end());
    // Simple and star-shaped about the origin when no angular gap reaches pi.
    double gap = angles.front() + 2 * Pi - angles.back();
    for (int i = 1; i < n; ++i)
    {
      gap = std::max(gap, angles[i] - angles[i - 1]);
    }
    if (gap > 0.9 * Pi)
    {
      continue;
    }
    std::vector<P2> p;
    for (double a : angles)
    {
      const double r = 0.2 + u(rng);
      p.push_back({ r * std::cos(a), r * std::sin(a) });
    }
    {
      out.push_back({ "random star-shaped " + std::to_string(k), p });
    }
  }
  return out;
}

// The triangles tile the polygon: each triangle has the polygon's winding and positive
// area, the areas sum to the polygon's, and sample points are inside exactly one triangle
// when inside the polygon and inside none when outside.
void expectTiles(const std::vector<P2>& poly, const std::vector<std::array<int, 3>>& tris,
  const std::string& name, std::mt19937& rng)
{
  const double area = shoelace(poly); // > 0: counter-clockwise
  ASSERT_GT(area, 0);
  double sum = 0;
  int flat = 0;
  for (const auto& t : tris)
  {
    for (int c = 0; c < 3; ++c)
    {
      ASSERT_GE(t[c], 0) << name;
      ASSERT_LT(t[c], static_cast<int>(poly.size())) << name;
    }
    const double a = cross2(poly[t[0]], poly[t[1]], poly[t[2]]) / 2;
    if (a == 0)
    {
      ++flat; // a flat ear over collinear points: no area, allowed (the scene drops it)
      continue;
    }
    EXPECT_GT(a, 0) << name << ": a triangle with the opposite winding";
    sum += a;
  }
  EXPECT_NEAR(sum, area, 1e-12 * area) << name;
  EXPECT_EQ(static_cast<int>(tris.size()), static_cast<int>(poly.size()) - 2) << name;
  double lo[2] = { 1e300, 1e300 }, hi[2] = { -1e300, -1e300 };
  for (const P2& p : poly)
  {
    for (int k = 0; k < 2; ++k)
    {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  }
  std::uniform_real_distribution<double> u(0, 1);
  const double size = std::max(hi[0] - lo[0], hi[1] - lo[1]);
  for (int s = 0; s < 1500; ++s)
  {
    const P2 q{ lo[0] + u(rng) * (hi[0] - lo[0]), lo[1] + u(rng) * (hi[1] - lo[1]) };
    // Away from every edge of the polygon and of the triangles.
    double d = 1e300;
    for (std::size_t i = 0; i < poly.size(); ++i)
    {
      d = std::min(d, distanceToSegment(q, poly[i], poly[(i + 1) % poly.size()]));
    }
    for (const auto& t : tris)
    {
      for (int c = 0; c < 3; ++c)
      {
        d = std::min(d, distanceToSegment(q, poly[t[c]], poly[t[(c + 1) % 3]]));
      }
    }
    if (d < 1e-9 * size)
    {
      continue;
    }
    int covering = 0;
    for (const auto& t : tris)
    {
      covering += strictlyInTriangle(q, poly[t[0]], poly[t[1]], poly[t[2]]) ? 1 : 0;
    }
    ASSERT_EQ(covering, insidePolygon(poly, q) ? 1 : 0)
      << name << ": point (" << q[0] << ", " << q[1] << ") covered " << covering << " times";
  }
  (void)flat;
}

} // namespace

TEST(SceneInput, ConcavePolygonsAreTiledExactly)
{
  std::mt19937 rng(8);
  const std::vector<NamedPolygon> polygons = concavePolygons();
  EXPECT_GT(polygons.size(), 40u);
  for (const NamedPolygon& np : polygons)
  {
    for (const Frame& f : frames())
    {
      for (int reversed = 0; reversed < 2; ++reversed)
      {
        // The polygon in the plane of the frame; reversed, it faces the other way (and in
        // the frame's 2-D coordinates it is clockwise: compare against the reversed list
        // with the order undone).
        std::vector<P2> local = np.points;
        if (reversed)
        {
          std::reverse(local.begin(), local.end());
        }
        std::vector<Vec3> poly3;
        for (const P2& p : local)
        {
          poly3.push_back(f.at(p));
        }
        const std::vector<std::array<int, 3>> tris = sr::triangulatePolygon(poly3);
        // Check in counter-clockwise 2-D coordinates: mirror v when reversed.
        std::vector<P2> ccw = local;
        if (reversed)
        {
          for (P2& p : ccw)
          {
            p[1] = -p[1];
          }
        }
        expectTiles(ccw, tris, np.name + (reversed ? " (reversed)" : ""), rng);
        if (::testing::Test::HasFatalFailure())
        {
          return;
        }
      }
    }
  }
}

// Through Scene::build: the patch's area, normal and centroid are the polygon's, and its
// triangles all wind like the patch.
TEST(SceneInput, ConcavePatchGeometry)
{
  for (const NamedPolygon& np : concavePolygons())
  {
    for (const Frame& f : frames())
    {
      for (int reversed = 0; reversed < 2; ++reversed)
      {
        std::vector<P2> local = np.points;
        if (reversed)
        {
          std::reverse(local.begin(), local.end());
        }
        sr::SceneInput in;
        std::vector<std::int64_t> ids;
        for (const P2& p : local)
        {
          ids.push_back(static_cast<std::int64_t>(in.points.size()));
          in.points.push_back(f.at(p));
        }
        in.polygons.push_back(ids);
        in.emission.push_back(1);
        in.reflectance.push_back(0.2);
        sr::Scene scene;
        std::string error;
        ASSERT_TRUE(scene.build(in, error)) << error;
        ASSERT_EQ(scene.patches().size(), 1u) << np.name;
        const sr::Patch& patch = scene.patches()[0];
        const double area = shoelace(np.points);
        const double scale = std::max(1.0, sr::length(f.origin));
        EXPECT_NEAR(patch.area, area, 1e-9 * area) << np.name;
        const Vec3 normal = sr::cross(f.u, f.v) * (reversed ? -1.0 : 1.0);
        EXPECT_NEAR(sr::length(patch.normal - normal), 0, 1e-9) << np.name;
        const P2 c = centroid2(np.points);
        EXPECT_NEAR(sr::length(patch.centroid - f.at(c)), 0, 1e-9 * scale) << np.name;
        double sum = 0;
        for (int t = patch.firstTriangle; t < patch.firstTriangle + patch.triangleCount; ++t)
        {
          const Vec3 n = sr::cross(scene.vertex(t, 1) - scene.vertex(t, 0), scene.vertex(t, 2) - scene.vertex(t, 0));
          EXPECT_GT(sr::dot(n, patch.normal), 0) << np.name << ": triangle " << t << " winds the other way";
          sum += sr::length(n) / 2;
          EXPECT_EQ(scene.triangles()[t].patch, 0);
        }
        EXPECT_NEAR(sum, area, 1e-9 * area) << np.name;
        // The box holds every point.
        for (const Vec3& p : in.points)
        {
          EXPECT_TRUE(patch.box.contains(sr::Box(p, p)));
        }
      }
    }
  }
}

namespace
{

// A scene of one polygon with these corners, in their order.
sr::Scene onePolygon(const std::vector<sr::Vec3>& corners)
{
  sr::SceneInput in;
  in.points = corners;
  std::vector<std::int64_t> polygon;
  for (std::size_t k = 0; k < corners.size(); ++k)
  {
    polygon.push_back(static_cast<std::int64_t>(k));
  }
  in.polygons = { polygon };
  in.emission = { 1 };
  in.reflectance = { 0.5 };
  return srtest::buildScene(in);
}

} // namespace

// The boundary the contour integral may run over instead of the triangles: kept for a
// planar polygon that is not convex and does not cross itself, in its own order (repeated
// corners dropped); none for a convex one (its outline serves), a warped one, one that
// crosses itself, or one that touches itself at a corner.
TEST(SceneInput, ABoundaryOnlyForAPlanarSimplePolygon)
{
  auto boundaryOf = [](const std::vector<sr::Vec3>& corners) {
    const sr::Scene scene = onePolygon(corners);
    int count = -1;
    scene.boundary(0, count);
    return count;
  };
  // An L, with a corner repeated.
  EXPECT_EQ(boundaryOf({ { 0, 0, 0 }, { 2, 0, 0 }, { 2, 0, 0 }, { 2, 1, 0 }, { 1, 1, 0 }, { 1, 2, 0 }, { 0, 2, 0 } }), 6);
  // The same L tilted out of the axes' planes.
  EXPECT_EQ(boundaryOf({ { 0, 0, 0 }, { 2, 0, 2 }, { 2, 1, 2 }, { 1, 1, 1 }, { 1, 2, 1 }, { 0, 2, 0 } }), 6);
  EXPECT_EQ(boundaryOf({ { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 } }), 0) << "convex";
  EXPECT_EQ(boundaryOf({ { 0, 0, 0 }, { 2, 0, 0 }, { 2, 1, 0.1 }, { 1, 1, 0 }, { 1, 2, 0 }, { 0, 2, 0 } }), 0) << "warped";
  EXPECT_EQ(boundaryOf({ { 0, 0, 0 }, { 2, 0, 0 }, { 0, 1, 0 }, { 2, 1, 0 } }), 0) << "a bow tie";
  // Two squares meeting at one corner, walked as one polygon.
  EXPECT_EQ(boundaryOf({ { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 2, 1, 0 }, { 2, 2, 0 }, { 1, 2, 0 }, { 1, 1, 0 }, { 0, 1, 0 } }), 0) << "touching itself";
}

// The hull of a boundary's corners: convex, wound as the boundary, every corner of the
// boundary inside it or on it, and the corners on its edges left out (a comb's collinear
// teeth tips), tilted out of the axes' planes too.
TEST(SceneInput, ABoundarysCornerHullHoldsEveryCorner)
{
  auto check = [](std::vector<sr::Vec3> corners, int expected, const char* what) {
    // Tilted: a rotation about (1, 1, 1) and a shift.
    const double c = std::cos(0.7), s = std::sin(0.7);
    for (sr::Vec3& p : corners)
    {
      p = sr::Vec3{ c * p.x - s * p.y, s * p.x + c * p.y, p.z };
      p = sr::Vec3{ p.x, c * p.y - s * p.z, s * p.y + c * p.z } + sr::Vec3{ 3, -2, 5 };
    }
    const sr::Scene scene = onePolygon(corners);
    int count = 0, corners0 = 0;
    const sr::Vec3* boundary = scene.boundary(0, corners0);
    const sr::Vec3* hull = scene.cornerHull(0, count);
    ASSERT_NE(boundary, nullptr) << what;
    ASSERT_NE(hull, nullptr) << what;
    EXPECT_EQ(count, expected) << what;
    const sr::Vec3 normal = scene.patches()[0].normal;
    for (int i = 0; i < count; ++i)
    {
      const sr::Vec3& a = hull[i];
      const sr::Vec3& b = hull[(i + 1) % count];
      EXPECT_GT(sr::dot(sr::cross(b - a, hull[(i + 2) % count] - b), normal), 1e-9) << what << ": turns left at " << i;
      for (int k = 0; k < corners0; ++k)
      {
        EXPECT_GE(sr::dot(sr::cross(b - a, boundary[k] - a), normal), -1e-12) << what << ": corner " << k << " outside";
      }
    }
  };
  check({ { 0, 0, 0 }, { 2, 0, 0 }, { 2, 1, 0 }, { 1, 1, 0 }, { 1, 2, 0 }, { 0, 2, 0 } }, 5, "an L");
  std::vector<sr::Vec3> comb{ { 0, 0, 0 } };
  for (int k = 0; k <= 20; ++k)
  {
    comb.push_back({ k / 20.0, k % 2 ? 1.0 : 0.8, 0 });
  }
  comb.push_back({ 1, 0, 0 });
  check(comb, 6, "a comb");
  std::vector<sr::Vec3> reversed(comb.rbegin(), comb.rend());
  check(reversed, 6, "a comb wound the other way");
  sr::SceneInput in = srtest::goodInput();
  const sr::Scene convex = srtest::buildScene(in);
  int count = -1;
  EXPECT_EQ(convex.cornerHull(0, count), nullptr);
  EXPECT_EQ(count, 0) << "a convex outline has no hull of its own";
}
