// The optional disk kernel (Wallace, Elmquist & Haines 1989) against the closed forms:
// good where emitter samples are small against their distance, worse than the exact
// point-to-polygon kernel (the default) where surfaces touch.
#include "base/Executor.h"
#include "Radiosity.h"
#include "scene/SceneLibrary.h"
#include "UnitTestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

namespace
{

// Area-average irradiance of the second grid (reflectance 0.5) from the first (E = 1).
double receiverIrradiance(const sr::Vec3 (&emitter)[4], const sr::Vec3 (&receiver)[4],
  sr::FormFactorKernel kernel)
{
  const double e1 = 1, r1 = 0, e2 = 0, r2 = 0.5;
  sr::SceneInput in;
  sr::appendGrid(in, emitter[0], emitter[1], emitter[2], emitter[3], 10, 10, &e1, &r1);
  const std::size_t emitterCells = in.polygons.size();
  sr::appendGrid(in, receiver[0], receiver[1], receiver[2], receiver[3], 10, 10, &e2, &r2);
  const sr::Scene scene = srtest::buildScene(in);
  sr::RadiosityOptions options;
  options.kernel = kernel;
  sr::Executor executor;
  const sr::RadiosityResult r = sr::solveRadiosity(scene, options, executor);
  EXPECT_TRUE(r.ok) << r.error;
  double h = 0, area = 0;
  for (std::size_t p = emitterCells; p < scene.patches().size() && r.ok; ++p)
  {
    h += scene.patches()[p].area * r.irradiance[p];
    area += scene.patches()[p].area;
  }
  return h / area;
}

const sr::Vec3 floorUp[4] = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 } };
const sr::Vec3 ceilingDown[4] = { { 0, 0, 1 }, { 0, 1, 1 }, { 1, 1, 1 }, { 1, 0, 1 } };
const sr::Vec3 wallX[4] = { { 0, 0, 0 }, { 0, 1, 0 }, { 0, 1, 1 }, { 0, 0, 1 } };

} // namespace

TEST(DiskKernel, ParallelSquaresWithinHalfAPercent)
{
  const double reference = 0.1998249; // analytic.md, parallel unit squares at distance 1
  const double disk = receiverIrradiance(floorUp, ceilingDown, sr::FormFactorKernel::Disk);
  std::cout << "  disk kernel, parallel squares: " << disk << " vs " << reference << "\n";
  EXPECT_NEAR(disk, reference, 5e-3 * reference);
}

TEST(DiskKernel, ExactKernelIsCloserWhereSurfacesTouch)
{
  const double reference = 0.2000438; // perpendicular unit squares sharing an edge
  const double disk = receiverIrradiance(floorUp, wallX, sr::FormFactorKernel::Disk);
  const double exact = receiverIrradiance(floorUp, wallX, sr::FormFactorKernel::PointToPolygon);
  std::cout << "  perpendicular squares: disk " << disk << ", exact " << exact << " vs "
            << reference << "\n";
  EXPECT_NEAR(disk, reference, 5e-2 * reference); // the disk kernel is an approximation
  EXPECT_LT(std::fabs(exact - reference), std::fabs(disk - reference));
}

// The disk kernel's own (model) error is not estimated, so no bound is claimed for it:
// in a white furnace, where the true error is large, the reported one is infinite, not
// the small quadrature difference it once was (0.3% against 88% in bench-accuracy).
TEST(DiskKernel, ClaimsNoErrorBound)
{
  const sr::Scene scene = srtest::buildScene(sr::clutteredFurnace(0.9, 0.01, 0, 3));
  sr::RadiosityOptions options;
  options.kernel = sr::FormFactorKernel::Disk;
  sr::Executor executor;
  const sr::RadiosityResult res = sr::solveRadiosity(scene, options, executor);
  ASSERT_TRUE(res.ok) << res.error;
  double worst = 0;
  for (std::size_t p = 0; p < scene.patches().size(); ++p)
  {
    worst = std::max(worst, std::fabs(res.radiosity[p] * (1 - 0.9) - 1));
    EXPECT_TRUE(std::isinf(res.radiosityError[p]));
  }
  EXPECT_GT(worst, 1e-2) << "the disk kernel is not accurate here";
  EXPECT_TRUE(std::isinf(res.errorEstimate));
  EXPECT_FALSE(res.warnings.empty());
  std::cout << "  disk kernel, empty white furnace at rho 0.9: worst error " << worst
            << ", reported " << res.errorEstimate << "\n";
}
