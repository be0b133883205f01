#include "solve/GatheringSolver.h"

#include "base/Executor.h"
#include "scene/Enclosure.h"
#include "solve/ConjugateGradients.h"
#include "solve/SolveState.h"
#include "solve/StoredMatrixBuild.h"
#include "transport/Transport.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace sr
{
namespace
{

// y = G x for the full stored matrix (the gathered power A_i H_i when x is B).
std::vector<double> gather(const StoredMatrix& m, const std::vector<double>& x)
{
  const std::size_t n = m.n;
  std::vector<double> y(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
  {
    for (std::size_t k = m.rowBegin(i); k < m.rowEnd(i); ++k)
    {
      y[i] += double(m.value[k]) * x[m.column[k]];
    }
  }
  return y;
}

// Closure correction for closed scenes: symmetric Sinkhorn scaling G_ij <- x_i G_ij x_j
// with x chosen so that every row sums to its patch's area (row sums of F equal to 1).
// Symmetric, so reciprocity holds after it too. What it changes is added to the errors:
// a correction is a claim about the scene (closed), not a measurement. `downOnly`
// scales only the rows above 1 down to 1, for any scene: what makes the matrix
// positive definite again after a breakdown.
void correctClosure(const Scene& scene, StoredMatrix& m, bool downOnly = false)
{
  const std::size_t n = m.n;
  std::vector<double> x(n, 1.0);
  for (int sweep = 0; sweep < 200; ++sweep)
  {
    double worst = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
      double s = 0;
      for (std::size_t k = m.rowBegin(i); k < m.rowEnd(i); ++k)
      {
        s += double(m.value[k]) * x[m.column[k]];
      }
      const double target = scene.patches()[i].area;
      if (s > 0 && (!downOnly || x[i] * s > target))
      {
        worst = std::max(worst, std::fabs(x[i] * s / target - 1));
        x[i] = std::sqrt(x[i] * target / s);
      }
    }
    if (worst < 1e-12)
    {
      break;
    }
  }
  // Entries not stored are zero before and after: nothing to scale, nothing to add.
  for (std::size_t i = 0; i < n; ++i)
  {
    for (std::size_t k = m.rowBegin(i); k < m.rowEnd(i); ++k)
    {
      const double before = m.value[k];
      const double after = x[i] * before * x[m.column[k]];
      m.value[k] = static_cast<float>(after);
      m.error[k] = static_cast<float>(m.error[k] + std::fabs(after - before));
    }
  }
}

// The residual the conjugate gradients run to: ConvergenceTolerance, or a tenth of the
// pair tolerance where that is smaller, so that a tight TargetError is not held up by a
// residual it did not ask for (on the Cornell box at TargetError 1e-4 the default
// residual was most of the estimate). Sweeps cost little next to the matrix.
double gatheringTolerance(const Scene& scene, const RadiosityOptions& options)
{
  return std::min(options.tolerance, 0.1 * Transport::pairTolerance(scene, options.targetError));
}

int cgLimit(const Scene& scene, const RadiosityOptions& options)
{
  if (options.maxIterations > 0)
  {
    return options.maxIterations;
  }
  const double rhoMax = scene.maxReflectance();
  const double kappa = (1 + rhoMax) / std::max(1 - rhoMax, 1e-12);
  return static_cast<int>(
    std::min(1e6, 100 + 4 * std::sqrt(kappa) * std::log(2 / gatheringTolerance(scene, options))));
}

// Channel c's system: the patches of non-zero reflectance are the unknowns, started at
// their emission; the right side A E / rho also holds the light of the patches that do
// not reflect, which is known.
SymmetricSystem channelSystem(const Scene& scene, const StoredMatrix& m, int c,
  const std::vector<double>& skyIrradiance, std::vector<double>& b, std::vector<double>& x)
{
  const std::size_t n = m.n;
  const std::vector<Patch>& patches = scene.patches();
  SymmetricSystem sys{ m, std::vector<double>(n, 0.0), std::vector<char>(n, 0) };
  x.assign(n, 0.0);
  b.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
  {
    const double rho = patches[i].reflectance[c];
    sys.unknown[i] = rho > 0;
    sys.diagonal[i] = rho > 0 ? patches[i].area / rho : 0;
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    if (!sys.unknown[i])
    {
      continue;
    }
    // Light from the patches that do not reflect and from the sky: known.
    double fixed = patches[i].area * skyIrradiance[i];
    for (std::size_t e = m.rowBegin(i); e < m.rowEnd(i); ++e)
    {
      const std::size_t k = m.column[e];
      fixed += sys.unknown[k] ? 0.0 : double(m.value[e]) * patches[k].emission[c];
    }
    b[i] = sys.diagonal[i] * patches[i].emission[c] + fixed;
    x[i] = patches[i].emission[c];
  }
  return sys;
}

// Conjugate gradients on channel c, stopping on the power of the radiosity residual,
// rho_i |r_i| = A_i |R_i|, relative to the emitted power; the steps are recorded after
// the `total` of the channels before. Returns the iterations taken (result.aborted when
// the caller asked to stop).
int solveChannel(const SymmetricSystem& sys, const std::vector<double>& b, std::vector<double>& x,
  int c, int total, int limit, double emitted, double tolerance, SolveState& st, bool& brokeDown)
{
  const std::vector<Patch>& patches = st.scene.patches();
  const std::size_t n = sys.m.n;
  const int ch = st.channels;
  const auto converged = [&](int it, const std::vector<double>& r) {
    double p = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
      p += sys.unknown[i] ? std::fabs(r[i]) * patches[i].reflectance[c] : 0.0;
    }
    const double rel = emitted > 0 ? p / emitted : 0;
    st.record(total + it, rel, true);
    if (st.progress && !st.progress(0.5 + 0.5 * (c + SolveState::logProgress(rel, tolerance)) / ch))
    {
      st.result.aborted = true;
      return true;
    }
    return rel <= tolerance / ch;
  };
  const int it = conjugateGradients(sys, b, x, limit, converged, &brokeDown);
  if (brokeDown)
  {
    st.result.warnings.push_back("conjugate gradients broke down on channel " +
      std::to_string(c) + " after " + std::to_string(it) +
      " steps: the stored matrix is not positive definite (form-factor rows summing above "
      "1 / reflectance); its rows above 1 were scaled down to 1 (symmetrically, what that "
      "moved added to RadiosityError) and the solve repeated (a smaller TargetError keeps "
      "the rows below 1)");
  }
  return it;
}

// Row i's gathering error sum_k dG_ik B_k where the row's true sum is its area (a closed
// scene). D = sum_k dG_ik is then known exactly (the stored sum less the area), and:
// - the entries' errors cannot sum below |D|: where they do, they are scaled up to it;
// - for any c, |sum_k dG_ik B_k| <= |D| |c| + sum_k |dG_ik| |B_k - c|,
//   taken at c the errors' mean of B (near the best c, a weighted median, in one pass).
// `weight` is the row's summed error and `plain` its sum_k |dG_ik| |B_k|. Returns the
// smaller bound, both with the scaled errors; infinite where an entry's error is (the
// disk kernel's).
double closedRowError(const StoredMatrix& m, const std::vector<double>& B, std::size_t i,
  double D, double weight, double plain, double brightest)
{
  if (!std::isfinite(weight))
  {
    return weight;
  }
  if (!(weight > 0))
  {
    // Entries said exact (or none stored), yet the row misses its area by |D|: that much
    // of the light of the scene's brightest patch.
    return std::fabs(D) * brightest;
  }
  const double scale = std::max(1.0, std::fabs(D) / weight);
  const double about = plain / weight;
  double spread = 0;
  for (std::size_t k = m.rowBegin(i); k < m.rowEnd(i); ++k)
  {
    spread += double(m.error[k]) * std::fabs(B[m.column[k]] - about);
  }
  return std::min(scale * plain, std::fabs(D) * about + scale * spread);
}

// One last gather, B = E + rho H with H from the CG answer, so that the output's
// radiosity and irradiance obey the radiosity equation exactly; it moves B by the
// residual R_i = E_i + rho_i H_i - B_i, whose power is added to `residualPower`.
// Returns the right side of the error system (I - rho F) e = |R| + rho |dF| B, in the
// same symmetric form; in a scene proven closed, |dF| B is closedRowError's.
std::vector<double> finalGather(const Scene& scene, const StoredMatrix& m,
  const SymmetricSystem& sys, const std::vector<double>& x, int c,
  const std::vector<double>& skyIrradiance, double skyRadiosity, bool closed,
  RadiosityResult& result, double& residualPower)
{
  const std::size_t n = m.n;
  const int ch = scene.channels();
  const std::vector<Patch>& patches = scene.patches();
  std::vector<double> B(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    B[i] = sys.unknown[i] ? x[i] : patches[i].emission[c];
  }
  const std::vector<double> gathered = gather(m, B);
  std::vector<double> s(n, 0.0);
  double brightest = 0;
  for (const double b : B)
  {
    brightest = std::max(brightest, std::fabs(b));
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    const double H = gathered[i] / patches[i].area + skyIrradiance[i];
    const double updated = patches[i].emission[c] + patches[i].reflectance[c] * H;
    const double R = updated - B[i];
    result.irradiance[i * ch + c] = H;
    result.radiosity[i * ch + c] = updated;
    residualPower += patches[i].area * std::fabs(R);
    // The sky's share is 1 less the row sum: the row's error is its error too.
    double spread = 0, rowError = 0, D = -patches[i].area;
    for (std::size_t k = m.rowBegin(i); k < m.rowEnd(i); ++k)
    {
      spread += double(m.error[k]) * std::fabs(B[m.column[k]]);
      rowError += double(m.error[k]);
      D += double(m.value[k]);
    }
    if (closed)
    {
      spread = closedRowError(m, B, i, D, rowError, spread, brightest);
      // The sky's share, 1 less the row sum, is then all error: at most |D| / A.
      rowError = std::max(rowError, std::fabs(D));
    }
    spread += rowError * skyRadiosity;
    s[i] = sys.unknown[i] ? sys.diagonal[i] * std::fabs(R) + spread : 0;
  }
  return s;
}

// Channel c's error estimate: the error system solved the same way (a nonnegative right
// side: every term of the Neumann series adds), to a residual of 0.1%. A relative
// residual bounds the relative error only up to the system's condition number, at most
// (1 + rho) / (1 - rho) for the largest reflectance rho: 3 at rho 0.5, 66 at 0.97. That
// much is added back, so the estimate holds at any reflectance.
void channelError(const SymmetricSystem& sys, const std::vector<double>& s, int c, int limit,
  int ch, double maxReflectance, RadiosityResult& result)
{
  const std::size_t n = sys.m.n;
  std::vector<double> e(n, 0.0);
  conjugateGradients(sys, s, e, limit, [&](int, const std::vector<double>& r) {
    double rr = 0, ss = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
      rr += std::fabs(r[i]);
      ss += std::fabs(s[i]);
    }
    return rr <= 1e-3 * ss;
  });
  const double allowance = 1 + 1e-3 * (1 + maxReflectance) / (1 - maxReflectance);
  for (std::size_t i = 0; i < n; ++i)
  {
    result.radiosityError[i * ch + c] = sys.unknown[i] ? allowance * std::max(e[i], 0.0) : 0;
  }
}

