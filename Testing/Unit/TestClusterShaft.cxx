// Box-to-box shafts between two clusters of patches, as a hierarchical solve forms them:
// formShaft between the clusters' boxes, then buildCandidateList with every member of
// both clusters left out (ReferencePatches). Checked against brute force over every
// triangle of the scene: a triangle that meets the convex hull of the two boxes (the
// shaft, exactly, for two boxes) must be a candidate unless it is a member's, and no
// member's triangle may be one, not even under a node the list keeps closed.
#include "scene/Bvh.h"
#include "scene/Scene.h"
#include "shaft/CandidateList.h"
#include "shaft/Shaft.h"
#include "solve/ClusterShaftProof.h"
#include "UnitTestSupport.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <set>
#include <vector>

namespace
{

using sr::Box;
using sr::Vec3;

struct ClusterScene
{
  sr::Scene scene;
  sr::ReferencePatches a, b; ///< the two clusters' members
  std::set<int> blocker;     ///< the box between them
};

class SceneBuilder
{
public:
  explicit SceneBuilder(const srtest::Rotation& turn)
    : Turn(turn)
  {
  }
  int polygon(const std::vector<Vec3>& corners)
  {
    std::vector<std::int64_t> ids;
    for (const Vec3& p : corners)
    {
      ids.push_back(static_cast<std::int64_t>(In.points.size()));
      In.points.push_back(Turn(p));
    }
    In.polygons.push_back(ids);
    In.emission.push_back(0);
    In.reflectance.push_back(0.5);
    return static_cast<int>(In.polygons.size()) - 1;
  }
  /// A grid of n x n unit quads at height z over [x0, x0 + n] x [y0, y0 + n], facing up
  /// or down; their ids into `ids`.
  void grid(double x0, double y0, double z, int n, bool up, std::set<int>& ids)
  {
    for (int i = 0; i < n; ++i)
    {
      for (int j = 0; j < n; ++j)
      {
        const Vec3 p{ x0 + i, y0 + j, z };
        std::vector<Vec3> q = { p, p + Vec3{ 1, 0, 0 }, p + Vec3{ 1, 1, 0 }, p + Vec3{ 0, 1, 0 } };
        if (!up)
        {
          std::swap(q[1], q[3]);
        }
        ids.insert(polygon(q));
      }
    }
  }
  /// The six outward faces of box b.
  void box(const Box& b, std::set<int>& ids)
  {
    auto c = [&](int k) { return Vec3{ k & 1 ? b.hi.x : b.lo.x, k & 2 ? b.hi.y : b.lo.y, k & 4 ? b.hi.z : b.lo.z }; };
    const int faces[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 },
      { 0, 4, 6, 2 }, { 1, 3, 7, 5 } };
    for (const auto& f : faces)
    {
      ids.insert(polygon({ c(f[0]), c(f[1]), c(f[2]), c(f[3]) }));
    }
  }
  sr::SceneInput In;

private:
  srtest::Rotation Turn;
};

// Two clusters (a floor grid with a block standing on it, a ceiling grid with a block
// hanging from it, offset so that the shaft has joining planes), a box between them, and
// small triangles scattered in and around the shaft.
ClusterScene clusterScene(const srtest::Rotation& turn, std::mt19937& rng)
{
  SceneBuilder b(turn);
  ClusterScene out;
  b.grid(0, 0, 0, 3, true, out.a);
  b.box(Box({ 0.5, 0.5, 0 }, { 1, 1, 0.5 }), out.a);
  b.grid(1, 1, 6, 3, false, out.b);
  b.box(Box({ 2.5, 2.5, 5.5 }, { 3, 3, 6 }), out.b);
  b.box(Box({ 1.2, 1.2, 2.5 }, { 2.8, 2.8, 3.5 }), out.blocker);
  std::uniform_real_distribution<double> u(0, 1);
  const Box region({ -2, -2, -1 }, { 7, 7, 7 });
  std::set<int> scattered;
  for (int k = 0; k < 300; ++k)
  {
    const Vec3 p = srtest::randomPointIn(region, rng);
    const Vec3 e1{ u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5 }, e2{ u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5 };
    if (sr::length(sr::cross(e1, e2)) > 1e-2)
    {
      scattered.insert(b.polygon({ p, p + e1 * 0.6, p + e2 * 0.6 }));
    }
  }
  out.scene = srtest::buildScene(b.In);
  return out;
}

