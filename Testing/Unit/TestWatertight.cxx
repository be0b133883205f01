// Watertight shadow rays (Woop, Benthin & Wald 2013): a ray aimed exactly at a shared
// edge or vertex of a closed mesh never slips through. Rays from inside closed meshes
// (an icosphere, a radially perturbed one, and cubes meshed into many triangles, one
// axis-aligned and one rotated) to points on every edge and vertex, continued outside,
// must all be blocked; and the triangle test itself never misses both triangles of an
// edge, nor every triangle of a closed fan.
#include "base/RayTriangle.h"
#include "scene/Bvh.h"
#include "scene/Scene.h"
#include "UnitTestSupport.h"
#include "visibility/ShadowRay.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <iostream>
#include <map>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace
{

using sr::Vec3;

struct Mesh
{
  std::vector<Vec3> points;
  std::vector<std::array<int, 3>> triangles;
};

using srtest::Rotation;
using srtest::rotationFromAngles;

// Icosahedron subdivided `levels` times; midpoints shared through an edge map, so every
// edge's two triangles use the very same point.
Mesh icosphere(int levels, double radius, const Vec3& center, double jitter, unsigned seed)
{
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<Vec3> p = { { -1, t, 0 }, { 1, t, 0 }, { -1, -t, 0 }, { 1, -t, 0 }, { 0, -1, t },
    { 0, 1, t }, { 0, -1, -t }, { 0, 1, -t }, { t, 0, -1 }, { t, 0, 1 }, { -t, 0, -1 },
    { -t, 0, 1 } };
  std::vector<std::array<int, 3>> f = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 },
    { 0, 10, 11 }, { 1, 5, 9 }, { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 },
    { 3, 9, 4 }, { 3, 4, 2 }, { 3, 2, 6 }, { 3, 6, 8 }, { 3, 8, 9 }, { 4, 9, 5 },
    { 2, 4, 11 }, { 6, 2, 10 }, { 8, 6, 7 }, { 9, 8, 1 } };
  for (Vec3& q : p)
  {
    q = sr::normalize(q);
  }
  for (int level = 0; level < levels; ++level)
  {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const std::pair<int, int> key(std::min(a, b), std::max(a, b));
      auto it = mid.find(key);
      if (it != mid.end())
      {
        return it->second;
      }
      p.push_back(sr::normalize(p[a] + p[b]));
      return mid[key] = static_cast<int>(p.size()) - 1;
    };
    std::vector<std::array<int, 3>> next;
    for (const auto& tri : f)
    {
      const int a = midpoint(tri[0], tri[1]), b = midpoint(tri[1], tri[2]), c = midpoint(tri[2], tri[0]);
      next.push_back({ tri[0], a, c });
      next.push_back({ tri[1], b, a });
      next.push_back({ tri[2], c, b });
      next.push_back({ a, b, c });
    }
    f = next;
  }
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(1 - jitter, 1 + jitter);
  Mesh m;
  for (const Vec3& q : p)
  {
    m.points.push_back(center + q * (radius * u(rng)));
  }
  m.triangles = f;
  return m;
}

// The surface of the cube [-1, 1]^3 meshed n x n per face from one lattice, so points on
// the cube's edges and corners are shared by the faces meeting there; quads split along
// alternating diagonals; then rotated and moved.
Mesh latticeCube(int n, const Rotation& rot, const Vec3& center, double halfSize)
{
  Mesh m;
  std::map<std::array<int, 3>, int> id;
  auto point = [&](int i, int j, int k) {
    const std::array<int, 3> key{ i, j, k };
    auto it = id.find(key);
    if (it != id.end())
    {
      return it->second;
    }
    const Vec3 local{ (2.0 * i / n - 1) * halfSize, (2.0 * j / n - 1) * halfSize, (2.0 * k / n - 1) * halfSize };
    m.points.push_back(center + rot(local));
    return id[key] = static_cast<int>(m.points.size()) - 1;
  };
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int side = 0; side <= n; side += n)
    {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      for (int a = 0; a < n; ++a)
      {
        for (int b = 0; b < n; ++b)
        {
          int q[4];
          const int du[4] = { 0, 1, 1, 0 }, dv[4] = { 0, 0, 1, 1 };
          for (int c = 0; c < 4; ++c)
          {
            std::array<int, 3> ijk{};
            ijk[axis] = side;
            ijk[u] = a + du[c];
            ijk[v] = b + dv[c];
            q[c] = point(ijk[0], ijk[1], ijk[2]);
          }
          if ((a + b) % 2 == 0)
          {
            m.triangles.push_back({ q[0], q[1], q[2] });
            m.triangles.push_back({ q[0], q[2], q[3] });
          }
          else
          {
            m.triangles.push_back({ q[0], q[1], q[3] });
            m.triangles.push_back({ q[1], q[2], q[3] });
          }
        }
      }
    }
  }
  return m;
}

