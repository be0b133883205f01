// ContactLines: a block standing on a floor cuts the floor along its footprint's edges,
// and only there; the cut pieces tile the triangle; and a pair whose integrated side has
// a block standing on it converges within its estimate, on the floor side, against a
// converged run (depth 7, target error 1e-9).
#include "scene/Bvh.h"
#include "scene/ContactLines.h"
#include "scene/SceneLibrary.h"
#include "transport/Transport.h"
#include "UnitTestSupport.h"

#include <cmath>

namespace
{

using sr::Vec3;

void addPolygon(sr::SceneInput& s, const std::vector<Vec3>& corners, double emission = 0)
{
  std::vector<std::int64_t> ids;
  for (const Vec3& c : corners)
  {
    ids.push_back(static_cast<std::int64_t>(s.points.size()));
    s.points.push_back(c);
  }
  s.polygons.push_back(ids);
  s.emission.push_back(emission);
  s.reflectance.push_back(0.5);
}

// A floor of side 2 * half at y = 0 facing up: patch 0.
void addFloor(sr::SceneInput& s, double half)
{
  addPolygon(s, { { -half, 0, -half }, { -half, 0, half }, { half, 0, half }, { half, 0, -half } });
}

// A block of footprint side 0.6, turned 30 degrees about y, from y = base to base + 0.4,
// its four sides and top facing out: patches first .. first + 4 (sides, then top).
void addBlock(sr::SceneInput& s, double base)
{
  const double turn = 0.5235987755982988, h = 0.3;
  Vec3 foot[4];
  for (int k = 0; k < 4; ++k)
  {
    const double a = turn + k * 1.5707963267948966;
    foot[k] = Vec3(0.1 + h * std::sqrt(2.0) * std::cos(a), base, 0.05 + h * std::sqrt(2.0) * std::sin(a));
  }
  const Vec3 up(0, 0.4, 0);
  for (int k = 0; k < 4; ++k)
  {
    const Vec3 &a = foot[k], &b = foot[(k + 1) % 4];
    // Counter-clockwise corners seen from outside (the footprint runs counter-clockwise
    // seen from below, so a, b, b + up, a + up faces out).
    addPolygon(s, { a, a + up, b + up, b });
  }
  addPolygon(s, { foot[0] + up, foot[3] + up, foot[2] + up, foot[1] + up });
}

// The block on a floor of side 2 * floorHalf (patches 0 to 5); above it, at y = 1, an
// emitting ceiling patch from (x0, z0) to (x1, z1) facing down (6), and a panel 0.3 x 0.3
// 0.001 below it (7), whose shadow on the ceiling is razor sharp.
sr::SceneInput blockUnderCeiling(double floorHalf, double x0, double z0, double x1, double z1)
{
  sr::SceneInput in;
  addFloor(in, floorHalf);
  addBlock(in, 0);
  addPolygon(in, { { x0, 1, z0 }, { x1, 1, z0 }, { x1, 1, z1 }, { x0, 1, z1 } }, 1.0);
  addPolygon(in, { { 0.1, 0.999, -0.15 }, { 0.4, 0.999, -0.15 }, { 0.4, 0.999, 0.15 }, { 0.1, 0.999, 0.15 } });
  return in;
}

std::vector<sr::PatchContacts> contactsOf(const sr::Scene& scene)
{
  sr::Bvh bvh;
  bvh.build(scene);
  return sr::findContacts(scene, bvh);
}

double signedDistance(const sr::ContactLine& l, const Vec3& p)
{
  return sr::dot(l.normal, p - l.on);
}

} // namespace

