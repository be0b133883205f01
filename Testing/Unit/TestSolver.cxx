// The solver's front door (sr::solveRadiosity): it refuses options outside their limits
// (OptionLimits.h) and scenes it cannot solve with a message, and its progress callback
// can abort a solve.
#include "base/Executor.h"
#include "kernels/Sampling.h"
#include "OptionLimits.h"
#include "Radiosity.h"
#include "scene/Scene.h"
#include "scene/SceneLibrary.h"
#include "IndependentReferences.h"
#include "output/FormFactorExport.h"
#include "UnitTestSupport.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <limits>
#include <string>

using srtest::goodInput;

// --- The solver's refusals ----------------------------------------------------------------
TEST(Solver, RefusesBadOptionsAndDarkScenes)
{
  sr::Scene scene;
  std::string error;
  ASSERT_TRUE(scene.build(goodInput(), error)) << error;
  sr::Executor executor;
  auto expectError = [&](const sr::Scene& s, const sr::RadiosityOptions& o, const char* what) {
    const sr::RadiosityResult r = sr::solveRadiosity(s, o, executor);
    EXPECT_FALSE(r.ok) << what;
    EXPECT_FALSE(r.error.empty()) << what;
    EXPECT_TRUE(r.radiosity.empty()) << what;
    std::cout << "  " << what << ": \"" << r.error << "\"\n";
  };
  {
    const sr::RadiosityResult r = sr::solveRadiosity(scene, sr::RadiosityOptions{}, executor);
    EXPECT_TRUE(r.ok) << r.error;
    EXPECT_TRUE(r.error.empty());
  }
  for (const int samples : { 2, 0, 4, 5, 8, -1 })
  {
    sr::RadiosityOptions o;
    o.receiverSamples = samples;
    expectError(scene, o, ("receiverSamples " + std::to_string(samples)).c_str());
  }
  for (const double tol : { 0.0, -1e-3, 1.0, std::numeric_limits<double>::quiet_NaN() })
  {
    sr::RadiosityOptions o;
    o.tolerance = tol;
    expectError(scene, o, ("tolerance " + std::to_string(tol)).c_str());
  }
  {
    sr::RadiosityOptions o;
    o.emitterSamples = 0;
    expectError(scene, o, "emitterSamples 0");
  }
  {
    sr::RadiosityOptions o;
    o.maxIterations = -1;
    expectError(scene, o, "maxIterations -1");
  }
  {
    sr::SceneInput dark = goodInput();
    dark.emission = { 0, 0 };
    sr::Scene darkScene;
    ASSERT_TRUE(darkScene.build(dark, error)) << error;
    expectError(darkScene, sr::RadiosityOptions{}, "no emission");
    sr::RadiosityOptions gathering;
    gathering.solver = sr::SolverKind::Gathering;
    expectError(darkScene, gathering, "no emission, gathering");
  }
  {
    const sr::Scene empty;
    expectError(empty, sr::RadiosityOptions{}, "empty scene");
  }
}

TEST(Solver, ProgressCallbackCanAbort)
{
  sr::Scene scene;
  std::string error;
  ASSERT_TRUE(scene.build(sr::clutteredRoom(4, 2, 1), error)) << error;
  sr::Executor executor;
  int calls = 0;
  for (const sr::SolverKind solver : { sr::SolverKind::ProgressiveRefinement, sr::SolverKind::Gathering })
  {
    sr::RadiosityOptions o;
    o.solver = solver;
    const sr::RadiosityResult r = sr::solveRadiosity(scene, o, executor, [&](double p) {
      EXPECT_GE(p, 0);
      EXPECT_LE(p, 1);
      ++calls;
      return false;
    });
    // Aborted at the first report (if the solve reported at all before finishing).
    if (calls > 0)
    {
      EXPECT_TRUE(r.aborted);
      EXPECT_FALSE(r.ok);
      EXPECT_TRUE(r.radiosity.empty());
    }
  }
  EXPECT_GT(calls, 0);
}

