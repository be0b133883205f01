// FullyBlocked: a shaft closed by one convex blocker, or by several in one plane, gets the
// factor 0 without rays or receiver points, and the same numbers as the modes that have
// no shaft.
#include "base/Executor.h"
#include "Radiosity.h"
#include "scene/SceneLibrary.h"
#include "shaft/FullyBlocked.h"
#include "transport/Transport.h"
#include "transport/TransportOptions.h"
#include "transport/TransportProbe.h"
#include "UnitTestSupport.h"
#include "visibility/ExactVisibility.h"
#include "visibility/ShadowRay.h"

#include <random>

namespace
{

std::vector<sr::Vec3> square(double z, double lo = 0, double hi = 1)
{
  return { { lo, lo, z }, { hi, lo, z }, { hi, hi, z }, { lo, hi, z } };
}

sr::RadiosityResult solve(
  const sr::Scene& scene, sr::VisibilityMode mode, sr::VisibilityEstimator estimator)
{
  sr::RadiosityOptions options;
  options.visibility = mode;
  options.estimator = estimator;
  options.maxSubdivision = 2;
  options.targetError = 0.05;
  sr::Executor executor;
  executor.threads = 2;
  sr::RadiosityResult r = sr::solveRadiosity(scene, options, executor);
  EXPECT_TRUE(r.ok) << r.error;
  return r;
}

} // namespace

TEST(FullyBlocked, APlateBetweenTwoSquares)
{
  const std::vector<sr::Vec3> a = square(0), b = square(2);
  const sr::Vec3 up(0, 0, 1), down(0, 0, -1); // each facing the other
  const std::vector<sr::Vec3> plate = square(1, -0.01, 1.01);
  EXPECT_TRUE(sr::blocksEverySegment(plate.data(), 4, a, up, b, down, 1e-9));
  EXPECT_TRUE(sr::blocksEverySegment(plate.data(), 4, b, down, a, up, 1e-9)); // either way round
  // Reversed winding: the same plate.
  const std::vector<sr::Vec3> reversed(plate.rbegin(), plate.rend());
  EXPECT_TRUE(sr::blocksEverySegment(reversed.data(), 4, a, up, b, down, 1e-9));
  // Exactly the squares' size: the segments along the edges graze it, not cross it.
  const std::vector<sr::Vec3> flush = square(1);
  EXPECT_FALSE(sr::blocksEverySegment(flush.data(), 4, a, up, b, down, 1e-9));
  // A plate smaller on one side: the slanted segments through the gap get by.
  const std::vector<sr::Vec3> shifted = { { 0.02, -0.01, 1 }, { 1.01, -0.01, 1 }, { 1.01, 1.01, 1 },
    { 0.02, 1.01, 1 } };
  EXPECT_FALSE(sr::blocksEverySegment(shifted.data(), 4, a, up, b, down, 1e-9));
  // Not between them: both on one side, or one touching its plane.
  EXPECT_FALSE(sr::blocksEverySegment(plate.data(), 4, a, up, square(0.5), down, 1e-9));
  EXPECT_FALSE(sr::blocksEverySegment(plate.data(), 4, a, up, square(1), down, 1e-9));
  // Facing away from each other: no segment leaves either front, whatever is between.
  EXPECT_FALSE(sr::blocksEverySegment(plate.data(), 4, a, -up, b, -down, 1e-9));
  // Grazing: a wall standing on a's plane, a plate between them. The segments from the
  // wall's foot run along a's plane, which the solver trims to nothing: not blocked.
  const std::vector<sr::Vec3> wall = { { 0, 2, 0 }, { 1, 2, 0 }, { 1, 2, 1 }, { 0, 2, 1 } };
  const std::vector<sr::Vec3> between = { { -1, 1.5, -1 }, { 2, 1.5, -1 }, { 2, 1.5, 2 }, { -1, 1.5, 2 } };
  EXPECT_FALSE(sr::blocksEverySegment(between.data(), 4, a, up, wall, sr::Vec3(0, -1, 0), 1e-9));
  // Lifted off the plane, the same wall is closed off.
  std::vector<sr::Vec3> lifted = wall;
  for (sr::Vec3& p : lifted)
  {
    p.z += 0.1;
  }
  EXPECT_TRUE(sr::blocksEverySegment(between.data(), 4, a, up, lifted, sr::Vec3(0, -1, 0), 1e-9));
  // A plate smaller than the squares: the segments near their edges escape it.
  const std::vector<sr::Vec3> small = square(1, 0.3, 0.7);
  EXPECT_FALSE(sr::blocksEverySegment(small.data(), 4, a, up, b, down, 1e-9));
}

