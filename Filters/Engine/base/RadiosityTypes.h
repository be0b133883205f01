// RadiosityTypes: what a solve is asked (options) and what it answers (result, stats).
// The lower floors (Transport, Solver) include this; Radiosity.h, the front door, sits on
// top of them.
#pragma once

#include "base/SparseMatrix.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace sr
{

enum class VisibilityMode
{
  None = 0,       ///< no occlusion (every pair fully visible)
  AllObjects = 1, ///< every triangle tested per ray (the naive reference)
  Hierarchy = 2,  ///< traversal from the hierarchy's root per ray (the paper's baseline)
  Shaft = 3,      ///< shaft culling with candidate lists and shadow cache (default)
  /// Shadow rays answered by Intel Embree 3 (float32, packets of 16; see
  /// EmbreeVisibility.h). Exact pairs get their blockers from the shaft, as in Hierarchy
  /// mode. Only where the build found Embree.
  Embree = 4,
};

enum class SolverKind
{
  ProgressiveRefinement = 0, ///< shoot the patch with the most unshot power first
  Gathering = 1,             ///< conjugate gradients on the stored symmetric matrix A_i F_ij
  Automatic = 2,             ///< Gathering where the matrix fits the budget, else progressive
  Hierarchical = 3,          ///< links between clusters of patches (HierarchicalSolver.h)
};

/// What the filter's input arrays mean (the engine solves radiometry either way).
enum class RadiosityMode
{
  Automatic = 0,   ///< Thermal where the input has Temperature and Emissivity, no Emission
  Radiometric = 1, ///< Emission and Reflectance, in any units
  Thermal = 2,     ///< Temperature (K) and Emissivity: W/m^2 and net heat flux out
  ViewFactors = 3, ///< no radiometry: unit emission, no reflection, for the view factors
};

/// How the visible part of the emitter is found from one receiver point.
enum class VisibilityEstimator
{
  /// Blockers of the shaft's candidate list are cut out of the emitter exactly, and the
  /// contour integral runs over what is left. No rays, no bias.
  Exact = 0,
  /// Shadow rays to the centres of `emitterSamples` emitter cells, each visible cell
  /// weighted by its own exact factor: consistent (it converges to the true factor as
  /// the cells shrink), and what the visibility modes compare ray for ray.
  Sampled = 1,
};

enum class FormFactorKernel
{
  PointToPolygon = 0, ///< exact differential-area-to-polygon factor of the visible part
  Disk = 1,           ///< Wallace et al. 1989 disk approximation per emitter sample
};

struct KeptMatrix;

struct RadiosityOptions
{
  VisibilityMode visibility = VisibilityMode::Shaft;
  SolverKind solver = SolverKind::Automatic;
  FormFactorKernel kernel = FormFactorKernel::PointToPolygon;
  VisibilityEstimator estimator = VisibilityEstimator::Exact;
  int emitterSamples = 4;  ///< Sampled: at least this many emitter cells (one ray each)
  int receiverSamples = 3; ///< quadrature points per receiver triangle (1, 3, 6 or 7)
  /// Relative radiosity error aimed at: each pair's receiver integral is subdivided until
  /// its estimated error is below this times (1 - max reflectance) of its value.
  double targetError = 1e-3;
  /// Depth limit of that subdivision (4^depth triangles). 0 = automatic
  /// (Transport::automaticDepth): 4 where the reflectance passes 0.95, else 2 where
  /// targetError (1 - max reflectance) is at least 1.75e-4 and 1 where it is at least
  /// 2e-2 (Exact estimator, point kernel), else 3; one level more for every fourfold
  /// tighter target below the one each of those was measured at.
  int maxSubdivision = 0;
  /// Shaft mode: candidate lists at least this long get a hierarchy of their own before
  /// rays are cast through them (CandidateHierarchy.h). The break-even measured by
  /// ShaftRadiosityScalingBench; engine only (benchmarks set it to compare).
  int candidateTreeMin = 16;
  /// Shaft mode, rays only (the Sampled estimator, the Disk kernel): blockers of the
  /// latest pairs that a pair's rays try before its own shaft is walked (ShadowCache.h);
  /// 0 turns it off. Engine only (benchmarks set it to compare).
  int shadowCacheSize = 128;
  /// Closed scenes only: scale the stored matrix (symmetrically, so reciprocity stays)
  /// until every row sums to 1. Off by default; ignored by progressive refinement.
  bool closureCorrection = false;
  /// Radiosity of what a patch sees past every other patch (an open scene's sky), the
  /// same in every channel: patch i receives (1 - its row sum) of it. 0 = a dark sky.
  /// The gathering solver only, which knows every row sum before it solves.
  double skyRadiosity = 0;
  double tolerance = 1e-4; ///< stop when unshot (or residual) power / emitted power < this
  int maxIterations = 0;   ///< shots (progressive) or sweeps (gathering); 0 = automatic
  /// Form-factor rows kept for reuse when a patch shoots again, in bytes; also what the
  /// gathering solver's stored matrix and the hierarchical solver's links may take. At
  /// most what memoryBudgetBytes leaves beside the per-patch state (the front door takes
  /// the smaller): by default that, with no cap of its own.
  std::size_t formFactorCacheBytes = std::numeric_limits<std::size_t>::max();
  /// All the solve may allocate, in bytes; 0 = defaultMemoryBudgetBytes() (a quarter of
  /// physical memory). The stored matrix and the row cache get what the per-patch state
  /// (solveBaseBytes) leaves; a scene whose per-patch state alone exceeds it is refused.
  std::size_t memoryBudgetBytes = 0;
  /// Keep the matrix A_i F_ij the solve used in RadiosityResult::areaFormFactors (for
  /// exporting it, FormFactorExport.h). Gathering hands over its stored matrix;
  /// progressive refinement fills the rows it did not shoot with the same
  /// Transport::formFactorsTo its shots use; what those entries may take (every pair
  /// that faces the other) comes out of the row cache's share of the memory budget,
  /// and a solve where it does not fit is refused.
  bool keepFormFactors = false;
  /// Several processes solving one scene together (MPI ranks under ParaView): each
  /// computes the stored matrix's rows of its share (every `ranks`-th block of rows),
  /// and `sum` adds a buffer up over all of them in place, so that every process then
  /// holds the whole matrix, as a single process would have computed it. `sum` is
  /// called the same number of times on every process, whatever happens (an abort is
  /// carried through it), so that none waits for another forever. Gathering only:
  /// progressive refinement does all its work on every process.
  struct Distribution
  {
    int rank = 0;
    int ranks = 1;
    std::function<void(double* values, std::size_t count)> sum;
  } distribution;
  /// Keep the gathering solver's matrix in RadiosityResult::keptMatrix, for a later
  /// solve of the same geometry with other emission or reflectance (a thermal model's
  /// new temperatures) to start from instead of integrating every pair again.
  bool keepMatrix = false;
  /// A kept matrix the gathering solver starts from when its fingerprint is this
  /// solve's (the same geometry and transport options, matrixFingerprint); otherwise
  /// ignored. Its errors come with it, so the estimates stay those of its pairs.
  std::shared_ptr<const KeptMatrix> reuseMatrix;
  /// The reuseMatrix was read from a file (FormFactorImport): the solve must start from
  /// it or be refused, and says that the factors' own errors are unknown.
  bool matrixFromFile = false;
};

/// A gathering solve's matrix and its errors, and what it was computed for.
struct KeptMatrix
{
  /// A_i F(i -> j) after ClosureCorrection, each with its error: the entries that are
  /// not zero, by rows.
  SparseMatrix areaFactors;
  std::uint64_t fingerprint = 0; ///< matrixFingerprint of the solve that made it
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
  /// Of those, candidates that only touch the shaft's hull (neighbours on adjacent walls,
  /// proven unable to block, PairVisibility::dropTouchingBlockers): visible without rays too.
  std::int64_t shaftsOnlyTouched = 0;
  /// Of those, closed by one convex blocker, or by several in one plane together (a
  /// partition wall): the factor is 0 without rays or receiver points (FullyBlocked.h).
  std::int64_t shaftsFullyBlocked = 0;
  /// Shaft mode, rays only: pairs whose every ray a recent pair's blocker answered, so
  /// that no shaft was built for them (ShadowCache.h).
  std::int64_t pairsAnsweredByShadowCache = 0;
  /// List entries summed over shafts built (under Sampled, a closed leaf of triangles
  /// counts as one entry: buildRayCandidateList)
  std::int64_t candidates = 0;
  std::int64_t walkNodes = 0;         ///< hierarchy nodes classified, summed over shafts built
  std::int64_t contourPairs = 0;      ///< unblocked pairs done by the contour integral
  std::int64_t pointEvaluations = 0;  ///< receiver points integrated (blocked pairs)
  /// Exact cut: quadrature elements one blocker closes (ElementBlockers.h), 0 without points.
  std::int64_t elementsDark = 0;
  /// Exact cut: quadrature elements no blocker can reach, integrated whole by the contour
  /// integral (no points, no refinement).
  std::int64_t elementsLit = 0;
  std::int64_t crowdedPairs = 0;      ///< Exact estimator: pairs cut by their shadows' union
  std::int64_t pairsSubdivided = 0;   ///< pairs refined past the first subdivision
  std::int64_t pairsAtDepthLimit = 0; ///< pairs whose error stopped only at maxSubdivision
  /// Sampled estimator: pairs whose emitter cells' own error (no depth lowers it) keeps
  /// them above their error target
  std::int64_t pairsShortOnCells = 0;
  /// Pairs settled before they were visited: in a block of two clusters whose shaft one
  /// blocker or one convex solid closes (HiddenClusterPairs.h), the factor 0 exactly.
  std::int64_t pairsInHiddenBlocks = 0;
  /// of shaftsFullyBlocked: closed by the polygon that closed the thread's previous one,
  /// tried before the walk (no shaft built)
  std::int64_t pairsClosedByRecentBlocker = 0;
  double seconds = 0;                 ///< thread time in visibility (shafts + rays)
  /// The pairs' summed form-factor error, A_receiver |dF| over every pair integrated, and
  /// the part of it the pairs short of their target hold: the share of the error that a
  /// deeper subdivision could still remove.
  double pairError = 0;
  double pairErrorShortOfTarget = 0;
  /// Pairs that stopped short of their error target: at the depth limit (or the element
  /// budget) with their error above it, or held above it by their emitter cells.
  std::int64_t pairsShortOfTarget() const { return pairsAtDepthLimit + pairsShortOnCells; }
  /// Their share of pairError (0 where no pair erred).
  double shortOfTargetShare() const { return pairError > 0 ? pairErrorShortOfTarget / pairError : 0; }
  double meanCandidates() const
  {
    return shaftsBuilt > 0 ? double(candidates) / double(shaftsBuilt) : 0;
  }
  void add(const VisibilityStats& o);
  /// Every counter above, once: add() and the sums across processes (solve/Distribution.h) go
  /// through this list, so a new counter is added in one place.
  static constexpr std::int64_t VisibilityStats::*Counters[] = { &VisibilityStats::raysCast,
    &VisibilityStats::pairs, &VisibilityStats::backFacingPairs, &VisibilityStats::shaftsBuilt,
    &VisibilityStats::shaftsEmpty, &VisibilityStats::shaftsOnlyTouched,
    &VisibilityStats::shaftsFullyBlocked, &VisibilityStats::pairsAnsweredByShadowCache,
    &VisibilityStats::candidates, &VisibilityStats::walkNodes, &VisibilityStats::contourPairs,
    &VisibilityStats::pointEvaluations, &VisibilityStats::elementsDark, &VisibilityStats::elementsLit,
    &VisibilityStats::crowdedPairs,
    &VisibilityStats::pairsSubdivided, &VisibilityStats::pairsAtDepthLimit,
    &VisibilityStats::pairsClosedByRecentBlocker, &VisibilityStats::pairsShortOnCells,
    &VisibilityStats::pairsInHiddenBlocks };
  /// The sums that are not counts, as Counters (summed by add() and across processes).
  static constexpr double VisibilityStats::*Sums[] = { &VisibilityStats::seconds,
    &VisibilityStats::pairError, &VisibilityStats::pairErrorShortOfTarget };
};

/// What the hierarchical solver built (empty under the other solvers).
struct HierarchyStats
{
  /// Final links by level: splits from the root's self-link (receiver + sender depth).
  std::vector<std::int64_t> linksByLevel;
  std::int64_t links = 0;        ///< final links
  std::int64_t leafLinks = 0;    ///< of those, between two input patches (pair integrals)
  std::int64_t clusterLinks = 0; ///< of those, with a cluster at one end at least
  std::int64_t refinements = 0;  ///< links split, over all passes
  std::int64_t leafPairIntegrations = 0; ///< unordered pairs integrated (pairFormFactor)
  /// links dropped: orientation bounds prove no light moves, or every pair of their
  /// members faces away
  std::int64_t facingAway = 0;
  /// Cluster links' shafts: no candidate (unoccluded), every sample ray blocked (not a
  /// proof: the link keeps its error), some rays through (partial).
  std::int64_t shaftsEmpty = 0;
  std::int64_t shaftsBlocked = 0;
  std::int64_t shaftsPartial = 0;
  /// of the blocked ones, proven closed by one blocker: no light and no error
  std::int64_t shaftsProvenBlocked = 0;
  /// of those, by a convex solid's faces together (ConvexSolids.h), where no one face did
  std::int64_t shaftsProvenBySolid = 0;
  std::int64_t shadowRays = 0;   ///< cast for cluster links' estimates
  /// links split on their open estimate alone (no shaft formed, no ray cast)
  std::int64_t geometrySplits = 0;
  /// cluster-link estimates this process made itself (all of them on a single process;
  /// RadiosityOptions::distribution shares them)
  std::int64_t estimatesHere = 0;
  int passes = 0;                ///< refine-and-solve rounds
  bool stoppedByBudget = false;  ///< the link budget stopped the refinement
  bool targetMet = false;        ///< PowerErrorEstimate within TargetError at the end
  std::size_t linkBytes = 0;     ///< memory of the links and the pair cache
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
  /// the solver's residual alone, scattered at most by 1 / (1 - max reflectance).
  double errorBound = 0;
  SolverKind solverUsed = SolverKind::ProgressiveRefinement;
  /// Per patch and channel: estimated absolute radiosity error, from the form factors'
  /// own error estimates and the solver's residual, carried through the transport.
  std::vector<double> radiosityError;
  /// Worst relative patch error, max over patches of radiosityError / radiosity (patches
  /// darker than 1e-12 of the brightest, with an error as small, left out: no light).
  double errorEstimate = 0;
  /// The same over the whole scene: sum A radiosityError / sum A radiosity.
  double powerErrorEstimate = 0;
  /// Per patch: sum of its form factors (rows known: all under Gathering, the shooters'
  /// under progressive refinement; -1 where unknown) and that sum's error estimate.
  std::vector<double> rowSum;
  std::vector<double> rowSumError;
  /// Worst excess of a row sum over 1 (0 when none exceeds 1).
  double closureError = 0;
  /// True when the form-factor errors could not be carried through the transport
  /// exactly (every progressive solve: its rows are not all known): the estimate is then
  /// the uniform bound max / (1 - max reflectance).
  bool errorEstimateIsUniformBound = false;
  /// The scene was proven closed (scene/Enclosure.h): every row's signed error is then
  /// known, and the gathering and hierarchical solvers' error estimates use it where it
  /// is the tighter bound.
  bool provenClosed = false;
  /// RadiosityOptions::closureCorrection was applied: only the gathering solver's stored
  /// matrix can be scaled, so a progressive solve leaves it false (and warns when asked).
  bool closureCorrected = false;
  /// RadiosityOptions::keepMatrix: the gathering solver's matrix, to start a later solve
  /// from (null for the other solvers).
  std::shared_ptr<const KeptMatrix> keptMatrix;
  /// The gathering solver started from RadiosityOptions::reuseMatrix: no pair was
  /// integrated.
  bool matrixReused = false;
  /// With RadiosityOptions::keepFormFactors: entry (i, j) = A_i F(i -> j), the entries
  /// that are not zero by rows (symmetric under Gathering, with the errors; progressive
  /// refinement keeps no errors); the matrix the solve used (after ClosureCorrection).
  /// Of no rows otherwise.
  SparseMatrix areaFormFactors;
  /// Gathering: bytes of the stored matrix the solve used (values, errors, column
  /// indices, row starts); 0 under the other solvers.
  std::size_t matrixBytes = 0;
  double solveSeconds = 0;
  VisibilityStats visibility;
  /// Gathering and Hierarchical: the pairs this process integrated itself
  /// (RadiosityOptions::distribution; all of them on a single process). `visibility` sums
  /// every process's.
  std::int64_t pairsHere = 0;
  HierarchyStats hierarchy;
  std::vector<ConvergenceStep> history;
  /// Things the caller should tell the user (a fallback taken, say).
  std::vector<std::string> warnings;
};

/// Called now and then with progress in [0, 1]; returning false aborts the solve.
using ProgressCallback = std::function<bool(double)>;

const char* toString(VisibilityMode mode);
const char* toString(SolverKind solver);

} // namespace sr
