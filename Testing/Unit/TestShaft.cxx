// Shaft classification against brute force (Haines & Wallace 1991, "Testing an item
// against the shaft"). For two boxes A and B the shaft must be their convex hull; this
// file checks classifyBox against two oracles of its own that share no code with the
// engine:
//  - an exact one-dimensional linear program: conv(A u B) is the union over s in [0, 1]
//    of the boxes (1 - s) A + s B, whose bounds are linear in s, so "point p in the hull"
//    and "box C meets the hull" are each an intersection of intervals of s;
//  - the convex hull of the 16 corners by brute force (every triple whose plane has all
//    points on one side), plus sampled segments between random points of A and B.
#include "scene/Bvh.h"
#include "scene/Scene.h"
#include "scene/SceneLibrary.h"
#include "shaft/CandidateList.h"
#include "shaft/Shaft.h"
#include "UnitTestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace
{

using sr::Box;
using sr::Overlap;
using sr::Vec3;

// --- Oracle 1: the 1-D linear program in s -------------------------------------------
// Collects constraints alpha + beta * s <= gamma and keeps the feasible interval of s.
struct SInterval
{
  double lo = 0, hi = 1;
  bool feasible = true;
  void lessEqual(double alpha, double beta, double gamma)
  {
    const double r = gamma - alpha;
    if (beta > 0)
    {
      hi = std::min(hi, r / beta);
    }
    else if (beta < 0)
    {
      lo = std::max(lo, r / beta);
    }
    else if (r < 0)
    {
      feasible = false;
    }
  }
  bool empty() const { return !feasible || lo > hi; }
};

// Does box C come within `slack` of conv(A u B) (slack < 0: does it meet it robustly)?
// For fixed s the set (1-s)A + sB is the box [(1-s)A.lo + sB.lo, (1-s)A.hi + sB.hi].
bool hullMeetsBox(const Box& a, const Box& b, const Box& c, double slack)
{
  SInterval s;
  for (int k = 0; k < 3; ++k)
  {
    // (1-s) a.lo + s b.lo <= c.hi + slack
    s.lessEqual(a.lo[k], b.lo[k] - a.lo[k], c.hi[k] + slack);
    // (1-s) a.hi + s b.hi >= c.lo - slack
    s.lessEqual(-a.hi[k], -(b.hi[k] - a.hi[k]), -(c.lo[k] - slack));
  }
  return !s.empty();
}

bool inHull(const Box& a, const Box& b, const Vec3& p, double slack)
{
  return hullMeetsBox(a, b, Box(p, p), slack);
}

// --- Oracle 2: brute-force hull of the 16 corners -------------------------------------
using srtest::outsideBy;
using srtest::Plane;

std::vector<Vec3> corners16(const Box& a, const Box& b)
{
  std::vector<Vec3> pts;
  for (int c = 0; c < 8; ++c)
  {
    pts.push_back(a.corner(c));
    pts.push_back(b.corner(c));
  }
  std::sort(pts.begin(), pts.end(), [](const Vec3& p, const Vec3& q) {
    return p.x != q.x ? p.x < q.x : (p.y != q.y ? p.y < q.y : p.z < q.z);
  });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  return pts;
}

// Facet planes of the hull; empty when the points are coplanar (a flat hull).
std::vector<Plane> bruteForceHull(const std::vector<Vec3>& pts, double eps)
{
  std::vector<Plane> planes;
  for (const srtest::SupportingPlane& s : srtest::supportingPlanes(pts, eps, 1e-12))
  {
    if (!s.flat)
    {
      planes.push_back(s.plane);
    }
  }
  return planes;
}

// --- Random boxes --------------------------------------------------------------------
using srtest::randomPointIn;

double snap(double v) { return std::round(v * 4) / 4; } // a coarse grid: equal faces happen

Box continuousBox(std::mt19937& rng)
{
  std::uniform_real_distribution<double> pos(-5, 5), size(0.05, 4);
  const Vec3 lo{ pos(rng), pos(rng), pos(rng) };
  return { lo, lo + Vec3{ size(rng), size(rng), size(rng) } };
}

Box gridBox(std::mt19937& rng)
{
  std::uniform_int_distribution<int> pos(-12, 12), size(0, 10);
  Vec3 lo, hi;
  for (int k = 0; k < 3; ++k)
  {
    lo[k] = pos(rng) * 0.25;
    hi[k] = lo[k] + size(rng) * 0.25; // size 0: a flat box
  }
  return { lo, hi };
}

Box flatten(Box b, int axis)
{
  b.hi[axis] = b.lo[axis];
  return b;
}

Box subBox(const Box& outer, std::mt19937& rng, bool snapped)
{
  Vec3 p = randomPointIn(outer, rng), q = randomPointIn(outer, rng);
  if (snapped)
  {
    for (int k = 0; k < 3; ++k)
    {
      p[k] = std::clamp(snap(p[k]), outer.lo[k], outer.hi[k]);
      q[k] = std::clamp(snap(q[k]), outer.lo[k], outer.hi[k]);
    }
  }
  return { sr::vmin(p, q), sr::vmax(p, q) };
}

struct BoxPair
{
  Box a, b;
  std::string kind;
};

// Pairs of every kind the solver meets: generic, on a grid (equal and touching faces),
// nested, equal, flat (patches) facing each other or at right angles, sharing an edge.
BoxPair randomPair(std::mt19937& rng, int trial)
{
  std::uniform_int_distribution<int> axisDist(0, 2);
  switch (trial % 10)
  {
    case 0:
    case 1: return { continuousBox(rng), continuousBox(rng), "generic" };
    case 2: return { gridBox(rng), gridBox(rng), "grid" };
    case 3:
    {
      const Box a = continuousBox(rng);
      const Box b = subBox(a, rng, false);
      return trial % 20 < 10 ? BoxPair{ a, b, "nested" } : BoxPair{ b, a, "nested" };
    }
    case 4:
    {
      const Box a = gridBox(rng);
      return { a, subBox(a, rng, true), "nested-grid" };
    }
    case 5:
    {
      const Box a = continuousBox(rng);
      return { a, a, "equal" };
    }
    case 6:
    {
      // Touching: b starts where a ends on one axis; on the grid other faces may match.
      Box a = gridBox(rng), b = gridBox(rng);
      const int k = axisDist(rng);
      const double w = b.hi[k] - b.lo[k];
      b.lo[k] = a.hi[k];
      b.hi[k] = a.hi[k] + w;
      return { a, b, "touching" };
    }
    case 7:
    {
      // Two patches facing each other: flat on the same axis at different heights.
      const int k = axisDist(rng);
      return { flatten(continuousBox(rng), k), flatten(continuousBox(rng), k), "flat-parallel" };
    }
    case 8:
    {
      const int k = axisDist(rng);
      const int l = (k + 1 + trial % 2) % 3;
      return { flatten(continuousBox(rng), k), flatten(continuousBox(rng), l), "flat-perpendicular" };
    }
    default:
    {
      // Two wall patches meeting at a corner of the room: flat on different axes, sharing
      // an edge line (grid values make the shared coordinates exact).
      Box a = flatten(gridBox(rng), 0), b = flatten(gridBox(rng), 1);
      b.lo.x = a.lo.x;
      a.lo.y = b.lo.y;
      a.hi.y = std::max(a.hi.y, a.lo.y);
      b.hi.x = std::max(b.hi.x, b.lo.x);
      return { a, b, "flat-edge" };
    }
  }
}

// Items: boxes of all sizes around and inside the pair, some flat, some on the grid, some
// small boxes around points of the hull (to get "inside"), some that straddle its surface.
Box randomItem(const Box& a, const Box& b, std::mt19937& rng, int k)
{
  Box extent = a;
  extent.expand(b);
  const double size = std::max(1.0, sr::length(extent.diagonal()));
  std::uniform_real_distribution<double> u(0, 1);
  const Box around = extent.padded(0.3 * size);
  switch (k % 6)
  {
    case 0: return subBox(around, rng, false);
    case 1: return subBox(around, rng, true);
    case 2:
    {
      // A small box around a point of the hull.
      const double s = u(rng);
      const Vec3 p = randomPointIn(a, rng) * (1 - s) + randomPointIn(b, rng) * s;
      const double r = u(rng) * 0.1 * size;
      return { p - Vec3{ r, r * u(rng), r }, p + Vec3{ r * u(rng), r, r * u(rng) } };
    }
    case 3:
    {
      Box c = subBox(around, rng, false);
      const int axis = static_cast<int>(u(rng) * 3) % 3;
      return flatten(c, axis);
    }
    case 4:
    {
      // A thin box near a random point close to the hull's surface.
      const double s = u(rng) < 0.5 ? 0.0 : (u(rng) < 0.5 ? 1.0 : u(rng));
      const Vec3 p = a.corner(static_cast<int>(u(rng) * 8) % 8) * (1 - s) +
        b.corner(static_cast<int>(u(rng) * 8) % 8) * s;
      const double r = u(rng) * 0.05 * size;
      return { p - Vec3{ r * u(rng), r * u(rng), r * u(rng) }, p + Vec3{ r * u(rng), r * u(rng), r * u(rng) } };
    }
    default: return subBox(extent, rng, false);
  }
}

// Closed slab test of the segment p -> q against box c.
bool segmentHitsBox(const Vec3& p, const Vec3& q, const Box& c)
{
  double t0 = 0, t1 = 1;
  for (int k = 0; k < 3; ++k)
  {
    const double d = q[k] - p[k];
    if (d == 0)
    {
      if (p[k] < c.lo[k] || p[k] > c.hi[k])
      {
        return false;
      }
      continue;
    }
    double ta = (c.lo[k] - p[k]) / d, tb = (c.hi[k] - p[k]) / d;
    if (ta > tb)
    {
      std::swap(ta, tb);
    }
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1)
    {
      return false;
    }
  }
  return true;
}

