// ContourIntegral: refined only as far as a tolerance asks, the double contour integral
// stays within that tolerance of its value refined to rounding level and of the closed
// form, and its error estimate covers what it gave up.
#include "IndependentReferences.h"
#include "kernels/ContourIntegral.h"
#include "scene/SceneLibrary.h"
#include "UnitTestSupport.h"

#include <random>

namespace
{

// Two unit squares facing each other across `gap`, the upper one turned by `turn` about
// the axis between them (turned edges are neither parallel nor perpendicular).
sr::SceneInput facingSquares(double gap, double turn)
{
  sr::SceneInput in;
  const double c = std::cos(turn), s = std::sin(turn);
  auto up = [&](double x, double y) {
    return sr::Vec3{ 0.5 + c * (x - 0.5) - s * (y - 0.5), 0.5 + s * (x - 0.5) + c * (y - 0.5), gap };
  };
  in.points = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, up(0, 0), up(0, 1), up(1, 1), up(1, 0) };
  in.polygons = { { 0, 1, 2, 3 }, { 4, 5, 6, 7 } };
  in.emission = { 1, 0 };
  in.reflectance = { 0.5, 0.5 };
  return in;
}

} // namespace

TEST(ContourIntegral, AToleranceIsKeptAgainstTheClosedForm)
{
  for (const double gap : { 0.01, 0.1, 1.0, 10.0 })
  {
    const sr::Scene scene = srtest::buildScene(facingSquares(gap, 0));
    const double exact = srref::parallelRectangles(1, 1, gap);
    // Below its rounding level (the estimate of the integral refined all the way) no
    // tolerance can be kept.
    const double rounding = sr::unoccludedAreaFactor(scene, 0, 1).error;
    for (const double relative : { 1e-3, 1e-6, 1e-9 })
    {
      const double tolerance = relative * exact;
      const sr::ContourResult c = sr::unoccludedAreaFactor(scene, 0, 1, nullptr, tolerance);
      EXPECT_LE(std::fabs(c.areaFactor - exact), tolerance + rounding) << "gap " << gap << ", tolerance " << relative;
      EXPECT_LE(c.error, tolerance + rounding) << "gap " << gap;
    }
  }
}

TEST(ContourIntegral, AToleranceIsKeptOnSkewAndTouchingPairs)
{
  // Turned squares (the adaptive outer quadrature, no closed form) and the Cornell box's
  // pairs (touching walls, the turned blocks against the walls), each against the same
  // integral refined to rounding level.
  std::vector<std::pair<sr::Scene, std::vector<std::pair<int, int>>>> cases;
  for (const double gap : { 0.01, 0.3, 3.0 })
  {
    cases.push_back({ srtest::buildScene(facingSquares(gap, 0.4)), { { 0, 1 }, { 1, 0 } } });
  }
  const sr::Scene cornell = srtest::buildScene(sr::cornellBox(4));
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> pick(0, static_cast<int>(cornell.patches().size()) - 1);
  std::vector<std::pair<int, int>> pairs;
  while (pairs.size() < 300)
  {
    const int a = pick(rng), b = pick(rng);
    const sr::Patch &pa = cornell.patches()[a], &pb = cornell.patches()[b];
    if (a != b && dot(pa.normal, pb.centroid - pa.centroid) > 0 && dot(pb.normal, pa.centroid - pb.centroid) > 0)
    {
      pairs.push_back({ a, b });
    }
  }
  cases.push_back({ cornell, pairs });
  int checked = 0;
  double loosest = 0;
  for (const auto& [scene, list] : cases)
  {
    for (const auto& [a, b] : list)
    {
      const sr::ContourResult fine = sr::unoccludedAreaFactor(scene, a, b);
      for (const double relative : { 1e-3, 1e-6 })
      {
        const double tolerance = relative * std::fabs(fine.areaFactor);
        const sr::ContourResult c = sr::unoccludedAreaFactor(scene, a, b, nullptr, tolerance);
        const double off = std::fabs(c.areaFactor - fine.areaFactor);
        EXPECT_LE(off, tolerance + fine.error) << a << " to " << b << ", tolerance " << relative;
        EXPECT_LE(off, c.error + fine.error) << "the estimate covers the error: " << a << " to " << b;
        EXPECT_LE(c.error, tolerance + fine.error) << a << " to " << b;
        loosest = std::max(loosest, c.error / std::max(fine.error, 1e-300));
        ++checked;
      }
    }
  }
  std::cout << "  " << checked << " integrals; the loosest estimate " << loosest
            << " times that of the integral refined to rounding\n";
  EXPECT_GT(loosest, 10) << "the tolerance was used: fewer halvings than to rounding level";
}
