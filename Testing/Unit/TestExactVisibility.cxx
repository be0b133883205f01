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

#include <cmath>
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