double scaleOf(const Box& a, const Box& b)
{
  Box e = a;
  e.expand(b);
  return std::max(1.0, e.magnitude());
}

} // namespace

// The oracles themselves: the linear program, the brute-force hull and sampled segments
// agree with each other away from the hull's surface.
TEST(ShaftClassify, OraclesAgree)
{
  std::mt19937 rng(11);
  int checked = 0;
  for (int trial = 0; trial < 300; ++trial)
  {
    const BoxPair pair = randomPair(rng, trial);
    const double eps = 1e-9 * scaleOf(pair.a, pair.b);
    const std::vector<Plane> hull = bruteForceHull(corners16(pair.a, pair.b), eps);
    // Points on segments between the boxes are in the hull by construction.
    for (int k = 0; k < 50; ++k)
    {
      const double s = std::uniform_real_distribution<double>(0, 1)(rng);
      const Vec3 p = randomPointIn(pair.a, rng) * (1 - s) + randomPointIn(pair.b, rng) * s;
      ASSERT_TRUE(inHull(pair.a, pair.b, p, eps)) << pair.kind;
      if (!hull.empty())
      {
        ASSERT_LE(outsideBy(hull, p), eps) << pair.kind;
      }
    }
    if (hull.empty())
    {
      continue;
    }
    Box extent = pair.a;
    extent.expand(pair.b);
    for (int k = 0; k < 200; ++k)
    {
      const Vec3 p = randomPointIn(extent.padded(1), rng);
      const double out = outsideBy(hull, p);
      if (std::fabs(out) < 1e-7)
      {
        continue;
      }
      ++checked;
      ASSERT_EQ(out < 0, inHull(pair.a, pair.b, p, 0)) << pair.kind << " outside by " << out;
    }
  }
  EXPECT_GT(checked, 10000);
}