// Each patch's row sum of F and its error, from the stored matrix A_i F(i -> j).
void storedRowSums(const Scene& scene, const StoredMatrix& m, RadiosityResult& result)
{
  const std::size_t n = m.n;
  result.rowSum.assign(n, 0.0);
  result.rowSumError.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
  {
    double sum = 0, err = 0;
    for (std::size_t k = m.rowBegin(i); k < m.rowEnd(i); ++k)
    {
      sum += m.value[k];
      err += m.error[k];
    }
    result.rowSum[i] = sum / scene.patches()[i].area;
    result.rowSumError[i] = err / scene.patches()[i].area;
  }
}

// What each patch receives from the sky: the part of its hemisphere no patch fills,
// 1 less its row sum (none where rounding or a closure error puts the sum past 1).
std::vector<double> skyIrradiance(const std::vector<double>& rowSum, double skyRadiosity)
{
  std::vector<double> sky(rowSum.size(), 0.0);
  if (skyRadiosity > 0)
  {
    for (std::size_t i = 0; i < rowSum.size(); ++i)
    {
      sky[i] = std::max(0.0, 1 - rowSum[i]) * skyRadiosity;
    }
  }
  return sky;
}

// Every channel solved on matrix m into `result`, from its row sums and the sky: the
// radiosity, irradiance, errors, iterations and residual. `brokeDown` says whether the
// conjugate gradients broke down on a channel (result.aborted whether the caller asked
// to stop).
void solveChannels(const Scene& scene, const StoredMatrix& m, const RadiosityOptions& options,
  SolveState& st, bool& brokeDown)
{
  RadiosityResult& result = st.result;
  const std::size_t n = st.patches;
  const int ch = st.channels;
  storedRowSums(scene, m, result);
  std::vector<double> sky = skyIrradiance(result.rowSum, options.skyRadiosity);
  // The power that enters the scene, which the residual is measured against: what the
  // patches emit and what they receive from the sky (an obstruction takes none).
  double emitted = st.emittedPower();
  for (std::size_t i = 0; i < n; ++i)
  {
    sky[i] = scene.patches()[i].obstruction ? 0.0 : sky[i];
    emitted += ch * scene.patches()[i].area * sky[i];
  }
  result.radiosity.assign(n * ch, 0.0);
  result.irradiance.assign(n * ch, 0.0);
  result.radiosityError.assign(n * ch, 0.0);
  const int limit = cgLimit(scene, options);
  int total = 0;
  double residual = 0;
  brokeDown = false;
  for (int c = 0; c < ch && !result.aborted; ++c)
  {
    std::vector<double> x, b;
    const SymmetricSystem sys = channelSystem(scene, m, c, sky, b, x);
    bool broke = false;
    total += solveChannel(sys, b, x, c, total, limit, emitted, gatheringTolerance(scene, options), st, broke);
    brokeDown = brokeDown || broke;
    if (result.aborted)
    {
      break;
    }
    const std::vector<double> s =
      finalGather(scene, m, sys, x, c, sky, options.skyRadiosity, result.provenClosed, result, residual);
    channelError(sys, s, c, limit, ch, scene.maxReflectance(), result);
  }
  result.iterations = total;
  result.residual = emitted > 0 ? residual / emitted : 0;
  st.record(total, result.residual, true);
}

} // namespace

