// Silhouette (visibility/Silhouette.h): a closed convex solid in front of an emitter is
// cut as one cone, its silhouette's (or its part in front's, where the emitter's plane
// cuts it), instead of face by face. Checked on
// - a cube, whose silhouette from a point is known: four edges seen over a face, six over
//   a corner; from inside, none;
// - tessellated ellipsoids between two squares: at points in the umbra, the penumbra and
//   the open, the silhouette cut against the face-by-face cut and against the union of
//   the faces' shadows (ShadowUnion, code the silhouette shares nothing with), to
//   rounding. Three ellipsoids one above another make each cut after the first meet the
//   fragments the first left; points level with an ellipsoid take its silhouette too, and
//   points it lies wholly behind its faces (which leave nothing);
// - ellipsoids and a leaning box through the emitter's plane beside it;
// - a floating box (quads, merged planes) from points in its faces' planes;
// - the walk along the crease graph against the scan of every crease;
// - that the transport's pair integral reaches them.
#include "scene/Bvh.h"
#include "scene/ConvexSolids.h"
#include "scene/Scene.h"
#include "scene/SceneLibrary.h"
#include "transport/PairScratch.h"
#include "transport/Transport.h"
#include "visibility/ExactVisibility.h"
#include "visibility/Silhouette.h"
#include "UnitTestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace
{

using sr::Vec3;

void addQuad(sr::SceneInput& in, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  const std::int64_t first = static_cast<std::int64_t>(in.points.size());
  in.points.insert(in.points.end(), { a, b, c, d });
  in.polygons.push_back({ first, first + 1, first + 2, first + 3 });
}

// The unit cube [0, 1]^3, faces wound outward.
sr::SceneInput unitCube()
{
  sr::SceneInput in;
  addQuad(in, { 0, 0, 0 }, { 0, 1, 0 }, { 1, 1, 0 }, { 1, 0, 0 }); // z = 0, facing -z
  addQuad(in, { 0, 0, 1 }, { 1, 0, 1 }, { 1, 1, 1 }, { 0, 1, 1 }); // z = 1
  addQuad(in, { 0, 0, 0 }, { 1, 0, 0 }, { 1, 0, 1 }, { 0, 0, 1 }); // y = 0
  addQuad(in, { 0, 1, 0 }, { 0, 1, 1 }, { 1, 1, 1 }, { 1, 1, 0 }); // y = 1
  addQuad(in, { 0, 0, 0 }, { 0, 0, 1 }, { 0, 1, 1 }, { 0, 1, 0 }); // x = 0
  addQuad(in, { 1, 0, 0 }, { 1, 1, 0 }, { 1, 1, 1 }, { 1, 0, 1 }); // x = 1
  in.emission.assign(6, 0.0);
  in.reflectance.assign(6, 0.5);
  return in;
}

sr::ConvexSolids solidsOf(const sr::Scene& scene)
{
  sr::Bvh bvh;
  bvh.build(scene);
  return sr::findConvexSolids(scene, bvh);
}

// Every supporting plane keeps the cube's corners on or behind it, and the cube's centre
// strictly behind.
void expectSupporting(const Vec3* planes, int count, const Vec3& x)
{
  for (int k = 0; k < count; ++k)
  {
    for (int c = 0; c < 8; ++c)
    {
      const Vec3 corner{ double(c & 1), double((c >> 1) & 1), double((c >> 2) & 1) };
      EXPECT_LE(dot(planes[k], corner - x), 1e-12 * length(planes[k]) * length(corner - x));
    }
    EXPECT_LT(dot(planes[k], Vec3{ 0.5, 0.5, 0.5 } - x), 0);
  }
}

// An emitter square at z = 1 facing down over a receiver square at z = 0 facing up,
// both (0, 0) - (1, 1); the emitter is patch 0, the receiver patch 1.
sr::SceneInput squares()
{
  sr::SceneInput in;
  addQuad(in, { 0, 0, 1 }, { 0, 1, 1 }, { 1, 1, 1 }, { 1, 0, 1 });
  addQuad(in, { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 });
  return in;
}

// The squares with geodesic ellipsoids of `level` (each a centre and semi-axes) between
// them, every patch grey, none emitting.
sr::SceneInput ellipsoidsBetweenSquares(int level, const std::vector<std::pair<Vec3, Vec3>>& ellipsoids)
{
  sr::SceneInput in = squares();
  for (const auto& [centre, axes] : ellipsoids)
  {
    srtest::appendGeodesicSphere(in, level, centre, axes, false);
  }
  in.emission.assign(in.polygons.size(), 0.0);
  in.reflectance.assign(in.polygons.size(), 0.5);
  return in;
}

struct Cuts
{
  int points = 0, partial = 0, bySilhouette = 0, byFaces = 0, mostPlanes = 0;
};

// At each point (with its normal), the cut of emitter patch 0 by every patch but 0 and 1:
// the silhouette cut against the face-by-face cut and the union of the shadows.
Cuts compareCutsAt(const sr::Scene& scene, const sr::ConvexSolids& solids,
  const std::vector<std::pair<Vec3, Vec3>>& at)
{
  std::vector<int> triangles, sorted;
  for (int t = 0; t < static_cast<int>(scene.triangles().size()); ++t)
  {
    if (scene.triangles()[t].patch > 1)
    {
      triangles.push_back(t);
    }
  }
  sr::BlockerPolygons blockers;
  sr::gatherBlockerPolygons(scene, triangles, 0, sorted, blockers, &solids);
  const double offset = scene.selfHitOffset();
  sr::ClipWorkspace work;
  Cuts cuts;
  for (const auto& [x, normal] : at)
  {
    const double open = sr::pointToPatch(scene, 0, x, normal);
    const double silhouette =
      sr::visiblePointToPatch(scene, 0, x, normal, blockers, offset, work, sr::CutMethod::Fragments);
    for (std::size_t k = 0; k < work.silhouetteCount.size(); ++k)
    {
      (work.silhouetteCount[k] >= 3 ? cuts.bySilhouette : cuts.byFaces) += 1;
      cuts.mostPlanes = std::max(cuts.mostPlanes, work.silhouetteCount[k]);
    }
    const double faces =
      sr::visiblePointToPatch(scene, 0, x, normal, blockers, offset, work, sr::CutMethod::FaceByFace);
    const double shadows =
      sr::visiblePointToPatch(scene, 0, x, normal, blockers, offset, work, sr::CutMethod::ShadowUnion);
    EXPECT_NEAR(silhouette, faces, 1e-12 * open + 1e-15) << "at " << x.x << " " << x.y << " " << x.z;
    EXPECT_NEAR(silhouette, shadows, 1e-9 * open + 1e-15) << "at " << x.x << " " << x.y << " " << x.z;
    cuts.partial += silhouette > 1e-6 * open && silhouette < (1 - 1e-6) * open;
    ++cuts.points;
  }
  std::printf("%d points, %d partly shadowed; solids cut %d times by silhouette (of up to %d "
              "planes), %d by faces\n",
    cuts.points, cuts.partial, cuts.bySilhouette, cuts.mostPlanes, cuts.byFaces);
  return cuts;
}

// An n x n grid of points over (-0.2, -0.2) - (1.2, 1.2) at z = 0, facing up, and the
// points `level` (facing up too).
Cuts compareCuts(const sr::Scene& scene, const sr::ConvexSolids& solids, const std::vector<Vec3>& level,
  int n = 12)
{
  std::vector<std::pair<Vec3, Vec3>> at;
  for (int i = 0; i <= n; ++i)
  {
    for (int j = 0; j <= n; ++j)
    {
      at.push_back({ { -0.2 + 1.4 * i / n, -0.2 + 1.4 * j / n, 0 }, { 0, 0, 1 } });
    }
  }
  for (const Vec3& x : level)
  {
    at.push_back({ x, { 0, 0, 1 } });
  }
  return compareCutsAt(scene, solids, at);
}

// The unit cube scaled by `size` from `corner`, faces wound outward, appended to `in`
// (without its floor z = 0 where `floor` is false: a building); every patch grey.
void appendBox(sr::SceneInput& in, const Vec3& corner, const Vec3& size, bool floor)
{
  const sr::SceneInput cube = unitCube();
  const std::int64_t base = static_cast<std::int64_t>(in.points.size());
  for (const Vec3& p : cube.points)
  {
    in.points.push_back({ corner.x + size.x * p.x, corner.y + size.y * p.y, corner.z + size.z * p.z });
  }
  for (std::size_t f = floor ? 0 : 1; f < cube.polygons.size(); ++f)
  {
    std::vector<std::int64_t> polygon = cube.polygons[f];
    for (std::int64_t& v : polygon)
    {
      v += base;
    }
    in.polygons.push_back(polygon);
  }
  in.emission.assign(in.polygons.size(), 0.0);
  in.reflectance.assign(in.polygons.size(), 0.5);
}

} // namespace