TEST(ContactLines, ABlockStandingOnAFloorCutsItAlongItsFootprint)
{
  sr::SceneInput in;
  addFloor(in, 1);
  addBlock(in, 0);
  const sr::Scene scene = srtest::buildScene(in);
  ASSERT_EQ(scene.patches().size(), 6u);
  // The sides face out: each side's normal points away from the block's axis.
  for (int p = 1; p <= 4; ++p)
  {
    const sr::Patch& side = scene.patches()[p];
    ASSERT_GT(sr::dot(side.normal, side.centroid - Vec3(0.1, side.centroid.y, 0.05)), 0) << p;
  }
  const std::vector<sr::PatchContacts> contacts = contactsOf(scene);
  const sr::PatchContacts& floor = contacts[0];
  EXPECT_EQ(floor.lines.size(), 4u);
  EXPECT_EQ(floor.standing, (std::vector<int>{ 1, 2, 3, 4 }));
  EXPECT_FALSE(floor.standsOnIt(5)) << "the top does not touch the floor";
  // Each line runs along one side's bottom edge: both its bottom corners on the line.
  for (int p = 1; p <= 4; ++p)
  {
    const sr::Patch& side = scene.patches()[p];
    std::vector<Vec3> bottom;
    for (int t = side.firstTriangle; t < side.firstTriangle + side.triangleCount; ++t)
    {
      for (int c = 0; c < 3; ++c)
      {
        const Vec3& v = scene.vertex(t, c);
        if (v.y == 0 && std::find(bottom.begin(), bottom.end(), v) == bottom.end())
        {
          bottom.push_back(v);
        }
      }
    }
    ASSERT_EQ(bottom.size(), 2u);
    int along = 0;
    for (const sr::ContactLine& l : floor.lines)
    {
      along += std::fabs(signedDistance(l, bottom[0])) < 1e-12 && std::fabs(signedDistance(l, bottom[1])) < 1e-12;
    }
    EXPECT_EQ(along, 1) << "side " << p;
  }
  // Nothing stands on the block: the floor reaches behind every side's plane, and the
  // sides and top lie behind each other's.
  for (int p = 1; p <= 5; ++p)
  {
    EXPECT_TRUE(contacts[p].lines.empty()) << p;
    EXPECT_TRUE(contacts[p].standing.empty()) << p;
  }
}

TEST(ContactLines, NoLineWithoutContactOrAlongTheBorder)
{
  // A block 0.01 above the floor touches nothing: its shadow is continuous.
  sr::SceneInput above;
  addFloor(above, 1);
  addBlock(above, 0.01);
  const std::vector<sr::PatchContacts> floating = contactsOf(srtest::buildScene(above));
  for (const sr::PatchContacts& c : floating)
  {
    EXPECT_TRUE(c.lines.empty());
    EXPECT_TRUE(c.standing.empty());
  }
  // A wall rising from the floor's border stands on it but cuts nothing off it; the
  // floor, meeting the wall at the wall's bottom border, stands on the wall in turn.
  sr::SceneInput walled;
  addFloor(walled, 1);
  addPolygon(walled, { { 1, 0, -1 }, { 1, 0, 1 }, { 1, 1, 1 }, { 1, 1, -1 } });
  const sr::Scene scene = srtest::buildScene(walled);
  ASSERT_LT(scene.patches()[1].normal.x, 0) << "the wall faces the room";
  const std::vector<sr::PatchContacts> contacts = contactsOf(scene);
  EXPECT_EQ(contacts[0].standing, (std::vector<int>{ 1 }));
  EXPECT_TRUE(contacts[0].lines.empty());
  EXPECT_EQ(contacts[1].standing, (std::vector<int>{ 0 }));
  EXPECT_TRUE(contacts[1].lines.empty());
}

TEST(ContactLines, ThePiecesTileTheTriangleAndCrossNoLine)
{
  sr::SceneInput in;
  addFloor(in, 1);
  addBlock(in, 0);
  const sr::Scene scene = srtest::buildScene(in);
  const std::vector<sr::PatchContacts> contacts = contactsOf(scene);
  const sr::Patch& floor = scene.patches()[0];
  double total = 0;
  std::size_t pieces = 0;
  for (int t = floor.firstTriangle; t < floor.firstTriangle + floor.triangleCount; ++t)
  {
    std::vector<sr::Triangle3> out;
    sr::cutAlongContacts(scene.vertex(t, 0), scene.vertex(t, 1), scene.vertex(t, 2), contacts[0].lines, out);
    pieces += out.size();
    const Vec3 n = sr::cross(scene.vertex(t, 1) - scene.vertex(t, 0), scene.vertex(t, 2) - scene.vertex(t, 0));
    for (const sr::Triangle3& piece : out)
    {
      const Vec3 m = sr::cross(piece[1] - piece[0], piece[2] - piece[0]);
      EXPECT_GT(sr::dot(m, n), 0) << "the triangle's winding";
      total += 0.5 * sr::length(m);
      for (const sr::ContactLine& l : contacts[0].lines)
      {
        bool before = false, behind = false;
        for (const Vec3& v : piece)
        {
          before = before || signedDistance(l, v) > 1e-12;
          behind = behind || signedDistance(l, v) < -1e-12;
        }
        EXPECT_FALSE(before && behind) << "a piece straddles a contact line";
      }
    }
  }
  EXPECT_NEAR(total, floor.area, 1e-12 * floor.area);
  EXPECT_GE(pieces, 9u) << "the footprint and what lies around it, in pieces";
}