// The heart of it: nothing called Outside meets the hull, everything called Inside lies in
// it, and everything robustly inside the hull is called Inside.
TEST(ShaftClassify, AgreesWithBruteForceHull)
{
  std::mt19937 rng(2024);
  std::map<std::string, std::array<int, 3>> counts; // per pair kind: outside, overlap, inside
  int segmentsTested = 0;
  for (int trial = 0; trial < 3000; ++trial)
  {
    const BoxPair pair = randomPair(rng, trial);
    const Box& a = pair.a;
    const Box& b = pair.b;
    const double eps = 1e-9 * scaleOf(a, b);
    const sr::Shaft shaft = sr::formShaft(a, b, 0);
    ASSERT_EQ(shaft.planeCount, shaft.joiningPlaneCount);
    const std::vector<Plane> hull = bruteForceHull(corners16(a, b), eps);
    for (int k = 0; k < 60; ++k)
    {
      const Box item = randomItem(a, b, rng, k);
      const Overlap c = sr::classifyBox(shaft, item);
      ++counts[pair.kind][static_cast<int>(c)];
      const bool meetsRobustly = hullMeetsBox(a, b, item, -eps);
      const bool nearOrMeets = hullMeetsBox(a, b, item, eps);
      if (c == Overlap::Outside)
      {
        ASSERT_FALSE(meetsRobustly) << pair.kind << ": item meets the hull but was called Outside";
        // The 16-corner hull agrees: no corner of the item lies inside it, and no corner
        // of either box lies inside the item.
        if (!hull.empty())
        {
          for (int v = 0; v < 8; ++v)
          {
            ASSERT_GT(outsideBy(hull, item.corner(v)), -eps) << pair.kind;
          }
        }
        for (int v = 0; v < 8; ++v)
        {
          for (const Box* ref : { &a, &b })
          {
            const Vec3 q = ref->corner(v);
            bool strictlyIn = true;
            for (int k = 0; k < 3; ++k)
            {
              strictlyIn = strictlyIn && q[k] > item.lo[k] + eps && q[k] < item.hi[k] - eps;
            }
            ASSERT_FALSE(strictlyIn) << pair.kind << ": a reference corner inside an Outside item";
          }
        }
        // Sampled segments between the boxes (corners included) never hit it, unless it
        // only touches the hull's surface within rounding.
        for (int s = 0; s < 40; ++s)
        {
          const Vec3 p = s < 8 ? a.corner(s) : randomPointIn(a, rng);
          const Vec3 q = s < 8 ? b.corner((s * 3) % 8) : randomPointIn(b, rng);
          ++segmentsTested;
          if (segmentHitsBox(p, q, item))
          {
            ASSERT_TRUE(nearOrMeets) << pair.kind << ": oracle missed a segment hit";
          }
        }
      }
      bool allCornersRobustlyInside = true;
      for (int v = 0; v < 8; ++v)
      {
        const Vec3 corner = item.corner(v);
        if (c == Overlap::Inside)
        {
          ASSERT_TRUE(inHull(a, b, corner, eps)) << pair.kind << ": Inside item with a corner out";
          if (!hull.empty())
          {
            ASSERT_LE(outsideBy(hull, corner), eps) << pair.kind;
          }
        }
        allCornersRobustlyInside = allCornersRobustlyInside && inHull(a, b, corner, -eps);
      }
      if (allCornersRobustlyInside)
      {
        // The shaft is exactly the hull: what lies strictly inside it is Inside.
        ASSERT_EQ(c, Overlap::Inside) << pair.kind << ": item strictly inside the hull";
      }
      if (meetsRobustly)
      {
        ASSERT_NE(c, Overlap::Outside);
      }
    }
  }
  for (const auto& kc : counts)
  {
    std::cout << "  " << kc.first << ": outside " << kc.second[0] << ", overlapping "
              << kc.second[1] << ", inside " << kc.second[2] << "\n";
    // Every pair kind produced items of every class that its geometry allows.
    EXPECT_GT(kc.second[0], 0) << kc.first;
    EXPECT_GT(kc.second[1], 0) << kc.first;
  }
  EXPECT_GT(counts["generic"][2], 0);
  EXPECT_GT(counts["nested"][2], 0);
  EXPECT_GT(segmentsTested, 100000);
}

