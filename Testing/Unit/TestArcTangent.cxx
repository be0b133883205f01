// fastAtan2 (ArcTangent.h) against long double atan2l: within two units in the last place
// over every octant, at extreme ratios and magnitudes, and the C library's answers for
// zeros, infinities and NaN.
#include "base/ArcTangent.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace
{

// |got - exact| in units of the last place of the exact value, rounded to double.
double ulpsOff(double got, long double exact)
{
  const double rounded = static_cast<double>(exact);
  const double ulp = std::nextafter(std::fabs(rounded), std::numeric_limits<double>::infinity()) -
    std::fabs(rounded);
  return static_cast<double>(std::fabs(static_cast<long double>(got) - exact) / ulp);
}

TEST(ArcTangent, IsWithinTwoUlpsEverywhere)
{
  std::mt19937_64 random(2026);
  std::uniform_real_distribution<double> unit(-1, 1), decades(-30, 30);
  double worst = 0;
  for (int i = 0; i < 2000000; ++i)
  {
    double y = unit(random), x = unit(random);
    switch (i % 4)
    {
      case 1: // magnitudes far apart: ratios from 1e-30 to 1e30
        y *= std::pow(10.0, decades(random));
        break;
      case 2: // nearly on the diagonals, where the octants fold
        x = (i % 8 < 4 ? y : -y) * (1 + 1e-9 * unit(random));
        break;
      case 3: // on the nodes k / 32 and between them
        x = 1;
        y = std::round(unit(random) * 64) / 64;
        break;
      default:
        break;
    }
    const double off = ulpsOff(sr::fastAtan2(y, x), atan2l(y, x));
    worst = std::max(worst, off);
    ASSERT_LE(off, 2.0) << "y " << y << " x " << x;
  }
  // Not looser than it must be either: the rule is worth a tighter bound than 2.
  EXPECT_LT(worst, 1.75);
}

TEST(ArcTangent, SpecialValuesAreTheLibrarys)
{
  const double inf = std::numeric_limits<double>::infinity();
  const double values[] = { 0.0, -0.0, 1.0, -1.0, 5e-324, 3e-320, 5e-320, 1e-310, 3e-306,
    7e-306, 1e-290, 3e-290, 1e299, 1e300, -1e301, inf, -inf };
  for (const double y : values)
  {
    for (const double x : values)
    {
      const double want = std::atan2(y, x);
      const double got = sr::fastAtan2(y, x);
      EXPECT_LE(ulpsOff(got, atan2l(y, x)), 2.0) << "y " << y << " x " << x;
      EXPECT_EQ(std::signbit(got), std::signbit(want)) << "y " << y << " x " << x;
    }
  }
  // Tiny magnitudes whose ratios fall between the nodes (a review found 45 ulp at 1e-306
  // and 8e5 ulp among subnormals before they went to the library).
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> unit(0.01, 1);
  for (const double scale : { 1e-322, 1e-315, 1e-306, 1e-295, 1e-289 })
  {
    for (int i = 0; i < 20000; ++i)
    {
      const double y = unit(random) * scale, x = -unit(random) * scale;
      ASSERT_LE(ulpsOff(sr::fastAtan2(y, x), atan2l(y, x)), 2.0) << "y " << y << " x " << x;
    }
  }
  EXPECT_TRUE(std::isnan(sr::fastAtan2(std::nan(""), 1.0)));
  EXPECT_TRUE(std::isnan(sr::fastAtan2(1.0, std::nan(""))));
  EXPECT_EQ(sr::fastAtan2(0.0, -1.0), std::atan2(0.0, -1.0));
  EXPECT_EQ(sr::fastAtan2(-0.0, -1.0), std::atan2(-0.0, -1.0));
}

} // namespace
