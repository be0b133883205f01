// The solver's front door (sr::solveRadiosity): it refuses options outside their limits
// (OptionLimits.h) and scenes it cannot solve with a message, and its progress callback
// can abort a solve.
#include "Executor.h"
#include "OptionLimits.h"
#include "Radiosity.h"
#include "Scene.h"
#include "Sampling.h"
#include "SceneLibrary.h"
#include "UnitTestSupport.h"

#include <gtest/gtest.h>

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
