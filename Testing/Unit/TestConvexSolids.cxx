// ConvexSolids: which sets of patches bound a convex solid (a building without its floor,
// a box, a tessellated sphere), and the corner test that proves every segment between two
// boxes passes through one, against segments traced through the solid's own triangles.
#include "base/RayTriangle.h"
#include "scene/Bvh.h"
#include "scene/ConvexSolids.h"
#include "scene/Scene.h"
#include "scene/SceneLibrary.h"
#include "shaft/CandidateList.h"
#include "shaft/Shaft.h"
#include "solve/ClusterShaftProof.h"
#include "transport/PairScratch.h"
#include "transport/Transport.h"
#include "transport/TransportProbe.h"
#include "visibility/ExactVisibility.h"
#include "UnitTestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <vector>

namespace
{

using sr::Box;
using sr::Vec3;

const double Dark[1] = { 0 }, Grey[1] = { 0.5 };

sr::ConvexSolids solidsOf(const sr::Scene& scene)
{
  sr::Bvh bvh;
  bvh.build(scene);
  return sr::findConvexSolids(scene, bvh);
}

void addQuad(sr::SceneInput& in, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  const std::int64_t first = static_cast<std::int64_t>(in.points.size());
  in.points.insert(in.points.end(), { a, b, c, d });
  in.polygons.push_back({ first, first + 1, first + 2, first + 3 });
  in.emission.push_back(0);
  in.reflectance.push_back(0.5);
}

// A building of side 2 and height 3 on (1, 1) - (3, 3), walls and roof wound outward (or
// `inward`: the same blocker, no solid), no floor, on a ground of unit quads over
// (0, 0) - (5, 4) with its footprint left out.
sr::SceneInput buildingOnGround(bool inward = false)
{
  sr::SceneInput in;
  for (int y = 0; y < 4; ++y)
  {
    for (int x = 0; x < 5; ++x)
    {
      if (x >= 1 && x < 3 && y >= 1 && y < 3)
      {
        continue;
      }
      addQuad(in, { double(x), double(y), 0 }, { x + 1.0, double(y), 0 }, { x + 1.0, y + 1.0, 0 },
        { double(x), y + 1.0, 0 });
    }
  }
  const double a = 1, b = 3, h = 3;
  const Vec3 faces[5][4] = {
    { { a, a, 0 }, { b, a, 0 }, { b, a, h }, { a, a, h } }, // y = 1, facing -y
    { { b, a, 0 }, { b, b, 0 }, { b, b, h }, { b, a, h } }, // x = 3, facing +x
    { { b, b, 0 }, { a, b, 0 }, { a, b, h }, { b, b, h } }, // y = 3, facing +y
    { { a, b, 0 }, { a, a, 0 }, { a, a, h }, { a, b, h } }, // x = 1, facing -x
    { { a, a, h }, { b, a, h }, { b, b, h }, { a, b, h } }, // roof
  };
  for (const auto& f : faces)
  {
    if (inward)
    {
      addQuad(in, f[3], f[2], f[1], f[0]);
    }
    else
    {
      addQuad(in, f[0], f[1], f[2], f[3]);
    }
  }
  return in;
}

sr::SceneInput withBox(const Vec3& lo, const Vec3& hi)
{
  sr::SceneInput in;
  sr::appendBox(in, lo, hi, Dark, Grey);
  return in;
}

sr::SceneInput without(sr::SceneInput in, std::size_t polygon)
{
  in.polygons.erase(in.polygons.begin() + polygon);
  in.emission.erase(in.emission.begin() + polygon);
  in.reflectance.erase(in.reflectance.begin() + polygon);
  return in;
}

// Whether the segment p q crosses a triangle of `patches` strictly between its ends.
bool hitsPatches(const sr::Scene& scene, const std::vector<int>& patches, const Vec3& p, const Vec3& q)
{
  const sr::WatertightRay ray(p, q - p);
  for (const int id : patches)
  {
    const sr::Patch& patch = scene.patches()[id];
    for (int t = patch.firstTriangle; t < patch.firstTriangle + patch.triangleCount; ++t)
    {
      double at = 0;
      if (sr::intersectWatertight(ray, scene.vertex(t, 0), scene.vertex(t, 1), scene.vertex(t, 2),
            1e-12, 1 - 1e-12, at))
      {
        return true;
      }
    }
  }
  return false;
}

Vec3 pointIn(const Box& b, std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(0, 1);
  const Vec3 d = b.diagonal();
  return b.lo + Vec3{ d.x * u(rng), d.y * u(rng), d.z * u(rng) };
}

} // namespace

