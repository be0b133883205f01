// The three visibility modes must agree bit for bit (ShadowRay.h): every triangle tested
// (the naive reference), traversal from the hierarchy's root, and the shaft's candidate
// list (Haines & Wallace 1991, part 3). Checked ray by ray on cluttered scenes and random
// triangle soups, then through the whole solver.
#include "base/Executor.h"
#include "Radiosity.h"
#include "scene/Bvh.h"
#include "scene/Scene.h"
#include "scene/SceneLibrary.h"
#include "shaft/CandidateHierarchy.h"
#include "shaft/CandidateList.h"
#include "shaft/Shaft.h"
#include "transport/TransportProbe.h"
#include "UnitTestSupport.h"
#include "visibility/ShadowRay.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <set>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace
{

using sr::Box;
using sr::Vec3;

// Random triangles in a 10 m cube: sizes from slivers to 2 m, some sharing an edge with
// the previous one (a fan), each its own patch; the first one emits.
sr::SceneInput triangleSoup(int count, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(0, 10), off(-1, 1), u(0, 1);
  sr::SceneInput in;
  for (int t = 0; t < count; ++t)
  {
    const std::int64_t base = static_cast<std::int64_t>(in.points.size());
    if (t > 0 && u(rng) < 0.3)
    {
      // Shares the previous triangle's last edge (same point ids).
      const std::vector<std::int64_t>& prev = in.polygons.back();
      const Vec3 a = in.points[prev[1]], b = in.points[prev[2]];
      const Vec3 c = (a + b) * 0.5 + Vec3{ off(rng), off(rng), off(rng) };
      in.points.push_back(c);
      in.polygons.push_back({ prev[2], prev[1], base });
    }
    else
    {
      const Vec3 a{ pos(rng), pos(rng), pos(rng) };
      const double s = 0.2 + 1.8 * u(rng);
      in.points.push_back(a);
      in.points.push_back(a + Vec3{ off(rng), off(rng), off(rng) } * s);
      in.points.push_back(a + Vec3{ off(rng), off(rng), off(rng) } * s);
      in.polygons.push_back({ base, base + 1, base + 2 });
    }
    in.emission.push_back(t == 0 ? 1.0 : 0.0);
    in.reflectance.push_back(0.5);
  }
  return in;
}

using srtest::buildScene;
using srtest::randomPointIn;

Vec3 randomPointOnPatch(const sr::Scene& scene, int patch, std::mt19937& rng)
{
  const sr::Patch& p = scene.patches()[patch];
  std::uniform_int_distribution<int> tri(p.firstTriangle, p.firstTriangle + p.triangleCount - 1);
  std::uniform_real_distribution<double> u(0, 1);
  const int t = tri(rng);
  double a = u(rng), b = u(rng);
  if (a + b > 1)
  {
    a = 1 - a;
    b = 1 - b;
  }
  return scene.vertex(t, 0) * (1 - a - b) + scene.vertex(t, 1) * a + scene.vertex(t, 2) * b;
}

// A random box holding p: a point box, a small one or a large one.
Box boxAround(const Vec3& p, std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(0, 1);
  const double choice = u(rng);
  if (choice < 0.3)
  {
    return { p, p };
  }
  const double s = choice < 0.7 ? 0.2 : 2.0;
  return { p - Vec3{ u(rng), u(rng), u(rng) } * s, p + Vec3{ u(rng), u(rng), u(rng) } * s };
}

struct Tally
{
  int rays = 0, occluded = 0;
};

// One segment through all three modes. `list` is the candidate list of a shaft whose
// reference boxes hold the two ends; it is used as is (its order, the shadow cache, is
// whatever earlier rays left).
struct Lists
{
  sr::CandidateList open; ///< buildCandidateList: the exact cut's list
  sr::CandidateList rays; ///< buildRayCandidateList: overlapping leaves kept closed
};

// No segment of the shaft can reach triangle t: its box misses the grown extent box, or
// all three corners lie beyond one plane (the walk's own "outside?" for a triangle).
bool triangleOutsideShaft(const sr::Shaft& shaft, const sr::Scene& scene, int t)
{
  sr::Box box;
  for (int c = 0; c < 3; ++c)
  {
    box.expand(scene.vertex(t, c));
  }
  if (!box.overlaps(shaft.grownExtent))
  {
    return true;
  }
  for (int k = 0; k < shaft.planeCount; ++k)
  {
    const sr::ShaftPlane& p = shaft.planes[k];
    bool beyond = true;
    for (int c = 0; c < 3; ++c)
    {
      beyond = beyond && dot(p.normal, scene.vertex(t, c)) + p.d > p.slack;
    }
    if (beyond)
    {
      return true;
    }
  }
  return false;
}

// Both lists of one shaft. The ray list must stand for exactly the open list's triangles,
// in the same order. The recorded walk (the binary hierarchy node by node, triangles
// classified fully) stands for the same triangles in the same order, but for those that
// a closed node of its own brings in and the open list's four-wide walk (WideBvh.h),
// reaching their leaf, leaves out: a reference patch's own (a shaft without reference
// planes, here, may hold one inside), or a flake within half the offset in front of a
// patch.
void buildLists(const sr::Shaft& shaft, const sr::Bvh& bvh, const sr::Scene& scene, int a, int b,
  Lists& lists, int& closedLeaves, const char* what)
{
  sr::buildCandidateList(shaft, bvh, scene, a, b, lists.open);
  sr::buildRayCandidateList(shaft, bvh, a, b, lists.rays);
  std::vector<int> fromOpen, fromRays;
  sr::appendListTriangles(shaft, bvh, lists.open, fromOpen);
  sr::appendListTriangles(shaft, bvh, lists.rays, fromRays);
  ASSERT_EQ(fromOpen, fromRays) << what << ": the ray list stands for other triangles";
  for (const sr::Candidate& c : lists.rays)
  {
    closedLeaves += c.kind == sr::Candidate::Leaf ? 1 : 0;
  }
  sr::CandidateList recorded;
  std::vector<sr::VisitedItem> visited;
  sr::buildCandidateList(shaft, bvh, scene, a, b, recorded, &visited);
  std::vector<int> fromRecorded;
  sr::appendListTriangles(shaft, bvh, recorded, fromRecorded);
  std::size_t next = 0;
  for (const int t : fromRecorded)
  {
    if (next < fromOpen.size() && fromOpen[next] == t)
    {
      ++next;
      continue;
    }
    const int patch = scene.triangles()[t].patch;
    ASSERT_TRUE(patch == a || patch == b || triangleOutsideShaft(shaft, scene, t))
      << what << ": the open list lacks triangle " << t << " (patch " << scene.triangles()[t].patch << ", references " << a << ", " << b << ") of the recorded walk's list";
  }
  ASSERT_EQ(next, fromOpen.size()) << what << ": the open list has triangles the recorded walk's lacks";
  // The record's verdict on each triangle is its list's: kept exactly when not Outside.
  std::set<int> kept;
  for (const sr::Candidate& c : recorded)
  {
    if (c.kind == sr::Candidate::Object)
    {
      kept.insert(c.index);
    }
  }
  for (const sr::VisitedItem& v : visited)
  {
    if (v.item.kind == sr::Candidate::Object && !v.reference)
    {
      ASSERT_EQ(v.classification != sr::Overlap::Outside, kept.count(v.item.index) > 0) << what;
    }
    // The walk classifies a node's children in pairs (classifyBoxPair): each node's class
    // must be what the one-box test gives.
    if (v.item.kind == sr::Candidate::Node)
    {
      ASSERT_EQ(v.classification, sr::classifyBox(shaft, v.item.box)) << what << ", node " << v.item.index;
    }
  }
}

void expectAgree(const sr::Scene& scene, const sr::Bvh& bvh, Lists& lists,
  const sr::ShadowSegment& s, Tally& tally, const char* what)
{
  sr::CandidateList& list = lists.open;
  const bool all = sr::occludedByAllObjects(scene, s);
  const bool hier = sr::occludedByHierarchy(scene, bvh, s);
  const bool cand = sr::occludedByCandidates(scene, bvh, list, s);
  const bool rayList = sr::occludedByCandidates(scene, bvh, lists.rays, s);
  // The candidate hierarchy (long lists in Transport), over the list as it now stands,
  // asked twice so that the second answer goes through its shadow cache.
  sr::CandidateHierarchy tree;
  sr::buildCandidateHierarchy(list, tree);
  const bool treeFirst = sr::occludedByCandidateHierarchy(scene, bvh, list, tree, s);
  const bool treeCached = sr::occludedByCandidateHierarchy(scene, bvh, list, tree, s);
  ++tally.rays;
  tally.occluded += all ? 1 : 0;
  ASSERT_EQ(all, hier) << what << ": hierarchy disagrees with every-object test, origin ("
                       << s.origin.x << ", " << s.origin.y << ", " << s.origin.z << ")";
  ASSERT_EQ(all, cand) << what << ": candidate list disagrees with every-object test, origin ("
                       << s.origin.x << ", " << s.origin.y << ", " << s.origin.z << ")";
  ASSERT_EQ(all, rayList) << what << ": ray candidate list (closed leaves) disagrees";
  sr::CandidateHierarchy rayTree;
  sr::buildCandidateHierarchy(lists.rays, rayTree);
  ASSERT_EQ(all, sr::occludedByCandidateHierarchy(scene, bvh, lists.rays, rayTree, s))
    << what << ": hierarchy over the ray list disagrees";
  ASSERT_EQ(all, sr::occludedByCandidateHierarchy(scene, bvh, lists.rays, rayTree, s))
    << what << ": hierarchy over the ray list (cached: a closed leaf first) disagrees";
  ASSERT_EQ(all, treeFirst) << what << ": candidate hierarchy disagrees with every-object test";
  ASSERT_EQ(all, treeCached) << what << ": candidate hierarchy (cached) disagrees";
}

// Segments between random points, between points on patches facing each other, and aimed
// exactly at triangle vertices and edges (grazing: where pruning is most delicate).
void checkScene(const sr::Scene& scene, unsigned seed, int rounds, const char* name)
{
  sr::Bvh bvh;
  bvh.build(scene);
  std::mt19937 rng(seed);
  const double offset = scene.selfHitOffset();
  const Box bounds = scene.bounds();
  const int patches = static_cast<int>(scene.patches().size());
  const int triangles = static_cast<int>(scene.triangles().size());
  std::uniform_int_distribution<int> patchDist(0, patches - 1), triDist(0, triangles - 1),
    cornerDist(0, 2);
  std::uniform_real_distribution<double> u(0, 1);
  Tally free, onPatches, grazing, axial;
  Lists list;
  int closedLeaves = 0;
  std::mt19937 excludeRng(seed + 1000);
  std::uniform_int_distribution<int> excludeDist(-1, patches - 1); // -1: none

  for (int round = 0; round < rounds; ++round)
  {
    // (a) Free segments; shaft between boxes around the two ends.
    {
      const Vec3 p = randomPointIn(bounds, rng), q = randomPointIn(bounds, rng);
      const sr::Shaft shaft = sr::formShaft(boxAround(p, rng), boxAround(q, rng), offset);
      // Two patches excluded, drawn apart from the rest: their triangles are "reference"
      // triangles that lie anywhere in the shaft, not on a reference plane.
      const int ea = excludeDist(excludeRng), eb = excludeDist(excludeRng);
      buildLists(shaft, bvh, scene, ea, eb, list, closedLeaves, name);
      if (::testing::Test::HasFatalFailure())
      {
        return;
      }
      const sr::ShadowSegment s = sr::makeShadowSegment(p, q, offset, ea, eb);
      expectAgree(scene, bvh, list, s, free, name);
      if (::testing::Test::HasFatalFailure())
      {
        return;
      }
    }
    // (b) Patch to patch, as the solver does: formPatchShaft, both patches excluded,
    // several rays per shaft through one list (so the shadow cache reorders it).
    {
      const int e = patchDist(rng), r = patchDist(rng);
      // Pairs with one patch wholly on or behind the other's plane (to the self-hit
      // offset) exchange nothing and the solver casts no ray between them: skipped here,
      // by the engine's own facing test.
      if (e != r && !sr::Transport::backFacing(scene, e, r))
      {
        const sr::Patch& pe = scene.patches()[e];
        const sr::Patch& pr = scene.patches()[r];
        const sr::Shaft shaft = sr::formPatchShaft(pe, pr, offset);
        buildLists(shaft, bvh, scene, e, r, list, closedLeaves, name);
        if (::testing::Test::HasFatalFailure())
        {
          return;
        }
        for (int k = 0; k < 8; ++k)
        {
          const Vec3 from = randomPointOnPatch(scene, r, rng);
          const Vec3 to = randomPointOnPatch(scene, e, rng);
          const Vec3 d = to - from;
          if (!(sr::dot(pr.normal, d) > 0 && sr::dot(pe.normal, d) < 0))
          {
            continue; // behind one of them: the solver casts no such ray
          }
          const sr::ShadowSegment s = sr::makeShadowSegment(from, to, offset, e, r);
          expectAgree(scene, bvh, list, s, onPatches, name);
          if (::testing::Test::HasFatalFailure())
          {
            return;
          }
        }
      }
    }
    // (c) Grazing: from a random point through a vertex, or a point of an edge, of a
    // random triangle, and on beyond it.
    {
      const int t = triDist(rng);
      const int c = cornerDist(rng);
      const Vec3 a = scene.vertex(t, c), b = scene.vertex(t, (c + 1) % 3);
      const Vec3 target = u(rng) < 0.5 ? a : a + (b - a) * u(rng);
      const Vec3 p = randomPointIn(bounds, rng);
      const Vec3 q = p + (target - p) * (1.0 + u(rng));
      const sr::Shaft shaft = sr::formShaft(boxAround(p, rng), boxAround(q, rng), offset);
      buildLists(shaft, bvh, scene, -1, -1, list, closedLeaves, name);
      if (::testing::Test::HasFatalFailure())
      {
        return;
      }
      const sr::ShadowSegment s = sr::makeShadowSegment(p, q, offset, -1, -1);
      expectAgree(scene, bvh, list, s, grazing, name);
      if (::testing::Test::HasFatalFailure())
      {
        return;
      }
    }
    // (d) Axis-parallel segments (infinite inverse directions in the slab tests), half of
    // them in the plane of an axis-aligned face through a triangle's vertex, the other
    // half through the vertex itself.
    {
      const int t = triDist(rng);
      const Vec3 v = scene.vertex(t, cornerDist(rng));
      const int axis = cornerDist(rng);
      Vec3 p = randomPointIn(bounds, rng);
      if (u(rng) < 0.5)
      {
        p[(axis + 1) % 3] = v[(axis + 1) % 3];
      }
      else
      {
        p = v;
        p[axis] = bounds.lo[axis] + u(rng) * (bounds.hi[axis] - bounds.lo[axis]);
      }
      Vec3 q = p;
      q[axis] = bounds.lo[axis] + u(rng) * (bounds.hi[axis] - bounds.lo[axis]);
      const sr::Shaft shaft = sr::formShaft(boxAround(p, rng), boxAround(q, rng), offset);
      buildLists(shaft, bvh, scene, -1, -1, list, closedLeaves, name);
      if (::testing::Test::HasFatalFailure())
      {
        return;
      }
      const sr::ShadowSegment s = sr::makeShadowSegment(p, q, offset, -1, -1);
      expectAgree(scene, bvh, list, s, axial, name);
      if (::testing::Test::HasFatalFailure())
      {
        return;
      }
    }
  }
  std::cout << "  " << name << ": " << triangles << " triangles; rays (occluded): free "
            << free.rays << " (" << free.occluded << "), patch to patch " << onPatches.rays
            << " (" << onPatches.occluded << "), grazing " << grazing.rays << " ("
            << grazing.occluded << "), axis-parallel " << axial.rays << " (" << axial.occluded << ")\n";
  // The ray lists did keep leaves closed (else they would test nothing new).
  EXPECT_GT(closedLeaves, rounds) << name;
  // The scenes are cluttered enough that both answers occur (at least 1% each).
  for (const Tally* t : { &free, &onPatches, &grazing, &axial })
  {
    EXPECT_GT(t->occluded, t->rays / 100) << name;
    EXPECT_LT(t->occluded, t->rays - t->rays / 100) << name;
  }
}

} // namespace

