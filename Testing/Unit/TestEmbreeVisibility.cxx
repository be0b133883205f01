// VisibilityMode::Embree: Intel Embree 3 answers the solver's own shadow rays (float32).
// It cannot agree bit for bit with the engine's double-precision modes; these tests
// bound how often it disagrees, per ray and through the whole solver, and check that a
// build without Embree refuses the mode with a message.
#include "base/Executor.h"
#include "Radiosity.h"
#include "scene/SceneLibrary.h"
#include "transport/TransportProbe.h"
#include "UnitTestSupport.h"
#include "visibility/EmbreeVisibility.h"
#include "visibility/ShadowRay.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

namespace
{

using srtest::buildScene;

sr::RadiosityOptions sampledOptions(sr::VisibilityMode mode)
{
  sr::RadiosityOptions o;
  o.visibility = mode;
  o.estimator = sr::VisibilityEstimator::Sampled; // rays for every occluded pair
  o.solver = sr::SolverKind::ProgressiveRefinement;
  o.maxSubdivision = 2;
  o.targetError = 0.5;
  return o;
}

// The segments the solver casts for a sample of pairs (every `stride`-th pair).
std::vector<sr::ShadowSegment> solverSegments(const sr::Scene& scene, int stride)
{
  const sr::Transport transport(scene, sr::transportOptions(sampledOptions(sr::VisibilityMode::Hierarchy)));
  const sr::TransportProbe probe(transport);
  std::vector<sr::ShadowSegment> out;
  const int n = static_cast<int>(scene.patches().size());
  int k = 0;
  for (int i = 0; i < n; ++i)
  {
    for (int j = i + 1; j < n; ++j)
    {
      if (k++ % stride == 0 && !sr::Transport::backFacing(scene, i, j))
      {
        probe.shadowSegments(i, j, out);
      }
    }
  }
  return out;
}

// Embree's answers to `segments` handed over in packets of PacketSize, in order.
std::vector<char> packetAnswers(const sr::EmbreeVisibility& embree, const std::vector<sr::ShadowSegment>& segments)
{
  constexpr int P = sr::EmbreeVisibility::PacketSize;
  std::vector<char> out(segments.size(), 0);
  for (std::size_t first = 0; first < segments.size(); first += P)
  {
    const int count = static_cast<int>(std::min<std::size_t>(P, segments.size() - first));
    bool packet[P];
    embree.occluded(&segments[first], count, packet);
    std::copy(packet, packet + count, out.begin() + first);
  }
  return out;
}

} // namespace

TEST(EmbreeVisibility, RefusedWithAMessageWhereNotBuilt)
{
  const sr::Scene scene = buildScene(sr::cornellBox(2));
  const sr::RadiosityResult r =
    sr::solveRadiosity(scene, sampledOptions(sr::VisibilityMode::Embree), sr::Executor{});
  if (sr::EmbreeVisibility::available())
  {
    EXPECT_TRUE(r.ok) << r.error;
  }
  else
  {
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("Embree"), std::string::npos) << r.error;
  }
}

// Per ray, on the solver's own segments in a cluttered room: single rays and packets of
// 16 against the engine's hierarchy (which the other exact modes match bit for bit).
TEST(EmbreeVisibility, DisagreesWithTheExactModesOnAtMostOneRayInTenThousand)
{
  if (!sr::EmbreeVisibility::available())
  {
    GTEST_SKIP() << "this build has no Embree (RefusedWithAMessageWhereNotBuilt checks that)";
  }
  const sr::Scene scene = buildScene(sr::clutteredRoom(60, 3, 2));
  sr::Bvh bvh;
  bvh.build(scene);
  const sr::EmbreeVisibility embree(scene, 1);
  ASSERT_TRUE(embree.error().empty()) << embree.error();
  const std::vector<sr::ShadowSegment> segments = solverSegments(scene, 7);
  ASSERT_GT(segments.size(), 100000u);
  std::size_t blocked = 0, singleOff = 0, packetOff = 0;
  const std::vector<char> packet = packetAnswers(embree, segments);
  for (std::size_t k = 0; k < segments.size(); ++k)
  {
    const bool exact = sr::occludedByHierarchy(scene, bvh, segments[k]);
    blocked += exact ? 1 : 0;
    singleOff += embree.occluded(segments[k]) != exact ? 1 : 0;
    packetOff += (packet[k] != 0) != exact ? 1 : 0;
  }
  std::cout << "  " << segments.size() << " segments, " << blocked << " blocked; Embree disagrees on "
            << singleOff << " (single rays) and " << packetOff << " (packets of 16)\n";
  // Both answers occur often enough for agreement to mean something.
  EXPECT_GT(blocked, segments.size() / 10);
  EXPECT_LT(blocked, segments.size() - segments.size() / 10);
  EXPECT_LE(singleOff * 10000, segments.size());
  EXPECT_LE(packetOff * 10000, segments.size());
}