bool rowsSumToOne(const Scene& scene, const RadiosityOptions& options)
{
  // Without occlusion the factors are not those of the scene's geometry.
  return options.visibility != VisibilityMode::None && proveEnclosure(scene).closed;
}

std::uint64_t matrixFingerprint(const Scene& scene, const RadiosityOptions& options)
{
  // FNV-1a over the bytes of every value the matrix depends on.
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](const void* data, std::size_t bytes) {
    const unsigned char* p = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < bytes; ++k)
    {
      h = (h ^ p[k]) * 1099511628211ull;
    }
  };
  const std::size_t n = scene.patches().size();
  mix(&n, sizeof n);
  for (const Patch& p : scene.patches())
  {
    mix(&p.triangleCount, sizeof p.triangleCount);
    for (int t = p.firstTriangle; t < p.firstTriangle + p.triangleCount; ++t)
    {
      for (int c = 0; c < 3; ++c)
      {
        const Vec3& v = scene.vertex(t, c);
        mix(&v, sizeof v);
      }
    }
  }
  const int choices[] = { static_cast<int>(options.visibility), static_cast<int>(options.estimator),
    static_cast<int>(options.kernel), options.maxSubdivision, options.emitterSamples,
    options.receiverSamples, options.closureCorrection ? 1 : 0 };
  mix(choices, sizeof choices);
  mix(&options.targetError, sizeof options.targetError);
  return h;
}


