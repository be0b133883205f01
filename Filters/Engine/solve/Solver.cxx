#include "solve/Solver.h"

#include "base/Executor.h"
#include "scene/Enclosure.h"
#include "solve/ConjugateGradients.h"
#include "solve/Distribution.h"
#include "solve/HiddenClusterPairs.h"
#include "transport/Transport.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <mutex>

namespace sr
{
namespace
{

using Clock = std::chrono::steady_clock;

struct SolveState
{
  const Scene& scene;
  const ProgressCallback& progress;
  RadiosityResult& result;
  Clock::time_point start = Clock::now();
  // In the past, so that the first shot always reports: a caller's abort must work even
  // on a solve shorter than the reporting interval.
  Clock::time_point lastReport = Clock::now() - std::chrono::seconds(1);
  double lastRecorded = 2;
  int channels;
  std::size_t patches;

  SolveState(const Scene& s, const ProgressCallback& p, RadiosityResult& r)
    : scene(s), progress(p), result(r), channels(s.channels()), patches(s.patches().size())
  {
  }

  double seconds() const { return std::chrono::duration<double>(Clock::now() - start).count(); }

  // Keeps the history short on long solves: the first steps, then every 20% drop.
  void record(int step, double residual, bool force)
  {
    if (force || step <= 10 || residual < 0.8 * lastRecorded)
    {
      result.history.push_back({ step, seconds(), residual, result.visibility.raysCast });
      lastRecorded = residual;
    }
  }

  // Progress on a log scale of the residual; false when the caller wants to abort.
  bool report(double residual, double tolerance)
  {
    if (!progress)
    {
      return true;
    }
    const Clock::time_point now = Clock::now();
    if (now - lastReport < std::chrono::milliseconds(50))
    {
      return true;
    }
    lastReport = now;
    return progress(logProgress(residual, tolerance));
  }

  // How far a residual has come from 1 towards the tolerance, on a log scale, in [0, 1].
  static double logProgress(double residual, double tolerance)
  {
    const double done = residual > 0 ? std::log(residual) / std::log(tolerance) : 1.0;
    return std::clamp(done, 0.0, 1.0);
  }

  // Radiosity before any light has moved: the emission, `channels` values per patch.
  std::vector<double> emission() const
  {
    std::vector<double> e(patches * channels);
    for (std::size_t i = 0; i < patches; ++i)
    {
      for (int c = 0; c < channels; ++c)
      {
        e[i * channels + c] = scene.patches()[i].emission[c];
      }
    }
    return e;
  }

