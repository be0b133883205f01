// RadiosityOptions::distribution: several processes (here threads standing in for MPI
// ranks) share the stored matrix's rows and combine them through the sum; each must end
// with the very matrix and answer one process gives alone, and an abort on one must
// reach them all.
#include "base/Executor.h"
#include "Radiosity.h"
#include "scene/SceneLibrary.h"
#include "solve/HiddenClusterPairs.h"
#include "solve/HierarchicalSolver.h"
#include "UnitTestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace
{

// An all-reduce (sum) among `ranks` threads: each call blocks until every rank has made
// its own, then all get the sum. Calls must come in the same order on every rank.
class ThreadSum
{
public:
  explicit ThreadSum(int ranks) : Ranks(ranks) {}
  void sum(int rank, double* values, std::size_t count)
  {
    std::unique_lock<std::mutex> lock(Mutex);
    const long generation = Generation;
    if (Arrived == 0)
    {
      Total.assign(values, values + count);
    }
    else
    {
      for (std::size_t k = 0; k < count; ++k)
      {
        Total[k] += values[k];
      }
    }
    (void)rank;
    if (++Arrived == Ranks)
    {
      Result = Total;
      Arrived = 0;
      ++Generation;
      Changed.notify_all();
    }
    else
    {
      Changed.wait(lock, [&] { return Generation != generation; });
    }
    std::copy(Result.begin(), Result.end(), values);
  }

private:
  int Ranks;
  std::mutex Mutex;
  std::condition_variable Changed;
  std::vector<double> Total, Result;
  int Arrived = 0;
  long Generation = 0;
};

std::vector<sr::RadiosityResult> solveOnRanks(const sr::Scene& scene, sr::RadiosityOptions options,
  int ranks, int abortOnRank = -1, const std::vector<int>& threadsOf = {})
{
  ThreadSum reducer(ranks);
  std::vector<sr::RadiosityResult> results(ranks);
  std::vector<std::thread> threads;
  for (int r = 0; r < ranks; ++r)
  {
    threads.emplace_back([&, r] {
      sr::RadiosityOptions mine = options;
      mine.distribution.rank = r;
      mine.distribution.ranks = ranks;
      mine.distribution.sum = [&reducer, r](double* v, std::size_t n) { reducer.sum(r, v, n); };
      sr::Executor one;
      one.threads = threadsOf.empty() ? 1 : threadsOf[r];
      results[r] = sr::solveRadiosity(scene, mine, one,
        [r, abortOnRank](double) { return r != abortOnRank; });
    });
  }
  for (std::thread& t : threads)
  {
    t.join();
  }
  return results;
}

} // namespace

TEST(DistributedSolve, EveryRankGetsTheSerialAnswerBitForBit)
{
  const sr::Scene scene = srtest::buildScene(sr::clutteredFurnace(0.9, 0.01, 6, 3));
  sr::RadiosityOptions options;
  options.solver = sr::SolverKind::Gathering;
  options.keepMatrix = true; // the rows every rank ends with, errors included
  sr::Executor one;
  one.threads = 1;
  const sr::RadiosityResult serial = sr::solveRadiosity(scene, options, one);
  ASSERT_TRUE(serial.ok && serial.keptMatrix) << serial.error;
  const sr::SparseMatrix& whole = serial.keptMatrix->areaFactors;
  for (int ranks : { 2, 3 })
  {
    const std::vector<sr::RadiosityResult> got = solveOnRanks(scene, options, ranks);
    for (int r = 0; r < ranks; ++r)
    {
      ASSERT_TRUE(got[r].ok && got[r].keptMatrix) << got[r].error;
      const sr::SparseMatrix& mine = got[r].keptMatrix->areaFactors;
      EXPECT_TRUE(mine.rowStart == whole.rowStart && mine.column == whole.column &&
        mine.value == whole.value && mine.error == whole.error)
        << ranks << " ranks, rank " << r << ": not the serial matrix";
      EXPECT_TRUE(got[r].radiosity == serial.radiosity) << ranks << " ranks, rank " << r;
      EXPECT_TRUE(got[r].radiosityError == serial.radiosityError) << ranks << " ranks, rank " << r;
      EXPECT_EQ(got[r].visibility.pairs, serial.visibility.pairs);
      EXPECT_EQ(got[r].visibility.pointEvaluations, serial.visibility.pointEvaluations);
      EXPECT_EQ(got[r].iterations, serial.iterations);
    }
  }
}

