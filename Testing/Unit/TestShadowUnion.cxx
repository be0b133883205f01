// ShadowUnion: the crowded point's cut (the emitter less the union of the blockers'
// shadows) against closed forms where the shadows are rectangles, a hole and two
// overlapping shadows among them, and against the one-by-one fragment cut, which is
// other code, on every triangle of cluttered scenes.
#include "scene/SceneLibrary.h"
#include "UnitTestSupport.h"
#include "visibility/ExactVisibility.h"

#include <cmath>
#include <cstdio>
#include <random>

namespace
{

using sr::Vec3;

// Lambert's formula for a point at the origin with normal +z and a polygon of corners
// relative to it: written here, not the engine's kernel.
double lambert(const std::vector<Vec3>& q)
{
  double s = 0;
  for (std::size_t i = 0; i < q.size(); ++i)
  {
    const Vec3 g = cross(q[i], q[(i + 1) % q.size()]);
    const double len = length(g);
    if (len > 0)
    {
      s += g.z / len * std::atan2(len, dot(q[i], q[(i + 1) % q.size()]));
    }
  }
  return std::fabs(s) / (2 * std::acos(-1.0));
}

// The factor from the origin (normal +z) to the rectangle [x0, x1] x [y0, y1] at height h.
double rectangle(double x0, double y0, double x1, double y1, double h)
{
  return lambert({ { x0, y0, h }, { x1, y0, h }, { x1, y1, h }, { x0, y1, h } });
}

// The emitter: the square [-1, 1]^2 at z = 1 facing down (patch 0), seen from the origin.
// Blocker squares at z = 1/2, each given as its corners: its shadow is twice its size.
struct SquareScene
{
  sr::SceneInput in;
  SquareScene()
  {
    const double e[1] = { 1 }, r[1] = { 0.5 };
    sr::appendGrid(in, { -1, -1, 1 }, { -1, 1, 1 }, { 1, 1, 1 }, { 1, -1, 1 }, 1, 1, e, r);
  }
};

double unionCut(const sr::Scene& scene, const sr::BlockerPolygons& blockers)
{
  sr::ClipWorkspace work;
  return sr::visiblePointToPatch(scene, 0, { 0, 0, 0 }, { 0, 0, 1 }, blockers, scene.selfHitOffset(),
    work, sr::CutMethod::ShadowUnion);
}

void addSquare(sr::BlockerPolygons& b, double x0, double y0, double x1, double y1)
{
  const Vec3 q[4] = { { x0, y0, 0.5 }, { x1, y0, 0.5 }, { x1, y1, 0.5 }, { x0, y1, 0.5 } };
  b.add(q, 4);
}

} // namespace

TEST(ShadowUnion, AHoleInTheEmitterIsSubtracted)
{
  const SquareScene s;
  const sr::Scene scene = srtest::buildScene(s.in);
  sr::BlockerPolygons blockers;
  addSquare(blockers, -0.1, -0.2, 0.15, 0.1); // its shadow [-0.2, 0.3] x [-0.4, 0.2], inside
  const double expected = rectangle(-1, -1, 1, 1, 1) - rectangle(-0.2, -0.4, 0.3, 0.2, 1);
  EXPECT_NEAR(unionCut(scene, blockers), expected, 1e-13);
}

TEST(ShadowUnion, OverlappingShadowsCountOnce)
{
  const SquareScene s;
  const sr::Scene scene = srtest::buildScene(s.in);
  sr::BlockerPolygons blockers;
  addSquare(blockers, -0.3, -0.3, 0.1, 0.2);  // shadow A: [-0.6, 0.2] x [-0.6, 0.4]
  addSquare(blockers, -0.1, -0.2, 0.35, 0.3); // shadow B: [-0.2, 0.7] x [-0.4, 0.6]
  addSquare(blockers, 0.3, 0.1, 0.2, 0.25);   // wound the other way, within B: hides nothing more
  const double a = rectangle(-0.6, -0.6, 0.2, 0.4, 1), b = rectangle(-0.2, -0.4, 0.7, 0.6, 1);
  const double both = rectangle(-0.2, -0.4, 0.2, 0.4, 1);
  const double expected = rectangle(-1, -1, 1, 1, 1) - (a + b - both);
  EXPECT_NEAR(unionCut(scene, blockers), expected, 1e-13);
}

TEST(ShadowUnion, ShadowsSharingEdgesLeaveNoSliver)
{
  // A blocker meshed into 8 x 8 squares, each in two triangles, whose shadow covers the
  // emitter and more: nothing is seen, however the shared edges round.
  const SquareScene s;
  const sr::Scene scene = srtest::buildScene(s.in);
  sr::BlockerPolygons blockers;
  const int n = 8;
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      const double x0 = -0.6 + 1.2 * i / n, x1 = -0.6 + 1.2 * (i + 1) / n;
      const double y0 = -0.55 + 1.1 * j / n, y1 = -0.55 + 1.1 * (j + 1) / n;
      const Vec3 t1[3] = { { x0, y0, 0.5 }, { x1, y0, 0.5 }, { x1, y1, 0.5 } };
      const Vec3 t2[3] = { { x0, y0, 0.5 }, { x1, y1, 0.5 }, { x0, y1, 0.5 } };
      blockers.add(t1, 3);
      blockers.add(t2, 3);
    }
  }
  EXPECT_LE(unionCut(scene, blockers), 1e-15);
}

TEST(ShadowUnion, AgreesWithTheFragmentCutOnClutteredScenes)
{
  std::mt19937 rng(7);
  sr::ClipWorkspace work;
  int partial = 0, points = 0;
  for (const sr::SceneInput& in : { sr::cornellBox(2), sr::clutteredRoom(30, 3) })
  {
    const sr::Scene scene = srtest::buildScene(in);
    const double offset = scene.selfHitOffset();
    for (int k = 0; k < 40; ++k)
    {
      const auto [e, r] = srtest::randomFacingPair(scene, rng);
      const sr::BlockerPolygons all = srtest::everyTriangleBut(scene, e, r);
      const sr::Patch& pr = scene.patches()[r];
      std::uniform_real_distribution<double> unit(0, 1);
      for (int p = 0; p < 4; ++p)
      {
        const int t = pr.firstTriangle + static_cast<int>(unit(rng) * pr.triangleCount) % pr.triangleCount;
        double u = unit(rng), v = unit(rng);
        if (u + v > 1)
        {
          u = 1 - u;
          v = 1 - v;
        }
        const Vec3 x = scene.vertex(t, 0) * (1 - u - v) + scene.vertex(t, 1) * u + scene.vertex(t, 2) * v;
        const double open = sr::pointToPatch(scene, e, x, pr.normal);
        const double fragments =
          sr::visiblePointToPatch(scene, e, x, pr.normal, all, offset, work, sr::CutMethod::Fragments);
        const double shadows =
          sr::visiblePointToPatch(scene, e, x, pr.normal, all, offset, work, sr::CutMethod::ShadowUnion);
        EXPECT_NEAR(shadows, fragments, 1e-9 * open + 1e-15) << "patch " << r << " to " << e;
        partial += fragments > 1e-6 * open && fragments < (1 - 1e-6) * open;
        ++points;
      }
    }
  }
  // The comparison means something only where a shadow's edge crosses the emitter.
  EXPECT_GT(partial, points / 10) << "of " << points;
  std::printf("%d of %d points partly shadowed\n", partial, points);
}