// The tolerance only ever widens: an item Outside with tolerance is Outside without, and
// an item within the tolerance of the hull is never Outside.
TEST(ShaftClassify, ToleranceWidens)
{
  std::mt19937 rng(5);
  for (int trial = 0; trial < 1000; ++trial)
  {
    const BoxPair pair = randomPair(rng, trial);
    const double tol = 1e-3 * scaleOf(pair.a, pair.b);
    const sr::Shaft tight = sr::formShaft(pair.a, pair.b, 0);
    const sr::Shaft wide = sr::formShaft(pair.a, pair.b, tol);
    for (int k = 0; k < 30; ++k)
    {
      const Box item = randomItem(pair.a, pair.b, rng, k);
      const Overlap cw = sr::classifyBox(wide, item);
      if (cw == Overlap::Outside)
      {
        ASSERT_EQ(sr::classifyBox(tight, item), Overlap::Outside) << pair.kind;
        ASSERT_FALSE(hullMeetsBox(pair.a, pair.b, item, 0.5 * tol)) << pair.kind;
      }
    }
  }
}

namespace
{

// Trial `trial`'s random shaft for the batched-classification tests: every other one
// with a tolerance, every third with a reference plane.
sr::Shaft batchShaft(const BoxPair& pair, int trial, std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(-1, 1);
  const double tol = trial % 2 ? 1e-3 * scaleOf(pair.a, pair.b) : 0;
  sr::Shaft shaft = sr::formShaft(pair.a, pair.b, tol);
  if (trial % 3 == 0)
  {
    sr::addReferencePlane(shaft, sr::normalize(Vec3{ u(rng), u(rng), u(rng) }), pair.a.center());
  }
  return shaft;
}

} // namespace

// Two boxes at once (the walks classify a node's children together): the same answers
// as one at a time, for every class, with tolerance and reference planes, and when only
// one of the two meets the extent box.
TEST(ShaftClassify, PairOfBoxesAsOneAtATime)
{
  std::mt19937 rng(77);
  std::array<int, 3> seen{};
  for (int trial = 0; trial < 2000; ++trial)
  {
    const BoxPair pair = randomPair(rng, trial);
    const sr::Shaft shaft = batchShaft(pair, trial, rng);
    for (int k = 0; k < 30; ++k)
    {
      const Box first = randomItem(pair.a, pair.b, rng, k);
      const Box second = k % 5 == 0 ? first : randomItem(pair.a, pair.b, rng, k + 1);
      Overlap both[2];
      sr::classifyBoxPair(shaft, first, second, both);
      ASSERT_EQ(both[0], sr::classifyBox(shaft, first)) << pair.kind;
      ASSERT_EQ(both[1], sr::classifyBox(shaft, second)) << pair.kind;
      ++seen[static_cast<int>(both[0])];
    }
  }
  for (int c : seen)
  {
    EXPECT_GT(c, 1000);
  }
}