  double emittedPower() const
  {
    double p = 0;
    for (const Patch& patch : scene.patches())
    {
      for (int c = 0; c < channels; ++c)
      {
        p += patch.area * patch.emission[c];
      }
    }
    return p;
  }
};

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

// Blocks of pairs a cluster shaft proves dark, settled before any row: the paper's shafts
// where they pay most. In Shaft mode under the exact cut only: the other modes are the
// measure of Shaft mode pair by pair, and the Sampled estimator's rays, trimmed at their
// ends, let a little light past a blocker that touches a patch, which the exact cut and
// the proof do not. Null elsewhere, or once the transport is cancelled.
std::unique_ptr<HiddenClusterPairs> hiddenBlocks(const Scene& scene, const Transport& transport,
  const RadiosityOptions& options, const Executor& executor, const ProgressCallback& progress,
  const RadiosityOptions::Distribution* distribution = nullptr)
{
  if (options.visibility != VisibilityMode::Shaft || options.estimator != VisibilityEstimator::Exact)
  {
    return nullptr;
  }
  const std::function<void()> poll = [&]() {
    if (progress && !transport.cancelled() && !progress(0))
    {
      transport.cancel();
    }
  };
  auto hidden = std::make_unique<HiddenClusterPairs>(scene, executor,
    progress ? poll : std::function<void()>(), [&]() { return transport.cancelled(); },
    distribution);
  return transport.cancelled() ? nullptr : std::move(hidden);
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
  cache.hidden = hiddenBlocks(scene, transport, options, executor, progress);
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

namespace
{

// Row order that balances contiguous chunks: 0, n-1, 1, n-2, ... (row i has n-1-i pairs).
std::size_t balancedRow(std::size_t k, std::size_t n)
{
  return k % 2 == 0 ? k / 2 : n - 1 - k / 2;
}

// The slots [first, first + count) of the rows laid end to end (row i from start[i]),
// each visited as (row, entry within it, slot - first).
template <typename Visit>
void forEachSlot(const std::vector<std::size_t>& start, std::size_t first, std::size_t count,
  std::size_t& row, Visit visit)
{
  while (start[row + 1] <= first)
  {
    ++row;
  }
  for (std::size_t i = row; i + 1 < start.size() && start[i] < first + count; ++i)
  {
    const std::size_t from = std::max(start[i], first), to = std::min(start[i + 1], first + count);
    for (std::size_t slot = from; slot < to; ++slot)
    {
      visit(i, slot - start[i], slot - first);
    }
  }
}

// Every process's rows to all of them, by the sum alone. The row lengths first (a row
// is one process's; the others hold it empty), then the columns, values and errors in
// chunks of doubles: each slot written by the process that computed it and zero on the
// others, so that the sums are exact (a float or an index plus zeros is itself). False,
// on every process alike and before anything is allocated, when the whole matrix would
// pass `limit`.
bool combineRows(std::vector<SparseRow>& upper, const RadiosityOptions::Distribution& d,
  std::size_t limit)
{
  const std::size_t n = upper.size();
  std::vector<double> length(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    length[i] = double(upper[i].size());
  }
  d.sum(length.data(), n);
  std::vector<std::size_t> start(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i)
  {
    start[i + 1] = start[i] + static_cast<std::size_t>(length[i]);
  }
  if (storedMatrixBytes(start[n], n) > limit)
  {
    return false;
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    // Another process's row arrives as zeros filled in below.
    upper[i].column.resize(start[i + 1] - start[i], 0);
    upper[i].value.resize(start[i + 1] - start[i], 0.0f);
    upper[i].error.resize(start[i + 1] - start[i], 0.0f);
  }
  std::vector<double> chunk;
  const std::size_t step = std::size_t(1) << 20;
  for (std::size_t first = 0; first < start[n]; first += step)
  {
    const std::size_t count = std::min(step, start[n] - first);
    for (int field = 0; field < 3; ++field)
    {
      std::size_t row = 0;
      chunk.assign(count, 0.0);
      forEachSlot(start, first, count, row, [&](std::size_t i, std::size_t e, std::size_t k) {
        const SparseRow& r = upper[i];
        chunk[k] = field == 0 ? double(r.column[e]) : field == 1 ? double(r.value[e]) : double(r.error[e]);
      });
      d.sum(chunk.data(), count);
      row = 0;
      forEachSlot(start, first, count, row, [&](std::size_t i, std::size_t e, std::size_t k) {
        SparseRow& r = upper[i];
        if (field == 0)
        {
          r.column[e] = static_cast<std::uint32_t>(chunk[k]);
        }
        else
        {
          (field == 1 ? r.value : r.error)[e] = static_cast<float>(chunk[k]);
        }
      });
    }
  }
  return true;
}

// Why the stored matrix was not built.
enum class BuildStop
{
  None,
  Aborted,
  OverBudget,
};

// The rows of the balanced order this process computes: all of them, or when the solve is
// distributed, every ranks-th block of `block` rows from this rank's on.
std::vector<std::size_t> rowsHere(std::size_t n, std::size_t block, const RadiosityOptions::Distribution& d)
{
  std::vector<std::size_t> order;
  order.reserve(isDistributed(d) ? n / static_cast<std::size_t>(d.ranks) + block : n);
  for (std::size_t k = 0; k < n; ++k)
  {
    if (isMine(k, block, d))
    {
      order.push_back(balancedRow(k, n));
    }
  }
  return order;
}

// The upper triangles of `rows` into `upper`, each row's pairs compacted as they come.
// Every worker takes the next row as it ends one: rows differ in cost by orders of
// magnitude (a roof sees little, a street much), and with fixed shares one thread ends
// its share while another is still on a costly row. A row is one worker's own and starts
// with caches that forget earlier rows, so its values and counters do not depend on the
// thread count or on which thread took it; the pairs' summed errors are added row by row
// in `rows` order for the same reason. The pairs `blocks` hides (may be null) are not
// visited. Stops early, with `overBudget` set, once the entries kept pass `limit` bytes.
// Returns the rows' counters.
VisibilityStats buildUpperRows(const Scene& scene, const Transport& transport,
  const Executor& executor, const ProgressCallback& progress, const std::vector<std::size_t>& rows,
  const HiddenClusterPairs* blocks, std::size_t limit, std::vector<SparseRow>& upper,
  bool& overBudget, std::vector<std::array<double, 2>>* rowErrors = nullptr)
{
  const std::size_t n = upper.size();
  const std::size_t workers = std::max<std::size_t>(1, std::min(rows.size(), executor.threadCount()));
  std::atomic_size_t next{ 0 };
  std::atomic_size_t done{ 0 };
  std::atomic_size_t entries{ 0 };
  std::atomic_bool over{ false };
  VisibilityStats mine;
  std::mutex merge;
  // Each row's pairError and pairErrorShortOfTarget: doubles, whose sum depends on order.
  std::vector<std::array<double, 2>> rowError(rows.size(), { 0.0, 0.0 });
  const auto worker = [&]() {
    VisibilityStats local;
    PairScratch scratch;
    std::vector<unsigned> hidden(blocks ? n : 0, 0u);
    unsigned stamp = 0;
    for (std::size_t q = next++; q < rows.size() && !transport.cancelled() && !over; q = next++)
    {
      const std::size_t i = rows[q];
      scratch.visibility.forgetEarlierPairs();
      const double area = scene.patches()[i].area;
      SparseRow& row = upper[i];
      VisibilityStats inRow;
      if (blocks)
      {
        blocks->markHidden(static_cast<int>(i), hidden, ++stamp);
      }
      for (std::size_t j = i + 1; j < n; ++j)
      {
        if (blocks && hidden[j] == stamp)
        {
          ++inRow.pairs;
          ++inRow.pairsInHiddenBlocks;
          continue; // the factor 0, exactly: nothing to store
        }
        const PairFactor f = transport.pairFormFactor(static_cast<int>(j), static_cast<int>(i),
          transport.pairTolerance(), scratch, inRow);
        const float g = static_cast<float>(area * f.value);
        // The float the value is stored in rounds it by up to 2^-24: part of the error.
        const float e = static_cast<float>(area * f.error + 6.0e-8 * std::fabs(area * f.value));
        row.add(j, g, e);
      }
      row.shrink(); // the budget counts entries, not the vectors' spare room
      rowError[q] = { inRow.pairError, inRow.pairErrorShortOfTarget };
      local.add(inRow);
      if (storedMatrixBytes(entries += row.size(), n) > limit)
      {
        over = true;
      }
      ++done;
    }
    std::lock_guard<std::mutex> lock(merge);
    mine.add(local);
  };
  const auto poll = [&]() {
    if (progress && !transport.cancelled() &&
      !progress(0.5 * double(done) / double(std::max<std::size_t>(1, rows.size()))))
    {
      transport.cancel();
    }
  };
  // One index per worker: each runs the loop above.
  parallelForPolling(executor, workers, [&](std::size_t begin, std::size_t end) {
    for (std::size_t w = begin; w < end; ++w)
    {
      worker();
    }
  }, progress ? std::function<void()>(poll) : std::function<void()>());
  mine.pairError = mine.pairErrorShortOfTarget = 0;
  for (const std::array<double, 2>& e : rowError)
  {
    mine.pairError += e[0];
    mine.pairErrorShortOfTarget += e[1];
  }
  overBudget = over;
  if (rowErrors)
  {
    rowErrors->swap(rowError);
  }
  return mine;
}

// The stored matrix, one integral per unordered pair: rows' upper triangles (this
// process's share of them when distributed), then mirrored into the symmetric matrix.
// Stops with OverBudget as soon as what the entries need passes the cache's budget.
BuildStop buildStoredMatrix(const Scene& scene, const Transport& transport, const Executor& executor,
  const ProgressCallback& progress, const RadiosityOptions& options, RadiosityResult& result,
  StoredMatrix& m)
{
  const RadiosityOptions::Distribution& d = options.distribution;
  const std::size_t n = scene.patches().size();
  std::vector<SparseRow> upper(n);
  // Processes share the rows in blocks of about 8192 pairs, at least 4 rows.
  const std::size_t block = std::min<std::size_t>(std::max<std::size_t>(1, n),
    std::max<std::size_t>(4, 8192 / std::max<std::size_t>(1, n)));
  const bool distributed = isDistributed(d);
  bool overBudget = false;
  // This process's pairs (summed over the processes below).
  // The processes share the walk as they share the rows.
  const std::unique_ptr<HiddenClusterPairs> hidden =
    hiddenBlocks(scene, transport, options, executor, progress, &d);
  std::vector<std::array<double, 2>> rowErrors;
  VisibilityStats mine = buildUpperRows(scene, transport, executor, progress,
    rowsHere(n, block, d), hidden.get(), options.formFactorCacheBytes, upper, overBudget, &rowErrors);
  BuildStop stop = BuildStop::None;
  if (transport.cancelled() || (progress && !progress(0.5)))
  {
    stop = BuildStop::Aborted;
  }
  else if (overBudget)
  {
    stop = BuildStop::OverBudget;
  }
  result.pairsHere = mine.pairs;
  if (distributed)
  {
    // Every process gets here exactly once, stopped or not: the sums below are what
    // the others wait on.
    double flags[2] = { stop == BuildStop::Aborted ? 1.0 : 0.0, stop == BuildStop::OverBudget ? 1.0 : 0.0 };
    d.sum(flags, 2);
    stop = flags[0] > 0 ? BuildStop::Aborted : flags[1] > 0 ? BuildStop::OverBudget : BuildStop::None;
    std::vector<double> stats = packStats(mine);
    d.sum(stats.data(), stats.size());
    mine = unpackStats(stats);
    // The rows' summed errors in the serial order, as one process adds them: each row's
    // in its place (the others' 0), summed, then added up row by row.
    std::vector<double> perRow(2 * n, 0.0);
    for (std::size_t k = 0, q = 0; k < n && q < rowErrors.size(); ++k)
    {
      if (isMine(k, block, d))
      {
        perRow[2 * k] = rowErrors[q][0];
        perRow[2 * k + 1] = rowErrors[q][1];
        ++q;
      }
    }
    d.sum(perRow.data(), perRow.size());
    mine.pairError = mine.pairErrorShortOfTarget = 0;
    for (std::size_t k = 0; k < n; ++k)
    {
      mine.pairError += perRow[2 * k];
      mine.pairErrorShortOfTarget += perRow[2 * k + 1];
    }
    if (stop == BuildStop::None && !combineRows(upper, d, options.formFactorCacheBytes))
    {
      stop = BuildStop::OverBudget;
    }
  }
  if (stop == BuildStop::OverBudget)
  {
    result.pairsHere = 0;
    return stop; // the caller solves another way: these pairs' work is not its
  }
  result.visibility.add(mine);
  result.aborted = stop == BuildStop::Aborted;
  if (stop == BuildStop::None)
  {
    m = symmetricFromUpper(upper);
  }
  return stop;
}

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

std::size_t storedMatrixBytes(std::size_t pairs, std::size_t patches)
{
  // The symmetric matrix holds both orders of each pair; the upper triangle it is
  // mirrored from is alive beside it until the mirroring is done.
  return sparseMatrixBytes(2 * pairs, patches) + sparseMatrixBytes(pairs, patches);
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
