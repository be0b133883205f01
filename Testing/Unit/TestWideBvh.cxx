// The wide hierarchy's segment test (laneBoxesHit: four boxes at once, AVX lanes where the
// processor has them) against the one-box slab test it stands for (intersectBox), on
// random boxes and segments, on segments parallel to slabs, through corners, touching
// faces and starting inside, and with unused lanes.
#include "base/RayBox.h"
#include "scene/WideBvh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace
{

using sr::Box;
using sr::Vec3;

Box randomBox(std::mt19937& rng)
{
  std::uniform_real_distribution<double> at(-1, 1), size(0, 0.6);
  const Vec3 lo{ at(rng), at(rng), at(rng) };
  Vec3 hi = lo;
  for (int a = 0; a < 3; ++a)
  {
    // Now and then a flat box (a wall's), whose slab a segment may run along.
    hi[a] += rng() % 8 == 0 ? 0.0 : size(rng);
  }
  return Box(lo, hi);
}

// A segment's direction, some of its components zero (parallel to those slabs).
Vec3 randomDirection(std::mt19937& rng, int trial)
{
  std::uniform_real_distribution<double> d(-2, 2);
  Vec3 v{ d(rng), d(rng), d(rng) };
  for (int a = 0; a < 3; ++a)
  {
    if ((trial >> a) % 5 == 0)
    {
      v[a] = 0;
    }
  }
  return v;
}

} // namespace

TEST(WideBvh, LaneBoxesHitIsTheSlabTestLaneByLane)
{
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> at(-1.5, 1.5), unit(0, 1);
  int hits = 0, misses = 0, parallel = 0;
  for (int trial = 0; trial < 20000; ++trial)
  {
    sr::WideNode node;
    const int used = 1 + trial % 4;
    Box boxes[4];
    for (int lane = 0; lane < 4; ++lane)
    {
      boxes[lane] = lane < used ? randomBox(rng) : Box();
      for (int a = 0; a < 3; ++a)
      {
        node.lo[a][lane] = lane < used ? boxes[lane].lo[a] : INFINITY;
        node.hi[a][lane] = lane < used ? boxes[lane].hi[a] : -INFINITY;
      }
      node.node[lane] = lane < used ? lane : -1;
      node.first[lane] = node.count[lane] = 0;
    }
    // From a random point, or from a corner or face of the first box (touching cases).
    Vec3 from{ at(rng), at(rng), at(rng) };
    if (trial % 3 == 1)
    {
      from = boxes[0].corner(trial % 8);
    }
    else if (trial % 3 == 2)
    {
      from = boxes[0].lo + (boxes[0].hi - boxes[0].lo) * unit(rng);
      from[(trial / 3) % 3] = boxes[0].lo[(trial / 3) % 3]; // on one of its faces, each axis in turn
    }
    // Now and then aimed through a corner of a box (the near and far distances there equal
    // but for rounding: the widened far distance keeps it hit).
    const Vec3 d = trial % 4 == 3 ? (boxes[trial % used].corner(trial % 8) - from) * 2.0 : randomDirection(rng, trial);
    const Vec3 inv{ 1.0 / d.x, 1.0 / d.y, 1.0 / d.z };
    parallel += std::isinf(inv.x) || std::isinf(inv.y) || std::isinf(inv.z) ? 1 : 0;
    const double tMin = trial % 7 == 0 ? 0.25 : 0.0, tMax = trial % 5 == 0 ? 0.5 : 1.0;
    const int bits = sr::laneBoxesHit(node, from, inv, tMin, tMax);
    for (int lane = 0; lane < 4; ++lane)
    {
      const bool expected = lane < used && sr::intersectBox(from, inv, boxes[lane], tMin, tMax);
      ASSERT_EQ(((bits >> lane) & 1) != 0, expected) << "trial " << trial << ", lane " << lane;
      if (lane < used)
      {
        (expected ? hits : misses) += 1;
      }
    }
  }
  // Both answers, and segments parallel to a slab, were tried many times.
  EXPECT_GT(hits, 5000);
  EXPECT_GT(misses, 5000);
  EXPECT_GT(parallel, 3000);
}