sr::Scene sceneOf(const Mesh& m)
{
  sr::SceneInput in;
  in.points = m.points;
  for (const auto& t : m.triangles)
  {
    in.polygons.push_back({ t[0], t[1], t[2] });
    in.emission.push_back(0);
    in.reflectance.push_back(0.5);
  }
  sr::Scene scene = srtest::buildScene(in);
  EXPECT_EQ(scene.patches().size(), m.triangles.size());
  return scene;
}

// Every edge is shared by exactly two triangles: the mesh is closed.
void expectClosed(const Mesh& m)
{
  std::map<std::pair<int, int>, int> uses;
  for (const auto& t : m.triangles)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int a = t[c], b = t[(c + 1) % 3];
      ++uses[{ std::min(a, b), std::max(a, b) }];
    }
  }
  for (const auto& e : uses)
  {
    ASSERT_EQ(e.second, 2) << "edge " << e.first.first << "-" << e.first.second;
  }
}

std::set<std::pair<int, int>> edgesOf(const Mesh& m)
{
  std::set<std::pair<int, int>> edges;
  for (const auto& t : m.triangles)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int a = t[c], b = t[(c + 1) % 3];
      edges.insert({ std::min(a, b), std::max(a, b) });
    }
  }
  return edges;
}

// From each origin inside, a segment through every vertex, every edge's midpoint and
// random points a + t (b - a) of every edge, continued to twice the distance.
void expectNoLeak(const Mesh& m, const std::vector<Vec3>& origins, const char* name, unsigned seed)
{
  expectClosed(m);
  if (::testing::Test::HasFatalFailure())
  {
    return;
  }
  const sr::Scene scene = sceneOf(m);
  sr::Bvh bvh;
  bvh.build(scene);
  const double offset = scene.selfHitOffset();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Vec3> targets;
  for (const Vec3& p : m.points)
  {
    targets.push_back(p);
  }
  for (const auto& e : edgesOf(m))
  {
    const Vec3 a = m.points[e.first], b = m.points[e.second];
    targets.push_back(a + (b - a) * 0.5);
    for (int k = 0; k < 2; ++k)
    {
      targets.push_back(a + (b - a) * u(rng));
    }
    // Points a ulp-scale step from the ends: the ray passes all but through the vertex.
    targets.push_back(a + (b - a) * 1e-15);
    targets.push_back(b + (a - b) * 1e-15);
  }
  int leaksAll = 0, leaksHier = 0, rays = 0;
  for (const Vec3& o : origins)
  {
    for (const Vec3& p : targets)
    {
      const sr::ShadowSegment s = sr::makeShadowSegment(o, o + (p - o) * 2.0, offset, -1, -1);
      ++rays;
      const bool all = sr::occludedByAllObjects(scene, s);
      const bool hier = sr::occludedByHierarchy(scene, bvh, s);
      if (!all && leaksAll < 5)
      {
        ADD_FAILURE() << name << ": a ray from (" << o.x << ", " << o.y << ", " << o.z
                      << ") through (" << p.x << ", " << p.y << ", " << p.z
                      << ") leaks through the mesh (every-object test)";
      }
      if (!hier && leaksHier < 5)
      {
        ADD_FAILURE() << name << ": ray through (" << p.x << ", " << p.y << ", " << p.z
                      << ") leaks through the mesh (hierarchy)";
      }
      leaksAll += all ? 0 : 1;
      leaksHier += hier ? 0 : 1;
    }
  }
  std::cout << "  " << name << ": " << m.triangles.size() << " triangles, " << rays
            << " rays, leaks " << leaksAll << " / " << leaksHier << "\n";
  EXPECT_EQ(leaksAll, 0) << name;
  EXPECT_EQ(leaksHier, 0) << name;
}

} // namespace