// The building's five faces are one solid: their five planes and the floor's, the box of
// the building. The ground, flat, is none, and no ground quad belongs to the solid.
TEST(ConvexSolids, ABuildingWithoutItsFloorIsOneSolid)
{
  const sr::Scene scene = srtest::buildScene(buildingOnGround());
  const sr::ConvexSolids s = solidsOf(scene);
  ASSERT_EQ(s.size(), 1);
  EXPECT_EQ(s.solids[0].normals.size(), 6u);
  EXPECT_EQ(s.solids[0].patches.size(), 5u);
  EXPECT_EQ(s.solids[0].box.lo.x, 1);
  EXPECT_EQ(s.solids[0].box.hi.z, 3);
  for (std::size_t p = 0; p < scene.patches().size(); ++p)
  {
    EXPECT_EQ(s.solidOfPatch[p] == 0, scene.patches()[p].box.hi.z > 0) << "patch " << p;
  }
  // The inscribed ball about the vertices' mean (2, 2, 1.5) reaches the walls.
  EXPECT_NEAR(s.solids[0].radius, 1.0, 1e-12);
  // The missing floor's plane, facing away from the solid: z = 0, normal -z.
  const int open = s.solids[0].openPlane;
  ASSERT_GE(open, 0);
  EXPECT_EQ(s.solids[0].normals[open].z, -1);
  EXPECT_EQ(s.solids[0].offsets[open], 0);
  EXPECT_EQ(solidsOf(srtest::buildScene(withBox({ 0, 0, 0 }, { 1, 1, 1 }))).solids[0].openPlane, -1);
}

// What may see a building's faces from behind without their being needed: a patch
// outside the building and not below its missing floor.
TEST(ConvexSolids, OutsideAndOnTheFloorSide)
{
  const sr::Scene scene = srtest::buildScene(buildingOnGround());
  const sr::ConvexSolids solids = solidsOf(scene);
  ASSERT_EQ(solids.size(), 1);
  const sr::ConvexSolid& solid = solids.solids[0];
  auto test = [&](std::vector<Vec3> corners) {
    return sr::outsideAndOnTheFloorSide(solid, corners.data(), int(corners.size()), 1e-9);
  };
  EXPECT_TRUE(test({ { 4, 0, 0 }, { 5, 0, 0 }, { 5, 1, 0 }, { 4, 1, 0 } })) << "a ground quad away from it";
  EXPECT_TRUE(test({ { 0, 0, 5 }, { 5, 0, 5 }, { 5, 4, 5 } })) << "a sky above it";
  EXPECT_FALSE(test({ { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 } })) << "a ground quad touching its corner";
  EXPECT_FALSE(test({ { 1, 1, 3 }, { 3, 1, 3 }, { 3, 3, 3 } })) << "its own roof";
  EXPECT_FALSE(test({ { 1.2, 1.2, 1 }, { 1.8, 1.2, 1 }, { 1.8, 1.8, 1 } })) << "inside it";
  EXPECT_FALSE(test({ { 1.2, 1.2, -1 }, { 1.8, 1.2, -1 }, { 1.8, 1.8, -1 } })) << "under its floor";
  EXPECT_FALSE(test({ { 4, 0, -1 }, { 5, 0, -1 }, { 5, 1, -1 } })) << "below the floor's plane, beside it";
  EXPECT_FALSE(test({ { 4, 0, -1 }, { 5, 0, 1 }, { 5, 1, 1 } })) << "across the floor's plane";
}

