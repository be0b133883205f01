// The shaft as a polyhedron: closed, convex, planar faces, and for two boxes exactly
// their convex hull, which is computed here independently by brute force.
#include "shaft/Shaft.h"
#include "shaft/ShaftPolyhedron.h"
#include "UnitTestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <utility>
#include <vector>

namespace
{

using sr::Box;
using sr::Vec3;

using srtest::outsideBy;
using srtest::Plane;
using srtest::randomPointIn;

std::vector<Plane> facePlanes(const sr::ShaftPolyhedron& p)
{
  std::vector<Plane> planes;
  for (const auto& f : p.faces)
  {
    planes.push_back({ f.normal, f.d });
  }
  return planes;
}

// Random boxes: mostly solid, some flat (a patch's box), some nested or sharing values.
Box randomBox(std::mt19937& rng)
{
  std::uniform_real_distribution<double> pos(-10, 10), size(0.1, 6), u(0, 1);
  Vec3 lo{ pos(rng), pos(rng), pos(rng) };
  Vec3 hi = lo + Vec3{ size(rng), size(rng), size(rng) };
  if (u(rng) < 0.25)
  {
    const int axis = static_cast<int>(u(rng) * 3) % 3;
    hi[axis] = lo[axis]; // flat, like a wall patch
  }
  return { lo, hi };
}

// --- An independent convex hull of a point set, by brute force -------------------------
struct Hull
{
  std::vector<Plane> planes;
  double volume = 0;
};

double polygonArea(std::vector<Vec3> pts, const Vec3& n)
{
  // 2-D convex hull (monotone chain) in the plane's basis, then the shoelace formula.
  const Vec3 helper = std::fabs(n.x) < 0.9 ? Vec3{ 1, 0, 0 } : Vec3{ 0, 1, 0 };
  const Vec3 u = sr::normalize(sr::cross(helper, n));
  const Vec3 w = sr::cross(n, u);
  std::vector<std::pair<double, double>> q;
  for (const Vec3& p : pts)
  {
    q.emplace_back(sr::dot(p, u), sr::dot(p, w));
  }
  std::sort(q.begin(), q.end());
  q.erase(std::unique(q.begin(), q.end()), q.end());
  if (q.size() < 3)
  {
    return 0;
  }
  auto turn = [](const std::pair<double, double>& o, const std::pair<double, double>& a,
                const std::pair<double, double>& b) {
    return (a.first - o.first) * (b.second - o.second) - (a.second - o.second) * (b.first - o.first);
  };
  std::vector<std::pair<double, double>> h(2 * q.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < q.size(); ++i)
  {
    while (k >= 2 && turn(h[k - 2], h[k - 1], q[i]) <= 0)
    {
      --k;
    }
    h[k++] = q[i];
  }
  for (std::size_t i = q.size() - 1, t = k + 1; i > 0; --i)
  {
    while (k >= t && turn(h[k - 2], h[k - 1], q[i - 1]) <= 0)
    {
      --k;
    }
    h[k++] = q[i - 1];
  }
  h.resize(k - 1);
  double a = 0;
  for (std::size_t i = 0; i < h.size(); ++i)
  {
    const auto& p0 = h[i];
    const auto& p1 = h[(i + 1) % h.size()];
    a += p0.first * p1.second - p1.first * p0.second;
  }
  return std::fabs(a) / 2;
}

// Every triple of points spanning a plane with all points on one side gives a facet
// plane; the volume is the sum of pyramids from the centroid to each facet.
Hull bruteForceHull(const std::vector<Vec3>& pts, double eps)
{
  Hull hull;
  Vec3 centroid;
  for (const Vec3& p : pts)
  {
    centroid += p;
  }
  centroid = centroid / static_cast<double>(pts.size());
  for (const srtest::SupportingPlane& s : srtest::supportingPlanes(pts, eps, 1e-9))
  {
    bool known = false;
    for (const Plane& q : hull.planes)
    {
      known = known || (sr::length(q.n - s.plane.n) < 1e-9 && std::fabs(q.d - s.plane.d) < 1e-7);
    }
    if (!known)
    {
      hull.planes.push_back(s.plane);
    }
  }
  for (const Plane& pl : hull.planes)
  {
    std::vector<Vec3> on;
    for (const Vec3& p : pts)
    {
      if (std::fabs(pl.at(p)) <= eps)
      {
        on.push_back(p);
      }
    }
    hull.volume += polygonArea(on, pl.n) * -pl.at(centroid) / 3;
  }
  return hull;
}

// --- Structural checks --------------------------------------------------------------
void expectClosedConvexPlanar(const sr::Shaft& shaft, const sr::ShaftPolyhedron& p, double eps)
{
  ASSERT_FALSE(p.empty());
  // Every directed edge appears once, and its reverse once: closed and consistently
  // oriented (so outward everywhere, given one face is).
  std::map<std::pair<int, int>, int> directed;
  for (const auto& f : p.faces)
  {
    ASSERT_GE(f.loop.size(), 3u);
    for (std::size_t i = 0; i < f.loop.size(); ++i)
    {
      ++directed[{ f.loop[i], f.loop[(i + 1) % f.loop.size()] }];
    }
  }
  for (const auto& e : directed)
  {
    EXPECT_EQ(e.second, 1);
    const auto rev = directed.find({ e.first.second, e.first.first });
    ASSERT_NE(rev, directed.end()) << "open edge " << e.first.first << "-" << e.first.second;
    EXPECT_EQ(rev->second, 1);
  }
  const long long V = static_cast<long long>(p.vertices.size());
  const long long E = static_cast<long long>(directed.size() / 2);
  const long long F = static_cast<long long>(p.faces.size());
  EXPECT_EQ(V - E + F, 2);

  for (const auto& f : p.faces)
  {
    EXPECT_NEAR(sr::length(f.normal), 1, 1e-12);
    // Planar: every vertex on the face's plane.
    for (int v : f.loop)
    {
      EXPECT_NEAR(sr::dot(f.normal, p.vertices[v]) + f.d, 0, eps);
    }
    // Counter-clockwise from outside: the loop's Newell normal points along the normal.
    Vec3 newell;
    for (std::size_t i = 0; i < f.loop.size(); ++i)
    {
      const Vec3& a = p.vertices[f.loop[i]];
      const Vec3& b = p.vertices[f.loop[(i + 1) % f.loop.size()]];
      newell += sr::cross(a, b);
    }
    EXPECT_GT(sr::dot(newell, f.normal), 0);
    // Convex: no vertex beyond any face.
    for (const Vec3& q : p.vertices)
    {
      EXPECT_LE(sr::dot(f.normal, q) + f.d, eps);
    }
    // Tags name what the face came from.
    if (f.source == sr::ShaftPolyhedronFace::ExtentFace)
    {
      ASSERT_GE(f.index, 0);
      ASSERT_LT(f.index, 6);
      Vec3 axis;
      axis[f.index / 2] = (f.index % 2) ? 1 : -1;
      EXPECT_NEAR(sr::length(f.normal - axis), 0, 1e-12);
    }
    else
    {
      ASSERT_GE(f.index, 0);
      ASSERT_LT(f.index, shaft.planeCount);
      const Vec3 n = sr::normalize(shaft.planes[f.index].normal);
      EXPECT_NEAR(sr::length(f.normal - n), 0, 1e-12);
    }
  }
  EXPECT_GT(sr::polyhedronVolume(p), 0);
}

std::vector<Vec3> corners16(const Box& a, const Box& b)
{
  std::vector<Vec3> pts;
  for (int c = 0; c < 8; ++c)
  {
    pts.push_back(a.corner(c));
    pts.push_back(b.corner(c));
  }
  return pts;
}

} // namespace

