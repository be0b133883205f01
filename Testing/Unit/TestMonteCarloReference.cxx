// The Monte Carlo reference the benchmarks judge the solvers by
// (Testing/Support/MonteCarloReference.h), against closed forms: its matrix is kept row by
// row, and a row that lost or doubled an entry, or a mean that missed a batch's share,
// would show here.
#include "MonteCarloReference.h"
#include "scene/SceneLibrary.h"
#include "UnitTestSupport.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{

// F between directly opposed parallel rectangles a x b at distance c (analytic.md).
double opposedRectangles(double a, double b, double c)
{
  const double pi = std::acos(-1.0), x = a / c, y = b / c;
  const double sx = std::sqrt(1 + x * x), sy = std::sqrt(1 + y * y);
  return 2 / (pi * x * y) *
    (std::log(std::sqrt((1 + x * x) * (1 + y * y) / (1 + x * x + y * y))) + x * sy * std::atan(x / sy) +
      y * sx * std::atan(y / sx) - x * std::atan(x) - y * std::atan(y));
}

// F from rectangle [x1, x2] x [y1, y2] of the plane z = 0 to the parallel rectangle
// [u1, u2] x [v1, v2] of z = c, in any position (Howell's catalogue, C-11): a signed sum
// of sixteen corner terms.
double parallelRectangles(double x1, double x2, double y1, double y2, double u1, double u2, double v1,
  double v2, double c)
{
  const double pi = std::acos(-1.0);
  auto g = [c, pi](double x, double y) {
    const double rx = std::sqrt(x * x + c * c), ry = std::sqrt(y * y + c * c);
    return (y * rx * std::atan(y / rx) + x * ry * std::atan(x / ry) - 0.5 * c * c * std::log(x * x + y * y + c * c)) /
      (2 * pi);
  };
  const double x[2] = { x1, x2 }, y[2] = { y1, y2 }, u[2] = { u1, u2 }, v[2] = { v1, v2 };
  double sum = 0;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k)
        for (int l = 0; l < 2; ++l)
          sum += ((i + j + k + l) % 2 ? -1 : 1) * g(x[i] - u[k], y[j] - v[l]);
  return sum / ((x2 - x1) * (y2 - y1));
}

} // namespace

// A closed enclosure: every ray meets a patch's front, so each row sums to 1 and every
// batch, whatever its noise, gives each patch 1 / (1 - rho) (clutteredFurnace).
TEST(MonteCarloReference, TheClutteredFurnaceComesOutAtItsClosedForm)
{
  const double rho = 0.9;
  const sr::Scene scene = srtest::buildScene(sr::clutteredFurnace(rho, 0.01, 10, 3));
  const srref::MonteCarloRadiosity r = srref::monteCarloRadiosity(scene, 256, 4, 2);
  const double exact = 1 / (1 - rho);
  ASSERT_EQ(r.radiosity.size(), scene.patches().size());
  double area = 0;
  for (std::size_t i = 0; i < scene.patches().size(); ++i)
  {
    EXPECT_NEAR(r.radiosity[i], exact, 1e-9 * exact) << "patch " << i;
    area += scene.patches()[i].area;
  }
  for (const double p : r.batchPower)
  {
    EXPECT_NEAR(p, exact * area, 1e-9 * exact * area);
  }
}

// Two unit squares a unit apart, each split 4 x 4: the lit one's power is rho F (the
// emitter reflects nothing), within four of the reference's own standard errors, which
// must be small enough to mean something.
TEST(MonteCarloReference, OpposedSquaresAgainstTheClosedFormFactor)
{
  sr::SceneInput in;
  const double dark[1] = { 0 }, rho[1] = { 0.5 }, lit[1] = { 1 }, black[1] = { 0 };
  sr::appendGrid(in, { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, 4, 4, dark, rho);
  sr::appendGrid(in, { 0, 0, 1 }, { 0, 1, 1 }, { 1, 1, 1 }, { 1, 0, 1 }, 4, 4, lit, black);
  const sr::Scene scene = srtest::buildScene(in);
  const srref::MonteCarloRadiosity r = srref::monteCarloRadiosity(scene, 4096, 8, 2);
  double power = 0, noise = 0;
  for (int i = 0; i < 16; ++i)
  {
    power += scene.patches()[i].area * r.radiosity[i];
    noise += scene.patches()[i].area * r.standardError[i];
  }
  for (int i = 16; i < 32; ++i)
  {
    EXPECT_EQ(r.radiosity[i], 1.0) << "the emitter reflects nothing";
  }
  const double exact = 0.5 * opposedRectangles(1, 1, 1);
  EXPECT_NEAR(exact, 0.5 * 0.1998249, 1e-7);
  EXPECT_GT(noise, 0);
  EXPECT_LT(noise, 0.02 * exact);
  EXPECT_NEAR(power, exact, 4 * noise);
  // The power's own standard error, from the batches' powers, says the same.
  EXPECT_GT(r.powerStandardError, 0);
  EXPECT_NEAR(power, exact, 4 * r.powerStandardError + 1e-12);
}

// Each of the lit square's 4 x 4 patches against its own closed form, under an emitter of
// 4 x 4 patches each emitting its own amount (1 to 16): a row's entries in the wrong
// columns, which the sums above cannot see, would give a patch the wrong emitters' light.
TEST(MonteCarloReference, EachPatchUnderEmittersOfTheirOwnStrength)
{
  sr::SceneInput in;
  const double rho[1] = { 0.5 }, dark[1] = { 0 }, black[1] = { 0 };
  sr::appendGrid(in, { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, 4, 4, dark, rho);
  for (int j = 0; j < 16; ++j)
  {
    const double x0 = (j % 4) / 4.0, y0 = (j / 4) / 4.0, e[1] = { 1.0 + j };
    sr::appendGrid(in, { x0, y0, 1 }, { x0, y0 + 0.25, 1 }, { x0 + 0.25, y0 + 0.25, 1 }, { x0 + 0.25, y0, 1 }, 1, 1,
      e, black);
  }
  const sr::Scene scene = srtest::buildScene(in);
  ASSERT_EQ(scene.patches().size(), 32u);
  const srref::MonteCarloRadiosity r = srref::monteCarloRadiosity(scene, 4096, 8, 2);
  // The closed form checks itself on the aligned squares first.
  EXPECT_NEAR(parallelRectangles(0, 1, 0, 1, 0, 1, 0, 1, 1), 0.1998249, 1e-7);
  int lit = 0;
  for (int i = 0; i < 32; ++i)
  {
    const sr::Patch& p = scene.patches()[i];
    if (p.emission[0] > 0)
    {
      continue;
    }
    ++lit;
    double exact = 0;
    for (int j = 0; j < 32; ++j)
    {
      const sr::Patch& q = scene.patches()[j];
      if (q.emission[0] > 0)
      {
        exact += 0.5 * q.emission[0] *
          parallelRectangles(p.box.lo.x, p.box.hi.x, p.box.lo.y, p.box.hi.y, q.box.lo.x, q.box.hi.x, q.box.lo.y,
            q.box.hi.y, 1);
      }
    }
    EXPECT_LT(r.standardError[i], 0.02 * exact) << "patch " << i;
    EXPECT_NEAR(r.radiosity[i], exact, 4 * r.standardError[i]) << "patch " << i;
  }
  EXPECT_EQ(lit, 16);
}