TEST(Silhouette, ACubeSeenOverAFaceShowsFourEdgesAndOverACornerSix)
{
  const sr::Scene scene = srtest::buildScene(unitCube());
  const sr::ConvexSolids solids = solidsOf(scene);
  ASSERT_EQ(solids.size(), 1);
  const sr::ConvexSolid& cube = solids.solids[0];
  EXPECT_EQ(cube.creaseGraph.size(), 12u); // the quads' diagonals are no creases
  sr::SilhouetteScratch front;
  Vec3 planes[16];
  const Vec3 overFace{ 0.4, 0.7, 3 }, overCorner{ 2.5, -1.5, 3 }, inside{ 0.3, 0.6, 0.5 };
  const int face = sr::silhouettePlanes(cube, overFace, 1e-9, front, planes, 16);
  EXPECT_EQ(face, 4);
  expectSupporting(planes, face, overFace);
  const int corner = sr::silhouettePlanes(cube, overCorner, 1e-9, front, planes, 16);
  EXPECT_EQ(corner, 6);
  expectSupporting(planes, corner, overCorner);
  EXPECT_EQ(sr::silhouettePlanes(cube, inside, 1e-9, front, planes, 16), -1);
  EXPECT_EQ(sr::silhouettePlanes(cube, overCorner, 1e-9, front, planes, 5), -1) << "past the capacity";
}

