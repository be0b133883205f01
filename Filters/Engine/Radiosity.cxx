#include "Radiosity.h"

#include "base/Executor.h"
#include "kernels/Sampling.h"
#include "OptionLimits.h"
#include "solve/GatheringSolver.h"
#include "solve/HierarchicalSolver.h"
#include "solve/ProgressiveSolver.h"
#include "solve/StoredMatrixBuild.h"
#include "transport/Transport.h"
#include "visibility/EmbreeVisibility.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>
#include <sstream>
#include <thread>

#include <sys/resource.h>
#include <unistd.h>

namespace sr
{

void VisibilityStats::add(const VisibilityStats& o)
{
  for (std::int64_t VisibilityStats::*c : Counters)
  {
    this->*c += o.*c;
  }
  for (double VisibilityStats::*c : Sums)
  {
    this->*c += o.*c;
  }
}

const char* toString(VisibilityMode mode)
{
  switch (mode)
  {
    case VisibilityMode::None: return "None";
    case VisibilityMode::AllObjects: return "AllObjects";
    case VisibilityMode::Hierarchy: return "Hierarchy";
    case VisibilityMode::Shaft: return "Shaft";
    case VisibilityMode::Embree: return "Embree";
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
    case SolverKind::Hierarchical: return "Hierarchical";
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
  if (o.visibility == VisibilityMode::Embree && !EmbreeVisibility::available())
  {
    return "VisibilityMode Embree: this build has no Embree (install Debian's "
           "libembree-dev and rebuild)";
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

double mebibytes(std::size_t bytes)
{
  return double(bytes) / 1048576.0;
}

// Automatic: the stored symmetric matrix (each pair once, conjugate gradients, exact
// error propagation) wherever it fits the budget; progressive refinement beyond. How
// many of its pairs are not zero is known only once they are integrated, so the
// gathering solver is tried first and falls back when its matrix passes the budget
// (fallBackToProgressive). The few bytes per row it needs even without entries are
// checked here.
SolverKind chooseSolver(const Scene& scene, const RadiosityOptions& options)
{
  const bool fits = storedMatrixBytes(0, scene.patches().size()) <= options.formFactorCacheBytes;
  if (options.solver == SolverKind::ProgressiveRefinement || !fits)
  {
    return SolverKind::ProgressiveRefinement;
  }
  return SolverKind::Gathering;
}

// Unordered pairs of patches that face each other (Transport::backFacing), obstructions
// left out: what a matrix of the pairs that transfer light holds at most.
std::size_t facingPairs(const Scene& scene, const Executor& executor)
{
  const std::vector<Patch>& patches = scene.patches();
  const std::size_t n = patches.size();
  std::vector<std::size_t> perRow(n, 0);
  executor.parallelFor(n, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      for (std::size_t j = i + 1; j < n && !patches[i].obstruction; ++j)
      {
        perRow[i] += !patches[j].obstruction &&
          !Transport::backFacing(scene, static_cast<int>(i), static_cast<int>(j));
      }
    }
  });
  std::size_t total = 0;
  for (const std::size_t k : perRow)
  {
    total += k;
  }
  return total;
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

// Why the solve cannot start, before any work: options out of their limits, no patch,
// no light. Empty when it can.
std::string refusal(const Scene& scene, const RadiosityOptions& options)
{
  std::string error = checkOptions(options);
  if (error.empty() && scene.patches().empty())
  {
    error = "the scene has no polygon of non-zero area";
  }
  if (error.empty() && !(options.skyRadiosity >= 0 && options.skyRadiosity < 1e300))
  {
    error = "the sky's radiosity must be finite and >= 0";
  }
  if (error.empty() && !emitsAnything(scene) && !(options.skyRadiosity > 0))
  {
    error = "nothing emits: every Emission value is zero";
  }
  return error;
}

// The memory budget: refuse a scene whose per-patch state alone does not fit; the
// stored matrix and the row cache get what is left (Automatic falls back to
// progressive refinement when the matrix does not fit; the row cache just shrinks).
bool fitMemoryBudget(const Scene& scene, const Executor& executor, RadiosityOptions& options,
  RadiosityResult& result)
{
  const std::size_t budget =
    options.memoryBudgetBytes > 0 ? options.memoryBudgetBytes : defaultMemoryBudgetBytes();
  const std::size_t base = solveBaseBytes(scene, executor.threads);
  if (base > budget)
  {
    result.error = "the scene's " + std::to_string(scene.patches().size()) +
      " patches need about " + std::to_string(mebibytes(base)) +
      " MiB even without a stored matrix or row cache, more than the memory budget of " +
      std::to_string(mebibytes(budget)) +
      " MiB (MemoryBudget): raise it or use fewer patches";
    return false;
  }
  options.formFactorCacheBytes = std::min(options.formFactorCacheBytes, budget - base);
  return true;
}

// The solver that runs, with a warning when it is not the one asked for.
void pickSolver(const Scene& scene, const RadiosityOptions& options, RadiosityResult& result)
{
  // Hierarchical only when asked for: Automatic's choice stays the pairwise solvers'.
  result.solverUsed = options.solver == SolverKind::Hierarchical ? SolverKind::Hierarchical
                                                                 : chooseSolver(scene, options);
  if (options.solver == SolverKind::Gathering && result.solverUsed != SolverKind::Gathering)
  {
    result.warnings.push_back("the gathering solver's matrix would need " +
      std::to_string(mebibytes(storedMatrixBytes(0, scene.patches().size()))) +
      " MiB for its rows alone, more than the " +
      std::to_string(mebibytes(options.formFactorCacheBytes)) +
      " MiB the memory budget leaves for it; solved by progressive refinement instead");
  }
}

// Progressive refinement's export matrix: its entries (at most both orders of every
// pair facing the other) gathered column by column and turned into rows, the two side
// by side at the end; bytes for values and indices, no errors.
std::size_t progressiveExportBytes(std::size_t facing, std::size_t n)
{
  const std::size_t entries = 2 * facing;
  return 2 * ((n + 1) * sizeof(std::size_t) + entries * (sizeof(std::uint32_t) + sizeof(float)));
}

// The export's matrix: the gathering solver's own (no extra memory), or what progressive
// refinement's entries may take, out of its row-cache share (the cache gets the rest);
// refused before the solve, not after it.
bool reserveExportMatrix(const Scene& scene, const Executor& executor, RadiosityOptions& options,
  RadiosityResult& result)
{
  // The hierarchical solver keeps no matrix and refuses the export itself.
  if (!options.keepFormFactors || result.solverUsed == SolverKind::Gathering ||
    result.solverUsed == SolverKind::Hierarchical)
  {
    return true;
  }
  const std::size_t n = scene.patches().size();
  const std::size_t exportBytes = progressiveExportBytes(facingPairs(scene, executor), n);
  if (exportBytes > options.formFactorCacheBytes)
  {
    result.error = "the form-factor export needs the whole matrix, up to " +
      std::to_string(mebibytes(exportBytes)) + " MiB for the pairs that face each other, "
      "more than the " + std::to_string(mebibytes(options.formFactorCacheBytes)) +
      " MiB the memory budget leaves for it (MemoryBudget): raise it or use fewer patches";
    return false;
  }
  options.formFactorCacheBytes -= exportBytes;
  return true;
}

// The gathering solver's matrix passed its share of the budget: progressive refinement
// instead, said where Gathering was asked for, refused where only gathering will do (a
// bright sky) or the export does not fit. False when refused.
bool fallBackToProgressive(const Scene& scene, const Executor& executor,
  RadiosityOptions& options, RadiosityResult& result)
{
  const std::string passed = "the gathering solver's matrix passed the " +
    std::to_string(mebibytes(options.formFactorCacheBytes)) +
    " MiB the memory budget leaves for it";
  if (options.skyRadiosity > 0)
  {
    result.error = passed + ", and a bright sky needs every row sum before the solve, which "
      "only the Gathering solver has (raise MemoryBudget or use fewer patches)";
    return false;
  }
  result.solverUsed = SolverKind::ProgressiveRefinement;
  if (options.solver == SolverKind::Gathering)
  {
    result.warnings.push_back(passed + "; solved by progressive refinement instead");
  }
  return reserveExportMatrix(scene, executor, options, result);
}

// The disk approximation converges to the disk kernel's value, not to the form factor:
// its quadrature error is estimated, its model error is not (the white furnaces of
// bench-accuracy came out 64% to 99% low against a reported 0.3% to 20%). No bound is
// better than a false one.
void unboundDiskErrors(RadiosityResult& result)
{
  const double unbounded = std::numeric_limits<double>::infinity();
  std::fill(result.radiosityError.begin(), result.radiosityError.end(), unbounded);
  result.errorEstimate = result.powerErrorEstimate = unbounded;
  result.warnings.push_back("the Disk kernel is an approximation whose own error is not "
                            "estimated: ErrorEstimate is infinite (use PointToPolygon, the "
                            "default, for a bounded answer)");
}

// A solve whose own estimate misses its target says so, naming the pairs that stopped
// at the depth limit (or the element budget) with their error above their tolerance:
// that is where a deeper MaxSubdivision pays. (The Disk kernel has its own warning.)
void warnShortOfTarget(const Scene& scene, const RadiosityOptions& options, RadiosityResult& result)
{
  if (options.kernel == FormFactorKernel::Disk || !(result.powerErrorEstimate > options.targetError))
  {
    return;
  }
  const VisibilityStats& v = result.visibility;
  const std::int64_t facing = v.pairs - v.backFacingPairs;
  char text[160], share[96];
  std::snprintf(text, sizeof text, "PowerErrorEstimate %.2g is above TargetError %.2g: ",
    result.powerErrorEstimate, options.targetError);
  std::snprintf(share, sizeof share, "; they hold %.3g%% of the pairs' summed form-factor error",
    100 * v.shortOfTargetShare());
  const std::string depth = std::to_string(Transport::depthLimit(scene, transportOptions(options)));
  if (v.pairsShortOnCells > 0)
  {
    // Two causes, two cures: the depth limit, and the Sampled estimator's emitter cells.
    result.warnings.push_back(text + std::to_string(v.pairsShortOfTarget()) + " of " +
      std::to_string(facing) + " facing pairs stopped above their error target: " +
      std::to_string(v.pairsAtDepthLimit) + " at the depth limit (MaxSubdivision " + depth +
      "; a larger one refines them further) and " + std::to_string(v.pairsShortOnCells) +
      " held there by their emitter cells' error (a larger EmitterSamples lowers it)" + share +
      " (field data PairsShortOfTarget, PairsShortOnCells, ShortOfTargetErrorShare)");
    return;
  }
  result.warnings.push_back(text + std::to_string(v.pairsShortOfTarget()) + " of " +
    std::to_string(facing) + " facing pairs stopped at the depth limit (MaxSubdivision " + depth +
    ") above their error target" + share + " (field data PairsShortOfTarget, "
    "ShortOfTargetErrorShare); a larger MaxSubdivision refines them further");
}

} // namespace

std::size_t defaultMemoryBudgetBytes()
{
  double bytes = 0;
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long pageSize = sysconf(_SC_PAGE_SIZE);
  if (pages > 0 && pageSize > 0)
  {
    bytes = double(pages) * double(pageSize);
  }
  for (const int resource : { RLIMIT_AS, RLIMIT_DATA })
  {
    rlimit limit{};
    if (getrlimit(resource, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY &&
      (bytes == 0 || double(limit.rlim_cur) < bytes))
    {
      bytes = double(limit.rlim_cur);
    }
  }
  if (!(bytes > 0))
  {
    return std::size_t(256) << 20;
  }
  return static_cast<std::size_t>(std::min(bytes / 4, double(std::numeric_limits<std::size_t>::max() / 2)));
}

std::size_t solveBaseBytes(const Scene& scene, int threads)
{
  if (threads <= 0)
  {
    threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  }
  const std::size_t n = scene.patches().size();
  const std::size_t ch = static_cast<std::size_t>(scene.channels());
  // Per patch: about 16 doubles per channel of solver state (radiosity, unshot power,
  // errors, row sums, ...) and the transport's per-patch data; per thread a scratch row
  // of a few values per patch; 1 MiB for everything of fixed size.
  return n * (16 * 8 * ch + 256) + std::size_t(threads) * n * 32 + (std::size_t(1) << 20);
}

RadiosityResult solveRadiosity(const Scene& scene, const RadiosityOptions& requested,
  const Executor& executor, const ProgressCallback& progress)
{
  const auto start = std::chrono::steady_clock::now();
  RadiosityResult result;
  result.channels = scene.channels();
  result.error = refusal(scene, requested);
  RadiosityOptions options = requested;
  if (!result.error.empty() || !fitMemoryBudget(scene, executor, options, result))
  {
    return result;
  }
  const Transport transport(scene, transportOptions(options));
  if (!transport.error().empty())
  {
    result.error = transport.error();
    return result;
  }
  pickSolver(scene, options, result);
  if (options.matrixFromFile && result.solverUsed != SolverKind::Gathering)
  {
    result.error = std::string("view factors read from a file are solved by the Gathering "
      "solver only; this solve would use ") + toString(result.solverUsed) +
      " (set Solver to Gathering, or raise MemoryBudget for its matrix)";
    return result;
  }
  if (options.skyRadiosity > 0 && result.solverUsed != SolverKind::Gathering)
  {
    result.error = std::string("a bright sky needs every row sum before the solve, which only "
      "the Gathering solver has; this solve would use ") + toString(result.solverUsed) +
      " (set Solver to Gathering, or raise MemoryBudget for its matrix)";
    return result;
  }
  if (!reserveExportMatrix(scene, executor, options, result))
  {
    return result;
  }
  if (result.solverUsed == SolverKind::Hierarchical)
  {
    solveHierarchical(scene, transport, options, executor, progress, result);
  }
  else if (result.solverUsed == SolverKind::Gathering &&
    !solveGathering(scene, transport, options, executor, progress, result))
  {
    if (!fallBackToProgressive(scene, executor, options, result))
    {
      return result;
    }
    solveProgressive(scene, transport, options, executor, progress, result);
  }
  else if (result.solverUsed == SolverKind::ProgressiveRefinement)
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
  if (options.matrixFromFile)
  {
    result.warnings.push_back("the view factors were read from a file, which keeps no error "
      "estimate: ErrorEstimate counts their float rounding and the solver's residual only");
  }
  warnShortOfTarget(scene, options, result);
  if (options.closureCorrection && !result.closureCorrected)
  {
    result.warnings.push_back(std::string("ClosureCorrection was not applied: it scales the "
      "gathering solver's stored matrix, and this solve used ") + toString(result.solverUsed) +
      " (a form-factor export says encl 0)");
  }
  if (options.kernel == FormFactorKernel::Disk)
  {
    unboundDiskErrors(result);
  }
  else if (options.estimator == VisibilityEstimator::Sampled && result.visibility.raysCast > 0)
  {
    // Measured: on a 40-box room at 4 emitter samples the estimate was 0.85 of the true
    // power error (docs/benchmarks/accuracy-modes.md).
    result.warnings.push_back("the Sampled estimator's error estimate counts the receiver "
      "quadrature's error, not that of its " + std::to_string(options.emitterSamples) +
      " emitter cells' shadow rays, so ErrorEstimate may fall short of the true error "
      "(more EmitterSamples make both smaller; the Exact estimator, the default, bounds it)");
  }
  return result;
}

std::uint64_t keptMatrixFingerprint(const Scene& scene, const RadiosityOptions& options)
{
  return matrixFingerprint(scene, options);
}

} // namespace sr
