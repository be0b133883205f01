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

namespace
{

// A polygon of `corners` (x, y) at height z, facing up (+z) or down.
void appendPolygon(sr::SceneInput& in, const std::vector<std::array<double, 2>>& corners,
  double z, bool up, double emission)
{
  const std::int64_t base = static_cast<std::int64_t>(in.points.size());
  std::vector<std::int64_t> polygon;
  for (std::size_t k = 0; k < corners.size(); ++k)
  {
    in.points.push_back({ corners[k][0], corners[k][1], z });
    polygon.push_back(base + static_cast<std::int64_t>(up ? k : corners.size() - 1 - k));
  }
  in.polygons.push_back(polygon);
  in.emission.push_back(emission);
  in.reflectance.push_back(0.5);
}

// Every triangle of `patch` in `scene` appended to `out` as a patch of its own (a convex
// outline each: the clipped path of the contour integral); returns how many.
int appendEachTriangle(const sr::Scene& scene, int patch, double emission, sr::SceneInput& out)
{
  const sr::Patch& p = scene.patches()[patch];
  for (int t = p.firstTriangle; t < p.firstTriangle + p.triangleCount; ++t)
  {
    const std::int64_t base = static_cast<std::int64_t>(out.points.size());
    for (int c = 0; c < 3; ++c)
    {
      out.points.push_back(scene.vertex(t, c));
    }
    out.polygons.push_back({ base, base + 1, base + 2 });
    out.emission.push_back(emission);
    out.reflectance.push_back(0.5);
  }
  return p.triangleCount;
}

// The outline of a comb: `teeth` zig-zag teeth from y = 0.8 to 1 on a base [0, 1] x
// [0, 0.8], shifted by `dx` along x.
std::vector<std::array<double, 2>> comb(int teeth, double dx)
{
  std::vector<std::array<double, 2>> c;
  for (int k = 0; k <= 2 * teeth; ++k)
  {
    c.push_back({ dx + double(k) / (2 * teeth), k % 2 ? 1.0 : 0.8 });
  }
  c.push_back({ dx + 1, 0 });
  c.push_back({ dx, 0 });
  std::reverse(c.begin(), c.end()); // counter-clockwise seen from above
  return c;
}

// A_r F(r -> e) for a receiver made of rectangles at z = 0 facing up and an emitter of
// rectangles at height h facing down: each receiver rectangle cut 4 x 4, 24 x 24 Gauss
// points each, the closed-form point factor to each emitter rectangle. No engine code.
double rectanglesReference(const std::vector<srref::Rect>& receiver,
  const std::vector<srref::Rect>& emitter, double h)
{
  constexpr int order = 24, cuts = 4;
  double node[order], weight[order];
  srref::gaussLegendre(order, node, weight);
  double sum = 0;
  for (const srref::Rect& r : receiver)
  {
    const double wx = (r.x1 - r.x0) / cuts, wy = (r.y1 - r.y0) / cuts;
    for (int i = 0; i < cuts * order; ++i)
    {
      for (int j = 0; j < cuts * order; ++j)
      {
        const double px = r.x0 + wx * (i / order + 0.5 * (1 + node[i % order]));
        const double py = r.y0 + wy * (j / order + 0.5 * (1 + node[j % order]));
        double f = 0;
        for (const srref::Rect& e : emitter)
        {
          f += srref::pointToParallelRect(px, py, e, h);
        }
        sum += 0.25 * wx * wy * weight[i % order] * weight[j % order] * f;
      }
    }
  }
  return sum;
}

} // namespace

