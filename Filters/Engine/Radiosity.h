// Radiosity: the engine's front door. Takes a Scene, solves for the radiosity of every
// patch with shaft-culled ray-cast visibility, and says what it cost and how far from
// converged it stopped.
#pragma once

#include "Scene.h"

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace sr
{

class Executor;

enum class VisibilityMode
{
  None = 0,       ///< no occlusion (every pair fully visible)
  AllObjects = 1, ///< every triangle tested per ray (the naive reference)
  Hierarchy = 2,  ///< traversal from the hierarchy's root per ray (the paper's baseline)
  Shaft = 3,      ///< shaft culling with candidate lists and shadow cache (default)
};

enum class SolverKind
{
  ProgressiveRefinement = 0, ///< shoot the patch with the most unshot power first
  Gathering = 1,             ///< Gauss-Seidel on a stored form-factor matrix
};

enum class FormFactorKernel
{
  PointToPolygon = 0, ///< exact differential-area-to-polygon factor x visible fraction
  Disk = 1,           ///< Wallace et al. 1989 disk approximation per emitter sample
};

struct RadiosityOptions
{
  VisibilityMode visibility = VisibilityMode::Shaft;
  SolverKind solver = SolverKind::ProgressiveRefinement;
  FormFactorKernel kernel = FormFactorKernel::PointToPolygon;
  int emitterSamples = 4;  ///< shadow-ray targets per emitter patch
  int receiverSamples = 3; ///< quadrature points per receiver triangle (1, 3, 6 or 7)
  double tolerance = 1e-4; ///< stop when unshot power / total power falls below this
  int maxIterations = 0;   ///< shots (progressive) or sweeps (gathering); 0 = automatic
  /// Form-factor rows kept for reuse when a patch shoots again, in bytes.
  std::size_t formFactorCacheBytes = std::size_t(1) << 30;
};

struct ConvergenceStep
{
  int step = 0;
  double seconds = 0;  ///< since the solve started
  double residual = 0; ///< unshot power / total power
  std::int64_t raysCast = 0;
};

struct VisibilityStats
{
  std::int64_t raysCast = 0;          ///< shadow rays actually traced
  std::int64_t pairs = 0;             ///< emitter-receiver pairs considered
  std::int64_t backFacingPairs = 0;   ///< skipped: one faces away from the other
  std::int64_t shaftsBuilt = 0;       ///< emitter-to-receiver-patch shafts formed
  std::int64_t shaftsEmpty = 0;       ///< of those, no candidates: visible without rays
  std::int64_t candidates = 0;        ///< summed over shafts built
  double seconds = 0;                 ///< wall time in visibility (shafts + rays)
  double meanCandidates() const
  {
    return shaftsBuilt > 0 ? double(candidates) / double(shaftsBuilt) : 0;
  }
  void add(const VisibilityStats& o);
};

struct RadiosityResult
{
  bool ok = false;
  bool aborted = false;
  std::string error;
  int channels = 1;
  /// Per patch, `channels` values each: area-average radiosity and irradiance.
  std::vector<double> radiosity;
  std::vector<double> irradiance;
  int iterations = 0;
  double residual = 0;
  /// Bound on the power still missing from the answer, relative to the emitted power:
  /// the unshot residual, scattered at most by 1 / (1 - max reflectance).
  double errorBound = 0;
  double solveSeconds = 0;
  VisibilityStats visibility;
  std::vector<ConvergenceStep> history;
};

/// Called now and then with progress in [0, 1]; returning false aborts the solve.
using ProgressCallback = std::function<bool(double)>;

RadiosityResult solveRadiosity(const Scene& scene, const RadiosityOptions& options,
  const Executor& executor, const ProgressCallback& progress = {});

const char* toString(VisibilityMode mode);

} // namespace sr