// Four boxes as one wide node's children (AVX lanes where the processor has them), with
// unused lanes, against the one-box test.
TEST(ShaftClassify, FourBoxesAsOneAtATime)
{
  std::mt19937 rng(78);
  std::array<int, 3> seen{};
  for (int trial = 0; trial < 2000; ++trial)
  {
    const BoxPair pair = randomPair(rng, trial);
    const sr::Shaft shaft = batchShaft(pair, trial, rng);
    for (int k = 0; k < 10; ++k)
    {
      sr::WideNode node;
      const int used = 1 + (trial + k) % 4;
      Box boxes[4];
      for (int lane = 0; lane < 4; ++lane)
      {
        boxes[lane] = lane < used ? randomItem(pair.a, pair.b, rng, k + lane) : Box();
        for (int a = 0; a < 3; ++a)
        {
          node.lo[a][lane] = boxes[lane].lo[a];
          node.hi[a][lane] = boxes[lane].hi[a];
        }
        node.node[lane] = lane < used ? lane : -1;
        node.first[lane] = node.count[lane] = 0;
      }
      Overlap four[4];
      sr::classifyBoxQuad(shaft, node, four);
      for (int lane = 0; lane < 4; ++lane)
      {
        const Overlap expected = lane < used ? sr::classifyBox(shaft, boxes[lane]) : Overlap::Outside;
        ASSERT_EQ(four[lane], expected) << pair.kind << ", lane " << lane;
        ++seen[static_cast<int>(four[lane])];
      }
    }
  }
  for (int c : seen)
  {
    EXPECT_GT(c, 1000);
  }
}

// The plane set: unit normals with one zero component, every plane a supporting plane of
// both boxes (all 16 corners inside, touching each box), at most 8 of them, none when one
// box contains the other, and the count the face ownership predicts.
TEST(ShaftClassify, PlaneSet)
{
  std::mt19937 rng(77);
  std::map<int, int> histogram; // plane count -> trials, generic pairs only
  int genericTrials = 0;
  for (int trial = 0; trial < 5000; ++trial)
  {
    const BoxPair pair = randomPair(rng, trial);
    const Box& a = pair.a;
    const Box& b = pair.b;
    const double eps = 1e-9 * scaleOf(a, b);
    const sr::Shaft shaft = sr::formShaft(a, b, 0);
    ASSERT_GE(shaft.planeCount, 0);
    ASSERT_LE(shaft.planeCount, 8) << pair.kind;
    ASSERT_EQ(shaft.joiningPlaneCount, shaft.planeCount);
    Box extent = a;
    extent.expand(b);
    EXPECT_EQ(shaft.extent.lo, extent.lo);
    EXPECT_EQ(shaft.extent.hi, extent.hi);
    if (a.contains(b) || b.contains(a))
    {
      EXPECT_EQ(shaft.planeCount, 0) << pair.kind;
    }
    for (int k = 0; k < shaft.planeCount; ++k)
    {
      const sr::ShaftPlane& pl = shaft.planes[k];
      EXPECT_NEAR(sr::length(pl.normal), 1, 1e-12);
      const int zeros = (pl.normal.x == 0) + (pl.normal.y == 0) + (pl.normal.z == 0);
      EXPECT_EQ(zeros, 1) << pair.kind;
      double minA = 1e300, minB = 1e300;
      for (int c = 0; c < 8; ++c)
      {
        const double da = sr::dot(pl.normal, a.corner(c)) + pl.d;
        const double db = sr::dot(pl.normal, b.corner(c)) + pl.d;
        ASSERT_LE(da, eps) << pair.kind << " plane " << k << " cuts box A";
        ASSERT_LE(db, eps) << pair.kind << " plane " << k << " cuts box B";
        minA = std::min(minA, std::fabs(da));
        minB = std::min(minB, std::fabs(db));
      }
      EXPECT_LE(minA, eps) << pair.kind << " plane " << k << " does not touch A";
      EXPECT_LE(minB, eps) << pair.kind << " plane " << k << " does not touch B";
      // It cuts something away: the extent box has a corner strictly outside it.
      double maxExtent = -1e300;
      for (int c = 0; c < 8; ++c)
      {
        maxExtent = std::max(maxExtent, sr::dot(pl.normal, extent.corner(c)) + pl.d);
      }
      EXPECT_GT(maxExtent, eps) << pair.kind;
      // The stored corners are the nearest and farthest corners of any box.
      const Box probe = continuousBox(rng);
      double lo = 1e300, hi = -1e300;
      for (int c = 0; c < 8; ++c)
      {
        lo = std::min(lo, sr::dot(pl.normal, probe.corner(c)));
        hi = std::max(hi, sr::dot(pl.normal, probe.corner(c)));
      }
      EXPECT_EQ(sr::dot(pl.normal, probe.corner(pl.nearCorner)), lo);
      EXPECT_EQ(sr::dot(pl.normal, probe.corner(pl.farCorner)), hi);
    }
    // Generic pairs (no two face coordinates equal on any axis): with alpha faces of the
    // extent box owned by A and m axes on which A owns exactly one face, the planes are
    // the pairs (A face, B face) on different axes: alpha (6 - alpha) - m.
    bool generic = true;
    int alpha = 0, m = 0;
    for (int k = 0; k < 3; ++k)
    {
      generic = generic && a.lo[k] != b.lo[k] && a.hi[k] != b.hi[k];
      const int ownsLo = a.lo[k] < b.lo[k], ownsHi = a.hi[k] > b.hi[k];
      alpha += ownsLo + ownsHi;
      m += ownsLo + ownsHi == 1;
    }
    if (generic)
    {
      ++genericTrials;
      ++histogram[shaft.planeCount];
      EXPECT_EQ(shaft.planeCount, alpha * (6 - alpha) - m) << pair.kind;
      EXPECT_TRUE(shaft.planeCount == 0 || shaft.planeCount == 4 || shaft.planeCount == 6 ||
        shaft.planeCount == 8)
        << shaft.planeCount;
      EXPECT_EQ(shaft.planeCount == 0, a.contains(b) || b.contains(a)) << pair.kind;
    }
  }
  std::cout << "  plane counts over " << genericTrials << " generic pairs:";
  for (const auto& h : histogram)
  {
    std::cout << " " << h.first << ": " << 100.0 * h.second / genericTrials << "%";
  }
  std::cout << "\n";
  // Independent random boxes give mostly six planes, as the paper reports.
  EXPECT_GT(histogram[6], histogram[4]);
  EXPECT_GT(histogram[6], histogram[8]);
  EXPECT_GT(histogram[0], 0);
}

