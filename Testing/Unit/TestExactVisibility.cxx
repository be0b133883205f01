// The exact cut (visibility/ExactVisibility.h) keeps every visible fragment, however many
// corners cuts give it: 64 blockers, each hiding the emitter beyond one tangent of a
// circle, leave a visible regular 64-gon, more corners than the point kernel takes at
// once. Its factor is checked against Lambert's formula written out here, independent of
// the engine's kernels.
#include "base/Vec3.h"
#include "scene/Scene.h"
#include "visibility/ExactVisibility.h"
#include "UnitTestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace
{

constexpr double Pi = 3.14159265358979323846;

/// Lambert: F(point at the origin, normal +z -> polygon) = |sum of gamma_i (unit normal
/// of the plane through the origin, c_i, c_i+1) . z| / (2 pi).
double lambert(const std::vector<sr::Vec3>& c)
{
  double sum = 0;
  for (std::size_t i = 0; i < c.size(); ++i)
  {
    const sr::Vec3& a = c[i];
    const sr::Vec3& b = c[(i + 1) % c.size()];
    const sr::Vec3 g = sr::cross(a, b);
    const double gamma = std::atan2(sr::length(g), sr::dot(a, b));
    sum += gamma * g.z / sr::length(g);
  }
  return std::fabs(sum) / (2 * Pi);
}

} // namespace

TEST(ExactVisibility, AFragmentOfManyCornersIsKept)
{
  // Emitter: the unit square centred over the point, at height 1, facing down.
  sr::SceneInput in;
  in.points = { { -0.5, -0.5, 1 }, { -0.5, 0.5, 1 }, { 0.5, 0.5, 1 }, { 0.5, -0.5, 1 },
    { -0.5, -0.5, 0 }, { 0.5, -0.5, 0 }, { 0.5, 0.5, 0 }, { -0.5, 0.5, 0 } };
  in.polygons = { { 0, 1, 2, 3 }, { 4, 5, 6, 7 } };
  in.emission = { 1, 0 };
  in.reflectance = { 0.5, 0.5 };
  const sr::Scene scene = srtest::buildScene(in);
  // Blockers at height 0.9: big triangles beyond the tangents of a circle of radius
  // 0.3 * 0.9, which the point sees as radius 0.3 at the emitter's height.
  const int n = 64;
  const double h = 0.9, r = 0.3 * h;
  sr::BlockerPolygons blockers;
  std::vector<sr::Vec3> visible;
  for (int k = 0; k < n; ++k)
  {
    const double t = 2 * Pi * k / n;
    const sr::Vec3 u{ std::cos(t), std::sin(t), 0 }, v{ -std::sin(t), std::cos(t), 0 };
    const sr::Vec3 at{ r * u.x, r * u.y, h };
    const sr::Vec3 triangle[3] = { at + 2.0 * v, at - 2.0 * v, at + 4.0 * u };
    blockers.add(triangle, 3);
    // The visible 64-gon's corners at the emitter's height, between tangents k and k+1.
    const double mid = 2 * Pi * (k + 0.5) / n, reach = 0.3 / std::cos(Pi / n);
    visible.push_back({ reach * std::cos(mid), reach * std::sin(mid), 1 });
  }
  sr::ClipWorkspace work;
  const double f = sr::visiblePointToPatch(scene, 0, { 0, 0, 0 }, { 0, 0, 1 }, blockers, 1e-9, work);
  const double expect = lambert(visible);
  EXPECT_NEAR(f, expect, 1e-12 * expect) << "visible " << f << ", Lambert " << expect;
  EXPECT_GT(expect, 0.08); // about the disk's 0.09 / 1.09: a fair share, not a sliver
}

namespace
{

// A concave emitter at z = 1 facing down, one polygon: a comb of `teeth` teeth on a base
// [0, 1] x [0, 0.8] when `teeth` > 0, a star of -`teeth` points about (0.5, 0.5) of
// random depths when `teeth` < 0, else a U (a square with a slot cut into it).
sr::SceneInput concaveEmitter(int teeth)
{
  sr::SceneInput in;
  std::vector<std::int64_t> polygon;
  auto corner = [&](double x, double y) {
    in.points.push_back({ x, y, 1 });
    polygon.push_back(static_cast<std::int64_t>(in.points.size()) - 1);
  };
  if (teeth < 0)
  {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> depth(0.1, 0.45);
    const double pi = std::acos(-1.0);
    for (int k = 2 * -teeth - 1; k >= 0; --k) // clockwise from above: facing down
    {
      const double r = k % 2 ? 0.5 : depth(rng), t = pi * k / -teeth;
      corner(0.5 + r * std::cos(t), 0.5 + r * std::sin(t));
    }
  }
  else if (teeth > 0)
  {
    corner(0, 0);
    for (int k = 0; k <= 2 * teeth; ++k)
    {
      corner(double(k) / (2 * teeth), k % 2 ? 1.0 : 0.8);
    }
    corner(1, 0);
  }
  else
  {
    const double u[][2] = { { 0, 0 }, { 0, 1 }, { 0.2, 1 }, { 0.25, 0.9 }, { 0.3, 0.3 }, { 0.5, 0.25 },
      { 0.7, 0.3 }, { 0.75, 0.9 }, { 0.8, 1 }, { 1, 1 }, { 1, 0 }, { 0.5, 0.1 } };
    for (const auto& c : u)
    {
      corner(c[0], c[1]);
    }
  }
  in.polygons = { polygon };
  in.emission = { 1 };
  in.reflectance = { 0.5 };
  return in;
}

void addBox(sr::BlockerPolygons& blockers, const sr::Vec3& lo, const sr::Vec3& hi)
{
  sr::Vec3 v[8];
  for (int k = 0; k < 8; ++k)
  {
    v[k] = { k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z };
  }
  const int faces[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 },
    { 0, 4, 6, 2 }, { 1, 3, 7, 5 } };
  for (const auto& f : faces)
  {
    const sr::Vec3 quad[4] = { v[f[0]], v[f[1]], v[f[2]], v[f[3]] };
    blockers.add(quad, 4);
  }
}

} // namespace

