// White furnace (analytic.md, "Closed enclosures"): in a closed cube of uniform
// emission E and reflectance rho every patch has radiosity E / (1 - rho); with uniform rho
// and any emission, sum A B = sum A E / (1 - rho); and the unit cube lit by its top face
// alone has the radiosities of the 3 x 3 system built on the closed-form view factors.
#include "base/Executor.h"
#include "Radiosity.h"
#include "scene/Scene.h"
#include "scene/SceneLibrary.h"
#include "transport/Transport.h"
#include "UnitTestSupport.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace
{

using sr::Vec3;

constexpr double Pi = 3.14159265358979323846;

// The unit cube's six faces, n x n patches each, all facing inward. Face order: bottom
// (z = 0), top (z = 1), x = 0, x = 1, y = 0, y = 1; emission and reflectance per face.
sr::SceneInput inwardCube(int n, const double emission[6], const double reflectance[6])
{
  sr::SceneInput in;
  const Vec3 q[6][4] = {
    { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 } }, // +z
    { { 0, 0, 1 }, { 0, 1, 1 }, { 1, 1, 1 }, { 1, 0, 1 } }, // -z
    { { 0, 0, 0 }, { 0, 1, 0 }, { 0, 1, 1 }, { 0, 0, 1 } }, // +x
    { { 1, 0, 0 }, { 1, 0, 1 }, { 1, 1, 1 }, { 1, 1, 0 } }, // -x
    { { 0, 0, 0 }, { 0, 0, 1 }, { 1, 0, 1 }, { 1, 0, 0 } }, // +y
    { { 0, 1, 0 }, { 1, 1, 0 }, { 1, 1, 1 }, { 0, 1, 1 } }, // -y
  };
  for (int f = 0; f < 6; ++f)
  {
    sr::appendGrid(in, q[f][0], q[f][1], q[f][2], q[f][3], n, n, &emission[f], &reflectance[f]);
  }
  return in;
}

sr::Scene buildInward(const sr::SceneInput& in)
{
  sr::Scene scene = srtest::buildScene(in);
  const Vec3 centre{ 0.5, 0.5, 0.5 };
  for (const sr::Patch& p : scene.patches())
  {
    // Facing inward: the normal points at the centre, along an axis.
    const Vec3 to = sr::normalize(centre - p.centroid);
    EXPECT_GT(sr::dot(p.normal, to), 0.5);
    EXPECT_NEAR(std::fabs(p.normal.x) + std::fabs(p.normal.y) + std::fabs(p.normal.z), 1, 1e-12);
  }
  return scene;
}

sr::RadiosityResult solve(const sr::Scene& scene, sr::SolverKind solver, int receiverSamples = 3)
{
  sr::RadiosityOptions options;
  options.solver = solver;
  options.receiverSamples = receiverSamples;
  sr::Executor executor;
  sr::RadiosityResult r = sr::solveRadiosity(scene, options, executor);
  EXPECT_TRUE(r.ok) << r.error;
  return r;
}

const char* nameOf(sr::SolverKind s)
{
  return s == sr::SolverKind::Gathering ? "gathering" : "progressive";
}

// What every converged solve must report.
void expectConvergenceRecord(const sr::RadiosityResult& r, const sr::RadiosityOptions& options,
  const char* what)
{
  ASSERT_FALSE(r.history.empty()) << what;
  EXPECT_EQ(r.history.front().step, 0) << what;
  EXPECT_LE(r.residual, options.tolerance) << what;
  EXPECT_GE(r.residual, 0) << what;
  EXPECT_GE(r.errorBound, r.residual) << what;
  EXPECT_GT(r.iterations, 0) << what;
  EXPECT_EQ(r.history.back().step, r.iterations) << what;
  EXPECT_EQ(r.history.back().residual, r.residual) << what;
  for (std::size_t k = 1; k < r.history.size(); ++k)
  {
    EXPECT_GE(r.history[k].step, r.history[k - 1].step) << what;
    EXPECT_GE(r.history[k].seconds, r.history[k - 1].seconds) << what;
    EXPECT_GE(r.history[k].raysCast, r.history[k - 1].raysCast) << what;
  }
}

} // namespace

