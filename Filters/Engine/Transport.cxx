#include "Transport.h"

#include "Executor.h"
#include "FormFactor.h"
#include "ShadowRay.h"

#include <chrono>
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

// Form factor from point p (normal n) to the whole emitter patch, unoccluded.
double pointToPatch(const Scene& scene, const Patch& emitter, const Vec3& p, const Vec3& n)
{
  double f = 0;
  for (int t = emitter.firstTriangle; t < emitter.firstTriangle + emitter.triangleCount; ++t)
  {
    f += pointToTriangle(p, n, scene.vertex(t, 0), scene.vertex(t, 1), scene.vertex(t, 2), emitter.normal);
  }
  return f;
}

} // namespace

Transport::Transport(const Scene& scene, const RadiosityOptions& options)
  : TheScene(scene)
  , Options(options)
{
  Hierarchy.build(scene);
  const int n = static_cast<int>(scene.patches().size());
  ReceiverPoints.resize(n);
  EmitterPoints.resize(n);
  for (int p = 0; p < n; ++p)
  {
    ReceiverPoints[p] = receiverSamplePoints(scene, p, options.receiverSamples);
    EmitterPoints[p] = emitterSamples(scene, p, options.emitterSamples);
  }
}

bool Transport::backFacing(int emitter, int receiver) const
{
  // Back-facing (or coplanar) when one patch lies wholly on or behind the other's plane:
  // then no point of one sees the front of the other and no energy moves. The corners
  // tested are the patch's own vertices: a tilted patch's box sticks out of its plane.
  const double eps = TheScene.selfHitOffset();
  auto behind = [&](const Patch& plane, const Patch& other) {
    for (int t = other.firstTriangle; t < other.firstTriangle + other.triangleCount; ++t)
    {
      for (int c = 0; c < 3; ++c)
      {
        if (dot(plane.normal, TheScene.vertex(t, c) - plane.centroid) > eps)
        {
          return false;
        }
      }
    }
    return true;
  };
  const Patch& e = TheScene.patches()[emitter];
  const Patch& r = TheScene.patches()[receiver];
  return behind(e, r) || behind(r, e);
}

bool Transport::occluded(
  const Vec3& from, const Vec3& to, int emitter, int receiver, CandidateList& list) const
{
  const ShadowSegment s = makeShadowSegment(from, TheScene.patches()[receiver].normal, to,
    TheScene.patches()[emitter].normal, TheScene.selfHitOffset(), emitter, receiver);
  switch (Options.visibility)
  {
    case VisibilityMode::None: return false;
    case VisibilityMode::AllObjects: return occludedByAllObjects(TheScene, s);
    case VisibilityMode::Hierarchy: return occludedByHierarchy(TheScene, Hierarchy, s);
    case VisibilityMode::Shaft: return occludedByCandidates(TheScene, Hierarchy, list, s);
  }
  return false;
}

double Transport::pairFormFactor(
  int emitter, int receiver, CandidateList& list, VisibilityStats& stats) const
{
  if (emitter == receiver)
  {
    return 0;
  }
  ++stats.pairs;
  if (backFacing(emitter, receiver))
  {
    ++stats.backFacingPairs;
    return 0;
  }
  const Patch& e = TheScene.patches()[emitter];
  const Patch& r = TheScene.patches()[receiver];
  const std::vector<SamplePoint>& targets = EmitterPoints[emitter];
  const bool disk = Options.kernel == FormFactorKernel::Disk;
  const bool casts = Options.visibility != VisibilityMode::None;
  bool shaftReady = false, shaftEmpty = false;
  double total = 0;
  for (const SamplePoint& s : ReceiverPoints[receiver])
  {
    const double unoccluded = disk ? 1.0 : pointToPatch(TheScene, e, s.position, r.normal);
    if (unoccluded <= 0)
    {
      continue; // nothing to see from here: no ray is worth casting
    }
    double seen = 0;
    int considered = 0;
    const Clock::time_point start = Clock::now(); // one clock per sample point, not per ray
    for (const SamplePoint& q : targets)
    {
      const Vec3 d = q.position - s.position;
      const double term = disk
        ? diskFormFactor(s.position, r.normal, q.position, e.normal, e.area * q.weight)
        : (dot(r.normal, d) > 0 && dot(e.normal, d) < 0 ? 1.0 : 0.0);
      if (term <= 0)
      {
        continue; // the sample is behind one of the two surfaces
      }
      ++considered;
      if (casts && !shaftReady && Options.visibility == VisibilityMode::Shaft)
      {
        // Built only now that a ray is certain: pairs that need no ray build no shaft.
        const Shaft shaft = formPatchShaft(e, r, TheScene.selfHitOffset());
        buildCandidateList(shaft, Hierarchy, TheScene, emitter, receiver, list);
        shaftReady = true;
        shaftEmpty = list.empty();
        ++stats.shaftsBuilt;
        stats.shaftsEmpty += shaftEmpty ? 1 : 0;
        stats.candidates += static_cast<std::int64_t>(list.size());
      }
      bool blocked = false;
      if (casts && !shaftEmpty)
      {
        ++stats.raysCast;
        blocked = occluded(s.position, q.position, emitter, receiver, list);
      }
      seen += blocked ? 0.0 : term;
    }
    if (casts)
    {
      stats.seconds += secondsSince(start);
    }
    // Disk: the sum of the visible samples' factors. Exact kernel: the exact factor times
    // the visible fraction of the samples in front (all visible if none is in front).
    const double value = disk ? seen : (considered > 0 ? unoccluded * seen / considered : unoccluded);
    total += s.weight * value;
  }
  return total;
}

void Transport::formFactorsTo(
  int emitter, std::vector<float>& row, VisibilityStats& stats, const Executor& executor) const
{
  const std::size_t n = TheScene.patches().size();
  row.assign(n, 0.0f);
  std::mutex merge;
  executor.parallelFor(n, [&](std::size_t begin, std::size_t end) {
    VisibilityStats local;
    CandidateList list;
    for (std::size_t j = begin; j < end; ++j)
    {
      row[j] = static_cast<float>(pairFormFactor(emitter, static_cast<int>(j), list, local));
    }
    std::lock_guard<std::mutex> lock(merge);
    stats.add(local);
  });
}

} // namespace sr