// A room cut into bays by thin walls: shafts between bays are closed by a partition.
// Rays (Sampled estimator): Shaft, which skips those pairs, gives the radiosity of
// AllObjects, which casts their rays and finds every one blocked, bit for bit.
TEST(FullyBlocked, PartitionsCloseShaftsAndChangeNoNumber)
{
  const sr::Scene scene = srtest::buildScene(sr::partitionedRoom(2, 3));
  const sr::RadiosityResult all = solve(scene, sr::VisibilityMode::AllObjects, sr::VisibilityEstimator::Sampled);
  const sr::RadiosityResult shaft = solve(scene, sr::VisibilityMode::Shaft, sr::VisibilityEstimator::Sampled);
  EXPECT_GT(shaft.visibility.shaftsFullyBlocked, 0);
  EXPECT_EQ(all.visibility.shaftsFullyBlocked, 0);
  EXPECT_TRUE(shaft.radiosity == all.radiosity);
  EXPECT_TRUE(shaft.irradiance == all.irradiance);
  EXPECT_LT(shaft.visibility.raysCast, all.visibility.raysCast);
  // Exact estimator: Hierarchy takes its blockers from the same shafts.
  const sr::RadiosityResult hierExact = solve(scene, sr::VisibilityMode::Hierarchy, sr::VisibilityEstimator::Exact);
  const sr::RadiosityResult shaftExact = solve(scene, sr::VisibilityMode::Shaft, sr::VisibilityEstimator::Exact);
  EXPECT_GT(shaftExact.visibility.shaftsFullyBlocked, 0);
  EXPECT_TRUE(shaftExact.radiosity == hierExact.radiosity);
  std::cout << "  " << scene.patches().size() << " patches; rays: " << shaft.visibility.shaftsFullyBlocked
            << " shafts closed by one blocker, " << shaft.visibility.raysCast << " rays against "
            << all.visibility.raysCast << "; exact: " << shaftExact.visibility.shaftsFullyBlocked
            << " closed\n";
}

