// FullyBlocked: a shaft closed by one convex blocker gets the factor 0 without rays or
// receiver points, and the same numbers as the modes that have no shaft.
#include "Executor.h"
#include "ExactVisibility.h"
#include "FullyBlocked.h"
#include "Radiosity.h"
#include "SceneLibrary.h"
#include "UnitTestSupport.h"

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
