// Golden outputs: a handful of solves (every visibility mode, both estimators, both
// kernels, both solvers, stiff and cluttered scenes) written out exactly (hexadecimal
// floats) and compared with == against Testing/Data/Golden. They guard refactoring:
// moving code must not change a single bit of what a solve answers, its error
// estimates and its counters included. A change meant to alter the results rewrites
// them on purpose:
//
//   SR_WRITE_GOLDEN=1 build/Testing/Unit/ShaftRadiosityUnitTests --gtest_filter='Golden.*'
//
// and the diff of Testing/Data/Golden then shows what moved. Every solve runs on two
// threads of the engine's own executor: its chunks are fixed by the thread count, so
// the shadow cache's counters are reproducible too. The references are this machine
// kind's (x86-64, GCC, -ffp-contract=off); Embree's float32 rays may round otherwise
// on another instruction set.
#include "base/Executor.h"
#include "Radiosity.h"
#include "scene/SceneLibrary.h"
#include "UnitTestSupport.h"
#include "visibility/EmbreeVisibility.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#ifndef SR_GOLDEN_DIR
#error "SR_GOLDEN_DIR must name Testing/Data/Golden"
#endif

namespace
{

struct GoldenCase
{
  const char* name;
  std::function<sr::SceneInput()> scene;
  std::function<void(sr::RadiosityOptions&)> configure;
};

/// gtest names a failing case by this, not by its bytes.
void PrintTo(const GoldenCase& c, std::ostream* os)
{
  *os << c.name;
}

std::string hex(double v)
{
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%a", v);
  return buffer;
}

void writeArray(std::ostringstream& out, const char* name, const std::vector<double>& values)
{
  out << name << ' ' << values.size() << '\n';
  for (double v : values)
  {
    out << hex(v) << '\n';
  }
}

/// FNV-1a over the floats' bytes: the kept matrix is n^2 floats, too many to list.
std::uint64_t fnv1a(const std::vector<float>& values)
{
  std::uint64_t h = 1469598103934665603ull;
  const auto* bytes = reinterpret_cast<const unsigned char*>(values.data());
  for (std::size_t i = 0; i < values.size() * sizeof(float); ++i)
  {
    h = (h ^ bytes[i]) * 1099511628211ull;
  }
  return h;
}

/// Everything a solve answers but its timings.
std::string serialize(const sr::RadiosityResult& r)
{
  std::ostringstream out;
  out << "ok " << r.ok << "\naborted " << r.aborted << "\nerror " << r.error << '\n';
  out << "channels " << r.channels << "\niterations " << r.iterations << '\n';
  out << "solverUsed " << sr::toString(r.solverUsed) << '\n';
  out << "residual " << hex(r.residual) << "\nerrorBound " << hex(r.errorBound) << '\n';
  out << "errorEstimate " << hex(r.errorEstimate) << '\n';
  out << "powerErrorEstimate " << hex(r.powerErrorEstimate) << '\n';
  out << "closureError " << hex(r.closureError) << '\n';
  out << "errorEstimateIsUniformBound " << r.errorEstimateIsUniformBound << '\n';
  // Hashed as the dense n x n floats it stands for, zeros included.
  const std::vector<float> dense = srtest::denseValues(r.areaFormFactors);
  out << "areaFormFactors " << dense.size() << ' ' << fnv1a(dense) << '\n';
  int index = 0; // VisibilityStats::Counters' order
  for (std::int64_t sr::VisibilityStats::*counter : sr::VisibilityStats::Counters)
  {
    out << "counter " << index++ << ' ' << r.visibility.*counter << '\n';
  }
  out << "history " << r.history.size() << '\n';
  for (const sr::ConvergenceStep& s : r.history)
  {
    out << s.step << ' ' << hex(s.residual) << ' ' << s.raysCast << '\n';
  }
  out << "warnings " << r.warnings.size() << '\n';
  for (const std::string& w : r.warnings)
  {
    out << w << '\n';
  }
  writeArray(out, "radiosity", r.radiosity);
  writeArray(out, "irradiance", r.irradiance);
  writeArray(out, "radiosityError", r.radiosityError);
  writeArray(out, "rowSum", r.rowSum);
  writeArray(out, "rowSumError", r.rowSumError);
  return out.str();
}

std::string goldenPath(const char* name)
{
  return std::string(SR_GOLDEN_DIR) + "/" + name + ".txt";
}

/// The first line where two texts differ, for the failure message.
std::string firstDifference(const std::string& want, const std::string& got)
{
  std::istringstream a(want), b(got);
  std::string la, lb;
  for (int line = 1;; ++line)
  {
    const bool moreA = bool(std::getline(a, la)), moreB = bool(std::getline(b, lb));
    if (!moreA && !moreB)
    {
      return "no line differs";
    }
    if (la != lb || moreA != moreB)
    {
      return "line " + std::to_string(line) + ": golden '" + (moreA ? la : "<end>") +
        "', now '" + (moreB ? lb : "<end>") + "'";
    }
  }
}

const std::vector<GoldenCase>& cases()
{
  using sr::VisibilityMode;
  static const std::vector<GoldenCase> all = {
    { "CornellDefaults", [] { return sr::cornellBox(3); }, [](sr::RadiosityOptions&) {} },
    { "CornellHierarchySampledProgressive", [] { return sr::cornellBox(3); },
      [](sr::RadiosityOptions& o) {
        o.visibility = VisibilityMode::Hierarchy;
        o.estimator = sr::VisibilityEstimator::Sampled;
        o.solver = sr::SolverKind::ProgressiveRefinement;
        o.maxSubdivision = 2;
      } },
    { "FurnaceShaftExact", [] { return sr::clutteredFurnace(0.9, 0.01, 6, 4); },
      [](sr::RadiosityOptions&) {} },
    { "FurnaceStiffShaftSampled", [] { return sr::clutteredFurnace(0.97, 0.0, 4, 3); },
      [](sr::RadiosityOptions& o) {
        o.estimator = sr::VisibilityEstimator::Sampled;
        o.targetError = 1e-2;
        o.closureCorrection = true;
        o.keepFormFactors = true;
      } },
    { "FurnaceAllObjectsDisk", [] { return sr::clutteredFurnace(0.5, 0.01, 4, 3); },
      [](sr::RadiosityOptions& o) {
        o.visibility = VisibilityMode::AllObjects;
        o.estimator = sr::VisibilityEstimator::Sampled;
        o.kernel = sr::FormFactorKernel::Disk;
        o.emitterSamples = 9;
      } },
    { "RoomShaftSampledCache", [] { return sr::clutteredRoom(40, 4); },
      [](sr::RadiosityOptions& o) {
        o.estimator = sr::VisibilityEstimator::Sampled;
        o.solver = sr::SolverKind::ProgressiveRefinement;
        o.maxSubdivision = 2;
      } },
    { "RoomShaftExact", [] { return sr::clutteredRoom(40, 4); },
      [](sr::RadiosityOptions& o) { o.keepFormFactors = true; } },
    { "RoomHierarchyExact", [] { return sr::clutteredRoom(40, 4); },
      [](sr::RadiosityOptions& o) { o.visibility = VisibilityMode::Hierarchy; } },
    { "RoomNone", [] { return sr::clutteredRoom(40, 4); },
      [](sr::RadiosityOptions& o) { o.visibility = VisibilityMode::None; } },
    { "RoomEmbreeSampled", [] { return sr::clutteredRoom(40, 4); },
      [](sr::RadiosityOptions& o) {
        o.visibility = VisibilityMode::Embree;
        o.estimator = sr::VisibilityEstimator::Sampled;
        o.maxSubdivision = 2;
      } },
    { "PartitionsShaftExact", [] { return sr::partitionedRoom(2, 6); },
      [](sr::RadiosityOptions&) {} },
    { "GroundShaftSampled", [] { return sr::openGround(4, 10); },
      [](sr::RadiosityOptions& o) {
        o.estimator = sr::VisibilityEstimator::Sampled;
        o.receiverSamples = 7;
      } },
  };
  return all;
}

class Golden : public testing::TestWithParam<GoldenCase>
{
};

TEST_P(Golden, SolveIsBitForBitTheRecordedOne)
{
  const GoldenCase& c = GetParam();
  if (std::string(c.name).find("Embree") != std::string::npos &&
    !sr::EmbreeVisibility::available())
  {
    GTEST_SKIP() << "this build has no Embree (EmbreeVisibility.RefusedWithAMessageWhereNotBuilt)";
  }
  const sr::Scene scene = srtest::buildScene(c.scene());
  sr::RadiosityOptions options;
  c.configure(options);
  sr::Executor executor;
  executor.threads = 2;
  const std::string got = serialize(sr::solveRadiosity(scene, options, executor));
  const std::string path = goldenPath(c.name);
  if (const char* write = std::getenv("SR_WRITE_GOLDEN"); write && std::string(write) == "1")
  {
    std::ofstream(path, std::ios::binary) << got;
  }
  std::ifstream in(path, std::ios::binary);
  ASSERT_TRUE(in) << "no golden output " << path << " (SR_WRITE_GOLDEN=1 writes it)";
  std::ostringstream want;
  want << in.rdbuf();
  EXPECT_TRUE(want.str() == got) << c.name << ": " << firstDifference(want.str(), got);
}

INSTANTIATE_TEST_SUITE_P(Solves, Golden, testing::ValuesIn(cases()),
  [](const testing::TestParamInfo<GoldenCase>& info) { return std::string(info.param.name); });

} // namespace
