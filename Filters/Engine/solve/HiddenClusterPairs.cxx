#include "solve/HiddenClusterPairs.h"

#include "base/Executor.h"
#include "base/RayBox.h"
#include "scene/Bvh.h"
#include "scene/ConvexSolids.h"
#include "scene/PlanarFaces.h"
#include "scene/Scene.h"
#include "solve/ClusterShaftProof.h"
#include "solve/Distribution.h"
#include "solve/Links.h"
#include "transport/Transport.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <utility>

namespace sr
{
namespace
{

// Facing pairs of patches in the sample that decides whether the walk is worth its cost.
constexpr int SampleSize = 1024;
// Processes share the walks in blocks of this many, dealt in turn.
constexpr std::size_t TaskBlock = 8;

// The scene's blockers as the proof reads them, one item each: a convex solid whole (what
// its faces close, it closes), else a merged planar face, else a patch; each stands for
// itself through one of its triangles, and its box holds all of them. A segment then
// opens a few items where it would open every triangle of every building it passes.
struct Blockers
{
  Bvh bvh;                ///< over the items' boxes
  WideBvh wide;           ///< the same, four children a node, for the segments' walks
  std::vector<int> shown; ///< per item: the triangle that stands for it

  Blockers(const Scene& scene, const Bvh& triangles, const ConvexSolids& solids)
  {
    const PlanarFaces& faces = scene.planarFaces();
    const int solidCount = solids.size(), faceCount = std::max(0, faces.size());
    std::vector<int> itemOf(std::size_t(solidCount + faceCount) + scene.patches().size(), -1);
    std::vector<Box> boxes;
    const std::vector<Box>& triangleBoxes = triangles.triangleBoxes();
    for (int t = 0; t < int(scene.triangles().size()); ++t)
    {
      const int patch = scene.triangles()[t].patch;
      const int solid = solids.solidOfPatch.empty() ? -1 : solids.solidOfPatch[patch];
      const int face = faces.faceOfPatch[patch];
      const std::size_t key = solid >= 0 ? std::size_t(solid)
        : face >= 0                      ? std::size_t(solidCount + face)
                                         : std::size_t(solidCount + faceCount + patch);
      if (itemOf[key] < 0)
      {
        itemOf[key] = int(shown.size());
        shown.push_back(t);
        boxes.push_back(triangleBoxes[t]);
      }
      else
      {
        boxes[itemOf[key]].expand(triangleBoxes[t]);
      }
    }
    bvh.build(std::move(boxes), 2);
    wide.build(bvh.nodes());
  }

  // Appends to `out` the triangle standing for each item whose box the segment from
  // `from` (1 / its direction `inv`) meets within [0, 1], in the binary hierarchy's walk
  // order (right child first), four boxes a step through the wide one: a node's lanes hold
  // its descendants left to right, so the last pushed is walked first, and a leaf's items
  // are taken when it is popped. `stack` holds a wide node's index, or -1 - (4 node +
  // lane) for a leaf lane.
  void alongSegment(const Vec3& from, const Vec3& inv, std::vector<int>& stack, std::vector<int>& out) const
  {
    const std::vector<BvhNode>& nodes = bvh.nodes();
    if (nodes.empty() || !intersectBox(from, inv, nodes[Bvh::root].box, 0.0, 1.0))
    {
      return;
    }
    if (wide.nodes.empty())
    {
      itemsOfLeaf(nodes[Bvh::root].first, nodes[Bvh::root].count, from, inv, out); // the root a leaf
      return;
    }
    stack.assign(1, 0);
    while (!stack.empty())
    {
      const int entry = stack.back();
      stack.pop_back();
      if (entry < 0)
      {
        const WideNode& node = wide.nodes[(-1 - entry) / WideNode::Width];
        const int lane = (-1 - entry) % WideNode::Width;
        itemsOfLeaf(node.first[lane], node.count[lane], from, inv, out);
        continue;
      }
      const WideNode& node = wide.nodes[entry];
      const int hit = laneBoxesHit(node, from, inv, 0.0, 1.0);
      for (int k = 0; k < WideNode::Width; ++k)
      {
        if ((hit >> k) & 1)
        {
          stack.push_back(node.count[k] == 0 ? node.first[k] : -1 - (WideNode::Width * entry + k));
        }
      }
    }
  }

