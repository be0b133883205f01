// Blocks of pairs hidden from each other by one blocker or one convex solid, settled
// before their pairs are visited (solve/HiddenClusterPairs). Every pair a block hides is
// integrated on its own by the transport, which must find no light (beyond the exact
// cut's rounding); a wall hides exactly the pairs across it; a room of small boxes, where
// few pairs are closed, is not walked at all; the gathering solve's stored matrix holds
// no entry for a hidden pair; and both pairwise solvers give the radiosity of the pairs
// integrated one by one.
#include "base/Executor.h"
#include "scene/Scene.h"
#include "scene/SceneLibrary.h"
#include "solve/HiddenClusterPairs.h"
#include "Radiosity.h"
#include "transport/Transport.h"
#include "UnitTestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace
{

using sr::Vec3;

// Hidden pairs (i < j) as markHidden gives them, per row.
std::vector<std::vector<int>> hiddenRows(const sr::Scene& scene, const sr::HiddenClusterPairs& hidden)
{
  const std::size_t n = scene.patches().size();
  std::vector<unsigned> marks(n, 0);
  std::vector<std::vector<int>> rows(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    hidden.markHidden(int(i), marks, unsigned(i + 1));
    for (std::size_t j = i + 1; j < n; ++j)
    {
      if (marks[j] == unsigned(i + 1))
      {
        rows[i].push_back(int(j));
      }
    }
  }
  return rows;
}

} // namespace

TEST(HiddenClusterPairs, EveryHiddenPairIsDarkByItsOwnIntegral)
{
  // Buildings of varying height on a meshed ground: streets hidden from streets.
  const sr::Scene scene = srtest::buildScene(sr::urbanCanopy(600));
  sr::Executor executor;
  executor.threads = 2;
  const sr::HiddenClusterPairs hidden(scene, executor);
  const sr::HiddenClusterStats& stats = hidden.stats();
  EXPECT_GE(stats.sampleClosedShare, sr::HiddenClusterPairs::MinimumSampleShare);
  ASSERT_GT(stats.blocks, 100);
  const std::vector<std::vector<int>> rows = hiddenRows(scene, hidden);
  const sr::Transport transport(scene, sr::transportOptions(sr::RadiosityOptions{}));
  sr::PairScratch scratch;
  sr::VisibilityStats pairStats;
  std::int64_t marked = 0, facing = 0, lit = 0;
  double largest = 0;
  for (std::size_t i = 0; i < rows.size(); ++i)
  {
    for (const int j : rows[i])
    {
      ++marked;
      if (sr::Transport::backFacing(scene, int(i), j))
      {
        continue;
      }
      ++facing;
      const sr::PairFactor f = transport.pairFormFactor(j, int(i), transport.pairTolerance(), scratch, pairStats);
      // The exact cut leaves slivers of rounding (measured up to 2e-19 here), not light.
      lit += f.value > 1e-12 ? 1 : 0;
      largest = std::max(largest, f.value);
    }
  }
  // The blocks are disjoint: each hidden pair lies in exactly one.
  EXPECT_EQ(marked, stats.pairs);
  EXPECT_GT(facing, marked / 10) << "the blocks settle little but back-facing pairs";
  EXPECT_EQ(lit, 0) << "pairs a block hides that their own integral finds light between "
                       "(largest factor " << largest << ")";
}

TEST(HiddenClusterPairs, AWallHidesExactlyThePairsAcrossIt)
{
  // Two 4 x 4 grids of unit quads facing each other across x = 0 .. 10, and between them
  // at x = 5 a wall far wider than either.
  sr::SceneInput in;
  const double dark[1] = { 0 }, grey[1] = { 0.5 };
  sr::appendGrid(in, { 0, 0, 0 }, { 0, 4, 0 }, { 0, 4, 4 }, { 0, 0, 4 }, 4, 4, dark, grey);
  sr::appendGrid(in, { 10, 0, 0 }, { 10, 0, 4 }, { 10, 4, 4 }, { 10, 4, 0 }, 4, 4, dark, grey);
  sr::appendGrid(in, { 5, -10, -10 }, { 5, 14, -10 }, { 5, 14, 14 }, { 5, -10, 14 }, 1, 1, dark, grey);
  const sr::Scene scene = srtest::buildScene(in);
  ASSERT_EQ(scene.patches().size(), 33u);
  const sr::HiddenClusterPairs hidden(scene, sr::Executor{});
  const std::vector<std::vector<int>> rows = hiddenRows(scene, hidden);
  std::int64_t across = 0, other = 0;
  for (std::size_t i = 0; i < rows.size(); ++i)
  {
    for (const int j : rows[i])
    {
      (i < 16 && j >= 16 && j < 32 ? across : other) += 1;
    }
  }
  EXPECT_EQ(across, 16 * 16);
  EXPECT_EQ(other, 0) << "a pair with the wall, or within one grid, marked hidden";
  EXPECT_EQ(hidden.stats().pairs, 16 * 16);
}