// A concave polygon is integrated over its boundary alone (its triangles' shared edges
// would only cancel): an L-shaped receiver under a U-shaped emitter against the closed
// form's point factors integrated over their rectangles, and both ways round.
TEST(ContourIntegral, AConcavePolygonIsIntegratedOverItsBoundary)
{
  const double h = 0.5;
  sr::SceneInput in;
  appendPolygon(in, { { 0, 0 }, { 2, 0 }, { 2, 1 }, { 1, 1 }, { 1, 2 }, { 0, 2 } }, 0, true, 0);
  appendPolygon(in, { { 0.5, 0.5 }, { 2.5, 0.5 }, { 2.5, 2.5 }, { 2, 2.5 }, { 2, 1 }, { 1, 1 },
    { 1, 2.5 }, { 0.5, 2.5 } }, h, false, 1);
  const sr::Scene scene = srtest::buildScene(in);
  for (int p = 0; p < 2; ++p)
  {
    int count = 0;
    EXPECT_EQ(scene.outline(p, count), nullptr) << "concave: no convex outline";
    EXPECT_NE(scene.boundary(p, count), nullptr);
    EXPECT_EQ(count, p == 0 ? 6 : 8);
  }
  const double reference = rectanglesReference({ { 0, 2, 0, 1 }, { 0, 1, 1, 2 } },
    { { 0.5, 2.5, 0.5, 1 }, { 0.5, 1, 1, 2.5 }, { 2, 2.5, 1, 2.5 } }, h);
  for (const auto& [a, b] : { std::pair<int, int>{ 0, 1 }, std::pair<int, int>{ 1, 0 } })
  {
    const sr::ContourResult c = sr::unoccludedAreaFactor(scene, a, b);
    EXPECT_NEAR(c.areaFactor, reference, 1e-10 * reference) << a << " to " << b;
    EXPECT_LE(std::fabs(c.areaFactor - reference), c.error + 1e-12 * reference);
  }
}

// Two facing combs of 40 teeth (82 triangles each), near and offset: the boundaries'
// integral is the sum of every triangle's against every other's, each triangle a patch
// of its own (convex outlines: the clipped path), and so is each triangle of one comb
// against the other comb whole.
TEST(ContourIntegral, ABoundaryGivesWhatItsTrianglesGive)
{
  const double gap = 0.05;
  sr::SceneInput whole;
  appendPolygon(whole, comb(40, 0), 0, true, 0);
  appendPolygon(whole, comb(40, 0.3), gap, false, 1);
  const sr::Scene scene = srtest::buildScene(whole);
  int count = 0;
  ASSERT_NE(scene.boundary(0, count), nullptr);
  ASSERT_EQ(count, 83);
  ASSERT_GT(scene.patches()[0].triangleCount, 80);
  // The same triangles, each its own patch.
  sr::SceneInput split;
  std::vector<int> side;
  for (int p = 0; p < 2; ++p)
  {
    side.insert(side.end(), std::size_t(appendEachTriangle(scene, p, p, split)), p);
  }
  const sr::Scene pieces = srtest::buildScene(split);
  double sum = 0, sumError = 0;
  for (std::size_t i = 0; i < side.size(); ++i)
  {
    for (std::size_t j = 0; j < side.size(); ++j)
    {
      if (side[i] == 0 && side[j] == 1)
      {
        const sr::ContourResult c = sr::unoccludedAreaFactor(pieces, int(i), int(j));
        sum += c.areaFactor;
        sumError += c.error;
      }
    }
  }
  const sr::ContourResult c = sr::unoccludedAreaFactor(scene, 0, 1);
  const sr::ContourResult back = sr::unoccludedAreaFactor(scene, 1, 0);
  EXPECT_NEAR(c.areaFactor, sum, sumError + c.error + 1e-12 * sum);
  EXPECT_NEAR(back.areaFactor, sum, sumError + back.error + 1e-12 * sum) << "reciprocity";
  EXPECT_GT(sum, 0.1);
  // One triangle of the lower comb against the upper comb whole (its boundary) and
  // against the upper comb's triangles one by one.
  const sr::Patch& lower = scene.patches()[0];
  for (int t = lower.firstTriangle; t < lower.firstTriangle + lower.triangleCount; t += 17)
  {
    const sr::Vec3 tri[3] = { scene.vertex(t, 0), scene.vertex(t, 1), scene.vertex(t, 2) };
    const sr::ContourResult one = sr::unoccludedTriangleFactor(scene, tri, lower.normal, 1);
    double bySum = 0, bySumError = 0;
    for (std::size_t j = 0; j < side.size(); ++j)
    {
      if (side[j] == 1)
      {
        const sr::ContourResult c = sr::unoccludedTriangleFactor(pieces, tri, lower.normal, int(j));
        bySum += c.areaFactor;
        bySumError += c.error;
      }
    }
    EXPECT_NEAR(one.areaFactor, bySum, bySumError + one.error + 1e-12) << "triangle " << t;
  }
}

