// ClosedSolids: which surfaces bound a solid (closed, wound once each way along every
// edge, normals out), and the crowded pairs' cut leaving their faces seen from behind
// out without moving the factor.
#include "scene/ClosedSolids.h"
#include "scene/Scene.h"
#include "scene/SceneLibrary.h"
#include "transport/PairScratch.h"
#include "transport/Transport.h"
#include "UnitTestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace
{

using sr::Vec3;

const double Dark[1] = { 0 }, Grey[1] = { 0.5 }, Light[1] = { 1 };

sr::SceneInput withBox(const Vec3& lo, const Vec3& hi)
{
  sr::SceneInput in;
  sr::appendBox(in, lo, hi, Dark, Grey);
  return in;
}

// The input's polygons wound the other way.
sr::SceneInput reversed(sr::SceneInput in)
{
  for (std::vector<std::int64_t>& p : in.polygons)
  {
    std::reverse(p.begin(), p.end());
  }
  return in;
}

} // namespace

// A box of six quads with no point shared (sr::appendBox repeats its corners): edges are
// matched by position, so it is one solid, its box the box's.
TEST(ClosedSolids, ABoxIsOneSolid)
{
  const sr::Scene scene = srtest::buildScene(withBox({ 1, 2, 3 }, { 2, 4, 3.5 }));
  const sr::ClosedSolids& s = scene.closedSolids();
  ASSERT_EQ(s.size(), 1);
  for (const int solid : s.solidOfPatch)
  {
    EXPECT_EQ(solid, 0);
  }
  EXPECT_EQ(s.boxes[0].lo.x, 1);
  EXPECT_EQ(s.boxes[0].hi.y, 4);
  EXPECT_EQ(s.boxes[0].hi.z, 3.5);
}

TEST(ClosedSolids, InwardOpenOrCrackedSurfacesAreNotSolids)
{
  // Wound inward (a room seen from inside): no solid.
  EXPECT_EQ(srtest::buildScene(reversed(withBox({ 0, 0, 0 }, { 1, 1, 1 }))).closedSolids().size(), 0);
  // One face missing.
  sr::SceneInput open = withBox({ 0, 0, 0 }, { 1, 1, 1 });
  open.polygons.pop_back();
  open.emission.pop_back();
  open.reflectance.pop_back();
  EXPECT_EQ(srtest::buildScene(open).closedSolids().size(), 0);
  // One face wound the wrong way: every edge of it used twice the same way.
  sr::SceneInput flipped = withBox({ 0, 0, 0 }, { 1, 1, 1 });
  std::reverse(flipped.polygons[2].begin(), flipped.polygons[2].end());
  EXPECT_EQ(srtest::buildScene(flipped).closedSolids().size(), 0);
  // A T-junction: the top split 2 x 2 where its neighbours' edges are whole.
  sr::SceneInput cracked;
  sr::appendBox(cracked, { 0, 0, 0 }, { 1, 1, 1 }, Dark, Grey);
  const sr::Scene whole = srtest::buildScene(cracked);
  ASSERT_EQ(whole.closedSolids().size(), 1);
  std::size_t top = 0;
  while (top < whole.patches().size() && !(whole.patches()[top].normal.z > 0.5))
  {
    ++top;
  }
  ASSERT_LT(top, whole.patches().size());
  cracked.polygons.erase(cracked.polygons.begin() + top);
  cracked.emission.erase(cracked.emission.begin() + top);
  cracked.reflectance.erase(cracked.reflectance.begin() + top);
  sr::appendGrid(cracked, { 0, 0, 1 }, { 1, 0, 1 }, { 1, 1, 1 }, { 0, 1, 1 }, 2, 2, Dark, Grey);
  EXPECT_EQ(srtest::buildScene(cracked).closedSolids().size(), 0);
}

