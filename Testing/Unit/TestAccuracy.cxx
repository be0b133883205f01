// Accuracy where it is hard: occluded and near-field form factors against independent
// integrations and closed forms, reciprocity, closure, the closed cluttered white
// furnace at stiff reflectances, and whether the reported error covers the real one.
#include "base/Executor.h"
#include "IndependentReferences.h"
#include "Radiosity.h"
#include "scene/Scene.h"
#include "scene/SceneLibrary.h"
#include "transport/Transport.h"
#include "UnitTestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <vector>

namespace
{

using sr::Vec3;
using namespace srref;

// Receiver (patch 0, facing up), emitter (patch 1, facing down), the blocker (patch 2).
sr::SceneInput parallelWithBlocker(const Rect& b, double h, int blockerFacing)
{
  sr::SceneInput in;
  const double e[1] = { 1 }, r[1] = { 0.5 };
  sr::appendGrid(in, { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, 1, 1, e, r);
  sr::appendGrid(in, { 0, 0, 1 }, { 0, 1, 1 }, { 1, 1, 1 }, { 1, 0, 1 }, 1, 1, e, r);
  if (blockerFacing > 0)
  {
    sr::appendGrid(in, { b.x0, b.y0, h }, { b.x1, b.y0, h }, { b.x1, b.y1, h }, { b.x0, b.y1, h }, 1, 1, e, r);
  }
  else
  {
    sr::appendGrid(in, { b.x0, b.y0, h }, { b.x0, b.y1, h }, { b.x1, b.y1, h }, { b.x1, b.y0, h }, 1, 1, e, r);
  }
  return in;
}

sr::PairFactor factor(const sr::Scene& scene, const sr::RadiosityOptions& options, int emitter,
  int receiver)
{
  const sr::Transport transport(scene, sr::transportOptions(options));
  sr::PairScratch scratch;
  sr::VisibilityStats stats;
  return transport.pairFormFactor(emitter, receiver, transport.pairTolerance(), scratch, stats);
}

} // namespace

TEST(Accuracy, IndependentReferenceMatchesTheClosedFormWithoutBlocker)
{
  // The reference's own check: a blocker outside the shaft leaves the closed form.
  const double ref = occludedParallelReference({ 5, 6, 5, 6 }, 0.5, 400);
  EXPECT_NEAR(ref, parallelRectangles(1, 1, 1), 1e-6);
}

TEST(Accuracy, OccludedFactorMatchesAnIndependentIntegration)
{
  // Blockers close to the receiver, where the plain visible fraction of emitter samples
  // was 4% off: centred, off-centre, and one sticking out of the shaft.
  struct Case
  {
    Rect blocker;
    double height;
  };
  const Case cases[] = {
    { { 0.25, 0.75, 0.25, 0.75 }, 0.1 },
    { { 0.1, 0.45, 0.3, 0.95 }, 0.05 },
    { { 0.6, 1.4, -0.2, 0.5 }, 0.2 },
    { { 0.3, 0.7, 0.3, 0.7 }, 0.9 },
  };
  for (const Case& c : cases)
  {
    const double ref = occludedParallelReference(c.blocker, c.height, 1000);
    for (const int facing : { 1, -1 })
    {
      const sr::Scene scene = srtest::buildScene(parallelWithBlocker(c.blocker, c.height, facing));
      sr::RadiosityOptions options;
      options.maxSubdivision = 6; // the accuracy setting (the automatic depth, 2 to 4, is for speed)
      const sr::PairFactor f = factor(scene, options, 1, 0);
      const double error = std::fabs(f.value - ref);
      std::cout << "  blocker at " << c.height << ": " << f.value << " vs " << ref
                << " (error " << error << ", estimated " << f.error << ")\n";
      EXPECT_LT(error, 1e-3 * ref) << "height " << c.height;
      EXPECT_GE(f.error + 1e-6 * ref, error) << "the estimate must cover the error";
    }
  }
}

TEST(Accuracy, ATwistedWallAlongAnEdgeDoesNotChooseTheSharpSide)
{
  // The Cornell box in miniature: a panel just below the "ceiling" (the light, 1 mm
  // under it) and a wall along one edge of the "floor" whose quad is twisted (the red
  // wall), both turned about the vertical so that no extent box can drop the wall. The
  // wall leans outwards and blocks nothing, but one of its triangles bends across the
  // floor's far corner: kept as a blocker touching the floor, it made the floor's
  // shadows look the sharper, the ceiling was integrated under the panel's edge, and
  // the Cornell box's ceiling patches by the light missed their target (5e-3 against
  // 1e-3). The pair's hull drops it; the floor is integrated, where the panel's shadow
  // is soft. Reference: the independent integration, in the unturned frame.
  const Rect panel{ 0.3, 0.8, 0.2, 0.7 };
  const double height = 0.999;
  const double ref = occludedParallelReference(panel, height, 1000);
  for (const double twist : { 0.0002, 0.002 })
  {
    const double angle = 0.5, c = std::cos(angle), s = std::sin(angle);
    auto turn = [&](double x, double y, double z) { return Vec3(c * x - s * y, s * x + c * y, z); };
    sr::SceneInput in;
    const double e[1] = { 1 }, r[1] = { 0.5 };
    sr::appendGrid(in, turn(0, 0, 0), turn(1, 0, 0), turn(1, 1, 0), turn(0, 1, 0), 1, 1, e, r);
    sr::appendGrid(in, turn(0, 0, 1), turn(0, 1, 1), turn(1, 1, 1), turn(1, 0, 1), 1, 1, e, r);
    sr::appendGrid(in, turn(panel.x0, panel.y0, height), turn(panel.x0, panel.y1, height),
      turn(panel.x1, panel.y1, height), turn(panel.x1, panel.y0, height), 1, 1, e, r);
    // The wall's lowest strip (a tenth of the height, as a meshed wall's bottom row), facing
    // -x (into the room), leaning out by 0.001 and twisted by `twist`.
    sr::appendGrid(in, turn(1, 0, 0), turn(1.001, 0, 0.1), turn(1.001 + twist, 1, 0.1),
      turn(1, 1, 0), 1, 1, e, r);
    const sr::Scene scene = srtest::buildScene(in);
    const sr::PairFactor f = factor(scene, sr::RadiosityOptions{}, 1, 0);
    const double error = std::fabs(f.value - ref);
    std::cout << "  twist " << twist << ": " << f.value << " vs " << ref << " (error "
              << error / ref << " relative, estimated " << f.error / ref << ")\n";
    EXPECT_LT(error, 1e-3 * ref) << "twist " << twist;
    EXPECT_GE(f.error + 1e-6 * ref, error) << "the estimate must cover the error";
  }
}

TEST(Accuracy, SampledEstimatorConvergesToTheTrueFactor)
{
  // The consistent estimator: each visible cell weighted by its own exact factor. More
  // cells must come closer to the truth (the old visible-fraction estimator did not).
  const Rect blocker{ 0.25, 0.75, 0.25, 0.75 };
  const double ref = occludedParallelReference(blocker, 0.1, 1000);
  const sr::Scene scene = srtest::buildScene(parallelWithBlocker(blocker, 0.1, 1));
  // Few cells can land close by cancellation, so the sequence need not fall at every
  // step; the finest must be accurate, and better than the coarsest.
  std::vector<double> errors;
  for (const int cells : { 8, 128, 2048 })
  {
    sr::RadiosityOptions options;
    options.estimator = sr::VisibilityEstimator::Sampled;
    options.emitterSamples = cells;
    options.maxSubdivision = 6;
    errors.push_back(std::fabs(factor(scene, options, 1, 0).value - ref));
    std::cout << "  " << cells << " emitter cells: error " << errors.back() / ref << " (relative)\n";
  }
  EXPECT_LT(errors.back(), errors.front());
  EXPECT_LT(errors.back(), 2e-3 * ref);
}

TEST(Accuracy, TheSampledEstimateCoversTheEmitterCellsOwnError)
{
  // A cell's one ray counts it whole or not at all, and refining the receiver's points
  // does not lower that: with the receiver refined deep, the error left is the cells'.
  // The estimate must still cover it, against an independent integration, and say
  // something (below half the factor). Single pairs can land far closer than their
  // estimate: each receiver point errs by the cells its shadow's edge crosses, with a
  // sign that changes from point to point.
  const Rect blockers[] = { { 0.25, 0.75, 0.25, 0.75 }, { 0.1, 0.45, 0.3, 0.95 }, { 0.6, 1.4, -0.2, 0.5 } };
  const double heights[] = { 0.1, 0.5, 0.9 };
  int cases = 0;
  double worstRatio = 0;
  for (const Rect& b : blockers)
  {
    for (const double h : heights)
    {
      const double ref = occludedParallelReference(b, h, 1000);
      const sr::Scene scene = srtest::buildScene(parallelWithBlocker(b, h, 1));
      for (const int cells : { 8, 32, 128 })
      {
        sr::RadiosityOptions options;
        options.estimator = sr::VisibilityEstimator::Sampled;
        options.emitterSamples = cells;
        options.maxSubdivision = 5;
        const sr::PairFactor f = factor(scene, options, 1, 0);
        const double error = std::fabs(f.value - ref);
        std::cout << "  blocker at " << h << ", " << cells << " cells: error " << error / ref
                  << ", estimated " << f.error / ref << " (relative)\n";
        EXPECT_GE(f.error, error) << "height " << h << ", " << cells << " cells";
        EXPECT_LT(f.error, 0.5 * ref) << "height " << h << ", " << cells << " cells";
        worstRatio = std::max(worstRatio, f.error / std::max(error, 1e-12));
        ++cases;
      }
    }
  }
  std::cout << "  " << cases << " cases, the estimate at most " << worstRatio << " times the error\n";
}

TEST(Accuracy, NearFieldParallelSquaresAtAThousandthOfTheirSize)
{
  for (const double gap : { 1e-3, 1e-2 })
  {
    sr::SceneInput in;
    const double e[1] = { 1 }, r[1] = { 0.5 };
    sr::appendGrid(in, { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, 1, 1, e, r);
    sr::appendGrid(in, { 0, 0, gap }, { 0, 1, gap }, { 1, 1, gap }, { 1, 0, gap }, 1, 1, e, r);
    const sr::Scene scene = srtest::buildScene(in);
    const sr::PairFactor f = factor(scene, sr::RadiosityOptions{}, 1, 0);
    const double ref = parallelRectangles(1, 1, gap);
    std::cout << "  gap " << gap << ": " << f.value << " vs " << ref << " (estimated error "
              << f.error << ")\n";
    EXPECT_NEAR(f.value, ref, 1e-3 * ref);
    EXPECT_GE(f.error + 1e-9, std::fabs(f.value - ref));
  }
}

TEST(Accuracy, ReciprocityHoldsExactly)
{
  const sr::Scene scene = srtest::buildScene(sr::clutteredFurnace(0.5, 0.01, 3, 3));
  const sr::RadiosityOptions options;
  const sr::Transport transport(scene, sr::transportOptions(options));
  sr::PairScratch scratch;
  sr::VisibilityStats stats;
  const int n = static_cast<int>(scene.patches().size());
  int checked = 0;
  for (int i = 0; i < n; i += 3)
  {
    for (int j = i + 1; j < n; ++j)
    {
      const double fij = transport.pairFormFactor(j, i, transport.pairTolerance(), scratch, stats).value;
      const double fji = transport.pairFormFactor(i, j, transport.pairTolerance(), scratch, stats).value;
      const double ai = scene.patches()[i].area, aj = scene.patches()[j].area;
      EXPECT_NEAR(ai * fij, aj * fji, 1e-14 * std::max(ai * fij, 1e-300)) << i << ", " << j;
      checked += fij > 0 ? 1 : 0;
    }
  }
  EXPECT_GT(checked, 100);
}

TEST(Accuracy, ClutteredWhiteFurnace)
{
  // Closed: a unit room (3 x 3 quads per wall) with 3 boxes, two of them `gap` above the
  // floor. Exact: 1 / (1 - rho) everywhere, whatever the occlusion. Measured: worst
  // errors 1.6e-3 (0.9), 2.6e-3 (0.99), 2.2e-2 (0.999), against 6.5% to 16% before the
  // exact estimator. The limits below guard those figures; they are looser than the
  // default target 1e-3 (docs/accuracy.md), and so is the estimate, which covered
  // the true error within a factor 1.22 at 0.9 and fully at 0.99 and 0.999.
  struct Case
  {
    double rho, limit, gap;
  };
  const Case cases[] = { { 0.9, 2.5e-3, 0.01 }, { 0.99, 4e-3, 0.01 }, { 0.999, 3e-2, 0.01 } };
  for (const Case& c : cases)
  {
    const sr::Scene scene = srtest::buildScene(sr::clutteredFurnace(c.rho, c.gap, 3, 3));
    sr::Executor executor;
    sr::RadiosityOptions options;
    options.maxSubdivision = 6; // the accuracy setting (the automatic depth, 2 to 4, is for speed)
    const sr::RadiosityResult res = sr::solveRadiosity(scene, options, executor);
    ASSERT_TRUE(res.ok) << res.error;
    EXPECT_EQ(res.solverUsed, sr::SolverKind::Gathering);
    const double expect = 1 / (1 - c.rho);
    double worst = 0, worstExcess = 0, worstRowError = 0;
    for (std::size_t p = 0; p < scene.patches().size(); ++p)
    {
      worst = std::max(worst, std::fabs(res.radiosity[p] - expect) / expect);
      worstExcess = std::max(worstExcess, res.rowSum[p] - 1);
      worstRowError = std::max(worstRowError, res.rowSumError[p]);
    }
    std::cout << "  rho " << c.rho << ", gap " << c.gap << ": worst error " << worst
              << ", estimated " << res.errorEstimate << ", worst row sum - 1 " << worstExcess
              << " (worst row error estimate " << worstRowError << "), " << res.iterations
              << " CG iterations, " << res.solveSeconds << " s, " << res.visibility.contourPairs
              << " contour pairs, " << res.visibility.pointEvaluations << " points, "
              << res.visibility.pairsAtDepthLimit << " pairs at the depth limit\n";
    EXPECT_LT(worst, c.limit) << "rho " << c.rho;
    EXPECT_GE(1.3 * res.errorEstimate, worst) << "rho " << c.rho;
    EXPECT_LT(worstExcess, 2 * worstRowError + 1e-6) << "rho " << c.rho;
    EXPECT_LT(res.iterations, 200) << "conjugate gradients stay fast when stiff";
  }
}

TEST(Accuracy, EmptyRoomFurnaceIsExactAndItsEstimateCoversTheError)
{
  // Convex: every pair is unblocked (touching walls are proven not to block), so every
  // factor is a contour integral, and the estimate must cover the true error.
  for (const double rho : { 0.9, 0.99, 0.999 })
  {
    const sr::Scene scene = srtest::buildScene(sr::clutteredFurnace(rho, 0.01, 0, 4));
    sr::Executor executor;
    const sr::RadiosityResult res = sr::solveRadiosity(scene, sr::RadiosityOptions{}, executor);
    ASSERT_TRUE(res.ok) << res.error;
    double worst = 0;
    for (std::size_t p = 0; p < scene.patches().size(); ++p)
    {
      worst = std::max(worst, std::fabs(res.radiosity[p] * (1 - rho) - 1));
    }
    std::cout << "  rho " << rho << ": worst error " << worst << ", estimated "
              << res.errorEstimate << ", rays " << res.visibility.raysCast << ", points "
              << res.visibility.pointEvaluations << "\n";
    EXPECT_LT(worst, 5e-5); // float storage of the matrix, amplified by 1 / (1 - rho)
    EXPECT_GE(res.errorEstimate, worst);
    EXPECT_LT(res.errorEstimate, 1e-3);
    EXPECT_EQ(res.visibility.raysCast, 0);
    EXPECT_EQ(res.visibility.pointEvaluations, 0);
    EXPECT_EQ(res.visibility.contourPairs, res.visibility.pairs - res.visibility.backFacingPairs);
  }
}

TEST(Accuracy, FarFromTheOriginGapsOfAMillimetreSurvive)
{
  // A building in UTM metres: the cluttered furnace with boxes 1e-3 above the floor,
  // moved 5e6 from the origin, must give what it gives at the origin (the self-hit
  // offset follows the scene's size and its coordinates' rounding, not their magnitude).
  sr::SceneInput near = sr::clutteredFurnace(0.9, 1e-3, 3, 3);
  sr::SceneInput far = near;
  for (Vec3& p : far.points)
  {
    p = p + Vec3{ 5e6, 4e6, 1e3 };
  }
  const sr::Scene a = srtest::buildScene(near), b = srtest::buildScene(far);
  EXPECT_LT(b.selfHitOffset(), 1e-4); // was 5e-3: gaps of 1 mm vanished
  sr::Executor executor;
  const sr::RadiosityResult ra = sr::solveRadiosity(a, sr::RadiosityOptions{}, executor);
  const sr::RadiosityResult rb = sr::solveRadiosity(b, sr::RadiosityOptions{}, executor);
  ASSERT_TRUE(ra.ok && rb.ok);
  // Both against the exact 1 / (1 - rho): the adaptive refinement reacts to rounding, so
  // the two answers differ by about their own discretization error, not by far less.
  double worstNear = 0, worstFar = 0;
  for (std::size_t p = 0; p < a.patches().size(); ++p)
  {
    worstNear = std::max(worstNear, std::fabs(ra.radiosity[p] * 0.1 - 1));
    worstFar = std::max(worstFar, std::fabs(rb.radiosity[p] * 0.1 - 1));
  }
  std::cout << "  worst error at the origin " << worstNear << ", 5e6 away " << worstFar
            << " (offset " << b.selfHitOffset() << "; estimated " << rb.errorEstimate << ")\n";
  // The old offset (5e-3 there) made it 0.9. What is left is the adaptive refinement's
  // own error, which moves with rounding (1.3e-3 to 2.6e-3 as measured): it must stay
  // that small, and within the solve's own estimate.
  EXPECT_LT(worstFar, 5e-3);
  EXPECT_LT(worstFar, 3 * worstNear + 1e-4);
  EXPECT_LT(worstFar, rb.errorEstimate);
  EXPECT_GT(rb.visibility.shaftsBuilt - rb.visibility.shaftsEmpty, 0);
}

TEST(Accuracy, ClosureCorrectionForClosedScenes)
{
  // Off by default. On, in a closed scene, every row sums to 1 and reciprocity still
  // holds (a symmetric scaling); the furnace answer then no longer depends on how well
  // the blocked pairs were integrated. What it moved is added to the error estimate.
  const sr::Scene scene = srtest::buildScene(sr::clutteredFurnace(0.99, 0.01, 3, 3));
  sr::Executor executor;
  sr::RadiosityOptions options;
  EXPECT_FALSE(options.closureCorrection);
  options.closureCorrection = true;
  const sr::RadiosityResult res = sr::solveRadiosity(scene, options, executor);
  ASSERT_TRUE(res.ok) << res.error;
  double worst = 0, worstRow = 0;
  for (std::size_t p = 0; p < scene.patches().size(); ++p)
  {
    worst = std::max(worst, std::fabs(res.radiosity[p] * 0.01 - 1));
    worstRow = std::max(worstRow, std::fabs(res.rowSum[p] - 1));
  }
  std::cout << "  closure-corrected cluttered furnace, rho 0.99: worst error " << worst
            << ", worst |row sum - 1| " << worstRow << ", estimated " << res.errorEstimate << "\n";
  EXPECT_LT(worstRow, 1e-5);
  EXPECT_LT(worst, 1e-3);
  EXPECT_GE(res.errorEstimate, worst);
}

TEST(Accuracy, ExtremeEmittersKeepTheEnergyBalance)
{
  // The Cornell box (open at the front) with its light at 1e12 and one wall patch at
  // 1e-12: no NaN, nothing negative, and emitted = absorbed + escaped within the
  // reported error (escaped: what leaves each patch past its row sum).
  sr::SceneInput in = sr::cornellBox(3);
  for (std::size_t k = 0; k < in.emission.size(); ++k)
  {
    in.emission[k] = in.emission[k] > 0 ? 1e12 : 0.0;
  }
  in.emission[0] = 1e-12;
  const sr::Scene scene = srtest::buildScene(in);
  sr::Executor executor;
  const sr::RadiosityResult res = sr::solveRadiosity(scene, sr::RadiosityOptions{}, executor);
  ASSERT_TRUE(res.ok) << res.error;
  const int ch = scene.channels();
  double emitted = 0, absorbed = 0, escaped = 0, error = 0;
  for (std::size_t p = 0; p < scene.patches().size(); ++p)
  {
    const sr::Patch& patch = scene.patches()[p];
    for (int c = 0; c < ch; ++c)
    {
      const double B = res.radiosity[p * ch + c], H = res.irradiance[p * ch + c];
      ASSERT_TRUE(std::isfinite(B) && std::isfinite(H)) << p;
      EXPECT_GE(B, 0) << p;
      EXPECT_GE(H, 0) << p;
      emitted += patch.area * patch.emission[c];
      absorbed += patch.area * (1 - patch.reflectance[c]) * H;
      escaped += patch.area * B * (1 - res.rowSum[p]);
      error += patch.area * res.radiosityError[p * ch + c];
    }
  }
  std::cout << "  emitted " << emitted << ", absorbed + escaped " << absorbed + escaped
            << ", reported error " << error << "\n";
  EXPECT_NEAR(absorbed + escaped, emitted, std::max(error, 1e-9 * emitted));
  EXPECT_GT(escaped, 0);
}

TEST(Accuracy, APatchATenThousandthOfItsNeighbours)
{
  // A tiny square (1e-4 of its neighbours' area) in the floor of a closed furnace:
  // it must get the same radiosity as everything else.
  sr::SceneInput in = sr::clutteredFurnace(0.9, 0.01, 0, 3);
  const double e[1] = { 1 }, r[1] = { 0.9 };
  // Lift it 1e-6 above the floor (so it does not overlap the floor patch it lies on).
  const double z = 1e-6, s = 0.5 / 3 * 1e-2; // side 1e-2 of a 1/3 floor patch: area 1e-4
  sr::appendGrid(in, { 0.1, 0.1, z }, { 0.1 + s, 0.1, z }, { 0.1 + s, 0.1 + s, z }, { 0.1, 0.1 + s, z }, 1, 1, e, r);
  const sr::Scene scene = srtest::buildScene(in);
  sr::Executor executor;
  const sr::RadiosityResult res = sr::solveRadiosity(scene, sr::RadiosityOptions{}, executor);
  ASSERT_TRUE(res.ok) << res.error;
  const std::size_t tiny = scene.patches().size() - 1;
  EXPECT_LT(scene.patches()[tiny].area, 1.1e-4 * scene.patches()[0].area);
  std::cout << "  tiny patch: " << res.radiosity[tiny] << " (exact 10), estimated error "
            << res.radiosityError[tiny] << "\n";
  EXPECT_NEAR(res.radiosity[tiny], 10.0, 1e-2);
  EXPECT_GE(res.radiosityError[tiny] + 1e-9, std::fabs(res.radiosity[tiny] - 10.0));
}

namespace
{

// The parallel unit squares with one blocker polygon (corners given) in between.
sr::SceneInput parallelWithPolygons(const std::vector<std::vector<Vec3>>& blockers)
{
  sr::SceneInput in = parallelWithBlocker({ 0, 0, 0, 0 }, 0.5, 1);
  in.polygons.pop_back(); // the degenerate placeholder blocker
  in.emission.pop_back();
  in.reflectance.pop_back();
  for (const std::vector<Vec3>& polygon : blockers)
  {
    std::vector<std::int64_t> ids;
    for (const Vec3& p : polygon)
    {
      ids.push_back(static_cast<std::int64_t>(in.points.size()));
      in.points.push_back(p);
    }
    in.polygons.push_back(ids);
    in.emission.push_back(0);
    in.reflectance.push_back(0.5);
  }
  return in;
}

} // namespace

TEST(Accuracy, WarpedQuadsNeverLetLightThrough)
{
  // A warped (non-planar) quad sheet, 0.3 out of plane, wider than the shaft: no point of
  // the receiver sees the emitter past it, by any estimator or visibility mode, through
  // the seam between its two triangles or anywhere else.
  const std::vector<Vec3> sheet = { { -1, -1, 0.35 }, { 2, -1, 0.65 }, { 2, 2, 0.35 }, { -1, 2, 0.65 } };
  const sr::Scene scene = srtest::buildScene(parallelWithPolygons({ sheet }));
  int outlineCorners = -1;
  EXPECT_EQ(scene.outline(2, outlineCorners), nullptr) << "a warped quad is not one polygon";
  for (const sr::VisibilityEstimator estimator :
    { sr::VisibilityEstimator::Exact, sr::VisibilityEstimator::Sampled })
  {
    for (const sr::VisibilityMode mode :
      { sr::VisibilityMode::AllObjects, sr::VisibilityMode::Hierarchy, sr::VisibilityMode::Shaft })
    {
      sr::RadiosityOptions options;
      options.estimator = estimator;
      options.visibility = mode;
      options.emitterSamples = 64;
      const sr::PairFactor f = factor(scene, options, 1, 0);
      // Exact: what is left is rounding, slivers of 1e-18 from the cone cuts.
      EXPECT_LE(f.value, 1e-15) << sr::toString(mode) << ", estimator " << int(estimator);
    }
  }
}

TEST(Accuracy, AWarpedQuadHidesWhatItsTrianglesHide)
{
  // Partly in the way and 0.2 out of plane: the factor past the warped quad equals the
  // factor past one of its two triangulations, given as plain triangles. (Seen from below
  // both triangulations have the same silhouette here, so both must agree.)
  const Vec3 a{ 0.1, 0.2, 0.3 }, b{ 0.8, 0.1, 0.5 }, c{ 0.9, 0.7, 0.3 }, d{ 0.3, 0.8, 0.5 };
  sr::RadiosityOptions options;
  options.maxSubdivision = 4;
  const sr::PairFactor quad = factor(srtest::buildScene(parallelWithPolygons({ { a, b, c, d } })), options, 1, 0);
  const sr::PairFactor alongAC =
    factor(srtest::buildScene(parallelWithPolygons({ { a, b, c }, { a, c, d } })), options, 1, 0);
  const sr::PairFactor alongBD =
    factor(srtest::buildScene(parallelWithPolygons({ { a, b, d }, { b, c, d } })), options, 1, 0);
  std::cout << "  warped quad " << quad.value << "; as triangles along ac " << alongAC.value
            << ", along bd " << alongBD.value << "\n";
  const double nearest = std::min(std::fabs(quad.value - alongAC.value), std::fabs(quad.value - alongBD.value));
  EXPECT_LT(nearest, 1e-12);
  EXPECT_LT(quad.value, parallelRectangles(1, 1, 1) - 1e-2) << "the quad must hide something";
}


TEST(Accuracy, ErrorEstimatesBracketTheTrueErrorOnASuite)
{
  // The rule: on scenes with known answers the estimate must cover the true error
  // in at least 90% of them. Each case is one answer against its reference: an occluded
  // pair against the independent integration, near parallel squares against Howell's
  // closed form, and the worst patch of a furnace against 1 / (1 - rho), at several
  // accuracy settings, the coarse ones included (where an estimate is most tempted to lie).
  int cases = 0, covered = 0;
  auto count = [&](const char* what, double error, double estimate) {
    ++cases;
    covered += estimate >= error ? 1 : 0;
    if (estimate < error)
    {
      std::cout << "  not covered: " << what << ", error " << error << ", estimated " << estimate << "\n";
    }
  };
  const std::pair<Rect, double> blockers[] = { { { 0.25, 0.75, 0.25, 0.75 }, 0.1 },
    { { 0.1, 0.45, 0.3, 0.95 }, 0.05 }, { { 0.6, 1.4, -0.2, 0.5 }, 0.2 },
    { { 0.3, 0.7, 0.3, 0.7 }, 0.9 }, { { -0.5, 0.5, -0.5, 1.5 }, 0.5 } };
  for (const auto& [rect, height] : blockers)
  {
    const double ref = occludedParallelReference(rect, height, 1000);
    const sr::Scene scene = srtest::buildScene(parallelWithBlocker(rect, height, 1));
    for (const int depth : { 1, 2, 3, 5 })
    {
      for (const double target : { 1e-2, 1e-3 })
      {
        sr::RadiosityOptions options;
        options.maxSubdivision = depth;
        options.targetError = target;
        const sr::PairFactor f = factor(scene, options, 1, 0);
        count("occluded pair", std::fabs(f.value - ref), f.error);
      }
    }
  }
  for (const double gap : { 1e-3, 1e-2, 1e-1 })
  {
    sr::SceneInput in;
    const double e[1] = { 1 }, r[1] = { 0.5 };
    sr::appendGrid(in, { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, 1, 1, e, r);
    sr::appendGrid(in, { 0, 0, gap }, { 0, 1, gap }, { 1, 1, gap }, { 1, 0, gap }, 1, 1, e, r);
    const sr::PairFactor f = factor(srtest::buildScene(in), sr::RadiosityOptions{}, 1, 0);
    // The closed form itself is good to rounding: allow that much.
    count("near squares", std::fabs(f.value - parallelRectangles(1, 1, gap)), f.error + 1e-14);
  }
  sr::Executor executor;
  for (const double rho : { 0.5, 0.9, 0.99 })
  {
    for (const int depth : { 2, 3 })
    {
      for (const int boxes : { 0, 3 })
      {
        const sr::Scene scene = srtest::buildScene(sr::clutteredFurnace(rho, 0.01, boxes, 3));
        sr::RadiosityOptions options;
        options.maxSubdivision = depth;
        const sr::RadiosityResult res = sr::solveRadiosity(scene, options, executor);
        ASSERT_TRUE(res.ok) << res.error;
        double worst = 0;
        for (std::size_t p = 0; p < scene.patches().size(); ++p)
        {
          worst = std::max(worst, std::fabs(res.radiosity[p] * (1 - rho) - 1));
        }
        count("furnace", worst, res.errorEstimate);
      }
    }
  }
  std::cout << "  the estimate covers the true error in " << covered << " of " << cases << " cases\n";
  EXPECT_GE(covered, 0.9 * cases);
}

// A tighter TargetError reaches a closer answer at the automatic depth: an occluded pair
// against the independent integration, at 1e-3, 1e-4 and 1e-5. The error must shrink
// with the target and stay covered by the estimate. The reference is the Gauss rule
// between the shadow's kinks, exact to rounding: the midpoint grid's 7e-7 would be as
// large as the error judged at 1e-5.
TEST(Accuracy, TheAutomaticDepthFollowsTheTarget)
{
  const Rect blocker{ 0.1, 0.45, 0.3, 0.95 };
  const sr::Scene scene = srtest::buildScene(parallelWithBlocker(blocker, 0.05, 1));
  const double ref = occludedParallelGauss(blocker, 0.05);
  double previous = 1;
  for (const double target : { 1e-3, 1e-4, 1e-5 })
  {
    sr::RadiosityOptions options;
    options.targetError = target;
    const sr::PairFactor f = factor(scene, options, 1, 0);
    const double error = std::fabs(f.value - ref);
    std::cout << "  target " << target << ": depth "
              << sr::Transport::automaticDepth(scene, target) << ", error " << error / ref
              << " relative, estimated " << f.error / ref << "\n";
    EXPECT_GE(f.error, error) << target;
    if (target < 1e-3)
    {
      // Refined to the asked tolerance, not stopped by a depth measured for a looser
      // one (at the default target this pair stops at depth 2 and is counted in
      // PairsAtDepthLimit).
      EXPECT_LE(f.error, target * ref) << target;
    }
    EXPECT_LT(error, previous) << target;
    previous = error;
  }
  // Stopped shallower than the target asks (depth 3), its estimate still covers its error.
  sr::RadiosityOptions fixed;
  fixed.targetError = 1e-5;
  fixed.maxSubdivision = 3;
  const sr::PairFactor shallow = factor(scene, fixed, 1, 0);
  std::cout << "  depth 3: error " << std::fabs(shallow.value - ref) / ref << " relative, estimated "
            << shallow.error / ref << "\n";
  EXPECT_GE(shallow.error, std::fabs(shallow.value - ref));
}

TEST(Accuracy, TheDeepestSubdivisionStaysWithinItsBudget)
{
  // maxSubdivision 12 with an unreachable TargetError: 4^12 triangles per receiver
  // triangle if nothing stopped it. The per-pair element budget does, and the answer
  // keeps an estimate that covers its error.
  const Rect blocker{ 0.25, 0.75, 0.25, 0.75 };
  const sr::Scene scene = srtest::buildScene(parallelWithBlocker(blocker, 0.1, 1));
  sr::RadiosityOptions options;
  options.maxSubdivision = 12;
  options.targetError = 1e-9;
  const sr::Transport transport(scene, sr::transportOptions(options));
  sr::PairScratch scratch;
  sr::VisibilityStats stats;
  const sr::PairFactor f = transport.pairFormFactor(1, 0, transport.pairTolerance(), scratch, stats);
  const double ref = occludedParallelReference(blocker, 0.1, 1000);
  std::cout << "  " << stats.pointEvaluations << " points, error " << std::fabs(f.value - ref)
            << ", estimated " << f.error << "\n";

  // A split replaces one element by four, each costing its halves' rules (12 points): 16
  // points per element gained, plus 3 corners for a dark one.
  EXPECT_LE(stats.pointEvaluations, 19 * static_cast<std::int64_t>(sr::Transport::MaxElements + 8));
  EXPECT_GE(f.error + 1e-6 * ref, std::fabs(f.value - ref));
}

// The share of an all-dark element that light could still reach (Sampling.h): checked
// against a hull found another way (gift wrapping instead of the engine's monotone chain)
// for every rule and every set of dark corners, and against sampling for the default rule.
TEST(Accuracy, TheShareOutsideTheDarkHullMatchesAnIndependentHull)
{
  struct P
  {
    double u, v;
  };
  const P a{ 0, 0 }, b{ 1, 0 }, c{ 0, 1 }, ab{ 0.5, 0 }, bc{ 0.5, 0.5 }, ca{ 0, 0.5 };
  const P triangles[5][3] = { { a, b, c }, { a, ab, ca }, { ab, b, bc }, { ca, bc, c }, { ab, bc, ca } };
  const P corners[3] = { a, b, c };
  const auto cross = [](const P& o, const P& p, const P& q) {
    return (p.u - o.u) * (q.v - o.v) - (p.v - o.v) * (q.u - o.u);
  };
  for (const int n : { 1, 3, 6, 7 })
  {
    const sr::QuadratureRule rule = sr::quadratureRule(n);
    for (int mask = 0; mask < 8; ++mask)
    {
      const bool dark[3] = { (mask & 1) != 0, (mask & 2) != 0, (mask & 4) != 0 };
      std::vector<P> points;
      for (const auto& t : triangles)
      {
        for (int k = 0; k < rule.count; ++k)
        {
          const double* w = rule.points[k];
          points.push_back({ t[0].u * w[0] + t[1].u * w[1] + t[2].u * w[2],
            t[0].v * w[0] + t[1].v * w[1] + t[2].v * w[2] });
        }
      }
      for (int k = 0; k < 3; ++k)
      {
        if (dark[k])
        {
          points.push_back(corners[k]);
        }
      }
      // Gift wrapping from the lowest, leftmost point.
      std::size_t start = 0;
      for (std::size_t i = 1; i < points.size(); ++i)
      {
        if (points[i].v < points[start].v || (points[i].v == points[start].v && points[i].u < points[start].u))
        {
          start = i;
        }
      }
      std::vector<P> hull;
      std::size_t current = start;
      do
      {
        hull.push_back(points[current]);
        std::size_t next = (current + 1) % points.size();
        for (std::size_t i = 0; i < points.size(); ++i)
        {
          const double turn = cross(points[current], points[next], points[i]);
          const auto dist2 = [&](const P& p) {
            return (p.u - points[current].u) * (p.u - points[current].u) +
              (p.v - points[current].v) * (p.v - points[current].v);
          };
          if (turn < -1e-15 || (std::fabs(turn) <= 1e-15 && dist2(points[i]) > dist2(points[next])))
          {
            next = i;
          }
        }
        current = next;
      } while (current != start && hull.size() <= points.size());
      double twiceArea = 0;
      for (std::size_t i = 0; i < hull.size(); ++i)
      {
        const P& p = hull[i];
        const P& q = hull[(i + 1) % hull.size()];
        twiceArea += p.u * q.v - q.u * p.v;
      }
      const double expected = std::max(0.0, 1.0 - twiceArea);
      const double share = sr::shareOutsideDarkHull(rule, dark);
      EXPECT_NEAR(share, expected, 1e-12) << n << "-point rule, dark corners " << mask;
      if (mask == 7)
      {
        EXPECT_NEAR(share, 0.0, 1e-12) << "dark corners: the whole triangle is in their hull";
      }
      else
      {
        EXPECT_GT(share, 0.0) << "a lit corner lies outside the hull of the rest";
        EXPECT_LT(share, 1.0);
      }
    }
  }
  // Sampling, the default rule, one lit corner: the share of uniform points of the
  // triangle that lie in no triangle of three hull points.
  const sr::QuadratureRule rule = sr::quadratureRule(3);
  const bool oneLit[3] = { false, true, true };
  std::vector<P> points;
  for (const auto& t : triangles)
  {
    for (int k = 0; k < rule.count; ++k)
    {
      const double* w = rule.points[k];
      points.push_back({ t[0].u * w[0] + t[1].u * w[1] + t[2].u * w[2], t[0].v * w[0] + t[1].v * w[1] + t[2].v * w[2] });
    }
  }
  points.push_back(b);
  points.push_back(c);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> uniform(0, 1);
  const int samples = 4000;
  int outside = 0;
  for (int s = 0; s < samples; ++s)
  {
    double u = uniform(rng), v = uniform(rng);
    if (u + v > 1)
    {
      u = 1 - u;
      v = 1 - v;
    }
    const P x{ u, v };
    bool inside = false;
    for (std::size_t i = 0; i < points.size() && !inside; ++i)
    {
      for (std::size_t j = i + 1; j < points.size() && !inside; ++j)
      {
        for (std::size_t k = j + 1; k < points.size() && !inside; ++k)
        {
          const double d1 = cross(points[i], points[j], x), d2 = cross(points[j], points[k], x),
                       d3 = cross(points[k], points[i], x);
          inside = (d1 >= 0 && d2 >= 0 && d3 >= 0) || (d1 <= 0 && d2 <= 0 && d3 <= 0);
        }
      }
    }
    outside += inside ? 0 : 1;
  }
  const double sampled = double(outside) / samples;
  const double share = sr::shareOutsideDarkHull(rule, oneLit);
  std::cout << "  one lit corner, 3-point rule: share outside the dark hull " << share << " (sampled "
            << sampled << ")\n";
  EXPECT_NEAR(share, sampled, 4 * std::sqrt(share * (1 - share) / samples) + 1e-3);
}