// Pair by pair: where one gathered blocker closes the shaft, the exact cut with every
// triangle of the scene as a blocker of its own finds every receiver point dark.
TEST(FullyBlocked, ClosedPairsAreDarkEverywhere)
{
  const sr::Scene scene = srtest::buildScene(sr::partitionedRoom(2, 3));
  sr::ClipWorkspace work;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0, 1);
  const int patches = static_cast<int>(scene.patches().size());
  int closed = 0, lit = 0; // lit: points that would see the emitter without blockers
  for (int e = 0; e < patches; ++e)
  {
    for (int r = 0; r < patches; ++r)
    {
      const sr::Patch &pe = scene.patches()[e], &pr = scene.patches()[r];
      if (e == r)
      {
        continue;
      }
      auto corners = [&](const sr::Patch& p) {
        std::vector<sr::Vec3> out;
        for (int t = p.firstTriangle; t < p.firstTriangle + p.triangleCount; ++t)
        {
          for (int c = 0; c < 3; ++c)
          {
            out.push_back(scene.vertex(t, c));
          }
        }
        return out;
      };
      // Every blocker polygon the solver could gather: the faces and the lone patches.
      bool blocked = false;
      const sr::PlanarFaces& faces = scene.planarFaces();
      for (int f = 0; f < faces.size() && !blocked; ++f)
      {
        int count = 0;
        const sr::Vec3* outline = faces.outline(f, count);
        blocked = faces.faceOfPatch[e] != f && faces.faceOfPatch[r] != f &&
          sr::blocksEverySegment(outline, count, corners(pr), pr.normal, corners(pe), pe.normal,
            scene.selfHitOffset());
      }
      for (int q = 0; q < patches && !blocked; ++q)
      {
        int count = 0;
        const sr::Vec3* outline = scene.outline(q, count);
        blocked = q != e && q != r && faces.faceOfPatch[q] < 0 && outline &&
          sr::blocksEverySegment(outline, count, corners(pr), pr.normal, corners(pe), pe.normal,
            scene.selfHitOffset());
      }
      if (!blocked)
      {
        continue;
      }
      ++closed;
      const sr::BlockerPolygons everything = srtest::everyTriangleBut(scene, e, r);
      for (int k = 0; k < 8; ++k)
      {
        double u = unit(rng), v = unit(rng);
        if (u + v > 1)
        {
          u = 1 - u;
          v = 1 - v;
        }
        const int t = pr.firstTriangle + (k % pr.triangleCount);
        const sr::Vec3 x = scene.vertex(t, 0) * (1 - u - v) + scene.vertex(t, 1) * u + scene.vertex(t, 2) * v;
        // Dark to rounding: the many triangles' cuts leave dust of 1e-32.
        const double open = sr::pointToPatch(scene, e, x, pr.normal);
        EXPECT_LE(sr::visiblePointToPatch(scene, e, x, pr.normal, everything, scene.selfHitOffset(), work),
          1e-12 * open) << "pair " << e << " -> " << r;
        lit += open > 0;
      }
    }
  }
  EXPECT_GT(closed, 100);
  EXPECT_GT(lit, 400);
}

namespace
{

// Rectangle [x0, x1] x [y0, y1] at height z, counter-clockwise seen from above.
std::vector<sr::Vec3> rectangle(double x0, double y0, double x1, double y1, double z)
{
  return { { x0, y0, z }, { x1, y0, z }, { x1, y1, z }, { x0, y1, z } };
}

bool together(const std::vector<std::vector<sr::Vec3>>& blockers, const std::vector<sr::Vec3>& a,
  const std::vector<sr::Vec3>& b, double spread = 0)
{
  std::vector<const sr::Vec3*> corners;
  std::vector<int> counts;
  for (const std::vector<sr::Vec3>& p : blockers)
  {
    corners.push_back(p.data());
    counts.push_back(static_cast<int>(p.size()));
  }
  return sr::coplanarBlockersCloseEverySegment(
    corners, counts, sr::Vec3(0, 0, 1), spread, a, sr::Vec3(0, 0, 1), b, sr::Vec3(0, 0, -1), 1e-9);
}

} // namespace