TEST(ShaftPolyhedron, ExtentBoxWhenNested)
{
  const Box outer({ 0, 0, 0 }, { 4, 3, 2 });
  const Box inner({ 1, 1, 0.5 }, { 2, 2, 1 });
  const sr::Shaft shaft = sr::formShaft(outer, inner);
  EXPECT_EQ(shaft.planeCount, 0);
  const sr::ShaftPolyhedron p = sr::shaftPolyhedron(shaft);
  expectClosedConvexPlanar(shaft, p, 1e-9);
  EXPECT_EQ(p.vertices.size(), 8u);
  EXPECT_EQ(p.faces.size(), 6u);
  EXPECT_NEAR(sr::polyhedronVolume(p), 24, 1e-12);
}

TEST(ShaftPolyhedron, DiagonalCubesMakeAZonotope)
{
  // Two unit cubes offset along (1,1,1): the hull has 6 square-derived faces and 6
  // parallelograms, 14 vertices, volume 1 + 3 * (projected area 1 * offset 2) = 7.
  const Box a({ 0, 0, 0 }, { 1, 1, 1 });
  const Box b({ 2, 2, 2 }, { 3, 3, 3 });
  const sr::Shaft shaft = sr::formShaft(a, b);
  EXPECT_EQ(shaft.planeCount, 6);
  const sr::ShaftPolyhedron p = sr::shaftPolyhedron(shaft);
  expectClosedConvexPlanar(shaft, p, 1e-9);
  EXPECT_EQ(p.faces.size(), 12u);
  EXPECT_EQ(p.vertices.size(), 14u);
  EXPECT_NEAR(sr::polyhedronVolume(p), 7, 1e-9);
}