// The exact cut leaves out the faces of a building (a convex solid open at its floor)
// that the whole integrated side sees from behind: against the same building wound
// inward (no solid, every face kept), the factors of ground quads to a sky and a wall
// across the street, and of the sky to that wall, agree to rounding. A patch under the
// building's floor, which sees every face from behind through the ground's hole, keeps
// them all: with its faces left out, light would come up through the building.
TEST(ConvexSolids, TheCutLeavesOutABuildingsFacesSeenFromBehind)
{
  auto scene = [](bool inward) {
    sr::SceneInput in = buildingOnGround(inward);
    addQuad(in, { -1, -1, 6 }, { -1, 5, 6 }, { 6, 5, 6 }, { 6, -1, 6 });       // sky, facing down
    addQuad(in, { 5.5, -1, 0 }, { 5.5, 5, 0 }, { 5.5, 5, 4 }, { 5.5, -1, 4 }); // wall, facing -x
    addQuad(in, { 1.2, 1.2, -0.5 }, { 1.8, 1.2, -0.5 }, { 1.8, 1.8, -0.5 }, { 1.2, 1.8, -0.5 }); // under it
    in.emission.assign(in.polygons.size(), 1.0);
    return srtest::buildScene(in);
  };
  const sr::Scene solid = scene(false), hollow = scene(true);
  ASSERT_EQ(solidsOf(solid).size(), 1);
  ASSERT_EQ(solidsOf(hollow).size(), 0);
  const int n = static_cast<int>(solid.patches().size());
  const int sky = n - 3, wall = n - 2, under = n - 1;
  const sr::Transport a(solid, sr::transportOptions(sr::RadiosityOptions{}));
  const sr::Transport b(hollow, sr::transportOptions(sr::RadiosityOptions{}));
  sr::PairScratch scratch;
  sr::VisibilityStats stats;
  auto factors = [&](int emitter, int receiver) {
    return std::make_pair(a.pairFormFactor(emitter, receiver, a.pairTolerance(), scratch, stats),
      b.pairFormFactor(emitter, receiver, b.pairTolerance(), scratch, stats));
  };
  int shadowed = 0;
  for (int g = 0; g < 16; ++g) // the ground quads
  {
    for (const int target : { sky, wall })
    {
      const auto [f, h] = factors(target, g);
      EXPECT_NEAR(f.value, h.value, 1e-12 * std::max(h.value, 1e-3)) << "ground " << g << " to " << target;
      const double open = sr::pointToPatch(solid, target, solid.patches()[g].centroid, solid.patches()[g].normal);
      shadowed += h.value < 0.99 * open ? 1 : 0;
    }
  }
  EXPECT_GT(shadowed, 4) << "the building must shadow some of the ground";
  const auto [fw, hw] = factors(wall, sky);
  EXPECT_NEAR(fw.value, hw.value, 1e-12 * hw.value);
  // The cut takes fewer polygons with the solid: its faces seen from behind are out.
  const sr::TransportProbe probeA(a), probeB(b);
  int fewer = 0;
  for (int g = 0; g < 16; ++g)
  {
    fewer += probeA.cutPolygons(sky, g) < probeB.cutPolygons(sky, g) ? 1 : 0;
  }
  EXPECT_GT(fewer, 0) << "no pair's cut left a face out";
  std::cout << "  " << fewer << " of 16 ground quads' cuts to the sky left faces out\n";
  EXPECT_EQ(probeA.cutPolygons(sky, under), probeB.cutPolygons(sky, under));
  const auto [fu, hu] = factors(sky, under);
  EXPECT_NEAR(fu.value, hu.value, 1e-12) << "light came up through the building";
  EXPECT_LT(hu.value, 1e-12) << "the roof hides the sky from under the floor";
}

// Each of the canopy's buildings, and the four spheres of the sphere room (many planes,
// tested through their inscribed balls, of a radius just under the spheres' 0.6).
TEST(ConvexSolids, CanopyBuildingsAndTessellatedSpheres)
{
  const sr::Scene canopy = srtest::buildScene(sr::urbanCanopy(500));
  const sr::ConvexSolids c = solidsOf(canopy);
  EXPECT_EQ(c.size(), 9); // 3 x 3 plots, a building each
  for (const sr::ConvexSolid& solid : c.solids)
  {
    EXPECT_EQ(solid.normals.size(), 6u);
  }
  const sr::Scene room = srtest::buildScene(sr::sphereRoom(6));
  const sr::ConvexSolids s = solidsOf(room);
  ASSERT_EQ(s.size(), 4);
  for (const sr::ConvexSolid& solid : s.solids)
  {
    EXPECT_GT(int(solid.normals.size()), sr::PlaneTestLimit);
    EXPECT_GT(solid.radius, 0.5);
    EXPECT_LT(solid.radius, 0.6);
  }
}