TEST(ShaftClassify, NestedAndEqualBoxesHaveNoPlanes)
{
  const Box a({ 0, 0, 0 }, { 4, 4, 4 });
  EXPECT_EQ(sr::formShaft(a, a).planeCount, 0);
  EXPECT_EQ(sr::formShaft(a, Box({ 1, 1, 1 }, { 2, 2, 2 })).planeCount, 0);
  EXPECT_EQ(sr::formShaft(Box({ 1, 1, 1 }, { 2, 2, 2 }), a).planeCount, 0);
  EXPECT_EQ(sr::formShaft(a, Box({ 0, 0, 0 }, { 4, 4, 0 })).planeCount, 0); // its own face
  // Side by side, equal in two axes: the hull is the extent box.
  EXPECT_EQ(sr::formShaft(a, Box({ 4, 0, 0 }, { 8, 4, 4 })).planeCount, 0);
  // Diagonal cubes: every face owned, 3 x 3 - 3 = 6 planes.
  EXPECT_EQ(sr::formShaft(a, Box({ 5, 5, 5 }, { 9, 9, 9 })).planeCount, 6);
}

TEST(ShaftClassify, ShaftContainsMatchesHull)
{
  std::mt19937 rng(9);
  int checked = 0;
  for (int trial = 0; trial < 500; ++trial)
  {
    const BoxPair pair = randomPair(rng, trial);
    const double eps = 1e-9 * scaleOf(pair.a, pair.b);
    const sr::Shaft shaft = sr::formShaft(pair.a, pair.b, 0);
    Box extent = pair.a;
    extent.expand(pair.b);
    for (int k = 0; k < 100; ++k)
    {
      const Vec3 p = randomPointIn(extent.padded(0.5), rng);
      const bool robustlyIn = inHull(pair.a, pair.b, p, -eps);
      const bool nearIn = inHull(pair.a, pair.b, p, eps);
      if (robustlyIn == nearIn)
      {
        ++checked;
        ASSERT_EQ(sr::shaftContains(shaft, p), robustlyIn) << pair.kind;
      }
    }
  }
  EXPECT_GT(checked, 40000);
}

// --- formPatchShaft's reference planes --------------------------------------------------
namespace
{

using srtest::Rotation;
using srtest::rotationFromAngles;

void addPoly(sr::SceneInput& in, const std::vector<Vec3>& pts)
{
  std::vector<std::int64_t> ids;
  for (const Vec3& p : pts)
  {
    ids.push_back(static_cast<std::int64_t>(in.points.size()));
    in.points.push_back(p);
  }
  in.polygons.push_back(ids);
  in.emission.push_back(in.polygons.size() == 1 ? 1.0 : 0.0);
  in.reflectance.push_back(0.5);
}


} // namespace