// The rows are really shared: in a scene of several blocks of rows, every rank
// integrates some pairs itself, no pair twice, and together all of the serial solve's.
TEST(DistributedSolve, EveryRankIntegratesItsShareOfTheRows)
{
  const sr::Scene scene = srtest::buildScene(sr::clutteredFurnace(0.5, 0.01, 8, 5));
  sr::RadiosityOptions options;
  options.solver = sr::SolverKind::Gathering;
  options.estimator = sr::VisibilityEstimator::Sampled; // the rows' split, not accuracy
  options.maxSubdivision = 1;
  sr::Executor one;
  one.threads = 1;
  const sr::RadiosityResult serial = sr::solveRadiosity(scene, options, one);
  ASSERT_TRUE(serial.ok) << serial.error;
  EXPECT_EQ(serial.pairsHere, serial.visibility.pairs);
  for (int ranks : { 2, 3 })
  {
    const std::vector<sr::RadiosityResult> got = solveOnRanks(scene, options, ranks);
    std::int64_t sum = 0;
    for (int r = 0; r < ranks; ++r)
    {
      ASSERT_TRUE(got[r].ok) << got[r].error;
      EXPECT_GT(got[r].pairsHere, 0) << ranks << " ranks, rank " << r;
      EXPECT_LT(got[r].pairsHere, serial.visibility.pairs) << ranks << " ranks, rank " << r;
      EXPECT_TRUE(got[r].radiosity == serial.radiosity) << ranks << " ranks, rank " << r;
      sum += got[r].pairsHere;
    }
    EXPECT_EQ(sum, serial.visibility.pairs) << ranks << " ranks";
  }
}

TEST(DistributedSolve, AnAbortOnOneRankStopsThemAll)
{
  const sr::Scene scene = srtest::buildScene(sr::clutteredFurnace(0.9, 0.01, 6, 3));
  sr::RadiosityOptions options;
  options.solver = sr::SolverKind::Gathering;
  // Rank 0 aborts at its first progress call; rank 1 (with no block of its own in this
  // small scene, or with some) must stop too, not wait for it.
  const std::vector<sr::RadiosityResult> got = solveOnRanks(scene, options, 2, 0);
  for (const sr::RadiosityResult& r : got)
  {
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(r.aborted);
  }
}

// The walk that settles blocks of hidden pairs (HiddenClusterPairs) is shared too: each
// rank walks its blocks of the walks, and the sums give every rank every block, so each
// marks exactly the pairs one process marks alone, and the solve is the serial one.
TEST(DistributedSolve, RanksShareTheHiddenBlocksWalk)
{
  sr::SceneInput input = sr::urbanCanopy(600);
  std::fill(input.reflectance.begin(), input.reflectance.end(), 0.5);
  const sr::Scene scene = srtest::buildScene(input);
  const std::size_t n = scene.patches().size();
  sr::Executor one;
  one.threads = 1;
  const sr::HiddenClusterPairs serial(scene, one);
  ASSERT_GT(serial.stats().blocks, 0) << "the canopy is walked";
  EXPECT_EQ(serial.stats().triedHere, serial.stats().tried);
  auto marks = [n](const sr::HiddenClusterPairs& h) {
    std::vector<std::vector<unsigned>> all(n, std::vector<unsigned>(n, 0u));
    for (std::size_t i = 0; i < n; ++i)
    {
      h.markHidden(int(i), all[i], 1u);
    }
    return all;
  };
  const std::vector<std::vector<unsigned>> expected = marks(serial);
  for (int ranks : { 2, 3 })
  {
    ThreadSum reducer(ranks);
    std::vector<std::unique_ptr<sr::HiddenClusterPairs>> got(ranks);
    std::vector<std::thread> threads;
    for (int r = 0; r < ranks; ++r)
    {
      threads.emplace_back([&, r] {
        sr::RadiosityOptions::Distribution d;
        d.rank = r;
        d.ranks = ranks;
        d.sum = [&reducer, r](double* v, std::size_t count) { reducer.sum(r, v, count); };
        got[r] = std::make_unique<sr::HiddenClusterPairs>(scene, one, std::function<void()>(),
          std::function<bool()>(), &d);
      });
    }
    for (std::thread& t : threads)
    {
      t.join();
    }
    for (int r = 0; r < ranks; ++r)
    {
      const sr::HiddenClusterStats& s = got[r]->stats();
      EXPECT_EQ(s.tried, serial.stats().tried) << ranks << " ranks, rank " << r;
      EXPECT_EQ(s.blocks, serial.stats().blocks) << ranks << " ranks, rank " << r;
      EXPECT_EQ(s.pairs, serial.stats().pairs) << ranks << " ranks, rank " << r;
      EXPECT_LT(s.triedHere, s.tried * 3 / 4) << ranks << " ranks, rank " << r << ": not shared";
      EXPECT_TRUE(marks(*got[r]) == expected) << ranks << " ranks, rank " << r;
    }
  }
  // The whole solve, and an abort on one rank while the others walk.
  sr::RadiosityOptions options;
  options.solver = sr::SolverKind::Gathering;
  const sr::RadiosityResult alone = sr::solveRadiosity(scene, options, one);
  ASSERT_TRUE(alone.ok) << alone.error;
  ASSERT_GT(alone.visibility.pairsInHiddenBlocks, 0);
  const std::vector<sr::RadiosityResult> got = solveOnRanks(scene, options, 2);
  for (const sr::RadiosityResult& r : got)
  {
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_TRUE(r.radiosity == alone.radiosity);
    EXPECT_TRUE(r.radiosityError == alone.radiosityError);
    EXPECT_EQ(r.visibility.pairsInHiddenBlocks, alone.visibility.pairsInHiddenBlocks);
  }
  for (const sr::RadiosityResult& r : solveOnRanks(scene, options, 2, 1))
  {
    EXPECT_TRUE(r.aborted);
  }
}