TEST(ContactLines, APairOnAFloorWithABlockConvergesOnTheFloorSide)
{
  // Floor (1.2 x 1.2, the smaller patch) with the block standing on it; above, a ceiling
  // patch 1.4 x 1.4 facing down, and a small panel 0.001 below the ceiling: the ceiling's
  // own shadows are razor sharp, the floor's resolved by its cut. The floor is
  // integrated (before the contact lines, the block's sides counted as contacts of the
  // floor and sent the pair to the ceiling side).
  const sr::Scene scene = srtest::buildScene(blockUnderCeiling(0.6, -0.4, -0.7, 1.0, 0.7));
  ASSERT_LT(scene.patches()[6].normal.y, 0);
  ASSERT_LT(scene.patches()[7].normal.y, 0);
  sr::RadiosityOptions options;
  const sr::Transport transport(scene, sr::transportOptions(options));
  sr::PairScratch scratch;
  sr::VisibilityStats stats;
  const sr::PairFactor f = transport.pairFormFactor(6, 0, transport.pairTolerance(), scratch, stats);
  const long long points = stats.pointEvaluations;
  ASSERT_FALSE(scratch.quadrature.first.empty());
  EXPECT_GT(scratch.quadrature.first.size(), 2u) << "the floor's triangles cut along the footprint";
  // The pieces under the block are dark at once: their corners, on the footprint's
  // edges, are read from inside (Sampling.h: CornerInset), where the block hides the
  // ceiling; read on the edge, a corner sees past the block side it lies in.
  const std::vector<sr::PatchContacts> contacts = contactsOf(scene);
  int under = 0;
  for (const sr::QuadratureElement& e : scratch.quadrature.first)
  {
    EXPECT_EQ(e.corners[0].y, 0) << "integrated on the floor";
    const Vec3 centroid = (e.corners[0] + e.corners[1] + e.corners[2]) / 3.0;
    bool inside = true;
    for (const sr::ContactLine& l : contacts[0].lines)
    {
      inside = inside && signedDistance(l, centroid) * signedDistance(l, Vec3(0.1, 0, 0.05)) > 0;
    }
    if (inside)
    {
      ++under;
      // (Up to rounding: the cone cuts leave fragments of 1e-18 between the block's faces.)
      EXPECT_LT(e.fine, 1e-12) << "a piece under the block sees nothing";
      EXPECT_LT(e.error, 1e-12) << "and is known dark: no lit corner";
    }
  }
  EXPECT_GT(under, 0);
  // Converged runs: depth 6 and 7 agree to 2e-6 of the factor.
  sr::RadiosityOptions deep;
  deep.targetError = 1e-9;
  deep.maxSubdivision = 7;
  const double reference = sr::Transport(scene, sr::transportOptions(deep))
    .pairFormFactor(6, 0, sr::Transport::pairTolerance(scene, deep.targetError), scratch, stats).value;
  deep.maxSubdivision = 6;
  const double check = sr::Transport(scene, sr::transportOptions(deep))
    .pairFormFactor(6, 0, sr::Transport::pairTolerance(scene, deep.targetError), scratch, stats).value;
  ASSERT_NEAR(check, reference, 2e-6 * reference);
  const double error = std::fabs(f.value - reference);
  std::printf("  floor under a block to the ceiling: F %.9g, estimate %.3g, converged %.9g, "
              "error %.3g, %lld points\n",
    f.value, f.error, reference, error, points);
  EXPECT_LE(error, f.error);
  EXPECT_LT(error, 1e-3 * reference);
}

TEST(ContactLines, ASideWithTheBlockStandingOnItIsIntegratedWhenItIsTheTarget)
{
  // The same, the floor (1.6 x 1.6) now larger than the ceiling (1.2 x 1.2): by area the
  // ceiling is integrated, where the panel 0.001 below it is razor sharp. The block stands
  // on the target side, whose cut resolves it, so the pair turns to the floor.
  const sr::Scene scene = srtest::buildScene(blockUnderCeiling(0.8, -0.5, -0.6, 0.7, 0.6));
  ASSERT_LT(scene.patches()[6].area, scene.patches()[0].area);
  const sr::Transport transport(scene, sr::transportOptions(sr::RadiosityOptions{}));
  sr::PairScratch scratch;
  sr::VisibilityStats stats;
  transport.pairFormFactor(6, 0, transport.pairTolerance(), scratch, stats);
  ASSERT_FALSE(scratch.quadrature.first.empty());
  EXPECT_GT(scratch.quadrature.first.size(), 2u);
  for (const sr::QuadratureElement& e : scratch.quadrature.first)
  {
    EXPECT_EQ(e.corners[0].y, 0) << "integrated on the floor";
  }
}

