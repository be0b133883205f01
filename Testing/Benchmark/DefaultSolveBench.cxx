// What a user feels: the whole solve at default options (Exact estimator, TargetError
// 1e-3, Automatic solver), on the demo's Cornell box and on the closed cluttered
// white furnace (a unit room, 6 x 6 quads per wall, 10 boxes, half of them 0.01 above
// the floor), whose exact answer is 1 / (1 - rho) everywhere. Medians of --repeats runs.
//
//   build/bin/ShaftRadiosityDefaultSolveBench [--repeats N] [--threads T] [--quick] [--markdown]
//
// --markdown: one Markdown table instead of a line per scene (./run bench writes it to
// docs/benchmarks/default-solve.md).
#include "BenchSupport.h"
#include "base/Executor.h"
#include "Radiosity.h"
#include "scene/SceneLibrary.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace
{

bool markdown = false;

struct Run
{
  double seconds = 0;
  sr::RadiosityResult result;
};

Run solve(const sr::Scene& scene, int threads)
{
  sr::Executor executor;
  executor.threads = threads;
  const auto start = std::chrono::steady_clock::now();
  Run run;
  run.result = sr::solveRadiosity(scene, sr::RadiosityOptions{}, executor);
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

void report(const char* name, const sr::Scene& scene, int repeats, int threads, double rho)
{
  std::vector<double> seconds;
  Run run;
  for (int r = 0; r < repeats; ++r)
  {
    run = solve(scene, threads);
    if (!run.result.ok)
    {
      std::printf("%s: %s\n", name, run.result.error.c_str());
      return;
    }
    seconds.push_back(run.seconds);
  }
  const sr::VisibilityStats& v = run.result.visibility;
  double worst = -1; // the white furnaces' true error: B (1 - rho) = 1 everywhere
  if (rho > 0)
  {
    worst = 0;
    for (std::size_t p = 0; p < scene.patches().size(); ++p)
    {
      worst = std::max(worst, std::fabs(run.result.radiosity[p] * (1 - rho) - 1));
    }
  }
  if (markdown)
  {
    std::printf("| %s | %zu | %.2f | %lld | %lld | %lld | %lld | %.3g | ", name, scene.patches().size(),
      srbench::median(seconds), (long long)v.pointEvaluations, (long long)v.contourPairs,
      (long long)v.raysCast, (long long)v.pairsAtDepthLimit, run.result.errorEstimate);
    worst >= 0 ? std::printf("%.3g |\n", worst) : std::printf("(no closed form) |\n");
    return;
  }
  std::printf("%-28s %5zu patches  %7.2f s  points %9lld  contour pairs %6lld  rays %8lld  "
              "depth-limited pairs %6lld  estimate %.3g",
    name, scene.patches().size(), srbench::median(seconds), (long long)v.pointEvaluations,
    (long long)v.contourPairs, (long long)v.raysCast, (long long)v.pairsAtDepthLimit,
    run.result.errorEstimate);
  if (worst >= 0)
  {
    std::printf("  true worst error %.3g", worst);
  }
  std::printf("\n");
}

} // namespace

int main(int argc, char** argv)
{
  int repeats = 3, threads = 0;
  bool quick = false;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--repeats") && i + 1 < argc)
    {
      repeats = std::max(1, std::atoi(argv[++i]));
    }
    else if (!std::strcmp(argv[i], "--threads") && i + 1 < argc)
    {
      threads = std::atoi(argv[++i]);
    }
    else if (!std::strcmp(argv[i], "--quick"))
    {
      quick = true;
    }
    else if (!std::strcmp(argv[i], "--markdown"))
    {
      markdown = true;
    }
  }
  if (markdown)
  {
    const std::string threadText = threads > 0 ? std::to_string(threads) + " thread(s)" : "all cores";
    std::printf("Default options (Exact estimator, TargetError 1e-3, Automatic solver), %s, median of "
                "%d run(s); the furnaces' exact answer is 1 / (1 - rho).\n\n",
      threadText.c_str(), quick ? 1 : repeats);
    std::printf("| scene | patches | seconds | receiver points | contour pairs | rays | pairs at the depth "
                "limit | estimated worst error | true worst error |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
  }
  if (quick)
  {
    report("Cornell box, subdivisions 2", srbench::build(sr::cornellBox(2)), 1, threads, 0);
    report("cluttered furnace 3x3, rho 0.9", srbench::build(sr::clutteredFurnace(0.9, 0.01, 3, 3)), 1, threads, 0.9);
    return 0;
  }
  report("Cornell box (the demo)", srbench::build(sr::cornellBox(8)), repeats, threads, 0);
  for (const double rho : { 0.9, 0.99, 0.999 })
  {
    const std::string name = "cluttered furnace, rho " + std::to_string(rho).substr(0, 5);
    report(name.c_str(), srbench::build(sr::clutteredFurnace(rho, 0.01, 10, 6)), repeats, threads, rho);
  }
  return 0;
}
