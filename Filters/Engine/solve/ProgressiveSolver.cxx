#include "solve/ProgressiveSolver.h"

#include "base/Executor.h"
#include "solve/HiddenClusterPairs.h"
#include "solve/SolveState.h"
#include "transport/Transport.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

namespace sr
{
namespace
{

// Enough shots for the slowest case: unshot power shrinks at least by the largest
// reflectance per sweep of all patches, so about ln(tolerance) / ln(rho max) sweeps of n
// shots reach the tolerance. Twice that, so the limit only stops a solve that is not
// converging.
int automaticShotLimit(const Scene& scene, const RadiosityOptions& options)
{
  if (options.maxIterations > 0)
  {
    return options.maxIterations;
  }
  const double rhoMax = scene.maxReflectance();
  const double sweeps = rhoMax > 0 ? std::ceil(std::log(options.tolerance) / std::log(rhoMax)) : 1.0;
  const double limit = 1000.0 + 2.0 * sweeps * double(scene.patches().size());
  return static_cast<int>(std::min(limit, 2.0e9));
}

// What the shots of rows that did not fit the cache leave for the error estimate, noted
// as they shoot (the row is gone afterwards): per receiver and channel, rho_j dF(j -> i)
// times what shooter i shot; per shooter, its row sum and that sum's error.
struct UncachedShots
{
  std::vector<double> q;
  std::vector<double> rowSum, rowSumError;