// Brute force: does triangle t come within `margin` of the convex hull of `corners`?
// Separating axes: the coordinate axes, the hull's facet planes, the triangle's plane,
// and the cross of each triangle edge with each difference of two corners (every edge
// of the hull among them). They meet when no axis separates them.
bool meetsHull(const std::vector<Vec3>& corners, const std::vector<Vec3>& facets,
  const Vec3 (&t)[3], double margin)
{
  std::vector<Vec3> axes = facets;
  axes.push_back({ 1, 0, 0 });
  axes.push_back({ 0, 1, 0 });
  axes.push_back({ 0, 0, 1 });
  axes.push_back(sr::cross(t[1] - t[0], t[2] - t[0]));
  for (int e = 0; e < 3; ++e)
  {
    const Vec3 edge = t[(e + 1) % 3] - t[e];
    for (std::size_t i = 0; i < corners.size(); ++i)
    {
      for (std::size_t j = i + 1; j < corners.size(); ++j)
      {
        axes.push_back(sr::cross(edge, corners[j] - corners[i]));
      }
    }
  }
  for (const Vec3& axis : axes)
  {
    const double len = sr::length(axis);
    if (!(len > 1e-12))
    {
      continue;
    }
    const Vec3 n = axis / len;
    double hLo = 1e300, hHi = -1e300, tLo = 1e300, tHi = -1e300;
    for (const Vec3& p : corners)
    {
      hLo = std::min(hLo, sr::dot(n, p));
      hHi = std::max(hHi, sr::dot(n, p));
    }
    for (const Vec3& p : t)
    {
      tLo = std::min(tLo, sr::dot(n, p));
      tHi = std::max(tHi, sr::dot(n, p));
    }
    if (std::max(tLo - hHi, hLo - tHi) > margin)
    {
      return false;
    }
  }
  return true;
}

std::vector<Vec3> boxCorners(const Box& a, const Box& b)
{
  std::vector<Vec3> out;
  for (const Box* box : { &a, &b })
  {
    for (int k = 0; k < 8; ++k)
    {
      out.push_back(box->corner(k));
    }
  }
  return out;
}

Box clusterBox(const sr::Scene& scene, const sr::ReferencePatches& members)
{
  Box box;
  for (const int p : members)
  {
    box.expand(scene.patches()[p].box);
  }
  return box;
}

} // namespace