// Several blockers in one plane, none closing the shaft alone: together they do when
// their union covers every crossing by the margin, and not when a gap, a missing piece
// or a flush edge lets segments by.
TEST(FullyBlocked, CoplanarBlockersTogether)
{
  const std::vector<sr::Vec3> a = square(0), b = square(2);
  const double lo = -0.01, hi = 1.01;
  const std::vector<std::vector<sr::Vec3>> quarters = { rectangle(lo, lo, 0.5, 0.5, 1),
    rectangle(0.5, lo, hi, 0.5, 1), rectangle(0.5, 0.5, hi, hi, 1), rectangle(lo, 0.5, 0.5, hi, 1) };
  for (const std::vector<sr::Vec3>& q : quarters)
  {
    EXPECT_FALSE(sr::blocksEverySegment(q.data(), 4, a, sr::Vec3(0, 0, 1), b, sr::Vec3(0, 0, -1), 1e-9));
  }
  EXPECT_TRUE(together(quarters, a, b));
  // Any order, either winding.
  std::vector<std::vector<sr::Vec3>> shuffled = { quarters[2], quarters[0], quarters[3], quarters[1] };
  std::reverse(shuffled[1].begin(), shuffled[1].end());
  EXPECT_TRUE(together(shuffled, a, b));
  // Three of the four: the segments through the missing quarter get by.
  EXPECT_FALSE(together({ quarters[0], quarters[1], quarters[2] }, a, b));
  // T-junctions: the left half whole, the right half in two, corners not shared.
  EXPECT_TRUE(together({ rectangle(lo, lo, 0.5, hi, 1), quarters[1], quarters[2] }, a, b));
  // Overlapping blockers cover as well as touching ones.
  EXPECT_TRUE(together({ rectangle(lo, lo, 0.7, hi, 1), rectangle(0.3, lo, hi, hi, 1) }, a, b));
  // A real gap, however thin against the squares (1e-6), is not rounding.
  EXPECT_FALSE(together({ rectangle(lo, lo, 0.5, hi, 1), rectangle(0.5 + 1e-6, lo, hi, hi, 1) }, a, b));
  // The union exactly the squares' size: the segments along the edges graze it.
  EXPECT_FALSE(together({ rectangle(0, 0, 0.5, 1, 1), rectangle(0.5, 0, 1, 1, 1) }, a, b));
  // A slit between two blockers. The corner-to-corner segments cross the plane at 0, 0.5
  // and 1 on each axis, all on a blocker; the slit lies between them, and the segments
  // through it get by.
  EXPECT_FALSE(together({ rectangle(lo, lo, 0.24, hi, 1), rectangle(0.26, lo, hi, hi, 1) }, a, b));
  EXPECT_TRUE(together({ rectangle(lo, lo, 0.26, hi, 1), rectangle(0.24, lo, hi, hi, 1) }, a, b));
  // Both patches on one side of the plane: nothing between them.
  EXPECT_FALSE(together(quarters, a, square(0.5)));
  // Blockers off the plane by rounding are allowed for; by 1e-3 (steps a slanted ray
  // could pass between), the proof refuses.
  EXPECT_TRUE(together(quarters, a, b, 1e-16));
  std::vector<std::vector<sr::Vec3>> stepped = quarters;
  for (sr::Vec3& p : stepped[1])
  {
    p.z += 1e-3;
  }
  EXPECT_FALSE(together(stepped, a, b, 1e-3));
}