TEST(Silhouette, ABuildingWithoutItsFloorHasNoCreases)
{
  // Its faces are cut one by one: seen over one face or two, as an urban canopy's
  // buildings mostly are, the silhouette's four to six planes cut no faster.
  sr::SceneInput in;
  appendBox(in, { 0, 0, 0 }, { 1, 1, 1 }, false);
  const sr::Scene scene = srtest::buildScene(in);
  const sr::ConvexSolids solids = solidsOf(scene);
  ASSERT_EQ(solids.size(), 1);
  EXPECT_GE(solids.solids[0].openPlane, 0);
  EXPECT_TRUE(solids.solids[0].creaseGraph.empty());
}

TEST(Silhouette, AnEllipsoidCutAsItsSilhouetteHidesWhatItsFacesHide)
{
  const sr::Scene scene =
    srtest::buildScene(ellipsoidsBetweenSquares(3, { { { 0.52, 0.48, 0.5 }, { 0.28, 0.22, 0.11 } } }));
  const sr::ConvexSolids solids = solidsOf(scene);
  ASSERT_EQ(solids.size(), 1);
  EXPECT_EQ(solids.solids[0].creaseGraph.size(), 1920u); // 1280 triangles, no two in a plane
  // Level with the ellipsoid's middle, beside it: the silhouette's cone reaches below the
  // point too, but a ray up to the emitter meets only the top half, as the faces do.
  const Cuts cuts = compareCuts(scene, solids, { { 0.05, 0.5, 0.5 }, { 0.9, 0.2, 0.45 } });
  EXPECT_GT(cuts.partial, cuts.points / 5);
  EXPECT_EQ(cuts.bySilhouette, cuts.points);
  // Above it (z 0.39 to 0.61), the ellipsoid lies wholly behind the points: no cone.
  const Cuts behind = compareCutsAt(scene, solids, { { { 0.5, 0.5, 0.7 }, { 0, 0, 1 } }, { { 0.2, 0.8, 0.65 }, { 0, 0, 1 } } });
  EXPECT_EQ(behind.byFaces, behind.points);
}