  // The items of leaf entries [first, first + count) whose boxes the segment meets.
  void itemsOfLeaf(int first, int count, const Vec3& from, const Vec3& inv, std::vector<int>& out) const
  {
    const std::vector<Box>& boxes = bvh.triangleBoxes();
    const std::vector<int>& order = bvh.triangleOrder();
    for (int k = first; k < first + count; ++k)
    {
      if (intersectBox(from, inv, boxes[order[k]], 0.0, 1.0))
      {
        out.push_back(shown[order[k]]);
      }
    }
  }
};

// What one walk down from a pair of sibling clusters needs: the scene's pieces, and its
// own scratch (one a range of the parallel loop).
struct Walk
{
  const Scene& scene;
  const ClusterTree& tree;
  const Blockers& blockers;
  const ConvexSolids& solids;
  const std::vector<int>& position;
  const std::function<bool()>& cancelled;
  ClusterProofScratch proof;
  std::vector<int> stack;
  std::vector<std::pair<int, int>> pending;
  HiddenClusterStats stats;

  const ClusterNode& node(int id) const { return tree.nodes()[id]; }

  // Whether one blocker or one convex solid crosses every segment between the two
  // clusters' boxes. Whatever does crosses the segment between their centres too: the
  // blockers whose boxes that segment meets are the only ones tried, where a shaft's
  // candidate list would hold hundreds.
  bool closed(const ClusterNode& a, const ClusterNode& b)
  {
    ++stats.tried;
    const Vec3 from = a.box.center(), to = b.box.center();
    const Vec3 dir = to - from;
    const Vec3 inv{ 1.0 / dir.x, 1.0 / dir.y, 1.0 / dir.z };
    proof.triangles.clear();
    blockers.alongSegment(from, inv, stack, proof.triangles);
    const LinkMembers members{ &position, a.first, a.count, b.first, b.count };
    return boxesSeparated(scene, proof.triangles, solids, members, a.box, b.box,
      tree.members()[b.first], proof);
  }

  // One step under clusters a and b (a != b, neither holding the other): their block is
  // hidden (appended to `out`), or left to its pairs, or split on its larger side into
  // the two pairs appended to `next`.
  void step(int a, int b, std::vector<std::pair<int, int>>& out, std::vector<std::pair<int, int>>& next)
  {
    const ClusterNode& na = node(a);
    const ClusterNode& nb = node(b);
    if (cancelled && cancelled())
    {
      return;
    }
    const double bound = factorUpperBound(na, nb);
    if (bound == 0)
    {
      return; // no member faces the other: each pair's facing test says so for less
    }
    if (bound < std::numeric_limits<double>::infinity() && closed(na, nb))
    {
      out.emplace_back(a, b);
      ++stats.blocks;
      stats.pairs += std::int64_t(na.count) * nb.count;
      return;
    }
    if (!na.leaf() && (nb.leaf() || na.size() >= nb.size()))
    {
      next.emplace_back(na.left, b);
      next.emplace_back(na.right, b);
    }
    else if (!nb.leaf())
    {
      next.emplace_back(a, nb.left);
      next.emplace_back(a, nb.right);
    }
  }

