// Lambert's edge terms four at a time (edgeTermsSum: AVX lanes where the processor has
// them) against the one-edge term they stand for (edgeTerm), summed in the same order:
// equal bit for bit on random polygons of every size the kernels meet, on edges seen
// end-on, on corners whose angles fold into every octant, and on magnitudes that send
// the arc tangent to the C library.
#include "base/CpuFeatures.h"
#include "kernels/FormFactor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

namespace
{

using sr::Vec3;

double edgeByEdge(const std::vector<Vec3>& corners, const Vec3& n)
{
  double sum = 0;
  const int count = static_cast<int>(corners.size());
  for (int i = 0; i < count; ++i)
  {
    sum += sr::edgeTerm(corners[i], corners[i + 1 == count ? 0 : i + 1], n);
  }
  return sum;
}

bool sameBits(double a, double b)
{
  if (std::isnan(a) || std::isnan(b))
  {
    return std::isnan(a) && std::isnan(b);
  }
  std::uint64_t x, y;
  std::memcpy(&x, &a, sizeof x);
  std::memcpy(&y, &b, sizeof y);
  return x == y;
}

// A corner: mostly ordinary, now and then repeated (an edge of length zero), scaled to a
// magnitude where the arc tangent leaves its table, or exactly opposite its neighbour.
Vec3 randomCorner(std::mt19937& rng, const std::vector<Vec3>& before)
{
  std::uniform_real_distribution<double> at(-2, 2);
  const Vec3 v{ at(rng), at(rng), at(rng) };
  switch (rng() % 12)
  {
  case 0:
    return before.empty() ? v : before.back();
  case 1:
    return v * 1e-296;
  case 2:
    return v * 1e299;
  case 3:
    return before.empty() ? v : before.back() * -2.5;
  case 4:
    return { v.x, v.y, 0 }; // in the point's tangent plane
  default:
    return v;
  }
}

} // namespace

TEST(EdgeTerms, FourAtATimeAreEdgeTermsBitForBit)
{
  std::printf("four lanes in use: %s\n", sr::haveAvx() ? "yes (AVX)" : "no (this processor has no AVX)");
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> at(-1, 1);
  int compared = 0;
  for (int trial = 0; trial < 40000; ++trial)
  {
    const int count = 1 + static_cast<int>(rng() % 66);
    std::vector<Vec3> corners;
    for (int i = 0; i < count; ++i)
    {
      corners.push_back(randomCorner(rng, corners));
    }
    const Vec3 n = sr::normalize(Vec3{ at(rng), at(rng), at(rng) });
    const double expected = edgeByEdge(corners, n), got = sr::edgeTermsSum(corners.data(), count, n);
    ASSERT_TRUE(sameBits(expected, got)) << "trial " << trial << ", " << count << " corners: " << expected
                                         << " against " << got;
    ++compared;
  }
  EXPECT_EQ(compared, 40000);
}

// The arc tangent's table edge by edge: a first edge of unit corners at the angle a
// whose tangent is a table node (k / 32) or halfway between two (where the index
// rounds), a few units in the last place either side, and its mirrors across pi / 4,
// pi / 2 and pi, so that the ratio and the octant folds meet every node and boundary.
TEST(EdgeTerms, EveryTableNodeAndBoundaryInEveryOctant)
{
  const Vec3 n{ 0.3, -0.2, 0.93 };
  const double pi = std::acos(-1.0);
  int compared = 0;
  for (int k = 0; k <= 64; ++k)
  {
    const double base = std::atan(k / 64.0);
    for (const double a : { base, pi / 2 - base, pi / 2 + base, pi - base })
    {
      double angle = a;
      for (int step = 0; step < 4; ++step)
      {
        angle = std::nextafter(angle, -1.0);
      }
      for (int step = 0; step < 9; ++step, angle = std::nextafter(angle, 4.0))
      {
        const std::vector<Vec3> corners{ { 1, 0, 0 }, { std::cos(angle), std::sin(angle), 0 }, { 0.2, 0.3, 1 },
          { -0.5, 0.2, 0.7 } };
        ASSERT_TRUE(sameBits(edgeByEdge(corners, n), sr::edgeTermsSum(corners.data(), 4, n))) << "angle " << angle;
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 65 * 4 * 9);
}

TEST(EdgeTerms, ANaNCornerGivesNaNBothWays)
{
  const Vec3 n{ 0, 0, 1 };
  const std::vector<Vec3> corners{ { 1, 0, 1 }, { std::nan(""), 1, 1 }, { 0, 1, 1 }, { -1, 0, 1 }, { 0, -1, 1 } };
  EXPECT_TRUE(std::isnan(sr::edgeTermsSum(corners.data(), 5, n)));
  EXPECT_TRUE(std::isnan(edgeByEdge(corners, n)));
}