TEST(HiddenClusterPairs, ARoomOfSmallBoxesIsNotWalked)
{
  // Few pairs there are closed by one blocker: the sample says so, and no block is tried.
  const sr::Scene scene = srtest::buildScene(sr::densityRoom(40));
  const sr::HiddenClusterPairs hidden(scene, sr::Executor{});
  EXPECT_LT(hidden.stats().sampleClosedShare, sr::HiddenClusterPairs::MinimumSampleShare);
  EXPECT_EQ(hidden.stats().blocks, 0);
  EXPECT_LE(hidden.stats().tried, 1024);
}

TEST(HiddenClusterPairs, TheStoredMatrixHoldsNoHiddenPair)
{
  const sr::Scene scene = srtest::buildScene(sr::urbanCanopy(300));
  sr::Executor executor;
  executor.threads = 2;
  sr::RadiosityOptions options;
  options.solver = sr::SolverKind::Gathering;
  options.keepFormFactors = true;
  const sr::RadiosityResult r = sr::solveRadiosity(scene, options, executor);
  ASSERT_TRUE(r.ok) << r.error;
  const sr::HiddenClusterPairs hidden(scene, executor);
  ASSERT_GT(hidden.stats().pairs, 0);
  EXPECT_EQ(r.visibility.pairsInHiddenBlocks, hidden.stats().pairs);
  const std::vector<std::vector<int>> rows = hiddenRows(scene, hidden);
  std::int64_t stored = 0;
  for (std::size_t i = 0; i < rows.size(); ++i)
  {
    for (const int j : rows[i])
    {
      stored += r.areaFormFactors.at(i, std::size_t(j)) != 0 || r.areaFormFactors.at(std::size_t(j), i) != 0;
    }
  }
  EXPECT_EQ(stored, 0);
}

TEST(HiddenClusterPairs, BothSolversGiveTheRadiosityOfThePairsVisitedOneByOne)
{
  // Hierarchy mode cuts the same blockers from the same shafts pair by pair, without
  // the blocks: the same radiosity but for the exact cut's rounding on the hidden pairs.
  const sr::Scene scene = srtest::buildScene(sr::urbanCanopy(300));
  for (const sr::SolverKind solver : { sr::SolverKind::Gathering, sr::SolverKind::ProgressiveRefinement })
  {
    sr::RadiosityOptions options;
    options.solver = solver;
    sr::Executor executor;
    executor.threads = 2;
    const sr::RadiosityResult blocks = sr::solveRadiosity(scene, options, executor);
    options.visibility = sr::VisibilityMode::Hierarchy;
    const sr::RadiosityResult pairs = sr::solveRadiosity(scene, options, executor);
    ASSERT_TRUE(blocks.ok && pairs.ok) << blocks.error << pairs.error;
    EXPECT_GT(blocks.visibility.pairsInHiddenBlocks, 0) << sr::toString(solver);
    EXPECT_EQ(pairs.visibility.pairsInHiddenBlocks, 0) << sr::toString(solver);
    EXPECT_LT(blocks.visibility.pointEvaluations, pairs.visibility.pointEvaluations) << sr::toString(solver);
    ASSERT_EQ(blocks.radiosity.size(), pairs.radiosity.size());
    double worst = 0;
    for (std::size_t k = 0; k < pairs.radiosity.size(); ++k)
    {
      worst = std::max(worst, std::fabs(blocks.radiosity[k] - pairs.radiosity[k]) / std::max(1e-300, pairs.radiosity[k]));
    }
    EXPECT_LT(worst, 1e-12) << sr::toString(solver);
  }
}