TEST(Furnace, UniformCubeGivesEOverOneMinusRho)
{
  for (const double rho : { 0.5, 0.9 })
  {
    for (const sr::SolverKind solver : { sr::SolverKind::ProgressiveRefinement, sr::SolverKind::Gathering })
    {
      const double E = 1.5;
      const double e[6] = { E, E, E, E, E, E }, r[6] = { rho, rho, rho, rho, rho, rho };
      const sr::Scene scene = buildInward(inwardCube(4, e, r));
      ASSERT_EQ(scene.patches().size(), 96u);
      const sr::RadiosityResult res = solve(scene, solver);
      ASSERT_TRUE(res.ok);
      const double expect = E / (1 - rho);
      double worst = 0;
      for (std::size_t p = 0; p < scene.patches().size(); ++p)
      {
        ASSERT_NEAR(res.radiosity[p], expect, 1e-3 * expect)
          << nameOf(solver) << " rho " << rho << " patch " << p;
        // Irradiance: B = E + rho H, so H = E / (1 - rho) as well.
        ASSERT_NEAR(res.irradiance[p], expect, 1e-3 * expect)
          << nameOf(solver) << " rho " << rho << " patch " << p;
        worst = std::max(worst, std::fabs(res.radiosity[p] - expect) / expect);
      }
      std::cout << "  " << nameOf(solver) << ", rho " << rho << ": B = " << expect
                << ", worst relative error " << worst << " after " << res.iterations
                << " iterations, residual " << res.residual << "\n";
      expectConvergenceRecord(res, sr::RadiosityOptions{}, nameOf(solver));
    }
  }
}

TEST(Furnace, UniformReflectanceConservesPower)
{
  // Any emission, uniform rho: sum A B = sum A E / (1 - rho).
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(0, 1);
  const double rho = 0.7;
  sr::SceneInput in;
  {
    const double e[6] = { 0, 0, 0, 0, 0, 0 }, r[6] = { rho, rho, rho, rho, rho, rho };
    in = inwardCube(4, e, r);
  }
  for (double& e : in.emission)
  {
    e = u(rng) < 0.3 ? 5 * u(rng) : 0.0;
  }
  const sr::Scene scene = buildInward(in);
  for (const sr::SolverKind solver : { sr::SolverKind::ProgressiveRefinement, sr::SolverKind::Gathering })
  {
    const sr::RadiosityResult res = solve(scene, solver);
    ASSERT_TRUE(res.ok);
    double emitted = 0, radiant = 0;
    for (std::size_t p = 0; p < scene.patches().size(); ++p)
    {
      emitted += scene.patches()[p].area * scene.patches()[p].emission[0];
      radiant += scene.patches()[p].area * res.radiosity[p];
    }
    EXPECT_NEAR(radiant, emitted / (1 - rho), 1e-3 * emitted / (1 - rho)) << nameOf(solver);
    expectConvergenceRecord(res, sr::RadiosityOptions{}, nameOf(solver));
  }
}

namespace
{

double parallelUnitSquares()
{
  const double X = 1, Y = 1;
  return 2 / (Pi * X * Y) *
    (std::log(std::sqrt((1 + X * X) * (1 + Y * Y) / (1 + X * X + Y * Y))) +
      X * std::sqrt(1 + Y * Y) * std::atan(X / std::sqrt(1 + Y * Y)) +
      Y * std::sqrt(1 + X * X) * std::atan(Y / std::sqrt(1 + X * X)) - X * std::atan(X) - Y * std::atan(Y));
}

double perpendicularUnitSquares()
{
  const double H = 1, W = 1, S = 2;
  return 1 / (Pi * W) *
    (W * std::atan(1 / W) + H * std::atan(1 / H) - std::sqrt(S) * std::atan(1 / std::sqrt(S)) +
      0.25 * std::log((1 + W * W) * (1 + H * H) / (1 + S) *
        std::pow(W * W * (1 + S) / ((1 + W * W) * S), W * W) *
        std::pow(H * H * (1 + S) / ((1 + H * H) * S), H * H)));
}

// B_top, B_bottom, B_side of the unit cube, top emitting 1, every face rho, from the
// closed-form factors: B_i = E_i + rho sum_j F_ij B_j, by symmetry a 3 x 3 system
// (each side sees top, bottom and two sides at right angles, and one side opposite).
std::array<double, 3> cubeLitFromAbove(double rho)
{
  const double Fp = parallelUnitSquares(), Fq = perpendicularUnitSquares();
  // Unknowns t, b, s:
  //   t - rho (Fp b + 4 Fq s) = 1
  //   b - rho (Fp t + 4 Fq s) = 0
  //   s - rho (Fq t + Fq b + (2 Fq + Fp) s) = 0
  double M[3][4] = { { 1, -rho * Fp, -4 * rho * Fq, 1 }, { -rho * Fp, 1, -4 * rho * Fq, 0 },
    { -rho * Fq, -rho * Fq, 1 - rho * (2 * Fq + Fp), 0 } };
  for (int c = 0; c < 3; ++c) // Gauss-Jordan (diagonally dominant: no pivoting needed)
  {
    for (int r = 0; r < 3; ++r)
    {
      if (r != c)
      {
        const double f = M[r][c] / M[c][c];
        for (int k = 0; k < 4; ++k)
        {
          M[r][k] -= f * M[c][k];
        }
      }
    }
  }
  return { M[0][3] / M[0][0], M[1][3] / M[1][1], M[2][3] / M[2][2] };
}

} // namespace