// An emitter on z = 0 facing up and a receiver on z = 2 facing down, with neighbours in
// their planes, behind them and between them. Only what lies between may be a candidate.
TEST(ShaftClassify, ReferencePlanesDropWhatIsOnOrBehindAPatch)
{
  for (int rotated = 0; rotated < 2; ++rotated)
  {
    const Rotation R = rotated ? rotationFromAngles(0.3, -0.7, 1.1) : rotationFromAngles(0, 0, 0);
    sr::SceneInput in;
    // 0: emitter, z = 0, facing +z (counter-clockwise seen from above).
    addPoly(in, { R({ 0, 0, 0 }), R({ 1, 0, 0 }), R({ 1, 1, 0 }), R({ 0, 1, 0 }) });
    // 1: receiver, z = 2, facing -z, offset so the shaft has slanted planes.
    addPoly(in, { R({ 0.5, 0.5, 2 }), R({ 0.5, 1.5, 2 }), R({ 1.5, 1.5, 2 }), R({ 1.5, 0.5, 2 }) });
    // 2: a triangle in the emitter's plane inside the extent box (it shares an edge).
    addPoly(in, { R({ 1, 0, 0 }), R({ 1.5, 0.2, 0 }), R({ 1, 1, 0 }) });
    // 3: a triangle just behind the emitter (below z = 0); rotated, it lies inside the
    //    extent box and only the emitter's plane can drop it.
    addPoly(in, { R({ 0.2, 0.2, -0.01 }), R({ 0.8, 0.2, -0.01 }), R({ 0.5, 0.9, -0.01 }) });
    // 4: a triangle in the receiver's plane.
    addPoly(in, { R({ 0.5, 1.5, 2 }), R({ 0.0, 1.2, 2 }), R({ 0.3, 0.6, 2 }) });
    // 5: a triangle just behind the receiver.
    addPoly(in, { R({ 0.6, 0.6, 2.01 }), R({ 1.4, 0.6, 2.01 }), R({ 1.0, 1.4, 2.01 }) });
    // 6: a blocker half way: must be a candidate.
    addPoly(in, { R({ 0.4, 0.4, 1 }), R({ 1.1, 0.4, 1 }), R({ 0.8, 1.1, 1 }) });
    // 7: a vertical triangle standing on the emitter's plane next to it, reaching up.
    addPoly(in, { R({ 1.2, 0.1, 0 }), R({ 1.2, 0.9, 0 }), R({ 1.2, 0.5, 1.5 }) });
    sr::Scene scene;
    std::string error;
    ASSERT_TRUE(scene.build(in, error)) << error;
    ASSERT_EQ(scene.patches().size(), 8u);
    const sr::Patch& e = scene.patches()[0];
    const sr::Patch& r = scene.patches()[1];
    ASSERT_GT(sr::dot(e.normal, r.centroid - e.centroid), 0);
    ASSERT_GT(sr::dot(r.normal, e.centroid - r.centroid), 0);
    sr::Bvh bvh;
    bvh.build(scene, 1);
    const sr::Shaft shaft = sr::formPatchShaft(e, r, scene.selfHitOffset());
    EXPECT_EQ(shaft.planeCount, shaft.joiningPlaneCount + 2);
    sr::CandidateList list;
    sr::buildCandidateList(shaft, bvh, scene, 0, 1, list);
    const std::set<int> tris = srtest::candidateTriangles(bvh, list);
    std::set<int> patches;
    for (int t : tris)
    {
      patches.insert(scene.triangles()[t].patch);
    }
    EXPECT_EQ(patches.count(0), 0u);
    EXPECT_EQ(patches.count(1), 0u);
    EXPECT_EQ(patches.count(3), 0u) << "a triangle behind the emitter is a candidate";
    EXPECT_EQ(patches.count(5), 0u) << "a triangle behind the receiver is a candidate";
    EXPECT_EQ(patches.count(6), 1u) << "the blocker between the patches is missing";
    EXPECT_EQ(patches.count(7), 1u) << "the standing triangle meets the shaft";
    if (!rotated)
    {
      // Exactly on an axis-aligned patch plane: no rounding, so exactly Outside.
      EXPECT_EQ(patches.count(2), 0u) << "a triangle in the emitter's plane is a candidate";
      EXPECT_EQ(patches.count(4), 0u) << "a triangle in the receiver's plane is a candidate";
      const sr::Patch& side = scene.patches()[2];
      EXPECT_EQ(sr::classifyBox(shaft, side.box), Overlap::Outside);
      EXPECT_EQ(sr::classifyBox(shaft, scene.patches()[4].box), Overlap::Outside);
      EXPECT_EQ(sr::classifyBox(shaft, scene.patches()[3].box), Overlap::Outside);
      // Without the reference planes the coplanar triangle's box does touch the shaft.
      const sr::Shaft bare = sr::formShaft(e.box, r.box, scene.selfHitOffset());
      EXPECT_NE(sr::classifyBox(bare, side.box), Overlap::Outside);
    }
  }
}