// Every receiver sample count OptionLimits.h allows has a quadrature rule, and no other.
TEST(Solver, AllowedReceiverSamplesAreTheQuadratureRules)
{
  for (int n = -2; n <= 12; ++n)
  {
    EXPECT_EQ(sr::limits::isAllowedReceiverSamples(n), sr::isSupportedReceiverSampleCount(n)) << n;
    EXPECT_TRUE(sr::limits::isAllowedReceiverSamples(sr::limits::roundUpReceiverSamples(n))) << n;
  }
}

// Two facing comb-shaped polygons of 6000 vertices each: their one pair's contour
// integral, over the two boundaries, takes about 6 s on one thread (quadratic in the
// teeth), with no block boundary inside it. An abort asked for by the progress callback
// after 0.3 s must still stop the solve within a second, by either solver and on one
// thread or two: the callback keeps being asked from the calling thread while the pair
// runs, and the pair stops at its next check.
TEST(Solver, AnAbortStopsOneLongPairWithinASecond)
{
  sr::SceneInput in;
  const int teeth = 3000;
  for (int side = 0; side < 2; ++side)
  {
    const std::int64_t base = static_cast<std::int64_t>(in.points.size());
    for (int k = 0; k <= 2 * teeth; ++k)
    {
      in.points.push_back({ double(k) / (2 * teeth), k % 2 ? 1.0 : 0.8, double(side) });
    }
    in.points.push_back({ 1, 0, double(side) });
    in.points.push_back({ 0, 0, double(side) });
    const std::int64_t m = static_cast<std::int64_t>(in.points.size()) - base;
    std::vector<std::int64_t> polygon;
    for (std::int64_t k = 0; k < m; ++k)
    {
      polygon.push_back(base + (side == 1 ? k : m - 1 - k)); // facing each other
    }
    in.polygons.push_back(polygon);
    in.emission.push_back(side == 0 ? 1.0 : 0.0);
    in.reflectance.push_back(0.5);
  }
  const sr::Scene scene = srtest::buildScene(in);
  ASSERT_GT(scene.patches()[0].triangleCount, 5000);
  int corners = 0;
  ASSERT_NE(scene.boundary(0, corners), nullptr) << "the long pair is the boundaries' integral";
  for (const sr::SolverKind solver : { sr::SolverKind::Gathering, sr::SolverKind::ProgressiveRefinement })
  {
    for (const int threads : { 1, 2 })
    {
      sr::RadiosityOptions options;
      options.solver = solver;
      sr::Executor executor;
      executor.threads = threads;
      const auto start = std::chrono::steady_clock::now();
      auto seconds = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      };
      int calls = 0;
      const sr::RadiosityResult res = sr::solveRadiosity(scene, options, executor, [&](double) {
        ++calls;
        return seconds() < 0.3;
      });
      const double took = seconds();
      EXPECT_TRUE(res.aborted) << sr::toString(solver) << ", " << threads << " threads";
      EXPECT_FALSE(res.ok);
      EXPECT_TRUE(res.radiosity.empty());
      EXPECT_LT(took, 1.3) << sr::toString(solver) << ", " << threads << " threads";
      std::cout << "  " << sr::toString(solver) << ", " << threads << " threads: stopped after "
                << took << " s, " << calls << " progress calls\n";
    }
  }
}