TEST(Watertight, IcosphereHasNoLeaks)
{
  const Vec3 c{ 0.2, -0.1, 0.35 };
  const Mesh m = icosphere(3, 1.3, c, 0, 1);
  expectNoLeak(m, { c, c + Vec3{ 0.31, -0.27, 0.4 }, c + Vec3{ -0.6, 0.1, -0.2 } }, "icosphere", 1);
}

TEST(Watertight, PerturbedIcosphereHasNoLeaks)
{
  // Radii jittered by 20%: neighbouring triangles meet at irregular angles (star-shaped
  // about its centre, so the centre sees every point of it).
  const Vec3 c{ -3.7, 12.5, 0.9 };
  const Mesh m = icosphere(3, 2.0, c, 0.2, 7);
  expectNoLeak(m, { c, c + Vec3{ 0.05, 0.02, -0.03 } }, "perturbed icosphere", 2);
}

TEST(Watertight, AxisAlignedCubeHasNoLeaks)
{
  // Rays from the centre to the cube's edges and corners have zero direction components.
  const Mesh m = latticeCube(8, rotationFromAngles(0, 0, 0), { 0, 0, 0 }, 1);
  expectNoLeak(m, { { 0, 0, 0 }, { 0.25, -0.5, 0.125 }, { 0.9, 0.9, -0.9 } }, "axis-aligned cube", 3);
}

TEST(Watertight, RotatedCubeHasNoLeaks)
{
  const Vec3 c{ 4.1, -2.3, 7.9 };
  const Mesh m = latticeCube(8, rotationFromAngles(0.41, -1.07, 2.3), c, 1.5);
  expectNoLeak(m, { c, c + Vec3{ 0.3, 0.4, -0.5 } }, "rotated cube", 4);
}

namespace
{

// Independent reference for a ray through a triangle's interior: the plane's parameter.
double planeT(const Vec3& o, const Vec3& d, const Vec3& a, const Vec3& b, const Vec3& c)
{
  const Vec3 n = sr::cross(b - a, c - a);
  return sr::dot(n, a - o) / sr::dot(n, d);
}

Vec3 randomUnit(std::mt19937& rng)
{
  std::normal_distribution<double> g(0, 1);
  return sr::normalize(Vec3{ g(rng), g(rng), g(rng) });
}

} // namespace