  // Every step under clusters a and b, depth first.
  void visit(int a, int b, std::vector<std::pair<int, int>>& out)
  {
    pending.assign(1, { a, b });
    while (!pending.empty())
    {
      const std::pair<int, int> pair = pending.back();
      pending.pop_back();
      step(pair.first, pair.second, out, pending);
    }
  }
};

// The share of a fixed sample of facing pairs of patches (SampleSize at most, drawn by a
// fixed sequence: the same on every run) that the proof closes one by one.
double closedShareOfSample(Walk& walk, const Scene& scene, const ClusterTree& tree)
{
  const std::uint64_t n = scene.patches().size();
  std::uint64_t state = 0x9E3779B97F4A7C15ull;
  auto draw = [&]() {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return int((state >> 33) % n);
  };
  int tried = 0, closed = 0;
  for (int k = 0; k < 16 * SampleSize && tried < SampleSize; ++k)
  {
    const int i = draw(), j = draw();
    if (i == j || Transport::backFacing(scene, i, j))
    {
      continue;
    }
    const ClusterNode& a = tree.nodes()[tree.leafOf()[i]];
    const ClusterNode& b = tree.nodes()[tree.leafOf()[j]];
    const double bound = factorUpperBound(a, b);
    if (!(bound > 0 && bound < std::numeric_limits<double>::infinity()))
    {
      continue;
    }
    ++tried;
    closed += walk.closed(a, b) ? 1 : 0;
  }
  return tried > 0 ? double(closed) / tried : 0.0;
}

} // namespace

HiddenClusterPairs::HiddenClusterPairs(const Scene& scene, const Executor& executor,
  const std::function<void()>& poll, const std::function<bool()>& cancelled,
  const RadiosityOptions::Distribution* distribution)
{
  Tree.build(scene);
  const std::size_t n = scene.patches().size();
  HiddenFrom.assign(Tree.nodes().size(), {});
  if (n < 2)
  {
    return;
  }
  Bvh bvh;
  bvh.build(scene);
  const ConvexSolids solids = findConvexSolids(scene, bvh);
  const Blockers blockers(scene, bvh, solids);
  std::vector<int> position(n);
  for (std::size_t p = 0; p < n; ++p)
  {
    position[p] = Tree.nodes()[Tree.leafOf()[p]].first;
  }
  // One walk on this thread: the sample's proofs, then the largest blocks' steps.
  Walk serial{ scene, Tree, blockers, solids, position, cancelled, {}, {}, {}, {} };
  const double share = closedShareOfSample(serial, scene, Tree);
  Stats.sampleClosedShare = share;
  if (!(share >= MinimumSampleShare))
  {
    Stats.tried = Stats.triedHere = serial.stats.tried;
    return;
  }
  // Every pair of patches lies under exactly one pair of sibling clusters (the two
  // children of the deepest cluster holding both): the walks start from those. The
  // largest blocks are stepped through here, one thread, so that the walks left for the
  // threads are of like sizes (the root's two halves alone hold a quarter of the pairs).
  const std::int64_t all = std::int64_t(n) * std::int64_t(n - 1) / 2;
  const std::int64_t large = std::max<std::int64_t>(1, all / 4096);
  std::vector<std::pair<int, int>> first, tasks, next;
  for (const ClusterNode& p : Tree.nodes())
  {
    if (!p.leaf())
    {
      first.emplace_back(p.left, p.right);
    }
  }
  std::vector<std::pair<int, int>> blocks;
  while (!first.empty())
  {
    next.clear();
    for (const std::pair<int, int>& t : first)
    {
      const std::int64_t pairs = std::int64_t(Tree.nodes()[t.first].count) * Tree.nodes()[t.second].count;
      if (pairs > large)
      {
        serial.step(t.first, t.second, blocks, next);
      }
      else
      {
        tasks.push_back(t);
      }
    }
    first.swap(next);
  }
  // This process's walks: all of them, or its blocks of them dealt in turn.
  const RadiosityOptions::Distribution single;
  const RadiosityOptions::Distribution& d = distribution ? *distribution : single;
  std::vector<std::size_t> here;
  for (std::size_t k = 0; k < tasks.size(); ++k)
  {
    if (isMine(k, TaskBlock, d))
    {
      here.push_back(k);
    }
  }
  std::vector<std::vector<std::pair<int, int>>> found(tasks.size());
  std::vector<HiddenClusterStats> perTask(tasks.size());
  parallelForPolling(executor, here.size(), [&](std::size_t begin, std::size_t end) {
    Walk walk{ scene, Tree, blockers, solids, position, cancelled, {}, {}, {}, {} };
    for (std::size_t h = begin; h < end; ++h)
    {
      const std::size_t k = here[h];
      walk.stats = {};
      walk.visit(tasks[k].first, tasks[k].second, found[k]);
      perTask[k] = walk.stats;
    }
  }, poll);
  found.push_back(std::move(blocks));
  perTask.push_back(serial.stats);
  for (std::size_t k = 0; k < found.size(); ++k)
  {
    for (const std::pair<int, int>& block : found[k])
    {
      HiddenFrom[block.first].push_back(block.second);
      HiddenFrom[block.second].push_back(block.first);
    }
    Stats.tried += perTask[k].tried;
    Stats.blocks += perTask[k].blocks;
    Stats.pairs += perTask[k].pairs;
  }
  Stats.triedHere = Stats.tried;
  if (isDistributed(d))
  {
    shareBlocks(d, found, perTask);
  }
}

// The other processes' walks' blocks and counts, summed in: first how many blocks each
// found (and the counts), then the blocks, each process's in its own stretch of one
// buffer (a block as one number: its first cluster * nodes + its second, exact below 2^53).
// This process's own are already in; the sample's and the largest blocks' (walked by
// every process) are counted once.
void HiddenClusterPairs::shareBlocks(const RadiosityOptions::Distribution& d,
  const std::vector<std::vector<std::pair<int, int>>>& found,
  const std::vector<HiddenClusterStats>& perTask)
{
  const std::size_t ranks = static_cast<std::size_t>(d.ranks), rank = static_cast<std::size_t>(d.rank);
  const std::size_t walks = found.size() - 1; // the last: the largest blocks, every process's
  std::vector<double> head(ranks + 3, 0.0);
  for (std::size_t k = 0; k < walks; ++k)
  {
    head[rank] += double(found[k].size());
    head[ranks] += double(perTask[k].tried);
    head[ranks + 1] += double(perTask[k].blocks);
    head[ranks + 2] += double(perTask[k].pairs);
  }
  d.sum(head.data(), head.size());
  std::size_t total = 0, offset = 0;
  for (std::size_t r = 0; r < ranks; ++r)
  {
    offset += r < rank ? static_cast<std::size_t>(head[r]) : 0;
    total += static_cast<std::size_t>(head[r]);
  }
  const std::int64_t nodes = std::int64_t(Tree.nodes().size());
  std::vector<double> all(total, 0.0);
  std::size_t at = offset;
  for (std::size_t k = 0; k < walks; ++k)
  {
    for (const std::pair<int, int>& block : found[k])
    {
      all[at++] = double(std::int64_t(block.first) * nodes + block.second);
    }
  }
  d.sum(all.data(), all.size());
  for (std::size_t r = 0, start = 0; r < ranks; start += static_cast<std::size_t>(head[r]), ++r)
  {
    if (r == rank)
    {
      continue; // already in
    }
    for (std::size_t k = start; k < start + static_cast<std::size_t>(head[r]); ++k)
    {
      const std::int64_t code = static_cast<std::int64_t>(all[k]);
      const int a = int(code / nodes), b = int(code % nodes);
      HiddenFrom[a].push_back(b);
      HiddenFrom[b].push_back(a);
    }
  }
  const HiddenClusterStats& everyProcess = perTask.back();
  Stats.tried = everyProcess.tried + std::int64_t(head[ranks]);
  Stats.blocks = everyProcess.blocks + std::int64_t(head[ranks + 1]);
  Stats.pairs = everyProcess.pairs + std::int64_t(head[ranks + 2]);
}

void HiddenClusterPairs::markHidden(int patch, std::vector<unsigned>& hidden, unsigned stamp) const
{
  for (int k = Tree.leafOf()[patch]; k >= 0; k = Tree.nodes()[k].parent)
  {
    for (const int other : HiddenFrom[k])
    {
      const ClusterNode& o = Tree.nodes()[other];
      for (int m = o.first; m < o.first + o.count; ++m)
      {
        hidden[Tree.members()[m]] = stamp;
      }
    }
  }
}

std::unique_ptr<HiddenClusterPairs> findHiddenBlocks(const Scene& scene, const Transport& transport,
  const RadiosityOptions& options, const Executor& executor, const ProgressCallback& progress,
  const RadiosityOptions::Distribution* distribution)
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

} // namespace sr