TEST(VisibilityModes, SameAnswerPerRayInClutteredRooms)
{
  for (unsigned seed : { 1u, 2u, 3u })
  {
    const sr::Scene scene = buildScene(sr::clutteredRoom(60, 2, seed));
    checkScene(scene, 100 + seed, 3000, "clutteredRoom(60, 2)");
    if (::testing::Test::HasFatalFailure())
    {
      return;
    }
  }
}

TEST(VisibilityModes, SameAnswerPerRayInTriangleSoups)
{
  for (unsigned seed : { 7u, 8u })
  {
    const sr::Scene scene = buildScene(triangleSoup(400, seed));
    checkScene(scene, 200 + seed, 3000, "triangle soup");
    if (::testing::Test::HasFatalFailure())
    {
      return;
    }
  }
}

// Walls and boxes in no axis direction: planes, coplanar neighbours and boxes are only as
// exact as rounding makes them.
TEST(VisibilityModes, SameAnswerPerRayInARotatedRoom)
{
  sr::SceneInput in = sr::clutteredRoom(60, 2, 13);
  const double a = 0.5, b = -0.8, c = 1.9;
  const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b),
               cc = std::cos(c), sc = std::sin(c);
  for (Vec3& p : in.points)
  {
    p = Vec3{ cc * cb * p.x + (cc * sb * sa - sc * ca) * p.y + (cc * sb * ca + sc * sa) * p.z,
      sc * cb * p.x + (sc * sb * sa + cc * ca) * p.y + (sc * sb * ca - cc * sa) * p.z,
      -sb * p.x + cb * sa * p.y + cb * ca * p.z };
  }
  const sr::Scene scene = buildScene(in);
  checkScene(scene, 400, 3000, "rotated clutteredRoom(60, 2)");
}