TEST(ShaftClassify, AddReferencePlane)
{
  // Two boxes stacked in z; the lower one's top is a patch facing up at z = 1.
  sr::Shaft shaft = sr::formShaft(Box({ 0, 0, 0 }, { 2, 2, 1 }), Box({ 0, 0, 3 }, { 2, 2, 4 }), 0);
  const int before = shaft.planeCount;
  sr::addReferencePlane(shaft, { 0, 0, 1 }, { 1, 1, 1 });
  ASSERT_EQ(shaft.planeCount, before + 1);
  EXPECT_EQ(sr::classifyBox(shaft, Box({ 0.5, 0.5, 0.2 }, { 1, 1, 0.8 })), Overlap::Outside); // behind
  EXPECT_EQ(sr::classifyBox(shaft, Box({ 0.5, 0.5, 1 }, { 1, 1, 1 })), Overlap::Outside);     // on it
  EXPECT_EQ(sr::classifyBox(shaft, Box({ 0.5, 0.5, 0.5 }, { 1, 1, 1.5 })), Overlap::Overlapping);
  EXPECT_EQ(sr::classifyBox(shaft, Box({ 0.5, 0.5, 1.5 }, { 1, 1, 2.5 })), Overlap::Inside);
  EXPECT_FALSE(sr::shaftContains(shaft, { 1, 1, 1 }));
  EXPECT_FALSE(sr::shaftContains(shaft, { 1, 1, 0.5 }));
  EXPECT_TRUE(sr::shaftContains(shaft, { 1, 1, 1.5 }));
}

// Reference items of many patches (ReferencePatches): no triangle of any of them is a
// candidate, closed nodes hold none, and with two patches the set is the plain walk.
TEST(CandidateList, ReferencePatchesNeverBecomeCandidates)
{
  sr::Scene scene;
  std::string error;
  ASSERT_TRUE(scene.build(sr::cornellBox(4), error)) << error;
  sr::Bvh bvh;
  bvh.build(scene);
  const int patches = static_cast<int>(scene.patches().size());
  auto isRef = [&](const sr::ReferencePatches& refs, int tri) {
    return refs.count(scene.triangles()[tri].patch) > 0;
  };
  auto holdsRef = [&](const sr::ReferencePatches& refs, int node, auto&& self) -> bool {
    const sr::BvhNode& n = bvh.nodes()[node];
    if (n.isLeaf())
    {
      for (int k = n.first; k < n.first + n.count; ++k)
      {
        if (isRef(refs, bvh.triangleOrder()[k]))
        {
          return true;
        }
      }
      return false;
    }
    return self(refs, n.first, self) || self(refs, n.first + 1, self);
  };
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> pick(0, patches - 1);
  for (int round = 0; round < 40; ++round)
  {
    sr::ReferencePatches emitter, receiver;
    const int ne = 1 + round % 4, nr = 1 + (round / 4) % 3;
    while (static_cast<int>(emitter.size()) < ne)
    {
      emitter.insert(pick(rng));
    }
    while (static_cast<int>(receiver.size()) < nr)
    {
      const int p = pick(rng);
      if (!emitter.count(p))
      {
        receiver.insert(p);
      }
    }
    sr::Box a, b;
    for (int p : emitter)
    {
      a.expand(scene.patches()[p].box);
    }
    for (int p : receiver)
    {
      b.expand(scene.patches()[p].box);
    }
    const sr::Shaft shaft = sr::formShaft(a, b, scene.selfHitOffset());
    sr::ReferencePatches refs = emitter;
    refs.insert(receiver.begin(), receiver.end());
    sr::CandidateList list;
    std::vector<sr::VisitedItem> visited;
    sr::buildCandidateList(shaft, bvh, scene, refs, list, &visited);
    for (const sr::Candidate& c : list)
    {
      if (c.kind == sr::Candidate::Object)
      {
        EXPECT_FALSE(isRef(refs, c.index)) << "round " << round;
      }
      else
      {
        EXPECT_FALSE(holdsRef(refs, c.index, holdsRef)) << "round " << round;
        EXPECT_EQ(c.box.lo, bvh.nodes()[c.index].box.lo);
        EXPECT_EQ(c.box.hi, bvh.nodes()[c.index].box.hi);
      }
    }
    for (const sr::VisitedItem& v : visited)
    {
      if (v.item.kind == sr::Candidate::Object)
      {
        EXPECT_EQ(v.reference, isRef(refs, v.item.index)) << "round " << round;
      }
    }
    if (refs.size() == 2)
    {
      sr::CandidateList plain;
      sr::buildCandidateList(shaft, bvh, scene, *refs.begin(), *refs.rbegin(), plain);
      ASSERT_EQ(plain.size(), list.size());
      for (std::size_t k = 0; k < list.size(); ++k)
      {
        EXPECT_EQ(plain[k].kind, list[k].kind);
        EXPECT_EQ(plain[k].index, list[k].index);
      }
    }
  }
}