TEST(Furnace, UnitCubeLitFromAboveMatchesTheClosedForm)
{
  const std::array<double, 3> ref = cubeLitFromAbove(0.5);
  // The catalogue's digits (analytic.md).
  EXPECT_NEAR(ref[0], 1.090909, 1e-6);
  EXPECT_NEAR(ref[1], 0.181746, 1e-6);
  EXPECT_NEAR(ref[2], 0.181836, 1e-6);
  const double e[6] = { 0, 1, 0, 0, 0, 0 }, r[6] = { 0.5, 0.5, 0.5, 0.5, 0.5, 0.5 };
  const sr::Scene scene = buildInward(inwardCube(1, e, r));
  ASSERT_EQ(scene.patches().size(), 6u);
  // One patch per face: F(receiver -> emitter) is a quadrature over the receiver's sample
  // points of the exact point-to-patch factor, and with one patch per face that quadrature
  // is all there is. The default (3 points per triangle, 6 per face) is enough for 0.5%:
  // measured worst error -0.30%, on the bottom (0.18120 against 0.18175). 7 points per
  // triangle bring every face within 0.05% (about 0.01%).
  for (const int samples : { sr::RadiosityOptions{}.receiverSamples, 7 })
  {
    const double tolerance = samples == 7 ? 5e-4 : 5e-3;
    for (const sr::SolverKind solver : { sr::SolverKind::ProgressiveRefinement, sr::SolverKind::Gathering })
    {
      const sr::RadiosityResult res = solve(scene, solver, samples);
      ASSERT_TRUE(res.ok);
      const double top = res.radiosity[1], bottom = res.radiosity[0];
      std::cout << "  " << nameOf(solver) << " (" << samples << " receiver samples): top " << top
                << " (" << ref[0] << "), bottom " << bottom << " (" << ref[1] << "), sides";
      EXPECT_NEAR(top, ref[0], tolerance * ref[0]) << nameOf(solver) << ", " << samples << " samples";
      EXPECT_NEAR(bottom, ref[1], tolerance * ref[1]) << nameOf(solver) << ", " << samples << " samples";
      for (int side = 2; side < 6; ++side)
      {
        std::cout << " " << res.radiosity[side];
        EXPECT_NEAR(res.radiosity[side], ref[2], tolerance * ref[2])
          << nameOf(solver) << ", " << samples << " samples, side " << side;
      }
      std::cout << " (" << ref[2] << ")\n";
      sr::RadiosityOptions options;
      options.receiverSamples = samples;
      expectConvergenceRecord(res, options, nameOf(solver));
    }
  }
}

