// The hierarchical solver: its cluster tree, its links' bound, and its answers against
// the exact furnace and the gathering solver.
#include "base/Executor.h"
#include "Radiosity.h"
#include "scene/ClusterTree.h"
#include "scene/Scene.h"
#include "scene/SceneLibrary.h"
#include "solve/HierarchicalSolver.h"
#include "solve/Links.h"
#include "UnitTestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <set>
#include <vector>

namespace
{

sr::RadiosityResult solve(const sr::Scene& scene, sr::SolverKind kind, int threads = 2,
  double targetError = 1e-3)
{
  sr::Executor executor;
  executor.threads = threads;
  sr::RadiosityOptions options;
  options.solver = kind;
  options.targetError = targetError;
  return sr::solveRadiosity(scene, options, executor);
}

double areaPower(const sr::Scene& scene, const std::vector<double>& perPatch)
{
  double p = 0;
  for (std::size_t i = 0; i < scene.patches().size(); ++i)
  {
    p += scene.patches()[i].area * perPatch[i];
  }
  return p;
}

void printStats(const char* name, const sr::RadiosityResult& r)
{
  const sr::HierarchyStats& h = r.hierarchy;
  std::cout << "  " << name << ": " << h.links << " links (" << h.leafLinks << " leaf, "
            << h.clusterLinks << " cluster), " << h.leafPairIntegrations
            << " pair integrals, " << h.refinements << " refinements, " << h.passes
            << " passes, shafts empty/blocked/partial " << h.shaftsEmpty << "/" << h.shaftsBlocked
            << "/" << h.shaftsPartial << " (proven closed " << h.shaftsProvenBlocked << ", by a solid "
            << h.shaftsProvenBySolid
            << "), PowerErrorEstimate " << r.powerErrorEstimate
            << ", ErrorEstimate " << r.errorEstimate << ", " << r.solveSeconds << " s\n";
}

} // namespace

TEST(Hierarchical, ClusterTreeHoldsEveryPatchOnce)
{
  const sr::Scene scene = srtest::buildScene(sr::clutteredRoom(12, 4));
  sr::ClusterTree tree;
  tree.build(scene);
  const auto& nodes = tree.nodes();
  const std::size_t n = scene.patches().size();
  ASSERT_EQ(nodes.size(), 2 * n - 1);
  std::vector<int> inLeaves(n, 0);
  for (std::size_t k = 0; k < nodes.size(); ++k)
  {
    const sr::ClusterNode& node = nodes[k];
    double area = 0;
    for (int m = node.first; m < node.first + node.count; ++m)
    {
      const sr::Patch& p = scene.patches()[tree.members()[m]];
      area += p.area;
      EXPECT_TRUE(node.box.contains(p.box)) << "node " << k;
      if (!node.isotropic())
      {
        const double angle = std::acos(std::clamp(sr::dot(node.axis, p.normal), -1.0, 1.0));
        EXPECT_LE(angle, node.halfAngle + 1e-7) << "node " << k;
      }
    }
    EXPECT_NEAR(area, node.area, 1e-12 * area);
    if (node.leaf())
    {
      ASSERT_EQ(node.count, 1);
      ++inLeaves[tree.members()[node.first]];
      EXPECT_EQ(tree.leafOf()[tree.members()[node.first]], int(k));
    }
    else
    {
      const sr::ClusterNode& l = nodes[node.left];
      const sr::ClusterNode& r = nodes[node.right];
      EXPECT_EQ(l.parent, int(k));
      EXPECT_EQ(r.parent, int(k));
      EXPECT_EQ(l.first, node.first);
      EXPECT_EQ(l.count + r.count, node.count);
      EXPECT_EQ(r.first, l.first + l.count);
      EXPECT_NEAR(l.area + r.area, node.area, 1e-12 * node.area);
    }
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    EXPECT_EQ(inLeaves[i], 1) << "patch " << i;
  }
  // The root holds the whole scene; its members' normals point every way.
  EXPECT_EQ(nodes[0].count, int(n));
  EXPECT_TRUE(nodes[0].isotropic());
}