bool solveGathering(const Scene& scene, const Transport& transport,
  const RadiosityOptions& options, const Executor& executor, const ProgressCallback& progress,
  RadiosityResult& result)
{
  SolveState st(scene, progress, result);
  const std::size_t n = st.patches;
  StoredMatrix m;
  const std::uint64_t print =
    options.keepMatrix || options.reuseMatrix ? matrixFingerprint(scene, options) : 0;
  const KeptMatrix* reuse = options.reuseMatrix.get();
  if (reuse && reuse->fingerprint == print && reuse->areaFactors.n == n &&
    reuse->areaFactors.error.size() == reuse->areaFactors.entries() &&
    options.distribution.ranks <= 1)
  {
    m = reuse->areaFactors;
    result.matrixReused = true;
  }
  else if (options.matrixFromFile)
  {
    result.error = "the view factors read from a file are not for this scene and these options";
    return true;
  }
  else
  {
    const BuildStop stop = buildStoredMatrix(scene, transport, executor, progress, options, result, m);
    if (stop != BuildStop::None)
    {
      return stop != BuildStop::OverBudget;
    }
  }
  result.matrixBytes = m.bytes();
  result.provenClosed = rowsSumToOne(scene, options);
  if (options.closureCorrection)
  {
    correctClosure(scene, m);
    result.closureCorrected = true;
  }
  st.record(0, 1.0, true);
  bool brokeDown = false;
  solveChannels(scene, m, options, st, brokeDown);
  if (brokeDown && !result.aborted)
  {
    // Not positive definite: rows above 1 / rho. Scaled down to 1, it is again.
    correctClosure(scene, m, /*downOnly=*/true);
    solveChannels(scene, m, options, st, brokeDown);
  }
  if (result.aborted)
  {
    return true;
  }
  if (options.keepMatrix)
  {
    auto kept = std::make_shared<KeptMatrix>();
    kept->areaFactors = options.keepFormFactors ? m : std::move(m);
    kept->fingerprint = print;
    result.keptMatrix = kept;
  }
  if (options.keepFormFactors)
  {
    result.areaFormFactors = std::move(m); // the matrix solved, already in memory
  }
  return true;
}

} // namespace sr