// A wall of three slabs around a door (partitionedRoom's partitions): pairs whose shaft
// crosses the wall where two slabs meet are closed by the slabs together. Every pair the
// solver calls closed has every sampled segment blocked, by the brute-force test against
// every triangle; more pairs are closed than any one blocker closes.
TEST(FullyBlocked, PairsClosedBySlabsTogetherAreBlockedEverywhere)
{
  const sr::Scene scene = srtest::buildScene(sr::partitionedRoom(2, 4));
  sr::RadiosityOptions options;
  options.visibility = sr::VisibilityMode::Shaft;
  options.estimator = sr::VisibilityEstimator::Sampled;
  const sr::Transport transport(scene, sr::transportOptions(options));
  const sr::TransportProbe probe(transport);
  sr::PairScratch scratch;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0, 1);
  auto pointOn = [&](const sr::Patch& p) {
    double u = unit(rng), v = unit(rng);
    if (u + v > 1)
    {
      u = 1 - u;
      v = 1 - v;
    }
    const int t = p.firstTriangle + static_cast<int>(unit(rng) * p.triangleCount) % p.triangleCount;
    return scene.vertex(t, 0) * (1 - u - v) + scene.vertex(t, 1) * u + scene.vertex(t, 2) * v;
  };
  const int patches = static_cast<int>(scene.patches().size());
  int closed = 0, closedByOne = 0, segments = 0;
  for (int e = 0; e < patches; ++e)
  {
    for (int r = e + 1; r < patches; ++r)
    {
      sr::VisibilityStats stats;
      if (probe.shaftProof(e, r, scratch, stats) != sr::TransportProbe::ShaftProof::Blocked)
      {
        continue;
      }
      ++closed;
      const sr::Patch &pe = scene.patches()[e], &pr = scene.patches()[r];
      // Whether one polygon alone would have done it.
      const sr::BlockerPolygons& polygons = scratch.visibility.polygons;
      const sr::ProofScratch& proof = scratch.visibility.proof;
      for (int k = 0; k < polygons.size(); ++k)
      {
        if (sr::blocksEverySegment(&polygons.corners[polygons.starts[k]],
              polygons.starts[k + 1] - polygons.starts[k], proof.fromCorners, transport.integratedSide(e, r) == e ? pe.normal : pr.normal,
              proof.toCorners, transport.integratedSide(e, r) == e ? pr.normal : pe.normal, scene.selfHitOffset()))
        {
          ++closedByOne;
          break;
        }
      }
      for (int k = 0; k < 16; ++k)
      {
        const sr::ShadowSegment s = sr::makeShadowSegment(
          pointOn(pr), pr.normal, pointOn(pe), pe.normal, scene.selfHitOffset(), r, e);
        if (s.tMin < s.tMax)
        {
          ++segments;
          EXPECT_TRUE(sr::occludedByAllObjects(scene, s)) << "pair " << e << " - " << r;
        }
      }
    }
  }
  EXPECT_GT(closed, closedByOne + 100) << "the slabs together close pairs";
  EXPECT_GT(segments, 10000);
  std::cout << "  " << patches << " patches: " << closed << " pairs closed, " << closedByOne
            << " of them by one blocker; " << segments << " segments all blocked\n";
}

// A row of pairs tries the polygon that closed the previous pair's shaft before walking
// its own (PairVisibility's recentCloser): pairs behind one wall come in runs. Each pair
// gets bit for bit the factor and error it gets alone, with nothing recent, where its
// own walk and one-blocker proof decide; and the shortcut answers some of them.
TEST(FullyBlocked, ThePreviousPairsCloserAnswersAsTheWalkWould)
{
  for (const sr::SceneInput& in : { sr::partitionedRoom(2, 3), sr::urbanCanopy(300) })
  {
    const sr::Scene scene = srtest::buildScene(in);
    const sr::RadiosityOptions options;
    const sr::Transport transport(scene, sr::transportOptions(options));
    const int n = static_cast<int>(scene.patches().size());
    sr::VisibilityStats inRow, alone;
    std::int64_t compared = 0;
    for (int i = 0; i < n; ++i)
    {
      sr::PairScratch row;
      for (int j = i + 1; j < n; ++j)
      {
        sr::PairScratch fresh;
        const sr::PairFactor a = transport.pairFormFactor(j, i, transport.pairTolerance(), row, inRow);
        const sr::PairFactor b = transport.pairFormFactor(j, i, transport.pairTolerance(), fresh, alone);
        ASSERT_EQ(a.value, b.value) << "pair " << i << ", " << j;
        ASSERT_EQ(a.error, b.error) << "pair " << i << ", " << j;
        ++compared;
      }
    }
    EXPECT_EQ(inRow.shaftsFullyBlocked, alone.shaftsFullyBlocked);
    EXPECT_EQ(alone.pairsClosedByRecentBlocker, 0);
    EXPECT_GT(inRow.pairsClosedByRecentBlocker, 0);
    EXPECT_LT(inRow.shaftsBuilt, alone.shaftsBuilt);
    std::cout << "  " << n << " patches, " << compared << " pairs: "
              << inRow.pairsClosedByRecentBlocker << " of " << inRow.shaftsFullyBlocked
              << " closed shafts answered by the previous pair's closer\n";
  }
}