TEST(ClusterShaft, ListsTheBlockerAndEveryTriangleInTheShaftButNoMember)
{
  std::mt19937 rng(23);
  const srtest::Rotation turns[] = { srtest::rotationFromAngles(0, 0, 0),
    srtest::rotationFromAngles(0.3, -0.7, 1.1), srtest::rotationFromAngles(2.0, 0.4, -0.9) };
  for (int round = 0; round < 3; ++round)
  {
    const ClusterScene c = clusterScene(turns[round], rng);
    const sr::Scene& scene = c.scene;
    sr::Bvh bvh;
    bvh.build(scene);
    const Box a = clusterBox(scene, c.a), b = clusterBox(scene, c.b);
    const sr::Shaft shaft = sr::formShaft(a, b, scene.selfHitOffset());
    EXPECT_GT(shaft.joiningPlaneCount, 0) << round;
    sr::ReferencePatches members = c.a;
    members.insert(c.b.begin(), c.b.end());

    // The solver's walk (no record), and the recorded one: the same triangles.
    sr::CandidateList list, recorded;
    std::vector<sr::VisitedItem> visited;
    EXPECT_GT(sr::buildCandidateList(shaft, bvh, scene, members, list), 0);
    sr::buildCandidateList(shaft, bvh, scene, members, recorded, &visited);
    const std::set<int> listed = srtest::candidateTriangles(bvh, list);
    EXPECT_EQ(listed, srtest::candidateTriangles(bvh, recorded)) << round;

    // The plain walk that leaves nothing out, members then taken away: the same again.
    sr::CandidateList plain;
    sr::buildCandidateList(shaft, bvh, scene, -1, -1, plain);
    std::set<int> plainListed;
    for (const int t : srtest::candidateTriangles(bvh, plain))
    {
      if (!members.count(scene.triangles()[t].patch))
      {
        plainListed.insert(t);
      }
    }
    EXPECT_EQ(listed, plainListed) << round;

    // Against brute force over every triangle.
    const std::vector<Vec3> corners = boxCorners(a, b);
    std::vector<Vec3> facets;
    for (const srtest::SupportingPlane& s : srtest::supportingPlanes(corners, 1e-9, 1e-9))
    {
      facets.push_back(s.plane.n);
    }
    int meeting = 0, apart = 0;
    for (int t = 0; t < static_cast<int>(scene.triangles().size()); ++t)
    {
      const int patch = scene.triangles()[t].patch;
      const Vec3 tri[3] = { scene.vertex(t, 0), scene.vertex(t, 1), scene.vertex(t, 2) };
      Box box;
      for (const Vec3& p : tri)
      {
        box.expand(p);
      }
      if (members.count(patch))
      {
        EXPECT_EQ(listed.count(t), 0u) << "member patch " << patch << " listed, round " << round;
        continue;
      }
      if (c.blocker.count(patch))
      {
        EXPECT_EQ(listed.count(t), 1u) << "blocker patch " << patch << " missing, round " << round;
      }
      if (meetsHull(corners, facets, tri, 0))
      {
        ++meeting;
        EXPECT_EQ(listed.count(t), 1u) << "triangle " << t << " meets the shaft, round " << round;
      }
      else
      {
        ++apart;
      }
      if (sr::classifyBox(shaft, box) == sr::Overlap::Outside)
      {
        EXPECT_EQ(listed.count(t), 0u) << "triangle " << t << " outside the shaft, round " << round;
      }
    }
    // Both kinds are there: the check is not empty either way.
    EXPECT_GT(meeting, 30) << round;
    EXPECT_GT(apart, 100) << round;
  }
}

// Two clusters side by side on one floor (a hierarchical solve's neighbours): a flat
// extent box, members of both in it and nothing else; the list is empty.
TEST(ClusterShaft, NeighbouringClustersOnOneFloorListNothing)
{
  SceneBuilder b(srtest::rotationFromAngles(0.2, 0.1, 0.3));
  sr::ReferencePatches left, right;
  std::set<int> ids;
  b.grid(0, 0, 0, 2, true, ids);
  left = ids;
  ids.clear();
  b.grid(2, 0, 0, 2, true, ids);
  right = ids;
  const sr::Scene scene = srtest::buildScene(b.In);
  sr::Bvh bvh;
  bvh.build(scene);
  const sr::Shaft shaft = sr::formShaft(clusterBox(scene, left), clusterBox(scene, right), scene.selfHitOffset());
  sr::ReferencePatches members = left;
  members.insert(right.begin(), right.end());
  sr::CandidateList list;
  sr::buildCandidateList(shaft, bvh, scene, members, list);
  EXPECT_TRUE(list.empty());
  sr::CandidateList plain;
  sr::buildCandidateList(shaft, bvh, scene, -1, -1, plain);
  EXPECT_FALSE(plain.empty()) << "without the members left out, they would be candidates";
}