// Points below and beside the emitter's edge x = 1 (facing up, and tilted towards it),
// where a solid through the emitter's plane beside that edge stands between.
std::vector<std::pair<Vec3, Vec3>> besideTheEmittersEdge()
{
  std::vector<std::pair<Vec3, Vec3>> at;
  for (int i = 0; i <= 12; ++i)
  {
    for (int j = 0; j <= 8; ++j)
    {
      const double x = 1.0 + 1.8 * i / 12, y = -0.3 + 1.6 * j / 8;
      at.push_back({ { x, y, 0 }, { 0, 0, 1 } });
      at.push_back({ { x, y, 0.6 }, { -0.6, 0, 0.8 } });
    }
  }
  return at;
}

TEST(Silhouette, ASolidThroughTheEmittersPlaneIsCutAsItsPartInFront)
{
  // A ray from below to the emitter (z = 1) ends in its plane, so only a solid's part
  // below can stop it: the cut is that part's silhouette, the silhouette's creases that
  // reach below and the edges of the cut face (in z = 1) that border a face the point
  // sees from in front.
  // - An ellipsoid that reaches 0.07 above the plane beside the emitter shadows it.
  const sr::Scene low =
    srtest::buildScene(ellipsoidsBetweenSquares(3, { { { 1.3, 0.5, 0.97 }, { 0.22, 0.2, 0.1 } } }));
  const sr::ConvexSolids lowSolids = solidsOf(low);
  ASSERT_EQ(lowSolids.size(), 1);
  const Cuts cuts = compareCutsAt(low, lowSolids, besideTheEmittersEdge());
  EXPECT_GT(cuts.partial, cuts.points / 5);
  EXPECT_EQ(cuts.bySilhouette, cuts.points);
  // - One that dips 0.01 below the plane beside the emitter, and above it reaches back
  //   over the emitter's edge: the whole ellipsoid's cone would hide that edge behind its
  //   upper part (rays that pass the emitter and go on), the cut face's edges do not.
  const sr::Scene high =
    srtest::buildScene(ellipsoidsBetweenSquares(3, { { { 1.2, 0.5, 1.09 }, { 0.3, 0.2, 0.1 } } }));
  const sr::ConvexSolids highSolids = solidsOf(high);
  ASSERT_EQ(highSolids.size(), 1);
  const Cuts over = compareCutsAt(high, highSolids, besideTheEmittersEdge());
  EXPECT_EQ(over.bySilhouette, over.points);
  // - A leaning box (a solid of few planes: its creases are read, not walked), through
  //   the plane beside the emitter and over its edge above. Points in the planes of its
  //   sides y = 0.3 and y = 0.7 are cut face by face (the cut face's edges there would be
  //   unsure).
  sr::SceneInput in = squares();
  const Vec3 b[4] = { { 1.1, 0.3, 0.95 }, { 1.4, 0.3, 0.95 }, { 1.4, 0.7, 0.95 }, { 1.1, 0.7, 0.95 } };
  const Vec3 lean(-0.25, 0, 0.2);
  addQuad(in, b[0], b[3], b[2], b[1]);
  addQuad(in, b[0] + lean, b[1] + lean, b[2] + lean, b[3] + lean);
  addQuad(in, b[0], b[1], b[1] + lean, b[0] + lean);
  addQuad(in, b[2], b[3], b[3] + lean, b[2] + lean);
  addQuad(in, b[3], b[0], b[0] + lean, b[3] + lean);
  addQuad(in, b[1], b[2], b[2] + lean, b[1] + lean);
  in.emission.assign(in.polygons.size(), 0.0);
  in.reflectance.assign(in.polygons.size(), 0.5);
  const sr::Scene box = srtest::buildScene(in);
  const sr::ConvexSolids boxSolids = solidsOf(box);
  ASSERT_EQ(boxSolids.size(), 1);
  const Cuts boxCuts = compareCutsAt(box, boxSolids, besideTheEmittersEdge());
  EXPECT_GT(boxCuts.partial, boxCuts.points / 5);
  EXPECT_GE(boxCuts.bySilhouette, boxCuts.points * 3 / 4);
}

