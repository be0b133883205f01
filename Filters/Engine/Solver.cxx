#include "Solver.h"

#include "Executor.h"
#include "Transport.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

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

// Enough steps for the slowest case: unshot power shrinks at least by the largest
// reflectance per sweep of all patches, so about ln(tolerance) / ln(rho max) sweeps of n
// shots (progressive) or that many Gauss-Seidel sweeps (gathering) reach the tolerance.
// Twice that, so the limit only stops a solve that is not converging.
int automaticLimit(const Scene& scene, const RadiosityOptions& options, bool perPatch)
{
  if (options.maxIterations > 0)
  {
    return options.maxIterations;
  }
  double rhoMax = 0;
  for (const Patch& p : scene.patches())
  {
    for (int c = 0; c < scene.channels(); ++c)
    {
      rhoMax = std::max(rhoMax, p.reflectance[c]);
    }
  }
  const double sweeps = rhoMax > 0 ? std::ceil(std::log(options.tolerance) / std::log(rhoMax)) : 1.0;
  const double limit = 1000.0 + 2.0 * sweeps * (perPatch ? double(scene.patches().size()) : 1.0);
  return static_cast<int>(std::min(limit, 2.0e9));
}

} // namespace

void solveProgressive(const Scene& scene, const Transport& transport,
  const RadiosityOptions& options, const Executor& executor, const ProgressCallback& progress,
  RadiosityResult& result)
{
  SolveState st(scene, progress, result);
  const std::size_t n = st.patches;
  const int ch = st.channels;
  const std::vector<Patch>& patches = scene.patches();
  std::vector<double>& B = result.radiosity;
  std::vector<double>& H = result.irradiance;
  B = st.emission();
  std::vector<double> unshot = B;
  H.assign(n * ch, 0);
  const double emitted = st.emittedPower();
  auto unshotPower = [&](std::size_t i) {
    double p = 0;
    for (int c = 0; c < ch; ++c)
    {
      p += unshot[i * ch + c];
    }
    return p * patches[i].area;
  };
  std::vector<std::unique_ptr<std::vector<float>>> cache(n);
  std::size_t cachedBytes = 0;
  std::vector<float> scratch;
  const int limit = automaticLimit(scene, options, true);
  double residual = 1;
  int step = 0;
  st.record(0, residual, true);
  while (residual > options.tolerance && step < limit)
  {
    std::size_t shooter = 0;
    double best = -1, total = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
      const double p = unshotPower(i);
      total += p;
      if (p > best)
      {
        best = p;
        shooter = i;
      }
    }
    residual = total / emitted;
    if (residual <= options.tolerance || best <= 0)
    {
      break;
    }
    const std::vector<float>* row = cache[shooter].get();
    if (!row)
    {
      transport.formFactorsTo(static_cast<int>(shooter), scratch, result.visibility, executor);
      const std::size_t bytes = scratch.size() * sizeof(float);
      if (cachedBytes + bytes <= options.formFactorCacheBytes)
      {
        cache[shooter] = std::make_unique<std::vector<float>>(scratch);
        cachedBytes += bytes;
        row = cache[shooter].get();
      }
      else
      {
        row = &scratch;
      }
    }
    // Shoot: every receiver j gains F(j -> i) * unshot_i of irradiance.
    for (std::size_t j = 0; j < n; ++j)
    {
      const double f = (*row)[j];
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
    ++step;
    residual = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
      residual += unshotPower(i);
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
}

void solveGathering(const Scene& scene, const Transport& transport,
  const RadiosityOptions& options, const Executor& executor, const ProgressCallback& progress,
  RadiosityResult& result)
{
  SolveState st(scene, progress, result);
  const std::size_t n = st.patches;
  const int ch = st.channels;
  const std::vector<Patch>& patches = scene.patches();
  const double bytes = double(n) * double(n) * sizeof(float);
  if (bytes > double(options.formFactorCacheBytes))
  {
    result.error = "the form-factor matrix would need " + std::to_string(bytes / 1048576.0) +
      " MiB, more than the cache budget; use progressive refinement for this scene";
    return;
  }
  // F[j * n + i] = F(j -> i): one gathering sweep reads row j contiguously.
  std::vector<float> F(n * n);
  std::vector<float> column;
  for (std::size_t i = 0; i < n; ++i)
  {
    transport.formFactorsTo(static_cast<int>(i), column, result.visibility, executor);
    for (std::size_t j = 0; j < n; ++j)
    {
      F[j * n + i] = column[j];
    }
    if (progress && !progress(0.5 * double(i + 1) / double(n)))
    {
      result.aborted = true;
      return;
    }
  }
  std::vector<double>& B = result.radiosity;
  B = st.emission();
  const double emitted = st.emittedPower();
  const int limit = automaticLimit(scene, options, false);
  double residual = 1;
  int sweep = 0;
  st.record(0, residual, true);
  // Irradiance of patch j in channel c: sum_i F(j -> i) B_i, from the current B.
  auto gather = [&](std::size_t j, int c) {
    double gathered = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
      gathered += double(F[j * n + i]) * B[i * ch + c];
    }
    return gathered;
  };
  while (residual > options.tolerance && sweep < limit)
  {
    double changed = 0;
    for (std::size_t j = 0; j < n; ++j)
    {
      for (int c = 0; c < ch; ++c)
      {
        const double gathered = gather(j, c);
        const double updated = patches[j].emission[c] + patches[j].reflectance[c] * gathered;
        changed += patches[j].area * std::fabs(updated - B[j * ch + c]);
        B[j * ch + c] = updated;
      }
    }
    ++sweep;
    residual = changed / emitted;
    st.record(sweep, residual, true);
    if (progress && !progress(0.5 + 0.5 * SolveState::logProgress(residual, options.tolerance)))
    {
      result.aborted = true;
      return;
    }
  }
  std::vector<double>& H = result.irradiance;
  H.assign(n * ch, 0);
  for (std::size_t j = 0; j < n; ++j)
  {
    for (int c = 0; c < ch; ++c)
    {
      H[j * ch + c] = gather(j, c);
    }
  }
  result.iterations = sweep;
  result.residual = residual;
}

} // namespace sr
