#include "Radiosity.h"

#include "Executor.h"
#include "OptionLimits.h"
#include "Sampling.h"
#include "Solver.h"
#include "Transport.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <sstream>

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
  pointEvaluations += o.pointEvaluations;
  contourPairs += o.contourPairs;
  sampledPairs += o.sampledPairs;
  pairsSubdivided += o.pairsSubdivided;
  pairsAtDepthLimit += o.pairsAtDepthLimit;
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

const char* toString(SolverKind solver)
{
  switch (solver)
  {
    case SolverKind::ProgressiveRefinement: return "ProgressiveRefinement";
    case SolverKind::Gathering: return "Gathering";
    case SolverKind::Automatic: return "Automatic";
  }
  return "?";
}

namespace
{

std::string checkOptions(const RadiosityOptions& o)
{
  namespace L = limits;
  auto range = [](const char* name, double lo, double hi) {
    std::ostringstream m;
    m << name << " must lie in [" << lo << ", " << hi << "]";
    return m.str();
  };
  if (o.emitterSamples < L::EmitterSamplesMin || o.emitterSamples > L::EmitterSamplesMax)
  {
    return range("EmitterSamples", L::EmitterSamplesMin, L::EmitterSamplesMax);
  }
  if (!L::isAllowedReceiverSamples(o.receiverSamples))
  {
    return "ReceiverSamples must be 1, 3, 6 or 7 (quadrature points per triangle)";
  }
  if (!(o.tolerance >= L::ConvergenceToleranceMin && o.tolerance <= L::ConvergenceToleranceMax))
  {
    return range("ConvergenceTolerance", L::ConvergenceToleranceMin, L::ConvergenceToleranceMax);
  }
  if (!(o.targetError >= L::TargetErrorMin && o.targetError <= L::TargetErrorMax))
  {
    return range("TargetError", L::TargetErrorMin, L::TargetErrorMax);
  }
  if (o.maxSubdivision < L::MaxSubdivisionMin || o.maxSubdivision > L::MaxSubdivisionMax)
  {
    return range("maxSubdivision", L::MaxSubdivisionMin, L::MaxSubdivisionMax);
  }
  if (o.maxIterations < L::MaxIterationsMin)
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

// Automatic: the stored symmetric matrix (each pair once, conjugate gradients, exact
// error propagation) wherever it fits the budget; progressive refinement beyond.
SolverKind chooseSolver(const Scene& scene, const RadiosityOptions& options)
{
  const bool fits = storedMatrixBytes(scene.patches().size()) <= options.formFactorCacheBytes;
  if (options.solver == SolverKind::ProgressiveRefinement || !fits)
  {
    return SolverKind::ProgressiveRefinement;
  }
  return SolverKind::Gathering;
}

void summarizeErrors(const Scene& scene, RadiosityResult& result)
{
  const int ch = scene.channels();
  result.errorEstimate = 0;
  double error = 0, power = 0;
  // A patch no light reaches (a floor patch under a box standing on it) keeps a radiosity
  // of rounding noise, 1e-17 say, whose relative error means nothing: patches darker than
  // 1e-12 of the brightest, with an absolute error as small, stay out of the worst
  // relative error. Their absolute error still counts in RadiosityError and the power.
  double brightest = 0;
  for (const double B : result.radiosity)
  {
    brightest = std::max(brightest, B);
  }
  const double dark = 1e-12 * brightest;
  for (std::size_t k = 0; k < result.radiosity.size(); ++k)
  {
    const double B = result.radiosity[k], e = result.radiosityError[k];
    if (B <= dark && e <= dark)
    {
      // dark: see above
    }
    else if (B > 0)
    {
      result.errorEstimate = std::max(result.errorEstimate, e / B);
    }
    else if (e > 0)
    {
      result.errorEstimate = std::numeric_limits<double>::infinity(); // cannot be bounded
    }
    const double area = scene.patches()[k / ch].area;
    error += area * e;
    power += area * B;
  }
  result.powerErrorEstimate = power > 0 ? error / power : 0;
  result.closureError = 0;
  for (const double sum : result.rowSum)
  {
    result.closureError = std::max(result.closureError, sum - 1);
  }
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
  result.solverUsed = chooseSolver(scene, options);
  if (options.solver == SolverKind::Gathering && result.solverUsed != SolverKind::Gathering)
  {
    result.warnings.push_back("the gathering solver's matrix would need " +
      std::to_string(double(storedMatrixBytes(scene.patches().size())) / 1048576.0) +
      " MiB, more than the budget; solved by progressive refinement instead");
  }
  if (result.solverUsed == SolverKind::Gathering)
  {
    solveGathering(scene, transport, options, executor, progress, result);
  }
  else
  {
    solveProgressive(scene, transport, options, executor, progress, result);
  }
  result.solveSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.errorBound = result.residual / (1 - scene.maxReflectance());
  result.ok = result.error.empty() && !result.aborted;
  if (!result.ok)
  {
    result.radiosity.clear();
    result.irradiance.clear();
    result.radiosityError.clear();
    return result;
  }
  summarizeErrors(scene, result);
  return result;
}

} // namespace sr