// Progressive refinement whose rows do not fit the row cache still counts their
// form-factor errors: noted as each row shoots, with what it shot. With no cache at all
// the rows and the answer are the very same as with the whole cache; the error estimate
// may only be a little lower (what was shot against the final radiosity) and the row
// sums of the shooters are known in both.
TEST(Solver, ProgressiveErrorCountsRowsTheCacheDidNotKeep)
{
  const sr::Scene scene = srtest::buildScene(sr::clutteredRoom(12, 3));
  sr::RadiosityOptions options;
  options.solver = sr::SolverKind::ProgressiveRefinement;
  options.estimator = sr::VisibilityEstimator::Sampled;
  options.maxSubdivision = 2;
  sr::Executor executor;
  executor.threads = 2;
  const sr::RadiosityResult cached = sr::solveRadiosity(scene, options, executor);
  options.formFactorCacheBytes = 0;
  const sr::RadiosityResult uncached = sr::solveRadiosity(scene, options, executor);
  ASSERT_TRUE(cached.ok && uncached.ok) << cached.error << uncached.error;
  ASSERT_EQ(cached.radiosity, uncached.radiosity);
  double sumCached = 0, sumUncached = 0;
  for (std::size_t k = 0; k < cached.radiosityError.size(); ++k)
  {
    sumCached += cached.radiosityError[k];
    sumUncached += uncached.radiosityError[k];
    EXPECT_LE(uncached.radiosityError[k], cached.radiosityError[k] * (1 + 1e-9) + 1e-300) << k;
  }
  EXPECT_GT(sumUncached, 0.9 * sumCached);
  EXPECT_GE(uncached.errorEstimate, 0.9 * cached.errorEstimate);
  int shooters = 0;
  for (std::size_t i = 0; i < cached.rowSum.size(); ++i)
  {
    EXPECT_EQ(cached.rowSum[i] < 0, uncached.rowSum[i] < 0) << i;
    if (cached.rowSum[i] >= 0)
    {
      ++shooters;
      EXPECT_NEAR(cached.rowSum[i], uncached.rowSum[i], 1e-12) << i;
    }
  }
  EXPECT_GT(shooters, 10);
}

// A pair with more blocker polygons than the one-by-one cut takes is cut by the union
// of its shadows: exact too, so the Exact estimator casts no ray anywhere. The cluttered
// room has such pairs (counted), the Cornell box none.
TEST(Solver, CrowdedPairsAreCutExactly)
{
  sr::Executor executor;
  executor.threads = 2;
  const sr::RadiosityResult cornell =
    sr::solveRadiosity(srtest::buildScene(sr::cornellBox(3)), sr::RadiosityOptions{}, executor);
  ASSERT_TRUE(cornell.ok) << cornell.error;
  EXPECT_EQ(cornell.visibility.crowdedPairs, 0);
  const sr::RadiosityResult room =
    sr::solveRadiosity(srtest::buildScene(sr::clutteredRoom(40, 4)), sr::RadiosityOptions{}, executor);
  ASSERT_TRUE(room.ok) << room.error;
  EXPECT_GT(room.visibility.crowdedPairs, 0);
  EXPECT_EQ(room.visibility.raysCast, 0);
}

// A solve whose own PowerErrorEstimate misses TargetError says so, with the number of
// pairs stopped at the depth limit; one within its target says nothing.
TEST(Solver, ShortOfTargetIsAnnounced)
{
  sr::Executor executor;
  executor.threads = 2;
  const sr::Scene scene = srtest::buildScene(sr::cornellBox(3));
  auto shortWarnings = [](const sr::RadiosityResult& r) {
    std::vector<std::string> said;
    for (const std::string& w : r.warnings)
    {
      if (w.find("PairsShortOfTarget") != std::string::npos)
      {
        said.push_back(w);
      }
    }
    return said;
  };
  sr::RadiosityOptions loose;
  loose.targetError = 1e-2;
  const sr::RadiosityResult met = sr::solveRadiosity(scene, loose, executor);
  ASSERT_TRUE(met.ok) << met.error;
  EXPECT_LT(met.powerErrorEstimate, loose.targetError);
  EXPECT_TRUE(shortWarnings(met).empty());
  sr::RadiosityOptions shallow;
  shallow.maxSubdivision = 1;
  const sr::RadiosityResult missed = sr::solveRadiosity(scene, shallow, executor);
  ASSERT_TRUE(missed.ok) << missed.error;
  EXPECT_GT(missed.powerErrorEstimate, shallow.targetError);
  EXPECT_GT(missed.visibility.pairsShortOfTarget(), 0);
  const std::vector<std::string> said = shortWarnings(missed);
  ASSERT_EQ(said.size(), 1u);
  EXPECT_NE(said[0].find(std::to_string(missed.visibility.pairsShortOfTarget()) + " of "), std::string::npos) << said[0];
  EXPECT_NE(said[0].find("MaxSubdivision 1"), std::string::npos) << said[0];
  // The share they hold: of the pairs' summed error, which the stored matrix holds twice
  // (A_i dF_ij in row i, the same in row j), with each float's rounding (2^-24 of its
  // value), so its row sums' errors add up to it twice and that rounding.
  const sr::VisibilityStats& v = missed.visibility;
  double rows = 0, rounding = 0;
  for (std::size_t i = 0; i < scene.patches().size(); ++i)
  {
    rows += scene.patches()[i].area * missed.rowSumError[i];
    rounding += 6.0e-8 * scene.patches()[i].area * missed.rowSum[i];
  }
  EXPECT_NEAR(2 * v.pairError + rounding, rows, 1e-6 * rows);
  EXPECT_GT(v.pairErrorShortOfTarget, 0);
  EXPECT_LE(v.pairErrorShortOfTarget, v.pairError);
  char share[32];
  std::snprintf(share, sizeof share, "hold %.3g%% of", 100 * v.shortOfTargetShare());
  EXPECT_NE(said[0].find(share), std::string::npos) << said[0];
  // Within its target, fewer pairs stop short, and they hold less of the error.
  EXPECT_LT(met.visibility.shortOfTargetShare(), v.shortOfTargetShare());
}