TEST(Silhouette, EllipsoidsOneAboveAnother)
{
  // Each cut after the first meets the fragments the planes before it left. (Where the
  // largest could outgrow the workspace, that solid would be cut face by face; the
  // fragments a silhouette leaves are slivers of a few corners, and none comes near.)
  const sr::Scene scene = srtest::buildScene(ellipsoidsBetweenSquares(3,
    { { { 0.45, 0.5, 0.2 }, { 0.25, 0.2, 0.07 } }, { { 0.58, 0.46, 0.5 }, { 0.22, 0.26, 0.07 } },
      { { 0.5, 0.55, 0.8 }, { 0.27, 0.23, 0.07 } } }));
  const sr::ConvexSolids solids = solidsOf(scene);
  ASSERT_EQ(solids.size(), 3);
  const Cuts cuts = compareCuts(scene, solids, {}, 6);
  EXPECT_GT(cuts.partial, cuts.points / 5);
  EXPECT_EQ(cuts.bySilhouette, 3 * cuts.points);
}

TEST(Silhouette, AFineEllipsoidsLongSilhouette)
{
  // 5,120 triangles: silhouettes of more planes than the workspace's fixed buffers hold
  // corners (MaxCorners), cut in buffers grown to fit.
  const sr::Scene scene =
    srtest::buildScene(ellipsoidsBetweenSquares(4, { { { 0.5, 0.5, 0.5 }, { 0.3, 0.27, 0.15 } } }));
  const sr::ConvexSolids solids = solidsOf(scene);
  ASSERT_EQ(solids.size(), 1);
  const Cuts cuts = compareCuts(scene, solids, {}, 4);
  EXPECT_GT(cuts.partial, cuts.points / 5);
  EXPECT_EQ(cuts.bySilhouette, cuts.points);
  EXPECT_GT(cuts.mostPlanes, sr::ClipWorkspace::MaxCorners);
}

TEST(Silhouette, AFloatingBoxSeenAlongItsFaces)
{
  // Quads: merged planes, blockers that are patch outlines, and silhouettes of four to six
  // planes, cut in the fixed buffers. Points in the planes of its faces x = 0.3 and
  // y = 0.35, and on the line of its edge there, see those faces end-on.
  sr::SceneInput in = squares();
  appendBox(in, { 0.3, 0.35, 0.4 }, { 0.3, 0.25, 0.2 }, true);
  const sr::Scene scene = srtest::buildScene(in);
  const sr::ConvexSolids solids = solidsOf(scene);
  ASSERT_EQ(solids.size(), 1);
  EXPECT_EQ(solids.solids[0].creaseGraph.size(), 12u);
  const Cuts cuts = compareCuts(scene, solids, {}, 20);
  std::vector<std::pair<Vec3, Vec3>> along;
  for (const double t : { -0.2, 0.1, 0.35, 0.5, 0.8 })
  {
    along.push_back({ { 0.3, t, 0 }, { 0, 0, 1 } });
    along.push_back({ { t, 0.35, 0 }, { 0, 0, 1 } });
  }
  along.push_back({ { 0.3, 0.35, 0 }, { 0, 0, 1 } });
  const Cuts end = compareCutsAt(scene, solids, along);
  EXPECT_GT(cuts.partial, cuts.points / 5);
  EXPECT_EQ(cuts.bySilhouette, cuts.points);
  EXPECT_LE(cuts.mostPlanes, 6);
  EXPECT_GT(end.partial, 0);
  EXPECT_EQ(end.bySilhouette, end.points);
}

