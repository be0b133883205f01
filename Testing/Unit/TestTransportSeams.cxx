// The transport's seams for a second (hierarchical) solver: options of its own
// (TransportOptions, transportOptions) and the error tolerance asked per pair
// (Transport::pairFormFactor).
#include "base/Executor.h"
#include "scene/SceneLibrary.h"
#include "transport/Transport.h"
#include "UnitTestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

TEST(TransportSeams, DefaultOptionsAreTheSolvesDefaults)
{
  const sr::TransportOptions own;
  const sr::TransportOptions solve = sr::transportOptions(sr::RadiosityOptions{});
  EXPECT_EQ(own.visibility, solve.visibility);
  EXPECT_EQ(own.estimator, solve.estimator);
  EXPECT_EQ(own.kernel, solve.kernel);
  EXPECT_EQ(own.emitterSamples, solve.emitterSamples);
  EXPECT_EQ(own.receiverSamples, solve.receiverSamples);
  EXPECT_EQ(own.targetError, solve.targetError);
  EXPECT_EQ(own.maxSubdivision, solve.maxSubdivision);
  EXPECT_EQ(own.candidateTreeMin, solve.candidateTreeMin);
  EXPECT_EQ(own.shadowCacheSize, solve.shadowCacheSize);
  EXPECT_TRUE(own.exactCut());
  sr::TransportOptions sampled = own;
  sampled.estimator = sr::VisibilityEstimator::Sampled;
  EXPECT_FALSE(sampled.exactCut());
}

// At pairTolerance() a pair is what the solvers' rows hold, bit for bit; a looser
// tolerance refines each pair no further (its refinement stops at a prefix of the
// tighter one's) and stays within the two error estimates of it.
TEST(TransportSeams, ToleranceIsAskedPerPair)
{
  const sr::Scene scene = srtest::buildScene(sr::cornellBox(4));
  const sr::Transport transport(scene, sr::TransportOptions{});
  sr::Executor executor;
  executor.threads = 1;
  const int n = static_cast<int>(scene.patches().size());
  int emitter = 0;
  while (emitter < n && !(scene.patches()[emitter].emission[0] > 0))
  {
    ++emitter;
  }
  ASSERT_LT(emitter, n);
  std::vector<float> row, error;
  sr::VisibilityStats rowStats;
  transport.formFactorsTo(emitter, row, error, rowStats, executor);
  sr::PairScratch scratch;
  std::int64_t tightPoints = 0, loosePoints = 0;
  int lit = 0;
  for (int j = 0; j < n; ++j)
  {
    sr::VisibilityStats tightStats, looseStats;
    const sr::PairFactor tight =
      transport.pairFormFactor(emitter, j, transport.pairTolerance(), scratch, tightStats);
    EXPECT_EQ(static_cast<float>(tight.value), row[j]) << j;
    EXPECT_EQ(static_cast<float>(tight.error), error[j]) << j;
    const sr::PairFactor loose =
      transport.pairFormFactor(emitter, j, 30 * transport.pairTolerance(), scratch, looseStats);
    EXPECT_LE(looseStats.pointEvaluations, tightStats.pointEvaluations) << j;
    EXPECT_LE(std::fabs(loose.value - tight.value), loose.error + tight.error + 1e-15) << j;
    tightPoints += tightStats.pointEvaluations;
    loosePoints += looseStats.pointEvaluations;
    lit += tight.value > 0 ? 1 : 0;
  }
  EXPECT_GT(lit, n / 4);
  EXPECT_LT(loosePoints, tightPoints) << "the looser tolerance saves points somewhere";
}
