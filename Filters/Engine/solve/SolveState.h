// SolveState: what the progressive and gathering solves keep while they run: the clock,
// the residual history, progress on a log scale (through which the caller aborts), and
// the scene's emission.
#pragma once

#include "base/RadiosityTypes.h"
#include "scene/Scene.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <vector>

namespace sr
{

struct SolveState
{
  const Scene& scene;
  const ProgressCallback& progress;
  RadiosityResult& result;
  using Clock = std::chrono::steady_clock;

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

} // namespace sr