  UncachedShots(std::size_t n, int channels)
    : q(n * channels, 0.0)
    , rowSum(n, -1.0)
    , rowSumError(n, -1.0)
  {
  }
};

// One shooter's row F(j -> shooter) in the error estimate: its row sum and that sum's
// error, and rho_j dF(j -> shooter) times `radiosity` (per channel: what the shooter's
// radiosity carried through the row) added to q.
void addRowErrors(const Scene& scene, const std::vector<float>& row,
  const std::vector<float>& rowError, std::size_t shooter, const double* radiosity,
  std::vector<double>& q, double& rowSum, double& rowSumError)
{
  const std::vector<Patch>& patches = scene.patches();
  const int ch = scene.channels();
  double sum = 0, sumError = 0;
  for (std::size_t j = 0; j < patches.size(); ++j)
  {
    const double a = patches[j].area / patches[shooter].area;
    sum += a * row[j];
    sumError += a * rowError[j];
    for (int c = 0; c < ch; ++c)
    {
      q[j * ch + c] += patches[j].reflectance[c] * rowError[j] * radiosity[c];
    }
  }
  rowSum = sum;
  rowSumError = sumError;
}

// Notes the shot of `shooter` through a row the cache could not keep, before it shoots
// (`unshot` is then what it shoots).
void noteUncachedShot(const Scene& scene, const std::vector<float>& row,
  const std::vector<float>& rowError, std::size_t shooter, const std::vector<double>& unshot,
  UncachedShots& out)
{
  addRowErrors(scene, row, rowError, shooter, &unshot[shooter * scene.channels()], out.q,
    out.rowSum[shooter], out.rowSumError[shooter]);
}

// The progressive solve's error: what the form-factor errors of the rows that shot
// (s_j = rho_j sum_i dF(j -> i) B_i) and one more shot of everything unshot could still
// move, carried through the transport by the uniform bound max / (1 - rho max). A cached
// row counts with the shooter's final radiosity; a row that did not fit the cache with
// what it shot (`uncached`), the rest of its radiosity being unshot and so inside the
// one more shot. Rows that never shot are not known here, so the exact propagation of
// the gathering solver is not available.
void progressiveErrorEstimate(const Scene& scene,
  const std::vector<std::unique_ptr<std::vector<float>>>& rows,
  const std::vector<std::unique_ptr<std::vector<float>>>& errors, const UncachedShots& uncached,
  const std::vector<double>& unshot, RadiosityResult& result)
{
  const std::vector<Patch>& patches = scene.patches();
  const std::size_t n = patches.size();
  const int ch = scene.channels();
  const std::vector<double>& B = result.radiosity;
  result.rowSum = uncached.rowSum;
  result.rowSumError = uncached.rowSumError;
  std::vector<double> q = uncached.q;
  const double rhoMax = scene.maxReflectance();
  std::vector<double> maxUnshot(ch, 0.0);
  for (std::size_t i = 0; i < n; ++i)
  {
    for (int c = 0; c < ch; ++c)
    {
      maxUnshot[c] = std::max(maxUnshot[c], std::fabs(unshot[i * ch + c]));
    }
    if (rows[i])
    {
      addRowErrors(scene, *rows[i], *errors[i], i, &B[i * ch], q, result.rowSum[i],
        result.rowSumError[i]);
    }
  }
  std::vector<double> worst(ch, 0.0);
  for (std::size_t j = 0; j < n; ++j)
  {
    for (int c = 0; c < ch; ++c)
    {
      q[j * ch + c] += patches[j].reflectance[c] * maxUnshot[c];
      worst[c] = std::max(worst[c], q[j * ch + c]);
    }
  }
  result.radiosityError.assign(n * ch, 0.0);
  for (std::size_t j = 0; j < n; ++j)
  {
    for (int c = 0; c < ch; ++c)
    {
      result.radiosityError[j * ch + c] =
        q[j * ch + c] + patches[j].reflectance[c] * worst[c] / (1 - std::min(rhoMax, 1 - 1e-12));
    }
  }
  result.errorEstimateIsUniformBound = true;
}

// The whole matrix A_i F(i -> j) for an export (keepFormFactors): the rows that shot
// come from the cache, the others from the same Transport::formFactorsTo the shots use
// (row[j] = F(j -> i), so row i fills column i: the columns are gathered as rows of the
// transpose, then turned). solveRadiosity has taken what the entries may need out of the
// row cache's share of the budget, so cache and matrix together stay inside it. The
// extra rows are the export's work, not the solve's: they stay out of the solve's
// statistics.
void keepProgressiveMatrix(const Scene& scene, const Transport& transport,
  const Executor& executor, const ProgressCallback& progress,
  std::vector<std::unique_ptr<std::vector<float>>>& cache,
  std::vector<std::unique_ptr<std::vector<float>>>& errorCache, RadiosityResult& result)
{
  const std::vector<Patch>& patches = scene.patches();
  const std::size_t n = patches.size();
  SparseMatrix columns;
  columns.n = n;
  std::vector<float> row, rowError;
  SparseRow column;
  VisibilityStats exportStats;
  for (std::size_t i = 0; i < n; ++i)
  {
    const std::vector<float>* r = cache[i].get();
    if (!r)
    {
      transport.formFactorsTo(static_cast<int>(i), row, rowError, exportStats, executor, progress, 1.0);
      r = &row;
      if (transport.cancelled() || (progress && !progress(1.0)))
      {
        result.aborted = true;
        return;
      }
    }
    column.clear();
    for (std::size_t j = 0; j < n; ++j)
    {
      column.add(j, static_cast<float>(patches[j].area * double((*r)[j])), 0.0f);
    }
    columns.appendRow(column, /*withErrors=*/false);
    cache[i].reset();
    errorCache[i].reset();
  }
  result.areaFormFactors = transposed(columns);
}

// The rows of form factors kept for patches that shoot again (within the cache budget),
// and the scratch row of a shooter whose row does not fit.
struct RowCache
{
  std::vector<std::unique_ptr<std::vector<float>>> rows, errors;
  std::size_t bytes = 0;
  std::vector<float> scratch, scratchError;
  UncachedShots uncached;
  /// Blocks of hidden pairs (null: none), and the shooter's marks from them.
  std::unique_ptr<HiddenClusterPairs> hidden;
  std::vector<unsigned> hiddenMarks;
  unsigned stamp = 0;

