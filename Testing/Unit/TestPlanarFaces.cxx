// PlanarFaces: which coplanar patches merge into one blocker polygon, and the claim that
// lets the exact visibility cut a whole face for any of its patches: the parts of a face
// outside the pair's shaft hide nothing.
#include "scene/Bvh.h"
#include "scene/PlanarFaces.h"
#include "scene/SceneLibrary.h"
#include "shaft/CandidateList.h"
#include "shaft/Shaft.h"
#include "UnitTestSupport.h"
#include "visibility/ExactVisibility.h"

#include <random>

namespace
{

// An n x m grid of unit squares in the plane z = 0, facing +z, sharing their points.
sr::SceneInput grid(int n, int m, const std::vector<std::pair<int, int>>& holes = {})
{
  sr::SceneInput in;
  for (int j = 0; j <= m; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      in.points.push_back({ double(i), double(j), 0 });
    }
  }
  for (int j = 0; j < m; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      if (std::find(holes.begin(), holes.end(), std::make_pair(i, j)) != holes.end())
      {
        continue;
      }
      const std::int64_t a = j * (n + 1) + i;
      in.polygons.push_back({ a, a + 1, a + n + 2, a + n + 1 });
    }
  }
  in.emission.assign(in.polygons.size(), 0.0);
  in.reflectance.assign(in.polygons.size(), 0.5);
  return in;
}

double polygonArea(const sr::Vec3* corners, int count)
{
  sr::Vec3 sum;
  for (int k = 1; k + 1 < count; ++k)
  {
    sum += cross(corners[k] - corners[0], corners[k + 1] - corners[0]);
  }
  return 0.5 * length(sum);
}

} // namespace

TEST(PlanarFaces, AGridBecomesOneQuad)
{
  const sr::Scene scene = srtest::buildScene(grid(5, 3));
  const sr::PlanarFaces& faces = scene.planarFaces();
  ASSERT_EQ(faces.size(), 1);
  int count = 0;
  const sr::Vec3* corners = faces.outline(0, count);
  EXPECT_EQ(count, 4); // the grid's inner points on its edges are dropped
  EXPECT_DOUBLE_EQ(polygonArea(corners, count), 15.0);
  for (int p = 0; p < 15; ++p)
  {
    EXPECT_EQ(faces.faceOfPatch[p], 0);
  }
}

// An STL file (or pieces redistributed without global ids) repeats every point: the
// neighbours are found by position, and the same face comes out.
TEST(PlanarFaces, RepeatedPointsMergeTheSame)
{
  sr::SceneInput shared = grid(4, 3), soup = shared;
  soup.points.clear();
  for (std::vector<std::int64_t>& polygon : soup.polygons)
  {
    for (std::int64_t& id : polygon)
    {
      soup.points.push_back(shared.points[id]);
      id = static_cast<std::int64_t>(soup.points.size()) - 1;
    }
  }
  const sr::Scene a = srtest::buildScene(shared), b = srtest::buildScene(soup);
  ASSERT_EQ(b.planarFaces().size(), 1);
  EXPECT_EQ(a.planarFaces().corners, b.planarFaces().corners);
  EXPECT_EQ(a.planarFaces().faceOfPatch, b.planarFaces().faceOfPatch);
}

TEST(PlanarFaces, WhatDoesNotTileAConvexPolygonStaysApart)
{
  // An L (a 2 x 2 grid less one square): its hull is larger than its area.
  EXPECT_EQ(srtest::buildScene(grid(2, 2, { { 1, 1 } })).planarFaces().size(), 0);
  // A 3 x 3 grid with its middle missing: the hull is right, the area is not.
  EXPECT_EQ(srtest::buildScene(grid(3, 3, { { 1, 1 } })).planarFaces().size(), 0);
  // Two squares touching at one corner.
  EXPECT_EQ(srtest::buildScene(grid(2, 2, { { 1, 0 }, { 0, 1 } })).planarFaces().size(), 0);

  // Back to back: the same squares facing both ways are two faces, not one of twice
  // the area.
  sr::SceneInput in = grid(2, 1);
  for (std::size_t c = 0, cells = in.polygons.size(); c < cells; ++c)
  {
    std::vector<std::int64_t> back(in.polygons[c].rbegin(), in.polygons[c].rend());
    in.polygons.push_back(back);
    in.emission.push_back(0);
    in.reflectance.push_back(0.5);
  }
  const sr::Scene twoSided = srtest::buildScene(in);
  ASSERT_EQ(twoSided.planarFaces().size(), 2);
  EXPECT_NE(twoSided.planarFaces().faceOfPatch[0], twoSided.planarFaces().faceOfPatch[2]);

  // A fold: the second square tilted by 1e-3 out of the first's plane.
  sr::SceneInput folded = grid(2, 1);
  folded.points[2].z = folded.points[5].z = 1e-3;
  EXPECT_EQ(srtest::buildScene(folded).planarFaces().size(), 0);
}