// Far from the origin (kilometres, millimetre detail): the offsets scale with the scene.
TEST(VisibilityModes, SameAnswerPerRayFarFromTheOrigin)
{
  sr::SceneInput in = sr::clutteredRoom(40, 2, 5);
  for (Vec3& p : in.points)
  {
    p = p + Vec3{ 2.5e4, -1.3e4, 7.7e3 };
  }
  const sr::Scene scene = buildScene(in);
  checkScene(scene, 300, 1000, "translated clutteredRoom(40, 2)");
}

namespace
{

sr::RadiosityResult solve(const sr::Scene& scene, sr::VisibilityMode mode, int threads,
  sr::SolverKind solver = sr::SolverKind::ProgressiveRefinement, int shadowCacheSize = 128,
  sr::VisibilityEstimator estimator = sr::VisibilityEstimator::Sampled)
{
  sr::RadiosityOptions options;
  options.visibility = mode;
  options.shadowCacheSize = shadowCacheSize;
  options.solver = solver;
  options.estimator = estimator; // Sampled by default: the modes differ only in rays
  options.maxSubdivision = 2; // bit identity, not accuracy: keep the solves short
  options.targetError = 0.5;
  sr::Executor executor;
  executor.threads = threads;
  sr::RadiosityResult r = sr::solveRadiosity(scene, options, executor);
  EXPECT_TRUE(r.ok) << r.error;
  return r;
}

// Through the solver: AllObjects, Hierarchy and Shaft give the very same radiosity (==,
// not near), AllObjects and Hierarchy cast the same rays, Shaft no more; and one thread
// or two give the very same numbers. Shaft's rays are counted the same on any thread
// count without the shadow cache across pairs; with it, which pairs the cache answers
// before their proofs depends on where each thread's run of receivers starts.
void expectSolverModesAgree(const sr::Scene& scene, const char* sceneName)
{
  for (sr::SolverKind solver : { sr::SolverKind::ProgressiveRefinement, sr::SolverKind::Gathering })
  {
    const sr::RadiosityResult all1 = solve(scene, sr::VisibilityMode::AllObjects, 1, solver);
    const sr::RadiosityResult hier1 = solve(scene, sr::VisibilityMode::Hierarchy, 1, solver);
    const sr::RadiosityResult shaft1 = solve(scene, sr::VisibilityMode::Shaft, 1, solver);
    const sr::RadiosityResult all2 = solve(scene, sr::VisibilityMode::AllObjects, 2, solver);
    const sr::RadiosityResult hier2 = solve(scene, sr::VisibilityMode::Hierarchy, 2, solver);
    const sr::RadiosityResult shaft2 = solve(scene, sr::VisibilityMode::Shaft, 2, solver);
    const sr::RadiosityResult uncached1 = solve(scene, sr::VisibilityMode::Shaft, 1, solver, 0);
    const sr::RadiosityResult uncached2 = solve(scene, sr::VisibilityMode::Shaft, 2, solver, 0);
    const sr::RadiosityResult none = solve(scene, sr::VisibilityMode::None, 1, solver);
    ASSERT_EQ(all1.radiosity.size(), scene.patches().size());
    const std::string name = std::string(sceneName) + (solver == sr::SolverKind::Gathering ? ", gathering" : ", progressive");
    // == on the whole vectors: bit for bit.
    EXPECT_TRUE(all1.radiosity == hier1.radiosity) << name;
    EXPECT_TRUE(all1.radiosity == shaft1.radiosity) << name;
    EXPECT_TRUE(all1.irradiance == hier1.irradiance) << name;
    EXPECT_TRUE(all1.irradiance == shaft1.irradiance) << name;
    EXPECT_TRUE(all1.radiosity == all2.radiosity) << name << ": thread count changes AllObjects";
    EXPECT_TRUE(hier1.radiosity == hier2.radiosity) << name << ": thread count changes Hierarchy";
    EXPECT_TRUE(shaft1.radiosity == shaft2.radiosity) << name << ": thread count changes Shaft";
    EXPECT_TRUE(shaft1.irradiance == shaft2.irradiance) << name;
    EXPECT_TRUE(uncached1.radiosity == shaft1.radiosity) << name << ": the shadow cache changes Shaft";
    EXPECT_TRUE(uncached2.radiosity == shaft1.radiosity) << name << ": the shadow cache changes Shaft";
    int differing = 0;
    for (std::size_t i = 0; i < all1.radiosity.size() && i < shaft1.radiosity.size(); ++i)
    {
      if (all1.radiosity[i] != shaft1.radiosity[i] && differing++ < 3)
      {
        ADD_FAILURE() << name << ": patch " << i << " AllObjects " << all1.radiosity[i]
                      << ", Shaft " << shaft1.radiosity[i];
      }
    }
    EXPECT_EQ(all1.iterations, shaft1.iterations) << name;
    EXPECT_EQ(all1.visibility.raysCast, hier1.visibility.raysCast) << name;
    EXPECT_EQ(all1.visibility.raysCast, all2.visibility.raysCast) << name;
    EXPECT_EQ(uncached1.visibility.raysCast, uncached2.visibility.raysCast) << name;
    EXPECT_EQ(uncached1.visibility.pairsAnsweredByShadowCache, 0) << name;
    EXPECT_LE(shaft1.visibility.raysCast, all1.visibility.raysCast) << name;
    EXPECT_LE(shaft2.visibility.raysCast, all1.visibility.raysCast) << name;
    EXPECT_LE(uncached1.visibility.raysCast, shaft1.visibility.raysCast) << name;
    EXPECT_GT(shaft1.visibility.shaftsBuilt, 0) << name;
    EXPECT_EQ(all1.visibility.pairs, shaft1.visibility.pairs) << name;
    // Visibility matters in this scene: no occlusion gives other numbers.
    EXPECT_FALSE(none.radiosity == all1.radiosity) << name;
    std::cout << "  " << name << ": " << scene.patches().size() << " patches, rays AllObjects "
              << all1.visibility.raysCast << ", Shaft " << shaft1.visibility.raysCast << " ("
              << shaft1.visibility.shaftsBuilt << " shafts, " << shaft1.visibility.shaftsEmpty
              << " empty, mean candidates " << shaft1.visibility.meanCandidates() << ")\n";
  }
}

} // namespace