  RowCache(std::size_t n, int channels)
    : rows(n)
    , errors(n)
    , uncached(n, channels)
  {
  }
};

// Patch i's unshot power: its unshot radiosity over the channels times its area.
double unshotPower(const Scene& scene, const std::vector<double>& unshot, std::size_t i)
{
  const int ch = scene.channels();
  double p = 0;
  for (int c = 0; c < ch; ++c)
  {
    p += unshot[i * ch + c];
  }
  return p * scene.patches()[i].area;
}

// The patch with the most unshot power (the first of equals), that power in `best` and
// the sum over all patches in `total`.
std::size_t brightestShooter(
  const Scene& scene, const std::vector<double>& unshot, double& best, double& total)
{
  std::size_t shooter = 0;
  for (std::size_t i = 0; i < scene.patches().size(); ++i)
  {
    const double p = unshotPower(scene, unshot, i);
    total += p;
    if (p > best)
    {
      best = p;
      shooter = i;
    }
  }
  return shooter;
}

// The shooter's row F(j -> shooter): cached, or computed now (and cached while the budget
// allows). Null when the transport was cancelled.
const std::vector<float>* shooterRow(const Transport& transport, const RadiosityOptions& options,
  const Executor& executor, const ProgressCallback& progress, std::size_t shooter,
  double residual, RowCache& cache, RadiosityResult& result)
{
  if (const std::vector<float>* row = cache.rows[shooter].get())
  {
    return row;
  }
  std::vector<float>& scratch = cache.scratch;
  std::vector<float>& scratchError = cache.scratchError;
  if (cache.hidden)
  {
    cache.hidden->markHidden(static_cast<int>(shooter), cache.hiddenMarks, ++cache.stamp);
  }
  transport.formFactorsTo(static_cast<int>(shooter), scratch, scratchError,
    result.visibility, executor, progress, SolveState::logProgress(residual, options.tolerance),
    cache.hidden ? &cache.hiddenMarks : nullptr, cache.stamp);
  if (transport.cancelled())
  {
    return nullptr;
  }
  const std::size_t bytes = 2 * scratch.size() * sizeof(float);
  if (cache.bytes + bytes > options.formFactorCacheBytes)
  {
    return &scratch;
  }
  cache.rows[shooter] = std::make_unique<std::vector<float>>(scratch);
  cache.errors[shooter] = std::make_unique<std::vector<float>>(scratchError);
  cache.bytes += bytes;
  return cache.rows[shooter].get();
}

// Shoot: every receiver j gains F(j -> i) * unshot_i of irradiance, and reflects rho_j of
// it as radiosity, unshot until j shoots; the shooter has nothing left unshot.
void shoot(const Scene& scene, const std::vector<float>& row, std::size_t shooter,
  std::vector<double>& unshot, RadiosityResult& result)
{
  const int ch = scene.channels();
  const std::vector<Patch>& patches = scene.patches();
  std::vector<double>& B = result.radiosity;
  std::vector<double>& H = result.irradiance;
  for (std::size_t j = 0; j < patches.size(); ++j)
  {
    const double f = row[j];
    if (f == 0)
    {
      continue;
    }
    for (int c = 0; c < ch; ++c)
    {
      const double dh = f * unshot[shooter * ch + c];
      const double db = patches[j].reflectance[c] * dh;
      H[j * ch + c] += dh;
      B[j * ch + c] += db;
      unshot[j * ch + c] += db;
    }
  }
  for (int c = 0; c < ch; ++c)
  {
    unshot[shooter * ch + c] = 0;
  }
}


} // namespace

void solveProgressive(const Scene& scene, const Transport& transport,
  const RadiosityOptions& options, const Executor& executor, const ProgressCallback& progress,
  RadiosityResult& result)
{
  SolveState st(scene, progress, result);
  const std::size_t n = st.patches;
  result.radiosity = st.emission();
  std::vector<double> unshot = result.radiosity;
  result.irradiance.assign(n * st.channels, 0);
  const double emitted = st.emittedPower();
  RowCache cache(n, st.channels);
  cache.hidden = findHiddenBlocks(scene, transport, options, executor, progress);
  cache.hiddenMarks.assign(cache.hidden ? n : 0, 0u);
  const int limit = automaticShotLimit(scene, options);
  double residual = 1;
  int step = 0;
  st.record(0, residual, true);
  while (residual > options.tolerance && step < limit)
  {
    double best = -1, total = 0;
    const std::size_t shooter = brightestShooter(scene, unshot, best, total);
    residual = total / emitted;
    if (residual <= options.tolerance || best <= 0)
    {
      break;
    }
    const std::vector<float>* row =
      shooterRow(transport, options, executor, progress, shooter, residual, cache, result);
    if (!row)
    {
      result.aborted = true;
      return;
    }
    if (row == &cache.scratch)
    {
      noteUncachedShot(scene, cache.scratch, cache.scratchError, shooter, unshot, cache.uncached);
    }
    shoot(scene, *row, shooter, unshot, result);
    ++step;
    residual = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
      residual += unshotPower(scene, unshot, i);
    }
    residual /= emitted;
    st.record(step, residual, false);
    if (!st.report(residual, options.tolerance))
    {
      result.aborted = true;
      return;
    }
  }
  result.iterations = step;
  result.residual = residual;
  st.record(step, residual, true);
  progressiveErrorEstimate(scene, cache.rows, cache.errors, cache.uncached, unshot, result);
  if (options.keepFormFactors)
  {
    keepProgressiveMatrix(scene, transport, executor, progress, cache.rows, cache.errors, result);
  }
}

} // namespace sr