TEST(Silhouette, TheTransportsPairIntegralReachesThem)
{
  // Through the pair's shaft, its blockers' gathering, the face drop and each element's
  // culled blockers to the point's cut: a lost solids pointer on the way would switch the
  // silhouettes off with every factor unchanged.
  sr::SceneInput in = ellipsoidsBetweenSquares(2, { { { 0.5, 0.5, 0.5 }, { 0.25, 0.2, 0.1 } } });
  in.emission[0] = 1;
  const sr::Scene scene = srtest::buildScene(in);
  const sr::RadiosityOptions options;
  const sr::Transport transport(scene, sr::transportOptions(options));
  sr::PairScratch scratch;
  sr::VisibilityStats stats;
  const sr::PairFactor f = transport.pairFormFactor(0, 1, transport.pairTolerance(), scratch, stats);
  EXPECT_GT(f.value, 0.05);
  EXPECT_GT(scratch.quadrature.clip.silhouetteCuts, 0) << "no point cut the ellipsoid as its silhouette";
}

// At `points`, the walk's planes against the scan's, bit for bit as sets (the walk's order
// is its own). Counts in `scratch`.
void expectTheWalkFindsTheScansPlanes(const sr::ConvexSolid& solid, const std::vector<Vec3>& points,
  sr::SilhouetteScratch& scratch, const sr::SolidClip* clip = nullptr)
{
  const double margin = 1e-9;
  std::vector<Vec3> walked(8192), scanned(8192);
  auto order = [](const Vec3& a, const Vec3& b) {
    return a.x != b.x ? a.x < b.x : (a.y != b.y ? a.y < b.y : a.z < b.z);
  };
  int differ = 0;
  for (const Vec3& x : points)
  {
    const int w = sr::walkSilhouettePlanes(solid, x, margin, scratch, walked.data(), 8192, clip);
    const int s = sr::scanSilhouettePlanes(solid, x, margin, scratch, scanned.data(), 8192, clip);
    bool same = w == s;
    if (same && w > 0)
    {
      std::sort(walked.begin(), walked.begin() + w, order);
      std::sort(scanned.begin(), scanned.begin() + s, order);
      same = std::equal(walked.begin(), walked.begin() + w, scanned.begin());
    }
    if (!same && ++differ <= 3)
    {
      ADD_FAILURE() << "at (" << x.x << ", " << x.y << ", " << x.z << ") the walk found " << w
                    << " planes, the scan " << s;
    }
  }
  EXPECT_EQ(differ, 0);
}

// Points on a grid of a cube `reach` around the solid's centre, outside, inside and on
// its faces' planes alike.
std::vector<Vec3> gridAround(const sr::ConvexSolid& solid, double reach, int n)
{
  std::vector<Vec3> points;
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int k = 0; k < n; ++k)
      {
        const Vec3 t(i, j, k);
        points.push_back(solid.centre + (t * (2.0 / (n - 1)) - Vec3(1, 1, 1)) * reach);
      }
    }
  }
  return points;
}