TEST(PlanarFaces, TheCornellBoxFacesAreItsSidesAndTheyTileExactly)
{
  const sr::Scene scene = srtest::buildScene(sr::cornellBox(8));
  const sr::PlanarFaces& faces = scene.planarFaces();
  std::vector<double> tiled(faces.size(), 0.0);
  std::vector<int> patches(faces.size(), 0);
  for (std::size_t p = 0; p < scene.patches().size(); ++p)
  {
    if (faces.faceOfPatch[p] >= 0)
    {
      tiled[faces.faceOfPatch[p]] += scene.patches()[p].area;
      ++patches[faces.faceOfPatch[p]];
    }
  }
  // Four walls of 8 x 8 (the fifth, the red one, is warped: its tiles have no outline),
  // the light's 3 x 3, and five sides of each block, 3 x 3 and 5 x 5.
  ASSERT_EQ(faces.size(), 15);
  int of64 = 0, of9 = 0, of25 = 0;
  for (int f = 0; f < faces.size(); ++f)
  {
    int count = 0;
    const sr::Vec3* corners = faces.outline(f, count);
    EXPECT_EQ(count, 4);
    EXPECT_NEAR(polygonArea(corners, count), tiled[f], 1e-9 * tiled[f]);
    of64 += patches[f] == 64;
    of9 += patches[f] == 9;
    of25 += patches[f] == 25;
  }
  EXPECT_EQ(of64, 4);
  EXPECT_EQ(of9, 6);
  EXPECT_EQ(of25, 5);
}

// The exact visible factor with whole faces for the shaft's candidates equals the one
// with every triangle of the scene as a blocker of its own, on the Cornell box's
// occluded pairs, at random points: the parts of a face outside the shaft hide nothing.
TEST(PlanarFaces, WholeFacesHideWhatTheirTrianglesHide)
{
  const sr::Scene scene = srtest::buildScene(sr::cornellBox(8));
  ASSERT_GT(scene.planarFaces().size(), 10);
  sr::Bvh bvh;
  bvh.build(scene);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0, 1);
  const double offset = scene.selfHitOffset();
  sr::ClipWorkspace work;
  int compared = 0, merged = 0;
  double worst = 0;
  while (compared < 400)
  {
    const auto [e, r] = srtest::randomFacingPair(scene, rng);
    const sr::Patch &pe = scene.patches()[e], &pr = scene.patches()[r];
    const sr::Shaft shaft = sr::formPatchShaft(pe, pr, offset);
    sr::CandidateList list;
    sr::buildCandidateList(shaft, bvh, scene, e, r, list);
    const std::set<int> reachable = srtest::candidateTriangles(bvh, list);
    const std::vector<int> triangles(reachable.begin(), reachable.end());
    if (triangles.empty())
    {
      continue;
    }
    sr::BlockerPolygons gathered;
    std::vector<int> sorted;
    sr::gatherBlockerPolygons(scene, triangles, e, sorted, gathered);
    const sr::BlockerPolygons everything = srtest::everyTriangleBut(scene, e, r);
    merged += gathered.size() < static_cast<int>(triangles.size());
    const int t = pr.firstTriangle;
    double u = unit(rng), v = unit(rng);
    if (u + v > 1)
    {
      u = 1 - u;
      v = 1 - v;
    }
    const sr::Vec3 x = scene.vertex(t, 0) * (1 - u - v) + scene.vertex(t, 1) * u + scene.vertex(t, 2) * v;
    const double a = sr::visiblePointToPatch(scene, e, x, pr.normal, gathered, offset, work);
    const double b = sr::visiblePointToPatch(scene, e, x, pr.normal, everything, offset, work);
    worst = std::max(worst, std::fabs(a - b) / std::max(sr::pointToPatch(scene, e, x, pr.normal), 1e-300));
    ++compared;
  }
  EXPECT_GT(merged, 100); // the faces did stand in for patches
  EXPECT_LT(worst, 1e-9);
}