// Two triangles sharing edge (a, b), folded at a random dihedral angle, in random
// orientations. A line through a point inside the edge crosses the folded surface when
// its direction, seen along the edge, points into the fold's wedge (or out of it): then
// the ray must hit at least one of the two triangles, whichever winding they have.
TEST(Watertight, SharedEdgeIsNeverMissedByBoth)
{
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(0, 1), pos(-5, 5);
  int bothHit = 0, rays = 0, axisParallel = 0;
  for (int trial = 0; trial < 40000; ++trial)
  {
    const Vec3 a{ pos(rng), pos(rng), pos(rng) };
    const Vec3 b = a + randomUnit(rng) * (0.1 + 3 * u(rng));
    const Vec3 e = sr::normalize(b - a);
    const Vec3 uc = sr::normalize(sr::cross(e, randomUnit(rng))); // c's side, across the edge
    const Vec3 vc = sr::cross(e, uc);
    const double fold = 0.2 + 2.7 * u(rng); // wedge angle between the two triangles
    const Vec3 ud = uc * std::cos(fold) + vc * std::sin(fold);
    const Vec3 c = a + (b - a) * u(rng) + uc * (0.3 + u(rng));
    const Vec3 d = a + (b - a) * u(rng) + ud * (0.3 + u(rng));
    // A point strictly inside the edge: its midpoint, a random point, or next to an end.
    const int kind = trial % 4;
    const double t = kind == 0 ? 0.5 : (kind == 1 ? u(rng) : (kind == 2 ? 1e-9 : 1 - 1e-9));
    const Vec3 target = a + (b - a) * t;
    // Direction: alpha uc + beta ud with alpha, beta > 0 (into the wedge), either sense,
    // plus any component along the edge.
    Vec3 dir = (uc * (0.05 + u(rng)) + ud * (0.05 + u(rng))) * (u(rng) < 0.5 ? 1 : -1) +
      e * (2 * u(rng) - 1);
    if (trial % 16 == 3)
    {
      // Axis-parallel, kept when it points into the wedge (or out of it) clearly.
      dir = Vec3{};
      dir[trial % 3] = u(rng) < 0.5 ? 1 : -1;
      const Vec3 w = dir - e * sr::dot(e, dir);
      // Solve w = alpha uc + beta ud in the plane across the edge.
      const double cu = sr::dot(w, uc), cd = sr::dot(w, ud), cf = std::cos(fold);
      const double alpha = (cu - cd * cf) / (1 - cf * cf), beta = (cd - cu * cf) / (1 - cf * cf);
      if (!((alpha > 0.05 && beta > 0.05) || (alpha < -0.05 && beta < -0.05)))
      {
        continue;
      }
      ++axisParallel;
    }
    const Vec3 origin = target - dir * (0.5 + 3 * u(rng));
    const Vec3 ray = target - origin;
    const sr::WatertightRay wr(origin, ray);
    double t1 = 0, t2 = 0, t3 = 0;
    const bool h1 = sr::intersectWatertight(wr, a, b, c, 0, 10, t1);
    const bool h2 = sr::intersectWatertight(wr, b, a, d, 0, 10, t2);
    const bool h2Flipped = sr::intersectWatertight(wr, a, b, d, 0, 10, t3);
    ++rays;
    bothHit += h1 && h2;
    EXPECT_EQ(h2, h2Flipped) << "winding changes the answer, trial " << trial;
    if (!(h1 || h2))
    {
      ADD_FAILURE() << "ray through a shared edge missed both triangles, trial " << trial
                    << " (edge parameter " << t << ")";
      if (rays > 50)
      {
        break;
      }
    }
    if (h1)
    {
      EXPECT_NEAR(t1, 1.0, 1e-6) << "hit away from the edge point";
    }
  }
  EXPECT_GT(rays, 35000);
  EXPECT_GT(axisParallel, 300);
  std::cout << "  shared edges: " << rays << " rays (" << axisParallel << " axis-parallel), "
            << bothHit << " hit both\n";
}

// A closed fan: a vertex with a ring of triangles around it (flat, or a pyramid). A ray
// through the vertex whose direction lies inside the fan's cone (so that, seen along the
// ray, the fan surrounds the vertex) hits at least one triangle.
TEST(Watertight, SharedVertexIsNeverMissedByAll)
{
  std::mt19937 rng(43);
  std::uniform_real_distribution<double> u(0, 1), pos(-5, 5);
  int rays = 0;
  for (int trial = 0; trial < 20000; ++trial)
  {
    const Vec3 apex{ pos(rng), pos(rng), pos(rng) };
    const Vec3 axis = randomUnit(rng);
    const Vec3 e1 = sr::normalize(sr::cross(axis, randomUnit(rng)));
    const Vec3 e2 = sr::cross(axis, e1);
    const int n = 3 + static_cast<int>(u(rng) * 10);
    const double height = trial % 3 == 0 ? 0.0 : (u(rng) - 0.3) * 2; // flat, or a pyramid
    std::vector<Vec3> ring;
    for (int k = 0; k < n; ++k)
    {
      const double ang = 2 * M_PI * (k + 0.3 * u(rng)) / n;
      const double r = 0.5 + u(rng);
      ring.push_back(apex + e1 * (r * std::cos(ang)) + e2 * (r * std::sin(ang)) + axis * height);
    }
    Vec3 dir = axis + (e1 * (u(rng) - 0.5) + e2 * (u(rng) - 0.5)) * 0.3;
    if (trial % 10 == 0)
    {
      dir = Vec3{};
      dir[trial % 3] = sr::dot(axis, Vec3{ 1, 1, 1 }) > 0 ? 1 : -1; // axis-parallel
    }
    dir = dir * (u(rng) < 0.5 ? 1 : -1);
    // Inside the cone: (v_k x v_k+1) . dir has one sign, clearly, for every k.
    int positive = 0, negative = 0;
    for (int k = 0; k < n; ++k)
    {
      const Vec3 vk = sr::normalize(ring[k] - apex), vn = sr::normalize(ring[(k + 1) % n] - apex);
      const double s = sr::dot(sr::cross(vk, vn), sr::normalize(dir));
      positive += s > 1e-3;
      negative += s < -1e-3;
    }
    if (positive != n && negative != n)
    {
      continue;
    }
    const Vec3 origin = apex - dir * (1 + 3 * u(rng));
    const sr::WatertightRay ray(origin, apex - origin);
    int hits = 0;
    for (int k = 0; k < n; ++k)
    {
      double t;
      hits += sr::intersectWatertight(ray, apex, ring[k], ring[(k + 1) % n], 0, 10, t) ? 1 : 0;
      // Reversed winding too: shadow rays see both sides.
      hits += sr::intersectWatertight(ray, apex, ring[(k + 1) % n], ring[k], 0, 10, t) ? 1 : 0;
    }
    ++rays;
    if (hits == 0)
    {
      ADD_FAILURE() << "ray through a shared vertex missed every triangle of the fan, trial " << trial
                    << ", " << n << " triangles, height " << height;
      if (rays > 50)
      {
        break;
      }
    }
  }
  EXPECT_GT(rays, 8000);
}