TEST(Silhouette, TheWalkAlongTheCreasesFindsWhatTheScanFinds)
{
  // A cube (vertices of three planes), a geodesic ellipsoid (every triangle its own
  // plane, vertices of five and six) and a latitude-longitude sphere (planar quads, fans
  // of triangles at the poles): from points all around, the walk's silhouette is the scan's.
  sr::SilhouetteScratch scratch;
  const sr::Scene cube = srtest::buildScene(unitCube());
  const sr::ConvexSolids cubeSolids = solidsOf(cube);
  ASSERT_EQ(cubeSolids.size(), 1);
  expectTheWalkFindsTheScansPlanes(cubeSolids.solids[0], gridAround(cubeSolids.solids[0], 2.5, 11), scratch);
  // The grid's step is 0.5: many points lie in the cube's faces' planes, where the walk
  // reads a plane within the margin and hands over to the scan.
  EXPECT_GT(scratch.scans, 1331 + 100);

  const sr::Scene ellipsoid =
    srtest::buildScene(ellipsoidsBetweenSquares(3, { { { 0.52, 0.48, 0.5 }, { 0.28, 0.22, 0.11 } } }));
  const sr::ConvexSolids ellipsoidSolids = solidsOf(ellipsoid);
  ASSERT_EQ(ellipsoidSolids.size(), 1);
  scratch.walks = 0;
  expectTheWalkFindsTheScansPlanes(ellipsoidSolids.solids[0], gridAround(ellipsoidSolids.solids[0], 0.9, 13), scratch);
  EXPECT_GT(scratch.walks, 1500) << "the walk handed most points to the scan";

  const sr::Scene room = srtest::buildScene(sr::sphereRoom(12));
  const sr::ConvexSolids spheres = solidsOf(room);
  ASSERT_EQ(spheres.size(), 4);
  EXPECT_EQ(spheres.solids[0].normals.size(), 288u);
  scratch.walks = 0;
  expectTheWalkFindsTheScansPlanes(spheres.solids[0], gridAround(spheres.solids[0], 1.7, 13), scratch);
  EXPECT_GT(scratch.walks, 1500);
  // Cut by a plane through the sphere, a third of its radius off its centre: the points
  // in front of it.
  const sr::ConvexSolid& sphere = spheres.solids[0];
  sr::SolidClip clip;
  const Vec3 up(0.28, 0.96, 0);
  sr::clipSolid(sphere, up, dot(up, sphere.centre) + 0.2, 1e-9, clip);
  ASSERT_TRUE(clip.usable);
  EXPECT_GT(clip.crossing.size(), 10u);
  std::vector<Vec3> inFront;
  for (const Vec3& x : gridAround(sphere, 1.7, 13))
  {
    if (dot(up, x) > clip.offset + 1e-3)
    {
      inFront.push_back(x);
    }
  }
  scratch.walks = scratch.clipped = 0;
  expectTheWalkFindsTheScansPlanes(sphere, inFront, scratch, &clip);
  EXPECT_GT(scratch.walks, 300);
  EXPECT_GT(scratch.clipped, 600);
}

TEST(Silhouette, EveryCreaseTurnsToAnotherOfItsPlaneAtEachEnd)
{
  // The turns the walk follows: crease k's turn[s][e] shares plane[s] and vertex[e] with
  // it, and a turn's turn back about the same vertex across the same plane is k.
  const sr::Scene scene = srtest::buildScene(sr::sphereRoom(6));
  const sr::ConvexSolids solids = solidsOf(scene);
  ASSERT_EQ(solids.size(), 4);
  const sr::CreaseGraph& g = solids.solids[0].creaseGraph;
  ASSERT_FALSE(g.empty());
  for (std::size_t k = 0; k < g.size(); ++k)
  {
    const sr::CreaseGraph::Crease& c = g.creases[k];
    for (int s = 0; s < 2; ++s)
    {
      for (int e = 0; e < 2; ++e)
      {
        const sr::CreaseGraph::Crease& t = g.creases[std::size_t(c.turn[s][e])];
        EXPECT_TRUE(t.plane[0] == c.plane[s] || t.plane[1] == c.plane[s]);
        EXPECT_TRUE(t.vertex[0] == c.vertex[e] || t.vertex[1] == c.vertex[e]);
        const int ts = t.plane[0] == c.plane[s] ? 0 : 1, te = t.vertex[0] == c.vertex[e] ? 0 : 1;
        EXPECT_EQ(t.turn[ts][te], int(k));
      }
    }
  }
}