TEST(ClosedSolids, SolidsBesideOpenSurfaces)
{
  sr::SceneInput in;
  sr::appendGrid(in, { -5, -5, 0 }, { 5, -5, 0 }, { 5, 5, 0 }, { -5, 5, 0 }, 3, 3, Dark, Grey);
  sr::appendBox(in, { 0, 0, 0 }, { 1, 1, 1 }, Dark, Grey);
  sr::appendBox(in, { 2, 0, 0 }, { 3, 1, 2 }, Dark, Grey);
  srtest::appendGeodesicSphere(in, 2, { -2, -2, 1 }, { 0.5, 0.4, 0.3 }, false);
  in.emission.resize(in.polygons.size(), 0.0);
  in.reflectance.resize(in.polygons.size(), 0.5);
  // Far from the origin: the volume's sign must not drown in rounding.
  for (Vec3& p : in.points)
  {
    p = p + Vec3{ 5e6, -3e6, 2e6 };
  }
  const sr::Scene scene = srtest::buildScene(in);
  const sr::ClosedSolids& s = scene.closedSolids();
  ASSERT_EQ(s.size(), 3);
  for (int p = 0; p < 9; ++p)
  {
    EXPECT_EQ(s.solidOfPatch[p], -1) << "the ground is open";
  }
  EXPECT_EQ(s.solidOfPatch[9], s.solidOfPatch[14]);
  EXPECT_NE(s.solidOfPatch[9], s.solidOfPatch[15]);
  EXPECT_NE(s.solidOfPatch[15], s.solidOfPatch[21]);
  EXPECT_EQ(s.solidOfPatch[21], s.solidOfPatch[21 + 319]);
  ASSERT_EQ(scene.patches().size(), 21u + 320u);
}

// The cut leaves the ellipsoid's far side out of a crowded pair: the same blocker wound
// inward is no solid and keeps every face. The factor is the same to rounding, the pair
// crowded either way, and its error estimate too.
namespace
{

// The squares z = 0 (receiver) and z = 1 (emitter) and geodesic ellipsoids of 1,280
// triangles between them at heights `zs`, wound out (solids) or in (none).
sr::Scene squaresAndEllipsoids(std::vector<double> zs, bool inward)
{
  sr::SceneInput in;
  sr::appendGrid(in, { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, 1, 1, Dark, Grey);
  sr::appendGrid(in, { 0, 0, 1 }, { 0, 1, 1 }, { 1, 1, 1 }, { 1, 0, 1 }, 1, 1, Light, Grey);
  for (const double z : zs)
  {
    srtest::appendGeodesicSphere(in, 3, { 0.52, 0.48, z }, { 0.28, 0.22, 0.11 }, inward);
  }
  in.emission.resize(in.polygons.size(), 0.0);
  in.reflectance.resize(in.polygons.size(), 0.5);
  return srtest::buildScene(in);
}

struct Crowded
{
  sr::PairFactor f;
  sr::VisibilityStats stats;
};

// The receiver's factor from the emitter (patches 0 and 1) at the default options.
Crowded receiverFactor(const sr::Scene& scene)
{
  const sr::Transport transport(scene, sr::transportOptions(sr::RadiosityOptions{}));
  sr::PairScratch scratch;
  Crowded c;
  c.f = transport.pairFormFactor(1, 0, transport.pairTolerance(), scratch, c.stats);
  return c;
}

} // namespace

TEST(ClosedSolids, LeavingTheFarSideOutKeepsTheFactor)
{
  const sr::Scene solid = squaresAndEllipsoids({ 0.5 }, false), hollow = squaresAndEllipsoids({ 0.5 }, true);
  ASSERT_EQ(solid.closedSolids().size(), 1);
  ASSERT_EQ(hollow.closedSolids().size(), 0);
  const Crowded a = receiverFactor(solid), b = receiverFactor(hollow);
  EXPECT_EQ(a.stats.crowdedPairs, 1);
  EXPECT_EQ(b.stats.crowdedPairs, 1);
  EXPECT_GT(a.f.value, 0.1);
  EXPECT_NEAR(a.f.value, b.f.value, 1e-12 * b.f.value);
  EXPECT_NEAR(a.f.error, b.f.error, 1e-9 * b.f.error);
}

// A patch that reaches into the solid (the ellipsoid sunk into it, its points under the
// ellipsoid inside it) sees the faces above it from behind: left out, light would come
// through. The solid's box overlaps the patch's, so every face stays, and the factor is
// the hollow one's.
TEST(ClosedSolids, APatchInsideTheSolidsBoxKeepsEveryFace)
{
  // Sunk into both squares: whichever side the pair integrates has points inside a solid.
  const sr::Scene solid = squaresAndEllipsoids({ 0.05, 0.95 }, false),
                  hollow = squaresAndEllipsoids({ 0.05, 0.95 }, true);
  ASSERT_EQ(solid.closedSolids().size(), 2);
  const Crowded a = receiverFactor(solid), b = receiverFactor(hollow);
  EXPECT_EQ(a.stats.crowdedPairs, 1);
  EXPECT_NEAR(a.f.value, b.f.value, 1e-12 * b.f.value);
}
