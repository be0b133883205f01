// Gathering against the hierarchical solver at default options, 2 threads, on rooms of
// growing size: time, links, pair integrals, the power difference between the two and
// both PowerErrorEstimates. Usage:
//   ShaftRadiosityHierarchicalBench [--quick] [--no-gathering-above N] [scene ...]
// scenes: room:<boxes>:<subdivisions> (clutteredRoom) or scaling:<boxes> (scalingRoom).
#include "base/Executor.h"
#include "Radiosity.h"
#include "scene/Scene.h"
#include "scene/SceneLibrary.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{

double power(const sr::Scene& scene, const std::vector<double>& b)
{
  double p = 0;
  const int ch = scene.channels();
  for (std::size_t k = 0; k < b.size(); ++k)
  {
    p += scene.patches()[k / ch].area * b[k];
  }
  return p;
}

sr::SceneInput sceneOf(const std::string& spec)
{
  int a = 0, b = 8;
  if (std::sscanf(spec.c_str(), "room:%d:%d", &a, &b) >= 1)
  {
    return sr::clutteredRoom(a, b);
  }
  std::sscanf(spec.c_str(), "scaling:%d", &a);
  return sr::scalingRoom(a);
}

} // namespace

int main(int argc, char** argv)
{
  std::vector<std::string> scenes;
  std::size_t gatheringLimit = 3000;
  for (int k = 1; k < argc; ++k)
  {
    const std::string arg = argv[k];
    if (arg == "--quick")
    {
      scenes = { "room:10:4" };
    }
    else if (arg == "--no-gathering-above" && k + 1 < argc)
    {
      gatheringLimit = std::strtoul(argv[++k], nullptr, 10);
    }
    else
    {
      scenes.push_back(arg);
    }
  }
  if (scenes.empty())
  {
    scenes = { "room:25:8", "room:100:8", "room:200:8", "scaling:200", "scaling:1000" };
  }
  std::printf("| scene | patches | gathering s | hierarchical s | links (leaf/cluster) | pair integrals (of n(n-1)/2) | power difference | PowerErrorEstimate gathering | PowerErrorEstimate hierarchical | passes | target met |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string& spec : scenes)
  {
    sr::Scene scene;
    std::string error;
    if (!scene.build(sceneOf(spec), error))
    {
      std::fprintf(stderr, "%s: %s\n", spec.c_str(), error.c_str());
      return 1;
    }
    const std::size_t n = scene.patches().size();
    sr::Executor executor;
    executor.threads = 2;
    sr::RadiosityOptions options;
    options.solver = sr::SolverKind::Hierarchical;
    const sr::RadiosityResult h = sr::solveRadiosity(scene, options, executor);
    if (!h.ok)
    {
      std::fprintf(stderr, "%s: %s\n", spec.c_str(), h.error.c_str());
      return 1;
    }
    sr::RadiosityResult g;
    const bool gather = n <= gatheringLimit;
    if (gather)
    {
      options.solver = sr::SolverKind::Gathering;
      g = sr::solveRadiosity(scene, options, executor);
    }
    const sr::HierarchyStats& s = h.hierarchy;
    char gs[32] = "-", diff[32] = "-", gerr[32] = "-";
    if (gather && g.ok)
    {
      std::snprintf(gs, sizeof gs, "%.2f", g.solveSeconds);
      const double pg = power(scene, g.radiosity), ph = power(scene, h.radiosity);
      std::snprintf(diff, sizeof diff, "%.2e", std::abs(ph - pg) / pg);
      std::snprintf(gerr, sizeof gerr, "%.2e", g.powerErrorEstimate);
    }
    std::printf("| %s | %zu | %s | %.2f | %lld (%lld/%lld) | %lld (%.0f) | %s | %s | %.2e | %d | %s |\n",
      spec.c_str(), n, gs, h.solveSeconds, (long long)s.links, (long long)s.leafLinks,
      (long long)s.clusterLinks, (long long)s.leafPairIntegrations, double(n) * (n - 1) / 2, diff,
      gerr, h.powerErrorEstimate, s.passes, s.targetMet ? "yes" : (s.stoppedByBudget ? "budget" : "no"));
    std::fflush(stdout);
  }
  return 0;
}