// A scan inside a region (a quadrature element's triangle: its points' planes read
// against the corners once) returns the plain scan's planes bit for bit, in their order:
// triangles near and far, small and large, straddling the sphere's planes, touching a
// plane with a corner, clipped by a plane through the sphere or not.
TEST(Silhouette, AScanInsideARegionFindsThePlainScansPlanes)
{
  const sr::Scene room = srtest::buildScene(sr::sphereRoom(12));
  const sr::ConvexSolids spheres = solidsOf(room);
  ASSERT_EQ(spheres.size(), 4);
  const sr::ConvexSolid& sphere = spheres.solids[0];
  ASSERT_GE(sphere.normals.size(), 48u) << "few planes are scanned plainly";
  sr::SolidClip clip;
  const Vec3 up(0.28, 0.96, 0);
  sr::clipSolid(sphere, up, dot(up, sphere.centre) + 0.2, 1e-9, clip);
  ASSERT_TRUE(clip.usable);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(-1, 1);
  const double radius = sphere.radius;
  sr::SilhouetteScratch plain, inRegion;
  std::vector<Vec3> a(4096), b(4096);
  int regions = 0, compared = 0, silhouettes = 0;
  for (int t = 0; t < 400; ++t)
  {
    // A triangle about a point 1.2 to 4 radii from the centre, 0.01 to 2 radii across.
    const Vec3 dir = normalize(Vec3{ unit(rng), unit(rng), unit(rng) });
    const Vec3 at = sphere.centre + dir * (radius * (1.2 + 1.4 * (1 + unit(rng))));
    const double size = radius * std::pow(10.0, -2 + 1.15 * (1 + unit(rng)));
    Vec3 c[3];
    for (Vec3& p : c)
    {
      p = at + Vec3{ unit(rng), unit(rng), unit(rng) } * size;
    }
    if (t % 10 == 0)
    {
      // A corner on one of the sphere's planes, outside it.
      const std::size_t k = std::size_t(t) % sphere.normals.size();
      c[0] = c[0] - sphere.normals[k] * (dot(sphere.normals[k], c[0]) - sphere.offsets[k]);
    }
    const sr::SolidClip* by = t % 2 ? &clip : nullptr;
    sr::enterRegion(inRegion, c[0], c[1], c[2]);
    ++regions;
    for (int q = 0; q < 12; ++q)
    {
      double w[3] = { 1 + unit(rng), 1 + unit(rng), 1 + unit(rng) };
      const double sum = w[0] + w[1] + w[2];
      const Vec3 x = c[0] * (w[0] / sum) + c[1] * (w[1] / sum) + c[2] * (w[2] / sum);
      if (by && !(dot(up, x) > clip.offset + 1e-3))
      {
        continue;
      }
      const int n = sr::scanSilhouettePlanes(sphere, x, 1e-9, plain, a.data(), 4096, by);
      const int m = sr::scanSilhouettePlanes(sphere, x, 1e-9, inRegion, b.data(), 4096, by);
      ++compared;
      ASSERT_EQ(n, m) << "triangle " << t << ", point " << q;
      silhouettes += n > 0 ? 1 : 0;
      for (int k = 0; k < n; ++k)
      {
        ASSERT_EQ(a[k].x, b[k].x);
        ASSERT_EQ(a[k].y, b[k].y);
        ASSERT_EQ(a[k].z, b[k].z);
      }
    }
    sr::leaveRegion(inRegion);
  }
  EXPECT_EQ(regions, 400);
  EXPECT_GT(compared, 3000);
  EXPECT_GT(silhouettes, compared * 9 / 10);
}