// The bound must hold for every point of the receiver: checked against the exact
// point-to-patch factors of member centroids, unoccluded, summed over the sender.
// Members facing apart split by orientation before space: a box of six faces, each
// meshed 3 x 3, comes apart into its faces, so that every cluster of up to nine patches
// faces one way (a split at the median of the centroids mixes faces along every edge).
// The canopy's buildings likewise: no cluster of one building's patches mixes a wall
// with the roof or with another wall.
TEST(Hierarchical, ClusterTreeSplitsByOrientationFirst)
{
  sr::SceneInput box;
  const double e[1] = { 0 }, r[1] = { 0.5 };
  sr::appendBoxFaces(box, { 0, 0, 0 }, { 1, 2, 3 }, 3, false, e, r);
  for (const sr::SceneInput& input : { box, sr::urbanCanopy(500) })
  {
    const sr::Scene scene = srtest::buildScene(input);
    sr::ClusterTree tree;
    tree.build(scene);
    int mixed = 0, small = 0;
    for (const sr::ClusterNode& node : tree.nodes())
    {
      if (node.count > 9)
      {
        continue;
      }
      ++small;
      const sr::Vec3& n0 = scene.patches()[tree.members()[node.first]].normal;
      for (int m = node.first; m < node.first + node.count; ++m)
      {
        if (sr::dot(scene.patches()[tree.members()[m]].normal, n0) < 1 - 1e-9)
        {
          ++mixed;
          break;
        }
      }
    }
    std::cout << "  " << scene.patches().size() << " patches: " << mixed << " of " << small
              << " clusters of up to 9 patches mix orientations\n";
    EXPECT_GT(small, 0);
    EXPECT_EQ(mixed, 0);
  }
}

TEST(Hierarchical, UpperBoundHoldsForMemberPoints)
{
  const sr::Scene scene = srtest::buildScene(sr::clutteredRoom(6, 4));
  sr::ClusterTree tree;
  tree.build(scene);
  const auto& nodes = tree.nodes();
  int checked = 0, finite = 0;
  for (std::size_t r = 0; r < nodes.size(); r += 7)
  {
    for (std::size_t s = 3; s < nodes.size(); s += 11)
    {
      if (r == s)
      {
        continue;
      }
      const double upper = sr::factorUpperBound(nodes[r], nodes[s]);
      if (!std::isfinite(upper))
      {
        continue;
      }
      ++finite;
      for (int m = nodes[r].first; m < nodes[r].first + nodes[r].count; ++m)
      {
        const sr::Patch& pr = scene.patches()[tree.members()[m]];
        // The point-to-point kernel bound is what the upper bound claims for any point:
        // the sum over sender members of A cos cos / (pi d^2) from the receiver's centroid.
        double f = 0;
        for (int q = nodes[s].first; q < nodes[s].first + nodes[s].count; ++q)
        {
          const sr::Patch& ps = scene.patches()[tree.members()[q]];
          const sr::Vec3 d = ps.centroid - pr.centroid;
          const double dist = sr::length(d);
          const double ci = std::max(0.0, sr::dot(pr.normal, d) / dist);
          const double cj = std::max(0.0, -sr::dot(ps.normal, d) / dist);
          f += ps.area * ci * cj / (3.14159265358979323846 * dist * dist);
        }
        EXPECT_LE(std::min(f, 1.0), upper * (1 + 1e-9) + 1e-15) << r << " -> " << s;
        ++checked;
      }
    }
  }
  EXPECT_GT(finite, 20);
  EXPECT_GT(checked, 100);
}