TEST(ConvexSolids, WhatIsNotConvexWholeAndAloneIsNoSolid)
{
  // A closed box is one; wound inward (a room seen from inside) it is none.
  EXPECT_EQ(solidsOf(srtest::buildScene(withBox({ 0, 0, 0 }, { 1, 1, 1 }))).size(), 1);
  sr::SceneInput inward = withBox({ 0, 0, 0 }, { 1, 1, 1 });
  for (std::vector<std::int64_t>& p : inward.polygons)
  {
    std::reverse(p.begin(), p.end());
  }
  EXPECT_EQ(solidsOf(srtest::buildScene(inward)).size(), 0);
  // One face missing is a floor; two are not (their open edges lie in two planes).
  EXPECT_EQ(solidsOf(srtest::buildScene(without(withBox({ 0, 0, 0 }, { 1, 1, 1 }), 0))).size(), 1);
  EXPECT_EQ(solidsOf(srtest::buildScene(without(without(withBox({ 0, 0, 0 }, { 1, 1, 1 }), 0), 0))).size(), 0);
  // An L-shaped prism: its re-entrant edge is concave.
  sr::SceneInput ell;
  const Vec3 outline[6] = { { 0, 0, 0 }, { 2, 0, 0 }, { 2, 1, 0 }, { 1, 1, 0 }, { 1, 2, 0 }, { 0, 2, 0 } };
  const Vec3 up{ 0, 0, 1 };
  for (int k = 0; k < 6; ++k)
  {
    const Vec3 &a = outline[k], &b = outline[(k + 1) % 6];
    addQuad(ell, a, b, b + up, a + up);
  }
  std::int64_t base = static_cast<std::int64_t>(ell.points.size());
  for (int k = 0; k < 6; ++k)
  {
    ell.points.push_back(outline[k]);
  }
  ell.polygons.push_back({ base + 5, base + 4, base + 3, base + 2, base + 1, base });
  base = static_cast<std::int64_t>(ell.points.size());
  for (int k = 0; k < 6; ++k)
  {
    ell.points.push_back(outline[k] + up);
  }
  ell.polygons.push_back({ base, base + 1, base + 2, base + 3, base + 4, base + 5 });
  ell.emission.resize(ell.polygons.size(), 0);
  ell.reflectance.resize(ell.polygons.size(), 0.5);
  EXPECT_EQ(solidsOf(srtest::buildScene(ell)).size(), 0);
  // Something inside a box, or lying on one of its faces, makes it none.
  sr::SceneInput holding = withBox({ 0, 0, 0 }, { 1, 1, 1 });
  addQuad(holding, { 0.4, 0.4, 0.5 }, { 0.6, 0.4, 0.5 }, { 0.6, 0.6, 0.5 }, { 0.4, 0.6, 0.5 });
  EXPECT_EQ(solidsOf(srtest::buildScene(holding)).size(), 0);
  sr::SceneInput poster = withBox({ 0, 0, 0 }, { 1, 1, 1 });
  addQuad(poster, { 0.2, 0.2, 1 }, { 0.8, 0.2, 1 }, { 0.8, 0.8, 1 }, { 0.2, 0.8, 1 });
  EXPECT_EQ(solidsOf(srtest::buildScene(poster)).size(), 0);
  // A quad touching it along part of an edge, outside, leaves it one. (Sharing the edge
  // whole, a third triangle along the box's edge, it would not: the box's edge would no
  // longer be one of two triangles.)
  sr::SceneInput beside = withBox({ 0, 0, 0 }, { 1, 1, 1 });
  addQuad(beside, { 1, 0.25, 0 }, { 2, 0.25, 0 }, { 2, 0.75, 0 }, { 1, 0.75, 0 });
  EXPECT_EQ(solidsOf(srtest::buildScene(beside)).size(), 1);
}

// Random pairs of boxes about a solid, some overlapping it. Where the corner test says
// every segment meets the solid, every random segment between points of the boxes
// outside the solid crosses one of its faces (traced through its own triangles), but
// for segments in the floor's plane (two ground points: no light moves along it).
// Returns how often the test said closed and how often not.
void traceCornerTest(const sr::Scene& scene, const sr::ConvexSolid& solid, const Vec3& centre,
  double half, double largestSide, double floor, unsigned seed, int& proven, int& refused)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(-half, half), side(0, largestSide), u(0, 1);
  proven = refused = 0;
  for (int k = 0; k < 4000; ++k)
  {
    Box a, b;
    for (Box* box : { &a, &b })
    {
      const bool ground = u(rng) < 0.3;
      const Vec3 at{ centre.x + x(rng), centre.y + x(rng), ground ? floor : std::max(floor, centre.z + x(rng)) };
      *box = Box(at, at + Vec3{ side(rng), side(rng), ground ? 0.0 : side(rng) });
    }
    if (!sr::meetsEverySegmentBetween(solid, a, b, scene.selfHitOffset()))
    {
      ++refused;
      continue;
    }
    ++proven;
    for (int q = 0; q < 200; ++q)
    {
      const Vec3 p = pointIn(a, rng), r = pointIn(b, rng);
      const Box& s = solid.box;
      auto inside = [&](const Vec3& v) {
        return v.x > s.lo.x && v.x < s.hi.x && v.y > s.lo.y && v.y < s.hi.y && v.z > s.lo.z && v.z < s.hi.z;
      };
      if (inside(p) || inside(r) || (p.z == floor && r.z == floor))
      {
        continue;
      }
      ASSERT_TRUE(hitsPatches(scene, solid.patches, p, r))
        << "boxes " << k << ": a segment from (" << p.x << ", " << p.y << ", " << p.z << ") to ("
        << r.x << ", " << r.y << ", " << r.z << ") passes the solid";
    }
  }
}