TEST(VisibilityModes, SolverGivesBitIdenticalRadiosity)
{
  const sr::Scene scene = buildScene(sr::clutteredRoom(12, 2, 4));
  ASSERT_GT(scene.patches().size(), 80u);
  expectSolverModesAgree(scene, "clutteredRoom(12, 2)");
}

// Walls that are not axis-aligned: the patches' own planes and their coplanar neighbours
// are only as exact as rounding allows.
TEST(VisibilityModes, SolverGivesBitIdenticalRadiosityInARotatedRoom)
{
  sr::SceneInput in = sr::clutteredRoom(8, 2, 6);
  const double a = 0.5, b = -0.8, c = 1.9;
  const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b),
               cc = std::cos(c), sc = std::sin(c);
  const double m[3][3] = { { cc * cb, cc * sb * sa - sc * ca, cc * sb * ca + sc * sa },
    { sc * cb, sc * sb * sa + cc * ca, sc * sb * ca - cc * sa }, { -sb, cb * sa, cb * ca } };
  for (Vec3& p : in.points)
  {
    p = Vec3{ m[0][0] * p.x + m[0][1] * p.y + m[0][2] * p.z, m[1][0] * p.x + m[1][1] * p.y + m[1][2] * p.z,
          m[2][0] * p.x + m[2][1] * p.y + m[2][2] * p.z } + Vec3{ 3.25, -7.5, 11 };
  }
  expectSolverModesAgree(buildScene(in), "rotated clutteredRoom(8, 2)");
}