// A link stores its bound as a float: rounded up, never below the bound it stands for.
TEST(Hierarchical, AStoredBoundIsNeverBelowTheBound)
{
  const sr::Scene scene = srtest::buildScene(sr::clutteredRoom(6, 4));
  sr::ClusterTree tree;
  tree.build(scene);
  const auto& nodes = tree.nodes();
  int roundedUp = 0;
  for (std::size_t r = 0; r < nodes.size(); r += 5)
  {
    for (std::size_t s = 1; s < nodes.size(); s += 3)
    {
      const double bound = sr::factorUpperBound(nodes[r], nodes[s]);
      const float stored = sr::boundAsStored(bound);
      EXPECT_GE(double(stored), bound) << r << " -> " << s;
      EXPECT_LE(double(stored), bound * (1 + 1.2e-7)) << r << " -> " << s;
      roundedUp += double(stored) > bound ? 1 : 0;
    }
  }
  EXPECT_GT(roundedUp, 10); // the rounding is exercised, not only exact floats
  EXPECT_EQ(sr::boundAsStored(0.0), 0.0f);
  EXPECT_TRUE(std::isinf(sr::boundAsStored(std::numeric_limits<double>::infinity())));
  EXPECT_TRUE(std::isinf(sr::boundAsStored(1e300))); // past the float range: no bound
}

// The closed furnace: exactly 1 / (1 - rho) everywhere.
TEST(Hierarchical, FurnaceWithinItsErrorEstimate)
{
  const double rho = 0.5;
  const sr::Scene scene = srtest::buildScene(sr::clutteredFurnace(rho, 0.01, 4, 3));
  const sr::RadiosityResult h = solve(scene, sr::SolverKind::Hierarchical);
  ASSERT_TRUE(h.ok) << h.error;
  EXPECT_EQ(h.solverUsed, sr::SolverKind::Hierarchical);
  const sr::RadiosityResult g = solve(scene, sr::SolverKind::Gathering);
  ASSERT_TRUE(g.ok) << g.error;
  printStats("furnace", h);
  const double exact = 1 / (1 - rho);
  double worst = 0, worstVsGathering = 0;
  for (std::size_t i = 0; i < scene.patches().size(); ++i)
  {
    const double err = std::fabs(h.radiosity[i] - exact);
    worst = std::max(worst, err / exact);
    EXPECT_LE(err, h.radiosityError[i] * (1 + 1e-9) + 1e-12) << "patch " << i;
    worstVsGathering = std::max(worstVsGathering, std::fabs(h.radiosity[i] - g.radiosity[i]) / exact);
  }
  std::cout << "  furnace: worst error " << worst << ", worst against gathering "
            << worstVsGathering << "\n";
  sr::RadiosityOptions defaults;
  EXPECT_LT(worstVsGathering, 3 * defaults.targetError);
  // Refined to the leaves here, its estimate is the pair integrals' own: the gathering
  // solver's, which is above TargetError on this coarse furnace too.
  std::cout << "  furnace: PowerErrorEstimate " << h.powerErrorEstimate << ", gathering's "
            << g.powerErrorEstimate << "\n";
  EXPECT_LE(h.powerErrorEstimate, 1.5 * g.powerErrorEstimate);
}

TEST(Hierarchical, CornellBoxAgreesWithGathering)
{
  const sr::Scene scene = srtest::buildScene(sr::cornellBox(3));
  const sr::RadiosityResult h = solve(scene, sr::SolverKind::Hierarchical);
  const sr::RadiosityResult g = solve(scene, sr::SolverKind::Gathering);
  ASSERT_TRUE(h.ok) << h.error;
  ASSERT_TRUE(g.ok) << g.error;
  printStats("cornell", h);
  const int ch = scene.channels();
  sr::RadiosityOptions defaults;
  for (int c = 0; c < ch; ++c)
  {
    std::vector<double> bh, bg;
    for (std::size_t i = 0; i < scene.patches().size(); ++i)
    {
      bh.push_back(h.radiosity[i * ch + c]);
      bg.push_back(g.radiosity[i * ch + c]);
    }
    const double ph = areaPower(scene, bh), pg = areaPower(scene, bg);
    std::cout << "  cornell channel " << c << ": power difference " << std::fabs(ph - pg) / pg << "\n";
    EXPECT_LT(std::fabs(ph - pg) / pg, 3 * defaults.targetError) << "channel " << c;
  }
  for (std::size_t k = 0; k < h.radiosity.size(); ++k)
  {
    EXPECT_LE(std::fabs(h.radiosity[k] - g.radiosity[k]),
      (h.radiosityError[k] + g.radiosityError[k]) * (1 + 1e-9) + 1e-12)
      << "patch " << k / ch << " channel " << k % ch;
  }
}