// An open scene under a bright sky: two parallel unit squares a unit apart, neither
// emitting, each seeing the other with the closed-form factor F and the sky with 1 - F.
// By symmetry B = rho (F B + (1 - F) S), so B = rho (1 - F) S / (1 - rho F), and the
// irradiance is F B + (1 - F) S. Only the gathering solver takes a sky.
TEST(Solver, ABrightSkyLightsAnOpenScene)
{
  sr::SceneInput in = srtest::goodInput();
  in.emission = { 0, 0 };
  const sr::Scene scene = srtest::buildScene(in);
  sr::Executor executor;
  sr::RadiosityOptions options;
  options.solver = sr::SolverKind::Gathering;
  options.skyRadiosity = 2.5;
  options.targetError = 1e-5;
  const sr::RadiosityResult r = sr::solveRadiosity(scene, options, executor);
  ASSERT_TRUE(r.ok) << r.error;
  const double F = srref::parallelRectangles(1, 1, 1), rho = 0.5, S = options.skyRadiosity;
  const double B = rho * (1 - F) * S / (1 - rho * F);
  for (int i = 0; i < 2; ++i)
  {
    EXPECT_NEAR(r.radiosity[i], B, 1e-6 * S) << i;
    EXPECT_NEAR(r.irradiance[i], F * B + (1 - F) * S, 1e-6 * S) << i;
    EXPECT_LE(std::fabs(r.radiosity[i] - B), r.radiosityError[i] + 1e-9 * S) << i;
  }
  options.solver = sr::SolverKind::ProgressiveRefinement;
  const sr::RadiosityResult refused = sr::solveRadiosity(scene, options, executor);
  EXPECT_FALSE(refused.ok);
  EXPECT_NE(refused.error.find("Gathering"), std::string::npos) << refused.error;
  options.skyRadiosity = -1;
  options.solver = sr::SolverKind::Gathering;
  EXPECT_FALSE(sr::solveRadiosity(scene, options, executor).ok);
}

