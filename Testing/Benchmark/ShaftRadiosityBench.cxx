// ShaftRadiosityBench: the four visibility modes side by side on the Cornell box and a
// cluttered room, and error against run time on the Cornell box. Plain engine, no VTK.
//
//   ShaftRadiosityBench [--repeats N] [--threads T] [--quick]
//
// Every mode runs the same scene with the same options in one process, interleaved, N
// times; the table shows medians. Shared machines are noisy: compare the ratios.
#include "BenchSupport.h"
#include "base/Executor.h"
#include "Radiosity.h"
#include "scene/SceneLibrary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace
{

using srbench::build;
using srbench::median;

struct Run
{
  sr::RadiosityResult result;
  std::vector<double> visibility, total; // seconds, one per repeat
};



void compareModes(const char* name, const sr::Scene& scene, int repeats, const sr::Executor& ex)
{
  const sr::VisibilityMode modes[] = { sr::VisibilityMode::None, sr::VisibilityMode::AllObjects,
    sr::VisibilityMode::Hierarchy, sr::VisibilityMode::Shaft };
  Run runs[4];
  for (int r = 0; r < repeats; ++r)
  {
    for (int m = 0; m < 4; ++m)
    {
      // The naive reference is slow and only there to check the others: one run.
      if (modes[m] == sr::VisibilityMode::AllObjects && r > 0)
      {
        continue;
      }
      sr::RadiosityOptions options;
      options.visibility = modes[m];
      // Rays in every mode (the Exact estimator casts none where it can cut blockers out).
      options.estimator = sr::VisibilityEstimator::Sampled;
      options.solver = sr::SolverKind::ProgressiveRefinement;
      runs[m].result = sr::solveRadiosity(scene, options, ex);
      if (!runs[m].result.ok)
      {
        std::fprintf(stderr, "%s: %s\n", name, runs[m].result.error.c_str());
        std::exit(1);
      }
      runs[m].visibility.push_back(runs[m].result.visibility.seconds);
      runs[m].total.push_back(runs[m].result.solveSeconds);
    }
  }
  std::printf("\n### %s: %zu patches, %zu triangles, %d run(s) per mode (AllObjects: 1)\n\n", name,
    scene.patches().size(), scene.triangles().size(), repeats);
  std::printf("| mode | rays cast | shafts built | shafts empty | mean candidates | visibility s | total s | same radiosity as AllObjects |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (int m = 0; m < 4; ++m)
  {
    const sr::RadiosityResult& res = runs[m].result;
    const bool same = res.radiosity == runs[1].result.radiosity;
    std::printf("| %s | %lld | %lld | %lld | %.1f | %.3f | %.3f | %s |\n", sr::toString(modes[m]),
      (long long)res.visibility.raysCast, (long long)res.visibility.shaftsBuilt,
      (long long)res.visibility.shaftsEmpty, res.visibility.meanCandidates(),
      median(runs[m].visibility), median(runs[m].total),
      modes[m] == sr::VisibilityMode::None ? "(no occlusion)" : (same ? "yes, bit for bit" : "NO"));
  }
  std::printf("\nHierarchy / Shaft: visibility %.2fx, total %.2fx\n",
    median(runs[2].visibility) / median(runs[3].visibility), median(runs[2].total) / median(runs[3].total));
}

// Error against run time: the tolerance swept, each answer compared with a run converged
// to 1e-9 (same mesh and samples, so this is the solver's error, not the discretization's).
void errorAgainstTime(const sr::Scene& scene, const sr::Executor& ex)
{
  sr::RadiosityOptions options;
  options.solver = sr::SolverKind::ProgressiveRefinement; // the tolerance sweep is about shots
  options.tolerance = 1e-9;
  const sr::RadiosityResult reference = sr::solveRadiosity(scene, options, ex);
  double referencePower = 0;
  for (std::size_t p = 0; p < scene.patches().size(); ++p)
  {
    for (int c = 0; c < scene.channels(); ++c)
    {
      referencePower += scene.patches()[p].area * reference.radiosity[p * scene.channels() + c];
    }
  }
  std::printf("\n### Cornell box: error against run time (Shaft, progressive refinement)\n\n");
  std::printf("Reference: the same solve converged to a residual of %.1e (%d shots).\n\n", reference.residual, reference.iterations);
  std::printf("| tolerance | shots | seconds | residual | error bound | actual power error | max patch error |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (double tol : { 1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6 })
  {
    options.tolerance = tol;
    const sr::RadiosityResult r = sr::solveRadiosity(scene, options, ex);
    double power = 0, worst = 0;
    for (std::size_t p = 0; p < scene.patches().size(); ++p)
    {
      for (int c = 0; c < scene.channels(); ++c)
      {
        const std::size_t k = p * scene.channels() + c;
        power += scene.patches()[p].area * r.radiosity[k];
        if (reference.radiosity[k] > 0)
        {
          worst = std::max(worst, std::fabs(r.radiosity[k] - reference.radiosity[k]) / reference.radiosity[k]);
        }
      }
    }
    std::printf("| %.0e | %d | %.3f | %.2e | %.2e | %.2e | %.2e |\n", tol, r.iterations, r.solveSeconds,
      r.residual, r.errorBound, std::fabs(referencePower - power) / referencePower, worst);
  }
}

} // namespace

int main(int argc, char** argv)
{
  int repeats = 5, threads = 1;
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
    else
    {
      std::fprintf(stderr, "usage: %s [--repeats N] [--threads T] [--quick]\n", argv[0]);
      return 2;
    }
  }
  if (quick)
  {
    repeats = 1;
  }
  sr::Executor ex;
  ex.threads = threads;
  std::printf("ShaftRadiosityBench: %d thread(s), default options (4 emitter samples, 3 receiver "
              "samples per triangle, tolerance 1e-4)\n", threads);
  const sr::Scene cornell = build(sr::cornellBox(quick ? 4 : 8));
  compareModes(quick ? "Cornell box (subdivisions 4)" : "Cornell box (subdivisions 8)", cornell, repeats, ex);
  const sr::Scene room = build(sr::clutteredRoom(quick ? 50 : 200, 3, 1));
  compareModes(quick ? "Cluttered room (50 boxes, walls 3x3)" : "Cluttered room (200 boxes, walls 3x3)", room, repeats, ex);
  errorAgainstTime(cornell, ex);
  return 0;
}