// What holds today on the same room at 1e-2: fewer pair integrals than pairs, cluster
// links carrying light, the counters consistent.
TEST(Hierarchical, LargerRoomCountersAndClusterLinks)
{
  const sr::Scene scene = srtest::buildScene(sr::clutteredRoom(40, 6));
  const sr::RadiosityResult h = solve(scene, sr::SolverKind::Hierarchical, 2, 1e-2);
  ASSERT_TRUE(h.ok) << h.error;
  printStats("room", h);
  const double n = double(scene.patches().size());
  std::cout << "  room: " << n << " patches, " << n * (n - 1) / 2 << " pairs\n";
  EXPECT_LT(double(h.hierarchy.leafPairIntegrations), n * (n - 1) / 2);
  EXPECT_GT(h.hierarchy.clusterLinks, 1000);
  EXPECT_EQ(h.hierarchy.links, h.hierarchy.leafLinks + h.hierarchy.clusterLinks);
  std::int64_t byLevel = 0;
  for (const std::int64_t k : h.hierarchy.linksByLevel)
  {
    byLevel += k;
  }
  EXPECT_EQ(byLevel, h.hierarchy.links);
  EXPECT_GT(h.hierarchy.shaftsPartial + h.hierarchy.shaftsBlocked + h.hierarchy.shaftsEmpty, 0);
  // Near links split on their open estimate without a shaft; each is one refinement.
  EXPECT_GT(h.hierarchy.geometrySplits, 0);
  EXPECT_LE(h.hierarchy.geometrySplits, h.hierarchy.refinements);
  // The boxes' faces close some shafts whose rays all stopped: those links carry nothing.
  EXPECT_GT(h.hierarchy.shaftsProvenBlocked, 0);
  EXPECT_LE(h.hierarchy.shaftsProvenBlocked, h.hierarchy.shaftsBlocked);
}

// The speed lever, counted rather than timed: at the default TargetError the links
// integrate fewer than half of the pairs (estimates stand for the rest), and the answer
// still agrees with the gathering solver's within both error estimates, patch by patch,
// and within TargetError in area-weighted power.
TEST(Hierarchical, DefaultRoomIntegratesUnderHalfThePairs)
{
  const sr::Scene scene = srtest::buildScene(sr::clutteredRoom(40, 6));
  const sr::RadiosityResult h = solve(scene, sr::SolverKind::Hierarchical);
  const sr::RadiosityResult g = solve(scene, sr::SolverKind::Gathering);
  ASSERT_TRUE(h.ok) << h.error;
  ASSERT_TRUE(g.ok) << g.error;
  printStats("default room", h);
  const double n = double(scene.patches().size());
  std::cout << "  default room: " << h.hierarchy.leafPairIntegrations << " pair integrals of "
            << n * (n - 1) / 2 << " pairs\n";
  EXPECT_LT(double(h.hierarchy.leafPairIntegrations), 0.5 * n * (n - 1) / 2);
  EXPECT_GT(h.hierarchy.clusterLinks, h.hierarchy.leafLinks / 10);
  sr::RadiosityOptions defaults;
  const double ph = areaPower(scene, h.radiosity), pg = areaPower(scene, g.radiosity);
  std::cout << "  default room: power difference " << std::fabs(ph - pg) / pg << "\n";
  EXPECT_LT(std::fabs(ph - pg) / pg, defaults.targetError);
  for (std::size_t k = 0; k < h.radiosity.size(); ++k)
  {
    EXPECT_LE(std::fabs(h.radiosity[k] - g.radiosity[k]),
      (h.radiosityError[k] + g.radiosityError[k]) * (1 + 1e-9) + 1e-12)
      << "patch " << k;
  }
}

