#include "Radiosity.h"

#include "Executor.h"
#include "Sampling.h"
#include "Solver.h"
#include "Transport.h"

#include <algorithm>
#include <chrono>

namespace sr
{

void VisibilityStats::add(const VisibilityStats& o)
{
  raysCast += o.raysCast;
  pairs += o.pairs;
  backFacingPairs += o.backFacingPairs;
  shaftsBuilt += o.shaftsBuilt;
  shaftsEmpty += o.shaftsEmpty;
  candidates += o.candidates;
  seconds += o.seconds;
}

const char* toString(VisibilityMode mode)
{
  switch (mode)
  {
    case VisibilityMode::None: return "None";
    case VisibilityMode::AllObjects: return "AllObjects";
    case VisibilityMode::Hierarchy: return "Hierarchy";
    case VisibilityMode::Shaft: return "Shaft";
  }
  return "?";
}

namespace
{

std::string checkOptions(const RadiosityOptions& o)
{
  if (o.emitterSamples < 1 || o.emitterSamples > 1024)
  {
    return "EmitterSamples must lie in [1, 1024]";
  }
  if (!isSupportedReceiverSampleCount(o.receiverSamples))
  {
    return "ReceiverSamples must be 1, 3, 6 or 7 (quadrature points per triangle)";
  }
  if (!(o.tolerance > 0 && o.tolerance < 1))
  {
    return "ConvergenceTolerance must lie in (0, 1)";
  }
  if (o.maxIterations < 0)
  {
    return "MaxIterations must not be negative";
  }
  return {};
}

bool emitsAnything(const Scene& scene)
{
  for (const Patch& p : scene.patches())
  {
    for (int c = 0; c < scene.channels(); ++c)
    {
      if (p.emission[c] > 0)
      {
        return true;
      }
    }
  }
  return false;
}

} // namespace

RadiosityResult solveRadiosity(const Scene& scene, const RadiosityOptions& options,
  const Executor& executor, const ProgressCallback& progress)
{
  const auto start = std::chrono::steady_clock::now();
  RadiosityResult result;
  result.channels = scene.channels();
  result.error = checkOptions(options);
  if (result.error.empty() && scene.patches().empty())
  {
    result.error = "the scene has no polygon of non-zero area";
  }
  if (result.error.empty() && !emitsAnything(scene))
  {
    result.error = "nothing emits: every Emission value is zero";
  }
  if (!result.error.empty())
  {
    return result;
  }
  const Transport transport(scene, options);
  if (options.solver == SolverKind::Gathering)
  {
    solveGathering(scene, transport, options, executor, progress, result);
  }
  else
  {
    solveProgressive(scene, transport, options, executor, progress, result);
  }
  result.solveSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  double maxReflectance = 0;
  for (const Patch& p : scene.patches())
  {
    for (int c = 0; c < scene.channels(); ++c)
    {
      maxReflectance = std::max(maxReflectance, p.reflectance[c]);
    }
  }
  result.errorBound = result.residual / (1 - maxReflectance);
  result.ok = result.error.empty() && !result.aborted;
  if (!result.ok)
  {
    result.radiosity.clear();
    result.irradiance.clear();
  }
  return result;
}

} // namespace sr
