#include "solve/StoredMatrixBuild.h"

#include "base/Executor.h"
#include "solve/Distribution.h"
#include "solve/HiddenClusterPairs.h"
#include "transport/Transport.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

namespace sr
{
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

} // namespace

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
    findHiddenBlocks(scene, transport, options, executor, progress, &d);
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

std::size_t storedMatrixBytes(std::size_t pairs, std::size_t patches)
{
  // The symmetric matrix holds both orders of each pair; the upper triangle it is
  // mirrored from is alive beside it until the mirroring is done.
  return sparseMatrixBytes(2 * pairs, patches) + sparseMatrixBytes(pairs, patches);
}

} // namespace sr