// An urban canopy reflecting half its light: the buildings, convex solids without floors,
// prove links dark that no one face closes (a street behind a building from a wall). A
// link proven dark wrongly would drop light the gathering solver finds: the two agree
// patch by patch within their errors, and in power within TargetError, on one thread
// and on three alike.
TEST(Hierarchical, CanopyBuildingsProveLinksDarkAndAgreeWithGathering)
{
  sr::SceneInput in = sr::urbanCanopy(500);
  std::fill(in.reflectance.begin(), in.reflectance.end(), 0.5);
  const sr::Scene scene = srtest::buildScene(in);
  const sr::RadiosityResult h = solve(scene, sr::SolverKind::Hierarchical, 1);
  const sr::RadiosityResult h3 = solve(scene, sr::SolverKind::Hierarchical, 3);
  const sr::RadiosityResult g = solve(scene, sr::SolverKind::Gathering);
  ASSERT_TRUE(h.ok && h3.ok && g.ok) << h.error << g.error;
  printStats("canopy", h);
  std::cout << "  canopy: " << h.hierarchy.shaftsProvenBySolid << " shafts proven closed by a building\n";
  EXPECT_GT(h.hierarchy.shaftsProvenBySolid, 1000);
  EXPECT_LE(h.hierarchy.shaftsProvenBySolid, h.hierarchy.shaftsProvenBlocked);
  EXPECT_EQ(h.radiosity, h3.radiosity);
  EXPECT_EQ(h.hierarchy.shaftsProvenBySolid, h3.hierarchy.shaftsProvenBySolid);
  sr::RadiosityOptions defaults;
  const double ph = areaPower(scene, h.radiosity), pg = areaPower(scene, g.radiosity);
  std::cout << "  canopy: power difference " << (ph - pg) / pg << "\n";
  EXPECT_LT(std::fabs(ph - pg) / pg, defaults.targetError);
  for (std::size_t k = 0; k < h.radiosity.size(); ++k)
  {
    EXPECT_LE(std::fabs(h.radiosity[k] - g.radiosity[k]),
      (h.radiosityError[k] + g.radiosityError[k]) * (1 + 1e-9) + 1e-12)
      << "patch " << k;
  }
}

TEST(Hierarchical, SameAnswerOnOneAndTwoThreads)
{
  const sr::Scene scene = srtest::buildScene(sr::cornellBox(3));
  const sr::RadiosityResult one = solve(scene, sr::SolverKind::Hierarchical, 1);
  const sr::RadiosityResult two = solve(scene, sr::SolverKind::Hierarchical, 2);
  ASSERT_TRUE(one.ok && two.ok);
  EXPECT_EQ(one.radiosity, two.radiosity);
  EXPECT_EQ(one.radiosityError, two.radiosityError);
  EXPECT_EQ(one.hierarchy.links, two.hierarchy.links);
  EXPECT_EQ(one.hierarchy.leafPairIntegrations, two.hierarchy.leafPairIntegrations);
}

TEST(Hierarchical, RefusesFormFactorExport)
{
  const sr::Scene scene = srtest::buildScene(sr::cornellBox(2));
  sr::Executor executor;
  sr::RadiosityOptions options;
  options.solver = sr::SolverKind::Hierarchical;
  options.keepFormFactors = true;
  const sr::RadiosityResult r = sr::solveRadiosity(scene, options, executor);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("use Gathering or ProgressiveRefinement"), std::string::npos) << r.error;
  EXPECT_EQ(r.areaFormFactors.n, 0u);
}