TEST(VisibilityModes, SolverGivesBitIdenticalRadiosityInATriangleSoup)
{
  expectSolverModesAgree(buildScene(triangleSoup(120, 9)), "triangle soup (120)");
}

// The same under the default Exact estimator, where the modes' candidate lists become
// blocker polygons cut out of the emitter at every receiver point, in an order of their
// own (largest first, ExactVisibility.h): Hierarchy and Shaft, with the shadow cache and
// without, on 1 and 2 threads, give == radiosity. A rotated room, so that nothing lines
// up by luck.
TEST(VisibilityModes, SolverGivesBitIdenticalRadiosityUnderTheExactEstimator)
{
  sr::SceneInput in = sr::clutteredRoom(6, 2, 5);
  for (Vec3& p : in.points)
  {
    p = Vec3{ 0.8 * p.x - 0.6 * p.y, 0.6 * p.x + 0.8 * p.y, p.z } + Vec3{ 1.5, -2.25, 0.5 };
  }
  const sr::Scene scene = buildScene(in);
  auto solveExact = [&](sr::VisibilityMode mode, int threads, int cache) {
    return solve(scene, mode, threads, sr::SolverKind::ProgressiveRefinement, cache,
      sr::VisibilityEstimator::Exact);
  };
  const sr::RadiosityResult hier1 = solveExact(sr::VisibilityMode::Hierarchy, 1, 128);
  ASSERT_EQ(hier1.radiosity.size(), scene.patches().size());
  // Blocked pairs were cut, not sampled: the order of the cuts is exercised.
  ASSERT_GT(hier1.visibility.pointEvaluations, 0);
  EXPECT_EQ(hier1.visibility.crowdedPairs, 0);
  const sr::RadiosityResult runs[] = { solveExact(sr::VisibilityMode::Hierarchy, 2, 128),
    solveExact(sr::VisibilityMode::Shaft, 1, 128), solveExact(sr::VisibilityMode::Shaft, 2, 128),
    solveExact(sr::VisibilityMode::Shaft, 1, 0), solveExact(sr::VisibilityMode::Shaft, 2, 0) };
  for (const sr::RadiosityResult& r : runs)
  {
    EXPECT_TRUE(r.radiosity == hier1.radiosity);
    EXPECT_TRUE(r.radiosityError == hier1.radiosityError);
  }
}

// Under the Exact estimator Hierarchy and Shaft run the same code; the naive reference
// does not: AllObjects cuts every other triangle out of the emitter, without a shaft, a
// candidate list, a proof or the touching test. A small rotated room (few enough
// polygons that no pair leaves the exact cut), so that both cut exactly: they agree to
// rounding. A blocker the shaft's list missed would show here as light where the naive
// reference has none.
TEST(VisibilityModes, TheExactCutThroughTheShaftMatchesTheNaiveReference)
{
  sr::SceneInput in = sr::clutteredRoom(3, 1, 5);
  for (Vec3& p : in.points)
  {
    p = Vec3{ 0.8 * p.x - 0.6 * p.y, 0.6 * p.x + 0.8 * p.y, p.z } + Vec3{ 1.5, -2.25, 0.5 };
  }
  const sr::Scene scene = buildScene(in);
  auto solveExact = [&](sr::VisibilityMode mode) {
    return solve(scene, mode, 2, sr::SolverKind::Gathering, 128, sr::VisibilityEstimator::Exact);
  };
  const sr::RadiosityResult naive = solveExact(sr::VisibilityMode::AllObjects);
  const sr::RadiosityResult shaft = solveExact(sr::VisibilityMode::Shaft);
  ASSERT_TRUE(naive.ok && shaft.ok) << naive.error << shaft.error;
  EXPECT_EQ(naive.visibility.crowdedPairs, 0);
  EXPECT_EQ(shaft.visibility.crowdedPairs, 0);
  EXPECT_GT(shaft.visibility.shaftsFullyBlocked + shaft.visibility.pointEvaluations, 0);
  double worst = 0, brightest = 0;
  for (std::size_t k = 0; k < shaft.radiosity.size(); ++k)
  {
    brightest = std::max(brightest, naive.radiosity[k]);
  }
  for (std::size_t k = 0; k < shaft.radiosity.size(); ++k)
  {
    worst = std::max(worst, std::fabs(shaft.radiosity[k] - naive.radiosity[k]));
  }
  std::cout << "  worst difference " << worst / brightest << " of the brightest patch\n";
  // Rounding, and the element rules (all dark, unreachable) reading other blocker lists
  // near their thresholds: 2e-9 seen. A missed blocker moves a patch by far more, as
  // leaving visibility out altogether shows.
  EXPECT_LT(worst, 1e-7 * brightest);
  const sr::RadiosityResult none = solveExact(sr::VisibilityMode::None);
  double shadows = 0;
  for (std::size_t k = 0; k < none.radiosity.size(); ++k)
  {
    shadows = std::max(shadows, std::fabs(none.radiosity[k] - naive.radiosity[k]));
  }
  EXPECT_GT(shadows, 1e-4 * brightest); // 9e-4 of the light, the brightest patch
}