// Through the solver: the same rays as Hierarchy (the same count unless a flipped float32
// answer steers the adaptive integration elsewhere), and radiosity that differs
// only where a float32 answer flipped, by far less than the solve's own tolerance. With
// the Exact estimator, too (its blockers come from the shaft; it casts no ray).
TEST(EmbreeVisibility, SolverMatchesHierarchyToFloatRounding)
{
  if (!sr::EmbreeVisibility::available())
  {
    GTEST_SKIP() << "this build has no Embree (RefusedWithAMessageWhereNotBuilt checks that)";
  }
  const sr::Scene scene = buildScene(sr::clutteredRoom(20, 2, 4));
  sr::Executor two;
  two.threads = 2;
  for (sr::VisibilityEstimator estimator :
    { sr::VisibilityEstimator::Sampled, sr::VisibilityEstimator::Exact })
  {
    sr::RadiosityOptions h = sampledOptions(sr::VisibilityMode::Hierarchy);
    h.estimator = estimator;
    sr::RadiosityOptions e = h;
    e.visibility = sr::VisibilityMode::Embree;
    const sr::RadiosityResult rh = sr::solveRadiosity(scene, h, two);
    const sr::RadiosityResult re = sr::solveRadiosity(scene, e, two);
    ASSERT_TRUE(rh.ok && re.ok) << rh.error << re.error;
    EXPECT_LE(std::abs(rh.visibility.raysCast - re.visibility.raysCast), rh.visibility.raysCast / 1000);
    if (estimator == sr::VisibilityEstimator::Sampled)
    {
      EXPECT_GT(re.visibility.raysCast, 100000);
    }
    double worst = 0;
    for (std::size_t k = 0; k < rh.radiosity.size(); ++k)
    {
      worst = std::max(worst, std::fabs(re.radiosity[k] - rh.radiosity[k]) / rh.radiosity[k]);
    }
    std::cout << "  " << (estimator == sr::VisibilityEstimator::Sampled ? "Sampled" : "Exact")
              << ": rays " << re.visibility.raysCast << ", worst relative difference " << worst << "\n";
    EXPECT_LT(worst, 1e-4);
    // The same result again on one thread: Embree's answers do not depend on threads.
    sr::Executor one;
    one.threads = 1;
    const sr::RadiosityResult re1 = sr::solveRadiosity(scene, e, one);
    EXPECT_TRUE(re1.radiosity == re.radiosity);
  }
}

// An empty segment (its points do not face each other, or nearly touch) is answered "not
// blocked" untested by the exact modes. Embree must answer it so too: as a ray of the empty
// interval at t = 0 it hits a face touching its start. The partitioned room's slabs are
// boxes stacked face to face, so the faces where they meet start such segments.
TEST(EmbreeVisibility, EmptySegmentsAreNotBlockedAsInTheExactModes)
{
  if (!sr::EmbreeVisibility::available())
  {
    GTEST_SKIP() << "this build has no Embree (RefusedWithAMessageWhereNotBuilt checks that)";
  }
  const sr::Scene scene = buildScene(sr::partitionedRoom(1, 6));
  sr::Bvh bvh;
  bvh.build(scene);
  const sr::EmbreeVisibility embree(scene, 1);
  ASSERT_TRUE(embree.error().empty()) << embree.error();
  const std::vector<sr::ShadowSegment> segments = solverSegments(scene, 5);
  std::vector<sr::ShadowSegment> empty;
  std::size_t blocked = 0;
  for (const sr::ShadowSegment& s : segments)
  {
    if (!(s.tMin < s.tMax))
    {
      empty.push_back(s);
      EXPECT_FALSE(sr::occludedByHierarchy(scene, bvh, s));
    }
    else
    {
      blocked += sr::occludedByHierarchy(scene, bvh, s) ? 1 : 0;
    }
  }
  ASSERT_GT(empty.size(), 1000u);
  ASSERT_GT(blocked, 1000u); // the room's segments do meet blockers
  std::size_t singleBlocked = 0, packetBlocked = 0;
  const std::vector<char> packet = packetAnswers(embree, empty);
  for (std::size_t k = 0; k < empty.size(); ++k)
  {
    singleBlocked += embree.occluded(empty[k]) ? 1 : 0;
    packetBlocked += packet[k] ? 1 : 0;
  }
  std::cout << "  " << segments.size() << " segments, " << empty.size() << " empty; Embree blocks "
            << singleBlocked << " (single rays) and " << packetBlocked << " (packets)\n";
  EXPECT_EQ(singleBlocked, 0u);
  EXPECT_EQ(packetBlocked, 0u);
}
