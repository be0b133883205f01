// Tone mapping (ToneMap.h): the exposure puts the brightest non-emitting patch at white,
// falls back when nothing reflects light, and the byte is clamp(x)^(1/2.2) rounded.
#include "output/ToneMap.h"
#include "scene/Scene.h"
#include "UnitTestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace
{

TEST(ToneMap, Bytes)
{
  EXPECT_EQ(sr::toneMapChannel(0.0, 1.0), 0);
  EXPECT_EQ(sr::toneMapChannel(-1.0, 1.0), 0);
  EXPECT_EQ(sr::toneMapChannel(std::numeric_limits<double>::quiet_NaN(), 1.0), 0);
  EXPECT_EQ(sr::toneMapChannel(1.0, 1.0), 255);
  EXPECT_EQ(sr::toneMapChannel(50.0, 1.0), 255); // a light saturates
  EXPECT_EQ(sr::toneMapChannel(std::numeric_limits<double>::infinity(), 1.0), 255);
  // Half the white radiosity is 186 on a gamma-2.2 display, not 128.
  EXPECT_EQ(sr::toneMapChannel(0.5, 1.0), 186);
  EXPECT_EQ(sr::toneMapChannel(0.25, 2.0), 186);
  for (int k = 1; k < 100; ++k)
  {
    const double x = k / 100.0;
    EXPECT_EQ(sr::toneMapChannel(x, 1.0), std::lround(255 * std::pow(x, 1 / 2.2)));
  }
}

TEST(ToneMap, AutomaticExposureSkipsEmitters)
{
  // goodInput: two facing squares, the first emits.
  const sr::Scene scene = srtest::buildScene(srtest::goodInput());
  ASSERT_EQ(scene.patches().size(), 2u);
  const std::vector<double> grey = { 17.0, 0.25 };
  EXPECT_DOUBLE_EQ(sr::automaticExposure(scene, grey, 1), 4.0);
  // RGB: the brightest channel of the reflector.
  const std::vector<double> rgb = { 17, 17, 17, 0.1, 0.5, 0.2 };
  EXPECT_DOUBLE_EQ(sr::automaticExposure(scene, rgb, 3), 2.0);
  // Nothing reflected: the brightest patch of all is white; nothing at all: 1.
  EXPECT_DOUBLE_EQ(sr::automaticExposure(scene, { 8.0, 0.0 }, 1), 0.125);
  EXPECT_DOUBLE_EQ(sr::automaticExposure(scene, { 0.0, 0.0 }, 1), 1.0);
  // NaN is not a brightness.
  EXPECT_DOUBLE_EQ(
    sr::automaticExposure(scene, { 1.0, std::numeric_limits<double>::quiet_NaN() }, 1), 1.0);
}

} // namespace