namespace
{

Vec3 rotate(const Vec3& p, double a, double b, double c)
{
  const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b),
               cc = std::cos(c), sc = std::sin(c);
  return { cc * cb * p.x + (cc * sb * sa - sc * ca) * p.y + (cc * sb * ca + sc * sa) * p.z,
    sc * cb * p.x + (sc * sb * sa + cc * ca) * p.y + (sc * sb * ca - cc * sa) * p.z,
    -sb * p.x + cb * sa * p.y + cb * ca * p.z };
}

} // namespace

// Patches of one flat wall exchange nothing: every pair is coplanar, so the solver must
// call it back-facing, cast no ray and give the other patches no irradiance at all. Holds
// for an axis-aligned wall; the rotated wall is the same wall.
TEST(VisibilityModes, CoplanarPatchesExchangeNothing)
{
  for (int rotated = 0; rotated < 2; ++rotated)
  {
    sr::SceneInput in;
    const double e = 1, none = 0, r = 0.5;
    sr::appendGrid(in, { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, 1, 1, &e, &r);
    sr::appendGrid(in, { 1, 0, 0 }, { 3, 0, 0 }, { 3, 2, 0 }, { 1, 2, 0 }, 2, 2, &none, &r);
    if (rotated)
    {
      for (Vec3& p : in.points)
      {
        p = rotate(p, 0.5, -0.8, 1.9) + Vec3{ 3.25, -7.5, 11 };
      }
    }
    const sr::Scene scene = buildScene(in);
    for (const sr::VisibilityMode mode : { sr::VisibilityMode::AllObjects, sr::VisibilityMode::Shaft })
    {
      const sr::RadiosityResult res = solve(scene, mode, 1);
      ASSERT_TRUE(res.ok);
      const char* what = rotated ? "rotated wall" : "axis-aligned wall";
      EXPECT_EQ(res.visibility.backFacingPairs, res.visibility.pairs) << what << ", " << sr::toString(mode);
      EXPECT_EQ(res.visibility.raysCast, 0) << what << ", " << sr::toString(mode);
      EXPECT_EQ(res.visibility.shaftsBuilt, 0) << what << ", " << sr::toString(mode);
      for (std::size_t p = 1; p < scene.patches().size(); ++p)
      {
        EXPECT_EQ(res.irradiance[p], 0.0) << what << ", " << sr::toString(mode) << ", patch " << p;
      }
    }
  }
}

// The solver's form factors themselves (Transport's rows, before any solving blurs them
// below double precision) do not depend on the visibility mode, in a room whose walls are
// not axis-aligned.
TEST(VisibilityModes, FormFactorRowsAreBitIdenticalInARotatedRoom)
{
  sr::SceneInput in = sr::clutteredRoom(8, 2, 6);
  for (Vec3& p : in.points)
  {
    p = rotate(p, 0.5, -0.8, 1.9) + Vec3{ 3.25, -7.5, 11 };
  }
  const sr::Scene scene = buildScene(in);
  sr::RadiosityOptions all, hier, shaft;
  all.visibility = sr::VisibilityMode::AllObjects;
  hier.visibility = sr::VisibilityMode::Hierarchy;
  shaft.visibility = sr::VisibilityMode::Shaft;
  all.estimator = hier.estimator = shaft.estimator = sr::VisibilityEstimator::Sampled;
  all.maxSubdivision = hier.maxSubdivision = shaft.maxSubdivision = 2;
  const sr::Transport tAll(scene, sr::transportOptions(all)), tHier(scene, sr::transportOptions(hier)),
    tShaft(scene, sr::transportOptions(shaft));
  sr::Executor executor;
  executor.threads = 1;
  const int n = static_cast<int>(scene.patches().size());
  int differing = 0;
  for (int i = 0; i < n; ++i)
  {
    std::vector<float> rowAll, rowHier, rowShaft, error;
    sr::VisibilityStats stats;
    tAll.formFactorsTo(i, rowAll, error, stats, executor);
    tHier.formFactorsTo(i, rowHier, error, stats, executor);
    tShaft.formFactorsTo(i, rowShaft, error, stats, executor);
    for (int j = 0; j < n; ++j)
    {
      EXPECT_EQ(rowAll[j], rowHier[j]) << "F(" << j << " -> " << i << ")";
      if (rowAll[j] != rowShaft[j] && differing++ < 5)
      {
        ADD_FAILURE() << "F(" << j << " -> " << i << "): AllObjects " << rowAll[j] << ", Shaft "
                      << rowShaft[j] << "; patch normals' dot "
                      << sr::dot(scene.patches()[i].normal, scene.patches()[j].normal);
      }
    }
  }
  EXPECT_EQ(differing, 0);
}

// A convex enclosure needs no visibility at all, under the Sampled estimator too, whose
// lists keep overlapping leaves closed: the touching proof sees the leaves' triangles,
// finds they only touch each shaft's hull, and no ray is cast. Hierarchy mode, which has
// no shafts, casts every ray and must find nothing blocked (the same radiosity).
TEST(VisibilityModes, AConvexEnclosureCastsNoRaysWhenSampled)
{
  const sr::Scene scene = buildScene(sr::clutteredFurnace(0.9, 0.01, 0, 4));
  const sr::RadiosityResult shaft = solve(scene, sr::VisibilityMode::Shaft, 1);
  const sr::RadiosityResult hier = solve(scene, sr::VisibilityMode::Hierarchy, 1);
  std::cout << "  convex furnace, Sampled: " << shaft.visibility.shaftsBuilt << " shafts, "
            << shaft.visibility.shaftsOnlyTouched << " only touched, " << shaft.visibility.shaftsEmpty
            << " empty; Hierarchy cast " << hier.visibility.raysCast << " rays\n";
  EXPECT_EQ(shaft.visibility.raysCast, 0);
  EXPECT_GT(shaft.visibility.shaftsOnlyTouched, 0);
  EXPECT_GT(hier.visibility.raysCast, 0);
  ASSERT_EQ(shaft.radiosity.size(), hier.radiosity.size());
  for (std::size_t p = 0; p < shaft.radiosity.size(); ++p)
  {
    EXPECT_EQ(shaft.radiosity[p], hier.radiosity[p]) << "patch " << p;
  }
}

namespace
{

// A unit floor (patch 0) under a unit ceiling light (patch 1), and 100 small triangles
// (patches 2...) lying flat at `height` above the floor in a row along its edge x = 1,
// each reaching past it: no node of theirs lies inside the shaft (a node inside is kept
// closed whole), so the walk meets every one of them.
sr::SceneInput floorWithFlakes(double height)
{
  sr::SceneInput in;
  const double none = 0, one = 1, r = 0.5;
  sr::appendGrid(in, { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, 1, 1, &none, &r);
  sr::appendGrid(in, { 0, 0, 1 }, { 0, 1, 1 }, { 1, 1, 1 }, { 1, 0, 1 }, 1, 1, &one, &r);
  for (int k = 0; k < 100; ++k)
  {
    const std::int64_t base = static_cast<std::int64_t>(in.points.size());
    const Vec3 a{ 0.995, 0.001 + 0.01 * k, height };
    in.points.push_back(a);
    in.points.push_back(a + Vec3{ 0.01, 0, 0 });
    in.points.push_back(a + Vec3{ 0, 0.008, 0 });
    in.polygons.push_back({ base, base + 1, base + 2 });
    in.emission.push_back(0);
    in.reflectance.push_back(0.5);
  }
  return in;
}

} // namespace

// Flakes lying within half the self-hit offset in front of the floor cannot meet a shadow
// segment (they stay a full offset in front of both patches) nor the exact cut (it clips
// blockers to the same band): the open list drops them, the walk's record says Outside,
// and the ray list (closed leaves, more of them than the touching proof expands) is found
// to stand for nothing, so no ray is cast. At twice the offset they are real blockers.
TEST(VisibilityModes, FlakesOnAPatchWithinHalfTheOffsetAreNoCandidates)
{
  const double tol = buildScene(floorWithFlakes(0.5)).selfHitOffset();
  for (const double factor : { 0.4999, 2.0 })
  {
    const sr::Scene scene = buildScene(floorWithFlakes(factor * tol));
    ASSERT_EQ(scene.selfHitOffset(), tol);
    sr::Bvh bvh;
    bvh.build(scene);
    const sr::Shaft shaft = sr::formPatchShaft(scene.patches()[1], scene.patches()[0], tol);
    sr::CandidateList open, rays;
    std::vector<sr::VisitedItem> visited;
    sr::buildCandidateList(shaft, bvh, scene, 1, 0, open, &visited);
    sr::buildRayCandidateList(shaft, bvh, 1, 0, rays);
    const bool near = factor < 1;
    int flakesRecorded = 0;
    for (const sr::VisitedItem& v : visited)
    {
      if (v.item.kind == sr::Candidate::Object && !v.reference)
      {
        ++flakesRecorded;
        EXPECT_EQ(v.classification == sr::Overlap::Outside, near) << "flakes at " << factor;
      }
    }
    EXPECT_EQ(flakesRecorded, 100) << factor;
    EXPECT_EQ(open.size(), near ? 0u : 100u) << factor;
    EXPECT_GT(rays.size(), 32u) << factor; // closed leaves, more than PairVisibility::MaxTouchingProof
    EXPECT_EQ(sr::standsForAnyTriangle(shaft, bvh, rays), !near) << factor;

    sr::RadiosityOptions options;
    options.visibility = sr::VisibilityMode::Shaft;
    options.estimator = sr::VisibilityEstimator::Sampled;
    const sr::Transport transport(scene, sr::transportOptions(options));
    sr::PairScratch scratch;
    sr::VisibilityStats stats;
    const sr::TransportProbe::ShaftProof proof = sr::TransportProbe(transport).shaftProof(1, 0, scratch, stats);
    EXPECT_EQ(proof, near ? sr::TransportProbe::ShaftProof::Visible : sr::TransportProbe::ShaftProof::None) << factor;
    EXPECT_EQ(stats.shaftsEmpty, near ? 1 : 0) << factor;
  }
}

namespace
{

struct CachedRow
{
  std::vector<float> values, errors;
  sr::VisibilityStats stats;
};

CachedRow rowTo(const sr::Scene& scene, int emitter, sr::VisibilityMode mode, int cache,
  int threads, sr::FormFactorKernel kernel = sr::FormFactorKernel::PointToPolygon)
{
  sr::RadiosityOptions options;
  options.visibility = mode;
  options.estimator = sr::VisibilityEstimator::Sampled;
  options.kernel = kernel;
  options.maxSubdivision = 2;
  options.shadowCacheSize = cache;
  sr::Executor executor;
  executor.threads = threads;
  const sr::Transport transport(scene, sr::transportOptions(options));
  CachedRow r;
  transport.formFactorsTo(emitter, r.values, r.errors, r.stats, executor);
  return r;
}

int firstEmitter(const sr::Scene& scene)
{
  for (int p = 0; p < static_cast<int>(scene.patches().size()); ++p)
  {
    if (scene.patches()[p].emission[0] > 0)
    {
      return p;
    }
  }
  return -1;
}

// One emitter row in Shaft mode with the shadow cache across pairs (on one thread and
// two, and with room for a single blocker) against Hierarchy mode and Shaft without the
// cache: the very same factors and errors. Returns the cached 1-thread row.
CachedRow expectCachedRowAgrees(const sr::Scene& scene, int emitter, const char* name,
  sr::FormFactorKernel kernel = sr::FormFactorKernel::PointToPolygon)
{
  const CachedRow hierarchy = rowTo(scene, emitter, sr::VisibilityMode::Hierarchy, 128, 1, kernel);
  const CachedRow uncached = rowTo(scene, emitter, sr::VisibilityMode::Shaft, 0, 1, kernel);
  for (const CachedRow& cached : { rowTo(scene, emitter, sr::VisibilityMode::Shaft, 128, 1, kernel),
         rowTo(scene, emitter, sr::VisibilityMode::Shaft, 128, 2, kernel),
         rowTo(scene, emitter, sr::VisibilityMode::Shaft, 1, 1, kernel) })
  {
    EXPECT_TRUE(cached.values == hierarchy.values) << name;
    EXPECT_TRUE(cached.errors == hierarchy.errors) << name;
    // A pair answered by the cache builds no shaft; every other pair builds one.
    EXPECT_EQ(cached.stats.shaftsBuilt + cached.stats.pairsAnsweredByShadowCache,
      uncached.stats.shaftsBuilt) << name;
    EXPECT_LE(cached.stats.raysCast, hierarchy.stats.raysCast) << name;
    EXPECT_GE(cached.stats.raysCast, uncached.stats.raysCast) << name;
  }
  EXPECT_TRUE(uncached.values == hierarchy.values) << name;
  EXPECT_EQ(uncached.stats.pairsAnsweredByShadowCache, 0) << name;
  EXPECT_GT(hierarchy.stats.raysCast, 0) << name;
  const CachedRow cached = rowTo(scene, emitter, sr::VisibilityMode::Shaft, 128, 1, kernel);
  std::cout << "  " << name << ": " << scene.patches().size() << " patches; row " << emitter << ": "
            << cached.stats.pairsAnsweredByShadowCache << " pairs answered by the shadow cache, "
            << cached.stats.shaftsBuilt << " shafts against " << uncached.stats.shaftsBuilt
            << " without it (" << cached.stats.shaftsFullyBlocked << " closed, "
            << cached.stats.shaftsEmpty + cached.stats.shaftsOnlyTouched << " empty or touched); rays "
            << cached.stats.raysCast << " against " << uncached.stats.raysCast << " (Hierarchy "
            << hierarchy.stats.raysCast << ")\n";
  return cached;
}

} // namespace

// The shadow cache across pairs (ShadowCache.h) in a crowded room's light row, under the
// Sampled estimator: most rays are blocked, by boxes that hide neighbouring receivers
// too, so the cache answers whole pairs before any shaft is built, and every form factor
// stays bit for bit what Hierarchy mode (no shafts at all) gives. The disk kernel's rays
// go the same way.
TEST(VisibilityModes, TheShadowCacheAcrossPairsAnswersCrowdedPairsWithoutShafts)
{
  const sr::Scene scene = buildScene(sr::scalingRoom(600, 4, 5));
  const int light = firstEmitter(scene);
  ASSERT_GE(light, 0);
  const CachedRow cached = expectCachedRowAgrees(scene, light, "scalingRoom(600, 4)");
  EXPECT_GT(cached.stats.pairsAnsweredByShadowCache, cached.stats.shaftsBuilt / 20); // 128 of 1822 measured
  const CachedRow disk = expectCachedRowAgrees(scene, light, "scalingRoom(600, 4), disk kernel",
    sr::FormFactorKernel::Disk);
  EXPECT_GT(disk.stats.pairsAnsweredByShadowCache, 0);
}

// Walls that close shafts, and empty shafts, between pairs the cache answers: a pair
// whose walk the cache put off and whose proofs then answer it (closed: every later ray
// blocked; empty or only touched: every later ray visible) gives the same factor as
// without the cache. The partitioned room's rows alternate all of these.
TEST(VisibilityModes, TheShadowCacheAcrossPairsKeepsTheProofsAnswers)
{
  const sr::Scene scene = buildScene(sr::partitionedRoom(3, 6));
  const int light = firstEmitter(scene);
  ASSERT_GE(light, 0);
  for (int emitter : { light, static_cast<int>(scene.patches().size()) / 3 })
  {
    const CachedRow cached = expectCachedRowAgrees(scene, emitter, "partitionedRoom(3, 6)");
    EXPECT_GT(cached.stats.pairsAnsweredByShadowCache, 0);
    EXPECT_GT(cached.stats.shaftsFullyBlocked, 0);
    EXPECT_GT(cached.stats.shaftsEmpty + cached.stats.shaftsOnlyTouched, 0);
  }
}

// The cache's own bookkeeping: the latest first, a blocker held once, the oldest dropped.
TEST(ShadowCache, KeepsTheLatestBlockersFirstAndEachOnce)
{
  sr::RowShadowCache cache;
  cache.remember({ sr::Candidate::Object, 1, sr::Box() });
  EXPECT_TRUE(cache.empty()) << "capacity 0 holds nothing";
  cache.setCapacity(3);
  for (int k : { 1, 2, 3, 2, 4 })
  {
    cache.remember({ sr::Candidate::Leaf, k, sr::Box() });
  }
  cache.remember({ sr::Candidate::Object, 4, sr::Box() }); // another kind: another blocker
  auto order = [&] {
    std::vector<std::pair<int, int>> v;
    for (const sr::Candidate& c : cache.blockers())
    {
      v.push_back({ static_cast<int>(c.kind), c.index });
    }
    return v;
  };
  const std::vector<std::pair<int, int>> expected = { { sr::Candidate::Object, 4 },
    { sr::Candidate::Leaf, 4 }, { sr::Candidate::Leaf, 2 } };
  EXPECT_EQ(order(), expected);
  cache.remember({ sr::Candidate::Leaf, 2, sr::Box() }); // held: moves to the front
  const std::vector<std::pair<int, int>> moved = { { sr::Candidate::Leaf, 2 },
    { sr::Candidate::Object, 4 }, { sr::Candidate::Leaf, 4 } };
  EXPECT_EQ(order(), moved);
  cache.setCapacity(1);
  ASSERT_EQ(cache.blockers().size(), 1u);
  EXPECT_EQ(cache.blockers()[0].index, 2);
  cache.setCapacity(0);
  EXPECT_TRUE(cache.empty());
}
