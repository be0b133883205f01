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
  if (options.visibility != VisibilityMode::Shaft || n == 0)
  {
    return;
  }
  std::vector<Box> patchBoxes(n);
  for (int p = 0; p < n; ++p)
  {
    patchBoxes[p] = scene.patches()[p].box;
  }
  Clusters.build(std::move(patchBoxes), 4);
  // Tasks: open clusters breadth first until there are enough to keep every thread busy.
  ClusterTasks = { Bvh::root };
  for (std::size_t k = 0; k < ClusterTasks.size() && ClusterTasks.size() < 64;)
  {
    const BvhNode& node = Clusters.nodes()[ClusterTasks[k]];
    if (node.isLeaf())
    {
      ++k;
      continue;
    }
    ClusterTasks[k] = node.first;
    ClusterTasks.insert(ClusterTasks.begin() + k + 1, node.first + 1);
  }
}

bool Transport::behindEmitter(int emitter, const Box& box) const
{
  const Patch& e = TheScene.patches()[emitter];
  for (int c = 0; c < 8; ++c)
  {
    if (dot(e.normal, box.corner(c) - e.centroid) > TheScene.selfHitOffset())
    {
      return false;
    }
  }
  return true;
}

bool Transport::backFacing(int emitter, int receiver) const
{
  // Back-facing (or coplanar) when one box lies wholly on or behind the other's plane:
  // then no point of one sees the front of the other and no energy moves.
  const double eps = TheScene.selfHitOffset();
  auto behind = [&](const Patch& plane, const Patch& other) {
    for (int c = 0; c < 8; ++c)
    {
      if (dot(plane.normal, other.box.corner(c) - plane.centroid) > eps)
      {
        return false;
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
  const ShadowSegment s = makeShadowSegment(from, to, TheScene.selfHitOffset(), emitter, receiver);
  switch (Options.visibility)
  {
    case VisibilityMode::None: return false;
    case VisibilityMode::AllObjects: return occludedByAllObjects(TheScene, s);
    case VisibilityMode::Hierarchy: return occludedByHierarchy(TheScene, Hierarchy, s);
    case VisibilityMode::Shaft: return occludedByCandidates(TheScene, Hierarchy, list, s);
  }
  return false;
}

double Transport::pairFormFactor(int emitter, int receiver, CandidateList& list,
  VisibilityStats& stats, const CandidateList* clusterList) const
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
        if (clusterList)
        {
          refineCandidateList(shaft, Hierarchy, TheScene, emitter, receiver, *clusterList, list);
        }
        else
        {
          buildCandidateList(shaft, Hierarchy, TheScene, emitter, receiver, list);
        }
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
  if (!ClusterTasks.empty())
  {
    shootThroughClusters(emitter, row, stats, executor);
    return;
  }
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

void Transport::shootThroughClusters(
  int emitter, std::vector<float>& row, VisibilityStats& stats, const Executor& executor) const
{
  const CandidateList root{ { Candidate::Node, Bvh::root } };
  std::mutex merge;
  executor.parallelFor(ClusterTasks.size(), [&](std::size_t begin, std::size_t end) {
    VisibilityStats local;
    for (std::size_t t = begin; t < end; ++t)
    {
      visitCluster(emitter, ClusterTasks[t], root, row, local);
    }
    std::lock_guard<std::mutex> lock(merge);
    stats.add(local);
  });
}

void Transport::visitCluster(int emitter, int nodeIndex, const CandidateList& parent,
  std::vector<float>& row, VisibilityStats& stats) const
{
  const BvhNode& node = Clusters.nodes()[nodeIndex];
  if (behindEmitter(emitter, node.box))
  {
    // The whole cluster lies on or behind the emitter: every pair in it is back-facing.
    countBackFacing(emitter, nodeIndex, stats);
    return;
  }
  const Clock::time_point start = Clock::now();
  const Patch& e = TheScene.patches()[emitter];
  Shaft shaft = formShaft(e.box, node.box, TheScene.selfHitOffset());
  addReferencePlane(shaft, e.normal, e.centroid);
  CandidateList list;
  refineCandidateList(shaft, Hierarchy, TheScene, emitter, -1, parent, list, nullptr, true);
  ++stats.clusterShafts;
  stats.seconds += secondsSince(start);
  if (!node.isLeaf())
  {
    visitCluster(emitter, node.first, list, row, stats);
    visitCluster(emitter, node.first + 1, list, row, stats);
    return;
  }
  CandidateList scratch;
  for (int k = node.first; k < node.first + node.count; ++k)
  {
    const int j = Clusters.triangleOrder()[k];
    row[j] = static_cast<float>(pairFormFactor(emitter, j, scratch, stats, &list));
  }
}

void Transport::countBackFacing(int emitter, int nodeIndex, VisibilityStats& stats) const
{
  const BvhNode& node = Clusters.nodes()[nodeIndex];
  if (!node.isLeaf())
  {
    countBackFacing(emitter, node.first, stats);
    countBackFacing(emitter, node.first + 1, stats);
    return;
  }
  for (int k = node.first; k < node.first + node.count; ++k)
  {
    const int j = Clusters.triangleOrder()[k];
    if (j != emitter)
    {
      ++stats.pairs;
      ++stats.backFacingPairs;
    }
  }
}

} // namespace sr