TEST(ContactLines, ABlockBesideAFloorPatchIsNoContactInAnyTurn)
{
  // The Cornell box's tall block stands 6 mm beside floor patch 44's corner, and the
  // boxes of its sides overlap the patch's box (a box gap of 0). Against ceiling patch
  // 99, over which the light hangs 1 mm low, the floor must be integrated: its nearest
  // blocker is 6 mm off, not touching. Turned about three axes, rounding leaves a gap of
  // 1e-16 along the boxes' axes, which must not count as apart.
  const sr::SceneInput cornell = sr::cornellBox(8);
  for (int turn = 0; turn < 6; ++turn)
  {
    sr::SceneInput in = cornell;
    const srtest::Rotation r = srtest::rotationFromAngles(0.3 * turn, 0.7 * turn, 1.1 * turn);
    for (Vec3& p : in.points)
    {
      p = r(p);
    }
    const sr::Scene scene = srtest::buildScene(in);
    const sr::Patch& floor = scene.patches()[44];
    const sr::Transport transport(scene, sr::transportOptions(sr::RadiosityOptions{}));
    sr::PairScratch scratch;
    sr::VisibilityStats stats;
    transport.pairFormFactor(99, 44, transport.pairTolerance(), scratch, stats);
    ASSERT_FALSE(scratch.quadrature.first.empty()) << "turn " << turn;
    for (const sr::QuadratureElement& e : scratch.quadrature.first)
    {
      for (const Vec3& c : e.corners)
      {
        EXPECT_NEAR(sr::dot(floor.normal, c - floor.centroid), 0, 1e-9) << "turn " << turn << ": integrated on the floor";
      }
    }
  }
}

TEST(ContactLines, PiecesUnderTheCornellBlocksAreDarkWithoutError)
{
  // The Cornell box's blocks stand on the floor: every first-level piece under one of
  // them must come out dark with no error against the ceiling. Its corners lie on the
  // footprint's edges, in the plane of a block side; read there they see the light past
  // that side and would report a lit corner's share (CornerInset, Sampling.h).
  const double blocks[2][4][2] = { { { 130, 65 }, { 82, 225 }, { 240, 272 }, { 290, 114 } },
    { { 423, 247 }, { 265, 296 }, { 314, 456 }, { 472, 406 } } };
  auto under = [&](const Vec3& p) {
    for (const auto& b : blocks)
    {
      bool left = true, right = true;
      for (int k = 0; k < 4; ++k)
      {
        const double* u = b[k];
        const double* v = b[(k + 1) % 4];
        const double turn = (v[0] - u[0]) * (p.z - u[1]) - (v[1] - u[1]) * (p.x - u[0]);
        left = left && turn > 1e-6;
        right = right && turn < -1e-6;
      }
      if (left || right)
      {
        return true;
      }
    }
    return false;
  };
  const sr::Scene scene = srtest::buildScene(sr::cornellBox(8));
  const std::vector<sr::PatchContacts> contacts = contactsOf(scene);
  const sr::Transport transport(scene, sr::transportOptions(sr::RadiosityOptions{}));
  sr::PairScratch scratch;
  sr::VisibilityStats stats;
  int patches = 0, pieces = 0;
  for (int p = 0; p < static_cast<int>(scene.patches().size()); ++p)
  {
    if (contacts[p].lines.empty() || scene.patches()[p].normal.y < 0.99)
    {
      continue; // floor patches with a block standing on them
    }
    ++patches;
    for (int light = 0; light < static_cast<int>(scene.patches().size()); ++light)
    {
      if (scene.patches()[light].normal.y > -0.99 || scene.patches()[light].centroid.y < 548)
      {
        continue; // the ceiling's patches (larger than the floor's, so the floor is integrated)
      }
      transport.pairFormFactor(light, p, transport.pairTolerance(), scratch, stats);
      for (const sr::QuadratureElement& e : scratch.quadrature.first)
      {
        if (e.corners[0].y == 0 && under((e.corners[0] + e.corners[1] + e.corners[2]) / 3.0))
        {
          ++pieces;
          EXPECT_LT(e.fine, 1e-12) << "patch " << p << ", light " << light;
          EXPECT_LT(e.error, 1e-12) << "patch " << p << ", light " << light;
        }
      }
    }
  }
  EXPECT_GT(patches, 10);
  EXPECT_GT(pieces, 100);
  std::printf("  %d floor patches under the blocks, %d pieces under them against the ceiling\n", patches, pieces);
}