// Stiff and extreme: reflectance near 1, and the same cube at the size of a chip and of
// a city block, far from the origin. The answer E / (1 - rho) must not care, and the
// self-hit offsets (scaled to the scene) must neither leak nor self-shadow.
TEST(Furnace, StiffReflectanceAndExtremeScales)
{
  struct Case
  {
    double rho, scale;
    Vec3 offset;
  };
  const Case cases[] = {
    { 0.99, 1, { 0, 0, 0 } },
    { 0.999, 1, { 0, 0, 0 } },
    { 0.9, 1e-6, { 3e-4, -2e-4, 1e-4 } },  // a 1 um cube 300 um from the origin
    { 0.9, 1e5, { 2.5e7, -1.3e7, 7e6 } },   // a 100 km cube 30 000 km out
  };
  for (const Case& c : cases)
  {
    for (const sr::SolverKind solver : { sr::SolverKind::ProgressiveRefinement, sr::SolverKind::Gathering })
    {
      if (solver == sr::SolverKind::ProgressiveRefinement && c.rho > 0.9)
      {
        continue; // ~1e4 sweeps of shots: what the automatic choice of Gathering avoids
      }
      const double E = 2.0;
      const double e[6] = { E, E, E, E, E, E };
      const double r[6] = { c.rho, c.rho, c.rho, c.rho, c.rho, c.rho };
      sr::SceneInput in = inwardCube(4, e, r);
      for (Vec3& p : in.points)
      {
        p = p * c.scale + c.offset;
      }
      sr::Scene scene;
      std::string error;
      ASSERT_TRUE(scene.build(in, error)) << error;
      sr::RadiosityOptions options;
      options.solver = solver;
      sr::Executor executor;
      const sr::RadiosityResult res = sr::solveRadiosity(scene, options, executor);
      ASSERT_TRUE(res.ok) << res.error;
      const double expect = E / (1 - c.rho);
      double worst = 0;
      for (std::size_t p = 0; p < scene.patches().size(); ++p)
      {
        worst = std::max(worst, std::fabs(res.radiosity[p] - expect) / expect);
      }
      EXPECT_LT(worst, 1e-3) << nameOf(solver) << " rho " << c.rho << " scale " << c.scale;
      EXPECT_LE(res.residual, options.tolerance) << nameOf(solver) << " rho " << c.rho;
      std::cout << "  " << nameOf(solver) << ", rho " << c.rho << ", scale " << c.scale
                << ": worst relative error " << worst << " after " << res.iterations
                << " iterations, " << res.solveSeconds << " s\n";
    }
  }
}

namespace
{

// The worst patch's relative error in a white furnace of reflectance rho, whose every
// patch's exact radiosity is 1 / (1 - rho).
double worstFurnaceError(const sr::Scene& scene, const sr::RadiosityResult& res, double rho)
{
  double worst = 0;
  for (std::size_t p = 0; p < scene.patches().size(); ++p)
  {
    worst = std::max(worst, std::fabs(res.radiosity[p] * (1 - rho) - 1));
  }
  return worst;
}

} // namespace

// The cluttered furnace at default options: a unit room of 6 x 6 quads per wall and ten
// boxes, half of them resting 0.01 above the floor, every patch E = 1 and rho, so that
// 1 / (1 - rho) is exact everywhere. It must come within 1e-3 at rho 0.8 (the
// automatic depth's 2, Transport::automaticDepth), 0.9 (3) and 0.99 (4) and within 5e-3
// at rho 0.999, and the reported error must cover what is left.
TEST(Furnace, ClutteredFurnaceMeetsItsTargetsAtDefaults)
{
  struct Case
  {
    double rho, target;
    int depth;
  };
  for (const Case c : { Case{ 0.8, 1e-3, 2 }, Case{ 0.9, 1e-3, 3 }, Case{ 0.99, 1e-3, 4 },
         Case{ 0.999, 5e-3, 4 } })
  {
    sr::Scene scene;
    std::string error;
    ASSERT_TRUE(scene.build(sr::clutteredFurnace(c.rho, 0.01, 10, 6), error)) << error;
    EXPECT_EQ(sr::Transport::automaticDepth(scene, sr::RadiosityOptions{}.targetError), c.depth)
      << "rho " << c.rho;
    sr::Executor executor;
    const sr::RadiosityResult res = sr::solveRadiosity(scene, sr::RadiosityOptions{}, executor);
    ASSERT_TRUE(res.ok) << res.error;
    const double worst = worstFurnaceError(scene, res, c.rho);
    EXPECT_LT(worst, c.target) << "rho " << c.rho;
    EXPECT_GE(res.errorEstimate, worst) << "rho " << c.rho;
    std::cout << "  rho " << c.rho << ": worst relative error " << worst << " (target "
              << c.target << "), estimate " << res.errorEstimate << ", " << res.solveSeconds
              << " s\n";
  }
}