TEST(ShaftPolyhedron, FacingPatches)
{
  // A ceiling light over a floor patch: two flat boxes, the shaft a frustum-like hull.
  const Box light({ 2, 5, 2 }, { 3, 5, 3 });
  const Box floor({ 0, 0, 0 }, { 1, 0, 1 });
  const sr::Shaft shaft = sr::formShaft(light, floor);
  const sr::ShaftPolyhedron p = sr::shaftPolyhedron(shaft);
  expectClosedConvexPlanar(shaft, p, 1e-9);
  const Hull hull = bruteForceHull(corners16(light, floor), 1e-9);
  EXPECT_NEAR(sr::polyhedronVolume(p), hull.volume, 1e-9 * hull.volume);
}

TEST(ShaftPolyhedron, ToleranceIsNotDrawn)
{
  const Box a({ 0, 0, 0 }, { 1, 1, 1 });
  const Box b({ 2, 2, 2 }, { 3, 3, 3 });
  const sr::ShaftPolyhedron exact = sr::shaftPolyhedron(sr::formShaft(a, b));
  const sr::Shaft shaft = sr::formShaft(a, b, 1e-3);
  const sr::ShaftPolyhedron p = sr::shaftPolyhedron(shaft);
  expectClosedConvexPlanar(shaft, p, 1e-9);
  EXPECT_EQ(p.vertices.size(), exact.vertices.size());
  EXPECT_EQ(p.faces.size(), exact.faces.size());
  EXPECT_NEAR(sr::polyhedronVolume(p), 7, 1e-9);
  // shaftContains accepts up to the tolerance beyond the drawn faces, not more.
  EXPECT_TRUE(sr::shaftContains(shaft, Vec3{ -0.5e-3, 0.5, 0.5 }));
  EXPECT_FALSE(sr::shaftContains(shaft, Vec3{ -2e-3, 0.5, 0.5 }));
}