// A concave emitter of many triangles (a U, combs, a star of random depths) is cut whole,
// as its boundary less the union of the shadows, where it lies in front of the point:
// against the same emitter cut one
// triangle at a time (CutMethod::Fragments keeps the triangles), at points under and
// beside it, for a box, triangles across its edges and teeth (shadows in groups apart),
// boxes at either end (two groups), overlapping shadows, many small boxes (more shadows
// than are grouped), a blocker hiding all of it (on a comb of 150 teeth, more corners
// than the union takes: the triangles), blockers touching its plane and the point's, and
// points from which part of it lies behind their tangent plane (the triangles too).
TEST(ExactVisibility, AConcaveEmitterIsCutWholeAsItsTrianglesAre)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0, 1);
  for (const int teeth : { 0, 12, 40, 150, -30 })
  {
    const sr::Scene scene = srtest::buildScene(concaveEmitter(teeth));
    int count = 0;
    ASSERT_NE(scene.boundary(0, count), nullptr);
    ASSERT_GT(scene.patches()[0].triangleCount, 8);
    std::vector<sr::BlockerPolygons> sets(8);
    addBox(sets[0], { 0.35, 0.3, 0.4 }, { 0.6, 0.55, 0.6 });
    addBox(sets[1], { 0.1, 0.7, 0.5 }, { 0.9, 0.9, 0.7 }); // across the teeth or the slot
    addBox(sets[1], { 0.3, 0.6, 0.3 }, { 0.5, 1.2, 0.8 }); // overlapping the first
    for (int k = 0; k < 12; ++k)
    {
      const sr::Vec3 c{ unit(rng) * 1.4 - 0.2, unit(rng) * 1.4 - 0.2, 0.2 + 0.6 * unit(rng) };
      const sr::Vec3 triangle[3] = { c, c + sr::Vec3{ 0.3, 0.05, 0.1 }, c + sr::Vec3{ -0.1, 0.25, -0.05 } };
      sets[2].add(triangle, 3);
    }
    addBox(sets[3], { -1, -1, 0.5 }, { 2, 2, 0.6 }); // hides everything
    const sr::Vec3 onPlanes[2][3] = { { { 0.2, 0.2, 1 }, { 0.6, 0.3, 1 }, { 0.4, 0.6, 0.7 } },
      { { 0.2, 0.2, 0 }, { 0.7, 0.2, 0 }, { 0.5, 0.5, 0.4 } } };
    sets[4].add(onPlanes[0], 3); // touching the emitter's plane
    sets[4].add(onPlanes[1], 3); // touching the receiver points' plane
    sets[5] = sets[0];
    for (int b = 0; b < sets[2].size(); ++b)
    {
      sets[5].add(sets[2], b);
    }
    addBox(sets[6], { 0.02, 0.1, 0.4 }, { 0.12, 0.9, 0.5 }); // at either end
    addBox(sets[6], { 0.88, 0.1, 0.4 }, { 0.98, 0.9, 0.5 });
    for (int k = 0; k < 20; ++k)
    {
      const sr::Vec3 c{ 0.1 + 0.8 * unit(rng), 0.1 + 0.8 * unit(rng), 0.3 + 0.4 * unit(rng) };
      addBox(sets[7], c, c + sr::Vec3{ 0.04, 0.05, 0.03 });
    }
    double largest = 0;
    for (std::size_t s = 0; s < sets.size(); ++s)
    {
      for (int k = 0; k < 60; ++k)
      {
        // Under the emitter, facing it; every fifth point tilted so that part of the
        // emitter lies behind its plane.
        const sr::Vec3 x{ unit(rng) * 1.6 - 0.3, unit(rng) * 1.6 - 0.3, 0 };
        const sr::Vec3 n = k % 5 == 4 ? sr::normalize(sr::Vec3{ 1, 0.3, 0.4 }) : sr::Vec3{ 0, 0, 1 };
        sr::ClipWorkspace work;
        const double whole = sr::visiblePointToPatch(scene, 0, x, n, sets[s], 1e-9, work);
        const double pieces =
          sr::visiblePointToPatch(scene, 0, x, n, sets[s], 1e-9, work, sr::CutMethod::Fragments);
        const double open = sr::pointToPatch(scene, 0, x, n);
        EXPECT_NEAR(whole, pieces, 1e-12 * open + 1e-15)
          << "teeth " << teeth << ", blockers " << s << ", point " << k;
        largest = std::max(largest, open - pieces);
      }
    }
    EXPECT_GT(largest, 0.05) << "the blockers hide a fair share somewhere";
  }
}
