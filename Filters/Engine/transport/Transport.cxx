#include "transport/Transport.h"

#include "base/Executor.h"
#include "kernels/ContourIntegral.h"
#include "visibility/ExactVisibility.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>

namespace sr
{
namespace
{

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

} // namespace

Transport::Transport(const Scene& scene, const TransportOptions& options)
  : TheScene(scene)
  , Options(options)
  , PairTolerance(pairTolerance(scene, options.targetError))
  , Side(scene, Contacts)
  , Visibility(scene, Hierarchy, options, Side)
  , Sampled(scene, options, Visibility)
  , Quadrature(scene, options, depthLimit(scene, options), Contacts, Visibility, Sampled, Cancelled)
{
  Hierarchy.build(scene);
  if (options.exactCut() && Visibility.occludes())
  {
    Contacts = findContacts(scene, Hierarchy);
    Visibility.findSolids();
  }
}

const std::string& Transport::error() const
{
  return Visibility.error();
}

double Transport::pairTolerance(const Scene& scene, double targetError)
{
  // A relative error t on every form factor moves a radiosity by up to t / (1 - rho):
  // in a closed white scene every row's error adds up in the same direction.
  return targetError * std::clamp(1.0 - scene.maxReflectance(), 1e-2, 1.0);
}

int Transport::depthLimit(const Scene& scene, const TransportOptions& options)
{
  return options.maxSubdivision > 0
    ? options.maxSubdivision
    : Transport::automaticDepth(scene, options.targetError, options.exactCut());
}

int Transport::automaticDepth(const Scene& scene, double targetError, bool exactCut)
{
  const double tolerance = pairTolerance(scene, targetError);
  // A stiff scene multiplies every row's error by up to 1 / (1 - rho): the cluttered
  // white furnace at rho 0.99 comes within 2.3e-3 of 1 / (1 - rho) at depth 3 and 4.8e-4
  // at depth 4 (twice the time), while at rho 0.9 depth 3 already gives 6.1e-4.
  if (scene.maxReflectance() > 0.95)
  {
    return 4 + levelsBeyond(tolerance, 1e-5);
  }
  // Where each pair may err by about 2e-4 of its factor or more (the default target with
  // rho up to 0.8), one level fewer holds the target, in half the time: the same furnace
  // at depth 2 gives 3.7e-4 at rho 0.5 and 6.5e-4 at 0.8, but 9.7e-4 at 0.85 (tolerance
  // 1.5e-4), too near. The threshold lies between the two. Only for the exact cut, where
  // it was measured: rays to emitter cells and the disk kernel keep 3.
  if (exactCut && tolerance >= 1.75e-4)
  {
    // Where each pair may err by 2% of its factor or more (TargetError 5e-2 at rho 0.6,
    // 0.1 at 0.8), the first elements alone hold the target, in 60% to 75% of the time:
    // at TargetError 0.1 the same furnace's worst patch at depth 1 (and 2) is off by
    // 3.8e-3 (1.8e-3) at rho 0.5, 8.1e-3 (4.3e-3) at 0.8 and 1.1e-2 (1.2e-3) at 0.9,
    // and a 970-patch room of random boxes (rho up to 0.6), the nearest to its target
    // of the scenes measured, reports 1.9e-2 at depth 1.
    return tolerance >= 2e-2 ? 1 : 2;
  }
  return 3 + levelsBeyond(tolerance, 1e-4);
}

int Transport::levelsBeyond(double tolerance, double measured)
{
  // Each level halves an element's edges; the rules' error falls about fourfold where a
  // shadow edge crosses it (the elements that stop at the limit), so a tolerance four
  // times tighter than the one a depth was measured at takes one level more. Rounded to
  // the nearer level, and no deeper than the per-pair element budget allows.
  if (!(tolerance < measured))
  {
    return 0;
  }
  const double levels = std::floor(std::log(measured / tolerance) / std::log(4.0) + 0.5);
  return static_cast<int>(std::min(levels, double(MaxAutomaticExtraLevels)));
}

bool Transport::backFacing(const Scene& scene, int a, int b)
{
  // Back-facing (or coplanar) when one patch lies wholly on or behind the other's plane:
  // then no point of one sees the front of the other and no energy moves. The corners
  // tested are the patch's own vertices: a tilted patch's box sticks out of its plane.
  auto behind = [&](const Patch& plane, const Patch& other) {
    for (int t = other.firstTriangle; t < other.firstTriangle + other.triangleCount; ++t)
    {
      if (!triangleBehind(scene, plane, t))
      {
        return false;
      }
    }
    return true;
  };
  const Patch& pa = scene.patches()[a];
  const Patch& pb = scene.patches()[b];
  return behind(pa, pb) || behind(pb, pa);
}

PairFactor Transport::pairFormFactor(int emitter, int receiver, double tolerance,
  PairScratch& scratch, VisibilityStats& stats) const
{
  const std::vector<Patch>& patches = TheScene.patches();
  if (emitter == receiver || cancelled() || patches[emitter].obstruction || patches[receiver].obstruction)
  {
    return {}; // an obstruction only blocks
  }
  ++stats.pairs;
  if (backFacing(TheScene, emitter, receiver))
  {
    ++stats.backFacingPairs;
    return {};
  }
  PatchPair pair = Side.pair(emitter, receiver);
  const Clock::time_point start = Clock::now();
  Visibility.prepare(pair, scratch.visibility, stats);
  pair.budget = errorBudget(pair, tolerance);
  const std::int64_t shortBefore = stats.pairsShortOfTarget();
  PairFactor f;
  if (pair.fullyBlocked)
  {
    ++stats.shaftsFullyBlocked;
  }
  else if (pair.unblocked && Options.exactCut())
  {
    f = contourPair(pair, receiver, stats);
  }
  else
  {
    f = quadraturePair(pair, emitter, receiver, scratch, stats);
  }
  if (Visibility.occludes())
  {
    stats.seconds += secondsSince(start);
  }
  const double areaError = patches[receiver].area * f.error;
  stats.pairError += areaError;
  if (stats.pairsShortOfTarget() > shortBefore)
  {
    stats.pairErrorShortOfTarget += areaError;
  }
  return f;
}

PairErrorBudget Transport::errorBudget(const PatchPair& pair, double tolerance) const
{
  // A radiosity moves with its row's error, not with each entry's: letting every pair
  // err by (t / 2)(|F| + 1 / n) keeps a row's sum of errors below t (its factors sum to
  // at most 1), while the many small pairs of a fine mesh stop early. A pair with an
  // emitter keeps the relative criterion: the light it sends dominates what it lights.
  PairErrorBudget budget;
  budget.relative = tolerance;
  for (int c = 0; c < TheScene.channels(); ++c)
  {
    if (pair.from->emission[c] > 0 || pair.to->emission[c] > 0)
    {
      return budget;
    }
  }
  budget.floor = 0.5 * tolerance / static_cast<double>(TheScene.patches().size());
  return budget;
}

PairFactor Transport::contourPair(const PatchPair& pair, int receiver, VisibilityStats& stats) const
{
  // Nothing in between: the double contour integral, exact for touching and near pairs.
  ++stats.contourPairs;
  const ContourResult c = contourFactor(pair);
  const double area = TheScene.patches()[receiver].area;
  return { c.areaFactor / area, c.error / area };
}

ContourResult Transport::contourFactor(const PatchPair& pair) const
{
  // The contour integral's outer quadrature need only be as fine as the pair may err: an
  // eighth of the pair's budget (in A F), set from a first guess of the factor (at the
  // integrated side's centroid) and checked against the result. Refined to rounding
  // level it costs a third of a Cornell box solve.
  const double area = pair.from->area;
  const PairErrorBudget& budget = pair.budget;
  auto tolerance = [&](double factor) {
    return 0.125 * area * (0.5 * budget.relative * std::fabs(factor) + budget.floor);
  };
  const double guess = pointToPatch(TheScene, pair.target, pair.from->centroid, pair.from->normal);
  ContourResult c =
    unoccludedAreaFactor(TheScene, pair.integrated, pair.target, &Cancelled, tolerance(guess));
  const double needed = tolerance(c.areaFactor / area);
  if (c.error > needed)
  {
    c = unoccludedAreaFactor(TheScene, pair.integrated, pair.target, &Cancelled, needed);
  }
  return c;
}

PairFactor Transport::quadraturePair(PatchPair& pair, int emitter, int receiver,
  PairScratch& scratch, VisibilityStats& stats) const
{
  const PairFactor f = Quadrature.integrate(pair, scratch, stats);
  Visibility.endPair(scratch.visibility, stats);
  if (pair.crowded)
  {
    ++stats.crowdedPairs;
  }
  if (pair.integrated == receiver)
  {
    return f;
  }
  // Reciprocity: F(receiver -> emitter) = A_e F(emitter -> receiver) / A_r.
  const double scale = TheScene.patches()[emitter].area / TheScene.patches()[receiver].area;
  return { f.value * scale, f.error * scale };
}

std::function<void()> Transport::abortPoll(const ProgressCallback& progress, double fraction) const
{
  if (!progress)
  {
    return {};
  }
  return [this, &progress, fraction] {
    if (!cancelled() && !progress(fraction))
    {
      cancel();
    }
  };
}

void Transport::formFactorsTo(int emitter, std::vector<float>& row, std::vector<float>& error,
  VisibilityStats& stats, const Executor& executor, const ProgressCallback& progress,
  double fraction, const std::vector<unsigned>* hidden, unsigned stamp) const
{
  const std::size_t n = TheScene.patches().size();
  row.assign(n, 0.0f);
  error.assign(n, 0.0f);
  std::mutex merge;
  parallelForPolling(executor, n, [&](std::size_t begin, std::size_t end) {
    VisibilityStats local;
    PairScratch scratch;
    for (std::size_t j = begin; j < end && !cancelled(); ++j)
    {
      if (hidden && (*hidden)[j] == stamp)
      {
        ++local.pairs;
        ++local.pairsInHiddenBlocks;
        continue; // row and error are 0 there already
      }
      const PairFactor f = pairFormFactor(emitter, static_cast<int>(j), PairTolerance, scratch, local);
      row[j] = static_cast<float>(f.value);
      error[j] = static_cast<float>(f.error);
    }
    std::lock_guard<std::mutex> lock(merge);
    stats.add(local);
  }, abortPoll(progress, fraction));
}

} // namespace sr