// The hierarchical solve's pair integrals and link estimates are shared the same way:
// each rank makes its blocks of them, the sums give every rank all of them, and every
// rank then refines, solves and reports exactly what one process does alone.
TEST(DistributedSolve, HierarchicalRanksShareTheLinksAndGetTheSerialAnswerBitForBit)
{
  // The Cornell box: its pairs lean on the blockers recent pairs found (its blocks).
  const sr::Scene scene = srtest::buildScene(sr::cornellBox(4));
  sr::RadiosityOptions options;
  options.solver = sr::SolverKind::Hierarchical;
  sr::Executor one;
  one.threads = 1;
  const sr::RadiosityResult serial = sr::solveRadiosity(scene, options, one);
  ASSERT_TRUE(serial.ok) << serial.error;
  EXPECT_EQ(serial.pairsHere, serial.hierarchy.leafPairIntegrations);
  ASSERT_GT(serial.hierarchy.estimatesHere, 0);
  for (int ranks : { 2, 3 })
  {
    const std::vector<sr::RadiosityResult> got = solveOnRanks(scene, options, ranks);
    std::int64_t pairs = 0, estimates = 0;
    for (int r = 0; r < ranks; ++r)
    {
      const sr::RadiosityResult& g = got[r];
      ASSERT_TRUE(g.ok) << g.error;
      EXPECT_TRUE(g.radiosity == serial.radiosity) << ranks << " ranks, rank " << r;
      EXPECT_TRUE(g.radiosityError == serial.radiosityError) << ranks << " ranks, rank " << r;
      EXPECT_EQ(g.hierarchy.links, serial.hierarchy.links);
      EXPECT_EQ(g.hierarchy.shadowRays, serial.hierarchy.shadowRays);
      EXPECT_EQ(g.hierarchy.shaftsProvenBlocked, serial.hierarchy.shaftsProvenBlocked);
      // The costs too: each block of pairs starts its shadow cache afresh, wherever it runs.
      for (std::int64_t sr::VisibilityStats::*c : sr::VisibilityStats::Counters)
      {
        EXPECT_EQ(g.visibility.*c, serial.visibility.*c) << ranks << " ranks, rank " << r;
      }
      EXPECT_GT(g.pairsHere, 0) << ranks << " ranks, rank " << r;
      EXPECT_LT(g.pairsHere, serial.pairsHere) << ranks << " ranks, rank " << r;
      EXPECT_GT(g.hierarchy.estimatesHere, 0) << ranks << " ranks, rank " << r;
      EXPECT_LT(g.hierarchy.estimatesHere, serial.hierarchy.estimatesHere) << ranks << " ranks, rank " << r;
      pairs += g.pairsHere;
      estimates += g.hierarchy.estimatesHere;
    }
    EXPECT_EQ(pairs, serial.pairsHere) << ranks << " ranks";
    EXPECT_EQ(estimates, serial.hierarchy.estimatesHere) << ranks << " ranks";
  }
}

TEST(DistributedSolve, AnAbortOnOneRankStopsEveryHierarchicalRank)
{
  const sr::Scene scene = srtest::buildScene(sr::clutteredFurnace(0.9, 0.01, 6, 3));
  sr::RadiosityOptions options;
  options.solver = sr::SolverKind::Hierarchical;
  for (int onRank : { 0, 1 })
  {
    const std::vector<sr::RadiosityResult> got = solveOnRanks(scene, options, 2, onRank);
    for (const sr::RadiosityResult& r : got)
    {
      EXPECT_FALSE(r.ok) << "abort on rank " << onRank;
      EXPECT_TRUE(r.aborted) << "abort on rank " << onRank;
    }
  }
}

// The link budget comes from MemoryBudget less what each process's threads need: ranks
// with different thread counts must still refine alike (rank 0's budget for all), or
// their sums would pair different links.
TEST(DistributedSolve, HierarchicalRanksWithDifferentThreadsShareOneLinkBudget)
{
  const sr::Scene scene = srtest::buildScene(sr::cornellBox(4));
  sr::RadiosityOptions options;
  options.solver = sr::SolverKind::Hierarchical;
  // Room for about 3000 links beside one thread's share, so the budget binds.
  options.memoryBudgetBytes = sr::solveBaseBytes(scene, 1) + 3000 * sr::hierarchicalLinkBytes();
  sr::Executor one;
  one.threads = 1;
  const sr::RadiosityResult serial = sr::solveRadiosity(scene, options, one);
  ASSERT_TRUE(serial.ok) << serial.error;
  ASSERT_TRUE(serial.hierarchy.stoppedByBudget);
  const std::vector<sr::RadiosityResult> got = solveOnRanks(scene, options, 2, -1, { 1, 4 });
  for (int r = 0; r < 2; ++r)
  {
    ASSERT_TRUE(got[r].ok) << got[r].error;
    EXPECT_EQ(got[r].hierarchy.links, serial.hierarchy.links) << "rank " << r;
    EXPECT_TRUE(got[r].radiosity == serial.radiosity) << "rank " << r;
  }
}