namespace
{

// Does the segment p-q cross the convex planar polygon `poly`? (Brute force: the point
// where it meets the polygon's plane, inside every edge.)
bool segmentCrosses(const Vec3& p, const Vec3& q, const std::vector<Vec3>& poly)
{
  const Vec3 n = sr::cross(poly[1] - poly[0], poly[2] - poly[0]);
  const double hp = sr::dot(n, p - poly[0]), hq = sr::dot(n, q - poly[0]);
  if (!(hp * hq < 0))
  {
    return false;
  }
  const Vec3 x = p + (q - p) * (hp / (hp - hq));
  for (std::size_t k = 0; k < poly.size(); ++k)
  {
    const Vec3& a = poly[k];
    const Vec3& b = poly[(k + 1) % poly.size()];
    if (sr::dot(sr::cross(b - a, x - a), n) < 0)
    {
      return false;
    }
  }
  return true;
}

struct WallCase
{
  double half;   ///< the wall's half width about the shaft's axis
  double height; ///< where it stands between the floor (0 to 0.5) and ceiling (5.5 to 6)
};

// Two clusters of clusterScene's kind (a floor grid with a block, a ceiling grid with a
// block) and one wall quad between them: whether the proof closes their shaft.
bool wallClosesShaft(const srtest::Rotation& turn, const WallCase& w, std::mt19937& rng,
  int& segmentsMissing)
{
  SceneBuilder b(turn);
  sr::ReferencePatches a, c;
  std::set<int> wall;
  b.grid(0, 0, 0, 3, true, a);
  b.box(Box({ 0.5, 0.5, 0 }, { 1, 1, 0.5 }), a);
  b.grid(1, 1, 6, 3, false, c);
  b.box(Box({ 2.5, 2.5, 5.5 }, { 3, 3, 6 }), c);
  const double m = 2.0; // the shaft's axis passes over (2, 2)
  const std::vector<Vec3> quad = { { m - w.half, m - w.half, w.height },
    { m + w.half, m - w.half, w.height }, { m + w.half, m + w.half, w.height },
    { m - w.half, m + w.half, w.height } };
  b.polygon(quad);
  const sr::Scene scene = srtest::buildScene(b.In);
  sr::Bvh bvh;
  bvh.build(scene);
  const Box boxA = clusterBox(scene, a), boxC = clusterBox(scene, c);
  const sr::Shaft shaft = sr::formShaft(boxA, boxC, scene.selfHitOffset());
  sr::ReferencePatches members = a;
  members.insert(c.begin(), c.end());
  sr::CandidateList list;
  sr::buildCandidateList(shaft, bvh, scene, members, list);
  sr::ClusterProofScratch scratch;
  const bool closed =
    sr::clusterShaftClosed(scene, bvh, shaft, list, sr::ConvexSolids{}, sr::LinkMembers{}, boxA, boxC, *c.begin(), scratch);
  // Brute force: segments between the two boxes (corner to corner, and random) that miss
  // the wall.
  std::vector<Vec3> turned;
  for (const Vec3& p : quad)
  {
    turned.push_back(turn(p));
  }
  segmentsMissing = 0;
  for (int i = 0; i < 8; ++i)
  {
    for (int j = 0; j < 8; ++j)
    {
      segmentsMissing += segmentCrosses(boxA.corner(i), boxC.corner(j), turned) ? 0 : 1;
    }
  }
  for (int k = 0; k < 20000; ++k)
  {
    const Vec3 p = srtest::randomPointIn(boxA, rng), q = srtest::randomPointIn(boxC, rng);
    segmentsMissing += segmentCrosses(p, q, turned) ? 0 : 1;
  }
  return closed;
}

} // namespace

// A wall wide enough to cross every segment between two clusters' boxes closes their
// shaft (the link carries no light); one a little too narrow, or standing inside a
// cluster's box, does not. Brute force over random segments between the boxes agrees.
TEST(ClusterShaft, OneWallClosesTheShaftOnlyWhereItCrossesEverySegment)
{
  std::mt19937 rng(5);
  for (const srtest::Rotation& turn : { srtest::rotationFromAngles(0, 0, 0),
         srtest::rotationFromAngles(0.08, -0.05, 0.7) })
  {
    int missing = 0;
    // At height 3, the segments from [0, 3]^2 x [0, 0.5] to [1, 4]^2 x [5.5, 6] cross
    // within [0.45, 3.55]^2; turned, the boxes are those of the turned clusters, larger,
    // and their corners' segments cross within [-1.08, 5.08]^2.
    EXPECT_TRUE(wallClosesShaft(turn, { 3.5, 3.0 }, rng, missing));
    EXPECT_EQ(missing, 0);
    EXPECT_FALSE(wallClosesShaft(turn, { 1.4, 3.0 }, rng, missing));
    EXPECT_GT(missing, 0);
    // Inside the floor cluster's box (its block reaches 0.5): never closed, although
    // most segments cross it.
    EXPECT_FALSE(wallClosesShaft(turn, { 3.0, 0.3 }, rng, missing));
  }
}