// An obstruction (View3D's obstruction-only surface) blocks as the same polygon would as
// a patch, but has no radiosity and no form factor to or from it, and no row or column
// in an export.
TEST(Solver, ObstructionsBlockButTakeNoPart)
{
  sr::SceneInput in = srtest::goodInput();
  const std::int64_t first = static_cast<std::int64_t>(in.points.size());
  for (const sr::Vec3& p : { sr::Vec3{ 0.3, 0.3, 0.5 }, sr::Vec3{ 0.3, 0.8, 0.5 }, sr::Vec3{ 0.8, 0.8, 0.5 },
         sr::Vec3{ 0.8, 0.3, 0.5 } })
  {
    in.points.push_back(p);
  }
  in.polygons.push_back({ first, first + 1, first + 2, first + 3 }); // facing down
  in.emission.push_back(0);
  in.reflectance.push_back(0.5);
  sr::Executor executor;
  sr::RadiosityOptions options;
  options.solver = sr::SolverKind::Gathering;
  options.keepFormFactors = true;
  const sr::RadiosityResult patch = sr::solveRadiosity(srtest::buildScene(in), options, executor);
  in.obstruction = { 0, 0, 1 };
  in.emission.back() = 5; // not read
  const sr::Scene scene = srtest::buildScene(in);
  const sr::RadiosityResult blocked = sr::solveRadiosity(scene, options, executor);
  ASSERT_TRUE(patch.ok && blocked.ok) << patch.error << blocked.error;
  EXPECT_GT(patch.radiosity[2], 0);
  EXPECT_EQ(blocked.radiosity[2], 0);
  const auto G = [](const sr::RadiosityResult& r, int i, int j) { return r.areaFormFactors.at(i, j); };
  EXPECT_EQ(G(blocked, 0, 1), G(patch, 0, 1)); // blocked as the patch blocked
  EXPECT_LT(G(blocked, 0, 1), 0.9 * srref::parallelRectangles(1, 1, 1));
  EXPECT_GT(G(patch, 0, 2), 0); // the floor sees the plate's face
  for (int k = 0; k < 2; ++k)
  {
    EXPECT_EQ(G(blocked, k, 2), 0);
    EXPECT_EQ(G(blocked, 2, k), 0);
  }
  const sr::FormFactorPatches exported = sr::formFactorPatches(scene, 0);
  ASSERT_EQ(exported.patch, (std::vector<int>{ 0, 1 }));
  const sr::SparseMatrix sub = sr::exportedSubmatrix(exported, blocked.areaFormFactors);
  EXPECT_EQ(srtest::denseValues(sub), (std::vector<float>{ G(blocked, 0, 0), G(blocked, 0, 1), G(blocked, 1, 0), G(blocked, 1, 1) }));
}

// A stored matrix that is not positive definite (rows summing past 1 / rho, here made
// so by hand through a kept matrix) breaks the conjugate gradients down: the solve says
// so, scales the rows above 1 down to 1 and solves again, to a finite, non-negative
// answer within its tolerance whose estimate carries what the scaling moved.
TEST(Solver, ABreakdownScalesTheRowsAndSolvesAgain)
{
  const sr::Scene scene = srtest::buildScene(srtest::goodInput()); // rho 0.5 both
  sr::Executor executor;
  sr::RadiosityOptions options;
  options.solver = sr::SolverKind::Gathering;
  options.keepMatrix = true;
  const sr::RadiosityResult first = sr::solveRadiosity(scene, options, executor);
  ASSERT_TRUE(first.ok && first.keptMatrix) << first.error;
  auto bad = std::make_shared<sr::KeptMatrix>(*first.keptMatrix);
  // F_01 = F_10 = 3: rows past 1 / rho (the pair's two entries, one in each row).
  ASSERT_EQ(bad->areaFactors.entries(), 2u);
  bad->areaFactors.value[0] = bad->areaFactors.value[1] = 3.0f;
  options.reuseMatrix = bad;
  const sr::RadiosityResult r = sr::solveRadiosity(scene, options, executor);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_TRUE(r.matrixReused);
  int said = 0;
  for (const std::string& w : r.warnings)
  {
    said += w.find("broke down") != std::string::npos && w.find("scaled down") != std::string::npos;
  }
  EXPECT_EQ(said, 1);
  EXPECT_LE(r.residual, options.tolerance);
  for (int i = 0; i < 2; ++i)
  {
    EXPECT_TRUE(std::isfinite(r.radiosity[i]) && r.radiosity[i] >= 0) << r.radiosity[i];
    EXPECT_LE(r.rowSum[i], 1 + 1e-6);
    EXPECT_GT(r.radiosityError[i], 0.1 * r.radiosity[i]) << "the scaling moved the factor by 2";
  }
}