// A polygon that winds over the same corners again and again (as a fuzzer's did: 3,600
// triangles over 6 distinct ones, minutes of edge pairs) is integrated once per distinct
// triangle, times how often it comes: the same as every copy integrated.
TEST(ContourIntegral, ARepeatedTriangleIsIntegratedOnce)
{
  sr::SceneInput in;
  appendPolygon(in, { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } }, 1, false, 1);
  std::vector<std::array<double, 2>> wound;
  for (int turn = 0; turn < 12; ++turn)
  {
    for (const auto& c : std::vector<std::array<double, 2>>{ { 0.2, 0.1 }, { 0.9, 0.3 }, { 0.6, 0.8 } })
    {
      wound.push_back(c);
    }
  }
  appendPolygon(in, wound, 0, true, 0);
  const sr::Scene scene = srtest::buildScene(in);
  const sr::Patch& p = scene.patches()[1];
  ASSERT_GT(p.triangleCount, 8) << "the repeats are only looked for in many triangles";
  int count = 0;
  EXPECT_EQ(scene.boundary(1, count), nullptr) << "it crosses itself: no boundary";
  // Every triangle of the wound polygon as a patch of its own, against the square.
  sr::SceneInput split;
  appendPolygon(split, { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } }, 1, false, 1);
  appendEachTriangle(scene, 1, 0, split);
  const sr::Scene pieces = srtest::buildScene(split);
  double sum = 0, sumError = 0;
  for (int k = 1; k < static_cast<int>(pieces.patches().size()); ++k)
  {
    const sr::ContourResult c = sr::unoccludedAreaFactor(pieces, k, 0);
    sum += c.areaFactor;
    sumError += c.error;
  }
  const sr::ContourResult c = sr::unoccludedAreaFactor(scene, 1, 0);
  EXPECT_NEAR(c.areaFactor, sum, 1e-12 * std::fabs(sum) + 1e-15);
  EXPECT_NEAR(c.error, sumError, 1e-9 * sumError + 1e-18);
  EXPECT_NE(sum, 0.0);
  // The same against an L-shaped emitter, which has a boundary: the wound polygon's one
  // distinct triangle must not be taken for the whole polygon, once.
  const std::vector<std::array<double, 2>> ell{ { -0.5, -0.5 }, { 1.5, -0.5 }, { 1.5, 0.5 },
    { 0.5, 0.5 }, { 0.5, 1.5 }, { -0.5, 1.5 } };
  sr::SceneInput underL, splitUnderL;
  appendPolygon(underL, ell, 1, false, 1);
  appendPolygon(splitUnderL, ell, 1, false, 1);
  appendPolygon(underL, wound, 0, true, 0);
  appendEachTriangle(scene, 1, 0, splitUnderL);
  const sr::Scene withL = srtest::buildScene(underL), piecesUnderL = srtest::buildScene(splitUnderL);
  ASSERT_NE(withL.boundary(0, count), nullptr) << "the L has a boundary";
  double sumL = 0;
  for (int k = 1; k < static_cast<int>(piecesUnderL.patches().size()); ++k)
  {
    sumL += sr::unoccludedAreaFactor(piecesUnderL, k, 0).areaFactor;
  }
  EXPECT_NEAR(sr::unoccludedAreaFactor(withL, 1, 0).areaFactor, sumL, 1e-10 * std::fabs(sumL));
  EXPECT_NEAR(sr::unoccludedAreaFactor(withL, 0, 1).areaFactor, sumL, 1e-10 * std::fabs(sumL));
}