// The test is not trivially true: interior points are hit at the plane's parameter, points
// clearly outside are missed, and tMin / tMax bound the open interval.
TEST(Watertight, InteriorHitsAndClearMisses)
{
  std::mt19937 rng(44);
  std::uniform_real_distribution<double> u(0, 1), pos(-5, 5);
  for (int trial = 0; trial < 20000; ++trial)
  {
    const Vec3 a{ pos(rng), pos(rng), pos(rng) };
    const Vec3 b = a + randomUnit(rng) * (0.5 + u(rng)), c = a + randomUnit(rng) * (0.5 + u(rng));
    if (sr::length(sr::cross(b - a, c - a)) < 0.1)
    {
      continue;
    }
    double w1 = u(rng), w2 = u(rng);
    if (w1 + w2 > 1)
    {
      w1 = 1 - w1;
      w2 = 1 - w2;
    }
    const bool inside = trial % 2 == 0;
    if (inside)
    {
      w1 = 0.05 + 0.9 * w1 * 0.9;
      w2 = 0.05 + 0.9 * w2 * 0.9;
      if (w1 + w2 > 0.95)
      {
        continue;
      }
    }
    else
    {
      w1 = 1.2 + u(rng); // barycentric weight of b beyond 1: clearly outside
    }
    const Vec3 target = a * (1 - w1 - w2) + b * w1 + c * w2;
    const Vec3 origin = target + randomUnit(rng) * (1 + 3 * u(rng));
    const Vec3 dir = (target - origin) * 0.5; // the triangle at t = 2
    if (std::fabs(sr::dot(sr::normalize(sr::cross(b - a, c - a)), sr::normalize(dir))) < 0.05)
    {
      continue; // nearly edge-on
    }
    const sr::WatertightRay ray(origin, dir);
    double t = 0;
    const bool hit = sr::intersectWatertight(ray, a, b, c, 0, 10, t);
    if (inside)
    {
      ASSERT_TRUE(hit) << trial;
      EXPECT_NEAR(t, planeT(origin, dir, a, b, c), 1e-9) << trial;
      EXPECT_NEAR(t, 2.0, 1e-9);
      double t2;
      EXPECT_TRUE(sr::intersectWatertight(ray, a, c, b, 0, 10, t2)) << "either winding counts";
      EXPECT_FALSE(sr::intersectWatertight(ray, a, b, c, 0, 1.999, t2)) << "beyond tMax";
      EXPECT_FALSE(sr::intersectWatertight(ray, a, b, c, 2.001, 10, t2)) << "before tMin";
      EXPECT_FALSE(sr::intersectWatertight(sr::WatertightRay(origin, -dir), a, b, c, 0, 10, t2))
        << "behind the origin";
    }
    else
    {
      ASSERT_FALSE(hit) << trial;
    }
  }
}