// ClosureCorrection scales the gathering solver's stored matrix; progressive refinement
// has none to scale: the result says whether it was applied, and warns when it was not.
TEST(Solver, ClosureCorrectionSaysWhetherItWasApplied)
{
  const sr::Scene scene = srtest::buildScene(sr::clutteredFurnace(0.5, 0.01, 2, 2));
  sr::Executor executor;
  for (const sr::SolverKind solver : { sr::SolverKind::Gathering, sr::SolverKind::ProgressiveRefinement })
  {
    sr::RadiosityOptions options;
    options.solver = solver;
    options.closureCorrection = true;
    options.estimator = sr::VisibilityEstimator::Sampled;
    options.maxSubdivision = 1;
    const sr::RadiosityResult r = sr::solveRadiosity(scene, options, executor);
    ASSERT_TRUE(r.ok) << r.error;
    int said = 0;
    for (const std::string& w : r.warnings)
    {
      said += w.find("ClosureCorrection was not applied") != std::string::npos;
    }
    const bool gathering = solver == sr::SolverKind::Gathering;
    EXPECT_EQ(r.closureCorrected, gathering) << sr::toString(solver);
    EXPECT_EQ(said, gathering ? 0 : 1) << sr::toString(solver);
  }
}

// The stored matrix's rows go to whichever thread is free, and each starts with caches
// that forget earlier rows: the values, their errors, every counter and the pairs' summed
// errors are then the same on one thread and on three. A canopy, whose rows differ in
// cost, under the exact cut (where blocks of hidden pairs settle every closed pair) and
// in Sampled mode (where the shadow cache counts rays), and a room of boxes under the
// exact cut (no hidden blocks: the recent blocker closes pairs).
TEST(Solver, StoredRowsCountTheSameOnAnyThreadCount)
{
  enum class Cache
  {
    HiddenBlocks,
    Rays,
    RecentBlocker
  };
  struct Case
  {
    sr::SceneInput input;
    sr::VisibilityEstimator estimator;
    Cache counted;
  };
  const Case cases[] = { { sr::urbanCanopy(300), sr::VisibilityEstimator::Exact, Cache::HiddenBlocks },
    { sr::urbanCanopy(300), sr::VisibilityEstimator::Sampled, Cache::Rays },
    { sr::densityRoom(40), sr::VisibilityEstimator::Exact, Cache::RecentBlocker } };
  for (const Case& c : cases)
  {
    const sr::Scene scene = srtest::buildScene(c.input);
    sr::RadiosityOptions options;
    options.solver = sr::SolverKind::Gathering;
    options.estimator = c.estimator;
    options.keepFormFactors = true;
    sr::RadiosityResult r[2];
    for (int k = 0; k < 2; ++k)
    {
      sr::Executor executor;
      executor.threads = k == 0 ? 1 : 3;
      r[k] = sr::solveRadiosity(scene, options, executor);
      ASSERT_TRUE(r[k].ok) << r[k].error;
    }
    EXPECT_EQ(r[0].radiosity, r[1].radiosity);
    EXPECT_EQ(r[0].radiosityError, r[1].radiosityError);
    EXPECT_EQ(r[0].areaFormFactors.value, r[1].areaFormFactors.value);
    EXPECT_EQ(r[0].areaFormFactors.error, r[1].areaFormFactors.error);
    int index = 0;
    for (std::int64_t sr::VisibilityStats::*counter : sr::VisibilityStats::Counters)
    {
      EXPECT_EQ(r[0].visibility.*counter, r[1].visibility.*counter) << "counter " << index++;
    }
    // The pairs' summed errors (doubles, added row by row in a fixed order).
    EXPECT_EQ(r[0].visibility.pairError, r[1].visibility.pairError);
    EXPECT_EQ(r[0].visibility.pairErrorShortOfTarget, r[1].visibility.pairErrorShortOfTarget);
    EXPECT_GT(r[0].visibility.pairError, 0);
    // What the per-thread caches count is there to differ.
    const sr::VisibilityStats& v = r[0].visibility;
    EXPECT_GT(c.counted == Cache::HiddenBlocks ? v.pairsInHiddenBlocks
        : c.counted == Cache::Rays             ? v.raysCast
                                               : v.pairsClosedByRecentBlocker,
      0);
  }
}