TEST(Hierarchical, AutomaticNeverPicksIt)
{
  const sr::Scene scene = srtest::buildScene(sr::cornellBox(2));
  const sr::RadiosityResult r = solve(scene, sr::SolverKind::Automatic);
  ASSERT_TRUE(r.ok);
  EXPECT_NE(r.solverUsed, sr::SolverKind::Hierarchical);
  EXPECT_STREQ(sr::toString(sr::SolverKind::Hierarchical), "Hierarchical");
}

// Clusters at a level: one at the root, every patch its own past the deepest leaf, and at
// each level in between as many as the tree has nodes there or leaves above it, each a
// node's whole member range.
TEST(Hierarchical, ClustersAtALevelAreTheTreesNodes)
{
  const sr::Scene scene = srtest::buildScene(sr::clutteredRoom(10, 2));
  sr::ClusterTree tree;
  tree.build(scene);
  const std::size_t n = scene.patches().size();
  const std::vector<int> root = tree.clustersAtLevel(0);
  EXPECT_EQ(std::set<int>(root.begin(), root.end()), std::set<int>{ 0 });
  const std::vector<int> leaves = tree.clustersAtLevel(64);
  EXPECT_EQ(std::set<int>(leaves.begin(), leaves.end()).size(), n);
  for (int level = 1; level < 6; ++level)
  {
    std::size_t expected = 0;
    for (const sr::ClusterNode& node : tree.nodes())
    {
      expected += node.depth == level || (node.leaf() && node.depth < level);
    }
    const std::vector<int> at = tree.clustersAtLevel(level);
    EXPECT_EQ(std::set<int>(at.begin(), at.end()).size(), expected) << "level " << level;
    // A cluster's patches are one run of the leaf order.
    for (std::size_t k = 1; k < tree.members().size(); ++k)
    {
      EXPECT_LE(at[tree.members()[k - 1]], at[tree.members()[k]]);
    }
  }
}

// A link budget that kept some links from splitting is said, and so is whether the
// target was reached all the same: "short of TargetError" only where it was not.
TEST(Hierarchical, TheBudgetWarningSaysWhetherTheTargetWasMet)
{
  const sr::Scene scene = srtest::buildScene(sr::cornellBox(4));
  sr::Executor one;
  one.threads = 1;
  auto solve = [&](std::size_t links) {
    sr::RadiosityOptions options;
    options.solver = sr::SolverKind::Hierarchical;
    options.targetError = 0.2;
    options.memoryBudgetBytes = sr::solveBaseBytes(scene, 1) + links * sr::hierarchicalLinkBytes();
    return sr::solveRadiosity(scene, options, one);
  };
  auto said = [](const sr::RadiosityResult& r, const char* what) {
    return std::any_of(r.warnings.begin(), r.warnings.end(),
      [&](const std::string& w) { return w.find(what) != std::string::npos; });
  };
  const sr::RadiosityResult tight = solve(3000), roomy = solve(10000), free = solve(100000);
  ASSERT_TRUE(tight.ok && roomy.ok && free.ok);
  EXPECT_TRUE(tight.hierarchy.stoppedByBudget && !tight.hierarchy.targetMet);
  EXPECT_TRUE(said(tight, "stopped its refinement short of TargetError"));
  EXPECT_TRUE(roomy.hierarchy.stoppedByBudget && roomy.hierarchy.targetMet);
  EXPECT_LE(roomy.powerErrorEstimate, 0.2);
  EXPECT_FALSE(said(roomy, "short of TargetError"));
  EXPECT_TRUE(said(roomy, "reached TargetError"));
  EXPECT_TRUE(said(roomy, "kept some links from splitting"));
  EXPECT_FALSE(free.hierarchy.stoppedByBudget);
  EXPECT_FALSE(said(free, "link budget"));
}