TEST(ShaftPolyhedron, CoplanarPatchesGiveAThinSlab)
{
  // Two floor patches: a flat extent box, drawn as a closed slab of the tolerance.
  const Box a({ 0, 0, 0 }, { 1, 0, 1 });
  const Box b({ 3, 0, 2 }, { 4, 0, 3 });
  const sr::Shaft shaft = sr::formShaft(a, b, 1e-6);
  const sr::ShaftPolyhedron p = sr::shaftPolyhedron(shaft);
  expectClosedConvexPlanar(shaft, p, 1e-9);
  // The 2-D hull of the two squares: area 1 + 1 + the band between them.
  const Hull hull2d = bruteForceHull(
    [&] {
      std::vector<Vec3> pts = corners16(a, b);
      for (int i = 0; i < 16; ++i)
      {
        pts.push_back(pts[i] + Vec3{ 0, 1, 0 });
      }
      return pts;
    }(),
    1e-9);
  EXPECT_NEAR(sr::polyhedronVolume(p), hull2d.volume * 2e-6, 1e-9);
}

TEST(ShaftPolyhedron, EmptyExtentGivesEmptyPolyhedron)
{
  sr::Shaft shaft; // default: empty extent box
  EXPECT_TRUE(sr::shaftPolyhedron(shaft).empty());
  EXPECT_EQ(sr::polyhedronVolume(sr::shaftPolyhedron(shaft)), 0);
}

TEST(ShaftPolyhedron, RandomPairsEqualTheConvexHull)
{
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> u(0, 1);
  int planesSeen = 0;
  for (int trial = 0; trial < 300; ++trial)
  {
    const Box a = randomBox(rng);
    Box b = randomBox(rng);
    if (trial % 10 == 0)
    {
      const double shift = a.lo.x - b.lo.x; // equal values: neither box owns that face
      b.lo.x += shift;
      b.hi.x += shift;
    }
    if (bruteForceHull(corners16(a, b), 1e-9).volume < 1e-6)
    {
      continue; // two coplanar flat boxes: no volume to compare
    }
    const sr::Shaft shaft = sr::formShaft(a, b);
    planesSeen += shaft.planeCount;
    const sr::ShaftPolyhedron p = sr::shaftPolyhedron(shaft);
    const double eps = 1e-9;
    SCOPED_TRACE(trial);
    expectClosedConvexPlanar(shaft, p, eps);
    if (HasFatalFailure())
    {
      return;
    }
    const std::vector<Plane> faces = facePlanes(p);

    // Every segment between a point of A and a point of B lies in the polyhedron.
    for (int s = 0; s < 50; ++s)
    {
      const Vec3 pa = randomPointIn(a, rng), pb = randomPointIn(b, rng);
      const Vec3 q = pa + (pb - pa) * u(rng);
      EXPECT_LE(outsideBy(faces, q), eps);
      EXPECT_LE(outsideBy(faces, pa), eps);
      EXPECT_LE(outsideBy(faces, pb), eps);
    }

    // The polyhedron is the convex hull of the 16 corners: equal volume, and points
    // clearly outside (inside) the independent hull are outside (inside) it.
    const std::vector<Vec3> pts = corners16(a, b);
    const Hull hull = bruteForceHull(pts, eps);
    EXPECT_NEAR(sr::polyhedronVolume(p), hull.volume, 1e-9 * std::max(1.0, hull.volume));
    Box around = shaft.extent.padded(1);
    for (int s = 0; s < 200; ++s)
    {
      const Vec3 q = randomPointIn(around, rng);
      const double hullOut = outsideBy(hull.planes, q);
      const double polyOut = outsideBy(faces, q);
      if (hullOut > 1e-6)
      {
        EXPECT_GT(polyOut, 0);
      }
      else if (hullOut < -1e-6)
      {
        EXPECT_LT(polyOut, 0);
      }
      // The engine's own point test agrees with the geometry.
      if (polyOut > 1e-6)
      {
        EXPECT_FALSE(sr::shaftContains(shaft, q));
      }
      else if (polyOut < -1e-6)
      {
        EXPECT_TRUE(sr::shaftContains(shaft, q));
      }
    }
  }
  EXPECT_GT(planesSeen, 300); // the trials exercised real plane sets
}