// A loose target stops at the first elements (the automatic depth 1, where the pair
// tolerance TargetError (1 - max rho) reaches 2e-2) and still holds: the cluttered
// furnace at the threshold's targets for rho 0.5, 0.8 and 0.9, its worst patch within
// the target and within its reported error. Measured: 3.8e-3, 8.1e-3 and 1.1e-2 (at
// depth 2, 1.8e-3, 4.3e-3 and 1.2e-3).
TEST(Furnace, ALooseTargetStopsAtTheFirstElementsAndHolds)
{
  for (const double rho : { 0.5, 0.8, 0.9 })
  {
    sr::Scene scene;
    std::string error;
    ASSERT_TRUE(scene.build(sr::clutteredFurnace(rho, 0.01, 10, 6), error)) << error;
    sr::RadiosityOptions options;
    options.targetError = 2.0001e-2 / (1 - rho); // just past the threshold, whatever the rounding
    ASSERT_EQ(sr::Transport::automaticDepth(scene, options.targetError), 1) << "rho " << rho;
    sr::Executor executor;
    const sr::RadiosityResult res = sr::solveRadiosity(scene, options, executor);
    ASSERT_TRUE(res.ok) << res.error;
    const double worst = worstFurnaceError(scene, res, rho);
    std::cout << "  rho " << rho << ", TargetError " << options.targetError << ": worst relative error "
              << worst << ", estimate " << res.errorEstimate << ", PowerErrorEstimate " << res.powerErrorEstimate
              << "\n";
    EXPECT_LT(worst, options.targetError) << "rho " << rho;
    EXPECT_GE(res.errorEstimate, worst) << "rho " << rho;
    EXPECT_LE(res.powerErrorEstimate, options.targetError) << "rho " << rho;
    EXPECT_TRUE(res.warnings.empty()) << "rho " << rho << ": " << (res.warnings.empty() ? "" : res.warnings[0]);
  }
}

// The automatic depth follows the accuracy asked for, not the scene alone: the Cornell
// box (reflectance up to 0.78, its light's) takes 2 levels at the default target and
// more as the target tightens (pair tolerance 2.2e-5 at 1e-4: 3, measured at 1e-4, and
// one more for the 4.5 times tighter tolerance); the stiff furnace 4 down to a pair
// tolerance of 1e-5, deeper below it, never past the element budget's 4 extra levels.
TEST(Furnace, TheAutomaticDepthFollowsTheTargetError)
{
  sr::Scene cornell, stiff;
  std::string error;
  ASSERT_TRUE(cornell.build(sr::cornellBox(4), error)) << error;
  ASSERT_TRUE(stiff.build(sr::clutteredFurnace(0.99, 0.01, 10, 2), error)) << error;
  EXPECT_EQ(sr::Transport::automaticDepth(cornell, 0.1), 1);  // tolerance 2.2e-2
  EXPECT_EQ(sr::Transport::automaticDepth(cornell, 5e-2), 2);  // tolerance 1.1e-2
  EXPECT_EQ(sr::Transport::automaticDepth(cornell, 1e-3), 2);
  EXPECT_EQ(sr::Transport::automaticDepth(cornell, 4e-4), 3); // tolerance 8.8e-5
  EXPECT_EQ(sr::Transport::automaticDepth(cornell, 1e-4), 4);
  EXPECT_EQ(sr::Transport::automaticDepth(cornell, 1e-5), 6); // 2.2e-6: 45 times tighter
  EXPECT_EQ(sr::Transport::automaticDepth(cornell, 1e-9), 7); // capped: 3 + 4
  EXPECT_EQ(sr::Transport::automaticDepth(stiff, 1e-2), 4);
  EXPECT_EQ(sr::Transport::automaticDepth(stiff, 1e-3), 4);   // tolerance 1e-5, as measured
  EXPECT_EQ(sr::Transport::automaticDepth(stiff, 1e-4), 6);   // 1e-6
  for (double target = 1e-2; target > 1e-9; target /= 2)
  {
    EXPECT_GE(sr::Transport::automaticDepth(cornell, target / 2),
      sr::Transport::automaticDepth(cornell, target)) << target; // never shallower
  }
  EXPECT_NEAR(sr::Transport::pairTolerance(cornell, 1e-3), 1e-3 * (1 - 0.78), 1e-15);
  EXPECT_NEAR(sr::Transport::pairTolerance(stiff, 1e-3), 1e-3 * 0.01, 1e-15);
}