// The building (planes), and a tessellated sphere (its inscribed ball). Both answers
// occur.
TEST(ConvexSolids, CornerSegmentsDecideForEverySegment)
{
  const sr::Scene scene = srtest::buildScene(buildingOnGround());
  const sr::ConvexSolids s = solidsOf(scene);
  ASSERT_EQ(s.size(), 1);
  int proven = 0, refused = 0;
  traceCornerTest(scene, s.solids[0], { 2, 2, 2.5 }, 5, 1.5, 0, 7, proven, refused);
  std::cout << "  building: " << proven << " pairs of boxes closed, " << refused << " not\n";
  EXPECT_GT(proven, 100);
  EXPECT_GT(refused, 100);
  const sr::Scene room = srtest::buildScene(sr::sphereRoom(6));
  const sr::ConvexSolids balls = solidsOf(room);
  ASSERT_EQ(balls.size(), 4);
  const sr::ConvexSolid& ball = balls.solids[0];
  ASSERT_GT(int(ball.normals.size()), sr::PlaneTestLimit);
  traceCornerTest(room, ball, ball.box.center(), 1.6, 0.25, -100, 11, proven, refused);
  std::cout << "  sphere: " << proven << " pairs of boxes closed, " << refused << " not\n";
  EXPECT_GT(proven, 100);
  EXPECT_GT(refused, 100);
}

// A street corner south-west of the building and a panel north-east of it: segments
// enter through the west or the south wall and leave through the north or the east one,
// so no one face hides them all; the solid does. A link whose own members include a face
// of the building is not closed by it.
TEST(ConvexSolids, ClosesAClusterShaftNoOneFaceCloses)
{
  sr::SceneInput in = buildingOnGround();
  // A panel across the diagonal beyond the building, facing south-west, 0.2 to 2.5 high.
  addQuad(in, { 3.2, 4.5, 0.2 }, { 4.5, 3.2, 0.2 }, { 4.5, 3.2, 2.5 }, { 3.2, 4.5, 2.5 });
  const sr::Scene scene = srtest::buildScene(in);
  sr::Bvh bvh;
  bvh.build(scene);
  const sr::ConvexSolids solids = sr::findConvexSolids(scene, bvh);
  ASSERT_EQ(solids.size(), 1);
  const int panel = static_cast<int>(scene.patches().size()) - 1;
  int corner = -1; // the ground quad (0, 0) - (1, 1)
  for (std::size_t p = 0; p < scene.patches().size(); ++p)
  {
    const Box& b = scene.patches()[p].box;
    corner = b.hi.z == 0 && b.hi.x <= 1 && b.hi.y <= 1 ? static_cast<int>(p) : corner;
  }
  ASSERT_GE(corner, 0);
  const Box streetBox = scene.patches()[corner].box, panelBox = scene.patches()[panel].box;
  const sr::Shaft shaft = sr::formShaft(streetBox, panelBox, scene.selfHitOffset());
  sr::CandidateList list;
  sr::buildCandidateList(shaft, bvh, scene, corner, panel, list);
  // Member positions: the corner quad first, the panel after, the rest outside.
  std::vector<int> position(scene.patches().size(), -1);
  position[corner] = 0;
  position[panel] = 1;
  const sr::LinkMembers members{ &position, 0, 1, 1, 1 };
  sr::ClusterProofScratch scratch;
  EXPECT_FALSE(sr::clusterShaftClosed(scene, bvh, shaft, list, sr::ConvexSolids{}, members,
    streetBox, panelBox, panel, scratch)) << "one face closed it: the test proves nothing";
  EXPECT_TRUE(sr::clusterShaftClosed(scene, bvh, shaft, list, solids, members, streetBox,
    panelBox, panel, scratch));
  // Every segment between the boxes is indeed blocked by the building's faces.
  std::mt19937 rng(3);
  for (int q = 0; q < 2000; ++q)
  {
    ASSERT_TRUE(hitsPatches(scene, solids.solids[0].patches, pointIn(streetBox, rng), pointIn(panelBox, rng)));
  }
  // With the building's south wall among the receiver's members it proves nothing.
  std::vector<int> withWall = position;
  withWall[solids.solids[0].patches[0]] = 0;
  const sr::LinkMembers holding{ &withWall, 0, 1, 1, 1 };
  EXPECT_FALSE(sr::clusterShaftClosed(scene, bvh, shaft, list, solids, holding, streetBox,
    panelBox, panel, scratch));
}
