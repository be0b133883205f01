#include "solve/HierarchicalSolver.h"

#include "base/Executor.h"
#include "scene/Bvh.h"
#include "scene/ClusterTree.h"
#include "scene/ConvexSolids.h"
#include "solve/Distribution.h"
#include "solve/GatheringSolver.h"
#include "solve/LinkEstimate.h"
#include "solve/Links.h"
#include "transport/Transport.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <functional>
#include <limits>
#include <mutex>
#include <unordered_map>

namespace sr
{
namespace
{

// Processes share the pair integrals and the link estimates in blocks of this many.
constexpr std::size_t ShareBlock = 16;
// The counters a link's estimate adds to.
constexpr std::int64_t HierarchyStats::*EstimateCounters[] = { &HierarchyStats::shaftsEmpty,
  &HierarchyStats::shaftsBlocked, &HierarchyStats::shaftsPartial,
  &HierarchyStats::shaftsProvenBlocked, &HierarchyStats::shaftsProvenBySolid,
  &HierarchyStats::facingAway, &HierarchyStats::shadowRays };
// Refine-and-solve rounds at most: each either splits links or tightens eps.
constexpr int MaxPasses = 24;
// Times eps is tightened (by 4) while the solved error stays above the target.
constexpr int MaxTightenings = 6;
// The cluster links' share of the power error, relative to TargetError, below which
// tightening eps stops.
constexpr double ClusterShareOfTarget = 0.25;

// Links are kept in chunks (a deque): a vector of millions of links, grown by doubling,
// held the old copy and the new one at once, a third more than the links themselves at
// the peak, and the budget counts links, not their copies.
using LinkList = std::deque<Link>;

struct PairEntry
{
  PairFactor f; ///< F(a -> b) for the key's a < b
};

// A child link's level (for the counts by level only): held at the top of its range by a
// tree deeper than any the median splits make.
std::uint16_t deeper(std::uint16_t level, int by)
{
  return static_cast<std::uint16_t>(std::min<int>(level + by, std::numeric_limits<std::uint16_t>::max()));
}

std::uint64_t pairKey(int a, int b)
{
  return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
}

class HierarchicalSolve
{
public:
  HierarchicalSolve(const Scene& scene, const Transport& transport, const RadiosityOptions& options,
    const Executor& executor, const ProgressCallback& progress, RadiosityResult& result)
    : TheScene(scene)
    , TheTransport(transport)
    , Options(options)
    , Exec(executor)
    , Progress(progress)
    , Result(result)
    , Ch(scene.channels())
    , N(scene.patches().size())
  {
    Tree.build(scene);
    Hierarchy.build(scene);
    Solids = findConvexSolids(scene, Hierarchy);
    Closed = rowsSumToOne(scene, options);
    result.provenClosed = Closed;
    Shared = isDistributed(options.distribution);
    MemberPosition.resize(N);
    for (std::size_t p = 0; p < N; ++p)
    {
      MemberPosition[p] = Tree.nodes()[Tree.leafOf()[p]].first;
    }
    const std::size_t nodes = Tree.nodes().size();
    B.assign(nodes * Ch, 0.0);
    Bmax.assign(nodes * Ch, 0.0);
    Bmin.assign(nodes * Ch, 0.0);
    MaxLinks = std::max<std::size_t>(16, options.formFactorCacheBytes / hierarchicalLinkBytes());
    // A node's largest member reflectance: what turns its irradiance error into radiosity
    // error (a black receiver's light error costs nothing).
    NodeRho.assign(nodes, 0.0);
    for (std::size_t k = nodes; k-- > 0;)
    {
      const ClusterNode& n = Tree.nodes()[k];
      if (n.leaf())
      {
        for (int c = 0; c < Ch; ++c)
        {
          NodeRho[k] = std::max(NodeRho[k], scene.patches()[Tree.members()[n.first]].reflectance[c]);
        }
      }
      else
      {
        NodeRho[k] = std::max(NodeRho[n.left], NodeRho[n.right]);
      }
    }
  }

  void run();

private:
  const ClusterNode& node(int id) const { return Tree.nodes()[id]; }
  int patchOf(int leaf) const { return Tree.members()[node(leaf).first]; }
  double senderLight(int s) const
  {
    double sum = 0;
    for (int c = 0; c < Ch; ++c)
    {
      sum += Bmax[s * Ch + c];
    }
    return sum;
  }

  void pullUp();
  double epsilon(double scale) const;
  bool refine(LinkList work, double eps, LinkList& accepted);
  bool evaluate(LinkList& fresh);
  /// With `probes` (one for each link of `which`), each link is probed first against `eps`.
  bool estimateAll(LinkList& links, const std::vector<std::size_t>& which,
    double eps = 0, std::vector<ProbeOutcome>* probes = nullptr);
  /// The radiosity-error energy a link's factor error `error` may cause.
  double energy(const Link& l, double error) const
  {
    const double light = senderLight(l.sender);
    const double spread = senderSpread(l.sender);
    return light > 0 && (error > 0 || spread > 0)
      ? NodeRho[l.receiver] * node(l.receiver).area * (error * light + l.factor * spread)
      : 0;
  }
  /// How far the members' radiosity spreads (summed over channels): a cluster sender's
  /// light is its area average, while each member sends its own.
  double senderSpread(int s) const
  {
    double sum = 0;
    for (int c = 0; c < Ch; ++c)
    {
      sum += Bmax[s * Ch + c] - Bmin[s * Ch + c];
    }
    return sum;
  }
  bool sweep(int& iterations);
  void gatherIrradiance(const std::vector<double>& x, std::vector<double>& leafH) const;
  /// With `clusterOnly`, the share of the cluster links alone (no pair integral, no residual).
  /// With `closedBound`, in a scene proven closed, the tighter of the plain bound and the
  /// one from the rows' known signed errors (for the report only: refinement keeps the
  /// plain one, whose slack covers link estimates that fall short).
  void errors(bool clusterOnly = false, bool closedBound = false);
  bool aborted();
  /// Whether the caller asked to stop. Shared with other processes, a stop waits for the
  /// next exchange (every process must reach it): the transport is cancelled, so the work
  /// up to it ends early, and false is returned.
  bool stopAsked();
  /// Shared: sums `values` (each process's own items, 0 elsewhere) across the processes,
  /// with whether any was cancelled. False, on every process alike, when one was.
  bool exchange(std::vector<double>& values);

  const Scene& TheScene;
  const Transport& TheTransport;
  const RadiosityOptions& Options;
  const Executor& Exec;
  const ProgressCallback& Progress;
  RadiosityResult& Result;
  const int Ch;
  const std::size_t N;
  ClusterTree Tree;
  Bvh Hierarchy;
  ConvexSolids Solids;
  std::vector<int> MemberPosition; ///< per patch: where it is in the tree's member order
  LinkEstimator Estimator{ TheScene, Tree, Hierarchy, Solids, MemberPosition };
  LinkList Links;
  std::unordered_map<std::uint64_t, PairEntry> Pairs;
  std::vector<double> B, Bmax, Bmin; ///< per node and channel: area average, largest and smallest member
  std::vector<double> NodeRho;  ///< per node: largest member reflectance
  std::vector<double> LastChange; ///< per patch and channel: the last sweep's |residual|
  std::size_t MaxLinks = 0;
  double Fraction = 0;
  bool Closed = false; ///< the scene is proven closed: every leaf's factors sum to 1
  bool Shared = false; ///< other processes share the pair integrals and the estimates
};

// Node radiosity from the leaves' (already in B for the leaves): area averages and maxima,
// children before parents (a child's id is above its parent's).
void HierarchicalSolve::pullUp()
{
  const std::vector<ClusterNode>& nodes = Tree.nodes();
  for (std::size_t k = nodes.size(); k-- > 0;)
  {
    const ClusterNode& n = nodes[k];
    if (n.leaf())
    {
      for (int c = 0; c < Ch; ++c)
      {
        Bmax[k * Ch + c] = B[k * Ch + c];
        Bmin[k * Ch + c] = B[k * Ch + c];
      }
      continue;
    }
    for (int c = 0; c < Ch; ++c)
    {
      const double l = B[n.left * Ch + c], r = B[n.right * Ch + c];
      B[k * Ch + c] = (nodes[n.left].area * l + nodes[n.right].area * r) / n.area;
      Bmax[k * Ch + c] = std::max(Bmax[n.left * Ch + c], Bmax[n.right * Ch + c]);
      Bmin[k * Ch + c] = std::min(Bmin[n.left * Ch + c], Bmin[n.right * Ch + c]);
    }
  }
}

// eps = scale * TargetError * (1 - rhoMax) * (sum A B) / patches: each link may make an
// energy error of a patch's share of the target, shrunk by the scattering that carries
// it further ((1 - rhoMax) kept at least 0.01, as the pair tolerance keeps it).
double HierarchicalSolve::epsilon(double scale) const
{
  double power = 0;
  for (int c = 0; c < Ch; ++c)
  {
    power += Tree.nodes()[ClusterTree::root].area * B[ClusterTree::root * Ch + c];
  }
  const double damping = std::max(0.01, 1 - TheScene.maxReflectance());
  return scale * Options.targetError * damping * power / double(N);
}

// Splits the links of `work` (and their children) while their energy error exceeds eps
// and the budget allows: first on the bound alone (a link whose bound moves less than eps
// is kept unestimated), then on the estimate's own error. What stays goes to `accepted`.
// Returns whether any link was split; false with Result.aborted on an abort.
bool HierarchicalSolve::refine(LinkList work, double eps, LinkList& accepted)
{
  HierarchyStats& stats = Result.hierarchy;
  bool split = false;
  LinkList next, undecided;
  auto splitLink = [&](const Link& l) {
    const ClusterNode& r = node(l.receiver);
    const ClusterNode& s = node(l.sender);
    const bool splitReceiver = !r.leaf() && (s.leaf() || r.size() >= s.size());
    const ClusterNode& parent = splitReceiver ? r : s;
    for (const int c : { parent.left, parent.right })
    {
      Link child;
      child.receiver = splitReceiver ? c : l.receiver;
      child.sender = splitReceiver ? l.sender : c;
      child.level = deeper(l.level, 1);
      next.push_back(child);
    }
    ++stats.refinements;
    split = true;
  };
  auto budgetLeft = [&]() {
    return Links.size() + work.size() + accepted.size() + next.size() + undecided.size() + 4 <= MaxLinks;
  };
  while (!work.empty())
  {
    next.clear();
    undecided.clear();
    for (const Link& l : work)
    {
      const ClusterNode& r = node(l.receiver);
      if (l.receiver == l.sender)
      {
        if (r.leaf())
        {
          continue; // a planar patch does not light itself
        }
        // Light moves between a cluster's own members: a self-link always splits.
        for (const int a : { r.left, r.right })
        {
          for (const int b : { r.left, r.right })
          {
            Link child;
            child.receiver = a;
            child.sender = b;
            child.level = deeper(l.level, 2);
            next.push_back(child);
          }
        }
        ++stats.refinements;
        split = true;
        continue;
      }
      Link link = l;
      const bool leaves = r.leaf() && node(l.sender).leaf();
      link.upper = boundAsStored(factorUpperBound(r, node(l.sender)));
      if (link.upper == 0)
      {
        ++stats.facingAway;
        continue;
      }
      if (leaves && (!std::isfinite(link.upper) || l.leafPair))
      {
        // Touching (nothing bounds the directions), or its estimate was not good enough:
        // the transport's pair integral.
        link.leafPair = true;
        accepted.push_back(link);
        continue;
      }
      if (energy(link, link.upper) <= eps)
      {
        accepted.push_back(link); // the bound alone keeps it
      }
      else if (!budgetLeft())
      {
        stats.stoppedByBudget = true;
        accepted.push_back(link);
      }
      else if (!std::isfinite(link.upper))
      {
        splitLink(link); // boxes touching: nothing bounds the directions
      }
      else
      {
        undecided.push_back(link);
      }
    }
    // The estimates of this level's undecided links, in parallel, each into its own slot.
    std::vector<std::size_t> fresh;
    for (std::size_t k = 0; k < undecided.size(); ++k)
    {
      if (!undecided[k].evaluated)
      {
        fresh.push_back(k);
      }
    }
    // Geometry first: a link whose open estimate (no shaft, no rays) already errs too
    // much splits without its shaft being formed. Only a link kept is estimated whole,
    // from the same unoccluded factors.
    std::vector<ProbeOutcome> outcome;
    if (!estimateAll(undecided, fresh, eps, &outcome))
    {
      return false;
    }
    std::vector<char> splitOnGeometry(undecided.size(), 0);
    std::vector<char> facingAway(undecided.size(), 0);
    for (std::size_t f = 0; f < fresh.size(); ++f)
    {
      facingAway[fresh[f]] = outcome[f] == ProbeOutcome::FacingAway;
      splitOnGeometry[fresh[f]] = outcome[f] == ProbeOutcome::SplitOnGeometry;
      stats.facingAway += facingAway[fresh[f]];
    }
    for (std::size_t k = 0; k < undecided.size(); ++k)
    {
      Link& l = undecided[k];
      if (facingAway[k])
      {
        continue;
      }
      const bool leaves = node(l.receiver).leaf() && node(l.sender).leaf();
      if (leaves && energy(l, l.error) > eps)
      {
        // Two input patches whose estimate errs too much: the pair integral.
        l.leafPair = true;
        l.evaluated = false;
        accepted.push_back(l);
      }
      else if (energy(l, l.error) > eps && budgetLeft())
      {
        stats.geometrySplits += splitOnGeometry[k];
        splitLink(l);
      }
      else
      {
        stats.stoppedByBudget = stats.stoppedByBudget || energy(l, l.error) > eps;
        accepted.push_back(l);
      }
    }
    std::swap(work, next);
  }
  return split;
}

// Evaluates fresh links: the pair integrals not yet known (each unordered pair once, in
// parallel, each into its own slot), then the cluster links' estimates (the same).
// Returns false on an abort.
bool HierarchicalSolve::evaluate(LinkList& fresh)
{
  std::vector<std::uint64_t> missing;
  for (Link& l : fresh)
  {
    if (!l.leafPair)
    {
      continue;
    }
    const int a = patchOf(l.receiver), b = patchOf(l.sender);
    const std::uint64_t key = pairKey(std::min(a, b), std::max(a, b));
    if (Pairs.emplace(key, PairEntry{}).second)
    {
      missing.push_back(key);
    }
  }
  std::vector<PairFactor> computed(missing.size());
  // In blocks of ShareBlock pairs, each with scratch (and shadow cache) of its own, so
  // that neither the values nor the counters depend on which thread or process took it.
  // Shared: this process's blocks only, the others' summed in after.
  std::vector<std::size_t> here;
  for (std::size_t k = 0; k < missing.size(); k += ShareBlock)
  {
    if (isMine(k, ShareBlock, Options.distribution))
    {
      here.push_back(k);
      Result.pairsHere += std::int64_t(std::min(ShareBlock, missing.size() - k));
    }
  }
  // Each block's counters apart, added in block order: their sums (pairError) then do
  // not depend on which thread ended first.
  std::vector<VisibilityStats> perBlock(here.size());
  parallelForPolling(Exec, here.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t h = begin; h < end && !TheTransport.cancelled(); ++h)
    {
      PairScratch scratch;
      for (std::size_t k = here[h]; k < std::min(here[h] + ShareBlock, missing.size()); ++k)
      {
        const int a = int(missing[k] >> 32), b = int(missing[k] & 0xffffffffu);
        // F(a -> b): b is the emitter, a the receiver.
        computed[k] = TheTransport.pairFormFactor(b, a, TheTransport.pairTolerance(), scratch, perBlock[h]);
      }
    }
  }, TheTransport.abortPoll(Progress, Fraction));
  VisibilityStats mine;
  VisibilityStats& into = Shared ? mine : Result.visibility;
  for (const VisibilityStats& block : perBlock)
  {
    into.add(block);
  }
  if (Shared)
  {
    // Per pair its factor and error; per block its summed pair errors, added in block
    // order after (as one process adds them: doubles, whose sum depends on order); then
    // the other counters.
    const std::size_t blocks = (missing.size() + ShareBlock - 1) / ShareBlock;
    std::vector<double> values(2 * missing.size() + 2 * blocks, 0.0);
    for (std::size_t h = 0; h < here.size(); ++h)
    {
      const std::size_t first = here[h];
      for (std::size_t k = first; k < std::min(first + ShareBlock, missing.size()); ++k)
      {
        values[2 * k] = computed[k].value;
        values[2 * k + 1] = computed[k].error;
      }
      values[2 * missing.size() + 2 * (first / ShareBlock)] = perBlock[h].pairError;
      values[2 * missing.size() + 2 * (first / ShareBlock) + 1] = perBlock[h].pairErrorShortOfTarget;
    }
    mine.pairError = mine.pairErrorShortOfTarget = 0;
    const std::vector<double> counters = packStats(mine);
    values.insert(values.end(), counters.begin(), counters.end());
    if (!exchange(values))
    {
      return false;
    }
    for (std::size_t k = 0; k < missing.size(); ++k)
    {
      computed[k] = PairFactor{ values[2 * k], values[2 * k + 1] };
    }
    const std::size_t sums = 2 * missing.size() + 2 * blocks;
    Result.visibility.add(unpackStats(std::vector<double>(values.begin() + sums, values.end())));
    for (std::size_t b = 0; b < blocks; ++b)
    {
      Result.visibility.pairError += values[2 * missing.size() + 2 * b];
      Result.visibility.pairErrorShortOfTarget += values[2 * missing.size() + 2 * b + 1];
    }
  }
  if (TheTransport.cancelled())
  {
    return false;
  }
  for (std::size_t k = 0; k < missing.size(); ++k)
  {
    Pairs[missing[k]].f = computed[k];
  }
  Result.hierarchy.leafPairIntegrations += std::int64_t(missing.size());
  const std::vector<Patch>& patches = TheScene.patches();
  std::vector<std::size_t> clusterLinks;
  for (std::size_t k = 0; k < fresh.size(); ++k)
  {
    Link& l = fresh[k];
    if (!l.leafPair)
    {
      if (!l.evaluated)
      {
        clusterLinks.push_back(k);
      }
      continue;
    }
    const int a = patchOf(l.receiver), b = patchOf(l.sender);
    const PairFactor& f = Pairs[pairKey(std::min(a, b), std::max(a, b))].f;
    // Stored as F(min -> max); the other way by reciprocity, A_a F(a -> b) = A_b F(b -> a).
    const double scale = a < b ? 1.0 : patches[b].area / patches[a].area;
    l.factor = f.value * scale;
    l.error = f.error * scale;
    l.upper = boundAsStored(l.factor + l.error);
    l.evaluated = true;
  }
  if (!estimateAll(fresh, clusterLinks))
  {
    return false;
  }
  for (const Link& l : fresh)
  {
    if (l.factor > 0 || l.error > 0)
    {
      Links.push_back(l);
    }
  }
  return true;
}

// The estimates of links[which[k]], in parallel, each into its own slot. False on an abort.
bool HierarchicalSolve::estimateAll(LinkList& links, const std::vector<std::size_t>& which,
  double eps, std::vector<ProbeOutcome>* probes)
{
  if (probes)
  {
    probes->assign(which.size(), ProbeOutcome::Whole);
  }
  // Shared: this process's blocks of the links only, the others' summed in after.
  std::vector<std::size_t> here;
  for (std::size_t k = 0; k < which.size(); ++k)
  {
    if (isMine(k, ShareBlock, Options.distribution))
    {
      here.push_back(k);
    }
  }
  Result.hierarchy.estimatesHere += std::int64_t(here.size());
  HierarchyStats mine;
  HierarchyStats& into = Shared ? mine : Result.hierarchy;
  std::mutex merge;
  parallelForPolling(Exec, here.size(), [&](std::size_t begin, std::size_t end) {
    HierarchyStats local;
    // The proof's stamps are sized to the scene: one scratch a thread, not one a chunk.
    thread_local LinkEstimateScratch scratch;
    const std::function<bool(const Link&)> splitsOpen = [&](const Link& l) { return energy(l, l.error) > eps; };
    for (std::size_t h = begin; h < end && !TheTransport.cancelled(); ++h)
    {
      const std::size_t k = here[h];
      Estimator.estimate(links[which[k]], scratch, local, splitsOpen, probes ? &(*probes)[k] : nullptr);
    }
    std::lock_guard<std::mutex> lock(merge);
    for (std::int64_t HierarchyStats::*c : EstimateCounters)
    {
      into.*c += local.*c;
    }
  }, TheTransport.abortPoll(Progress, Fraction));
  if (Shared)
  {
    // Per link what its estimate set (factor, error, bound, evaluated, the probe's
    // outcome), then the counters.
    constexpr std::size_t PerLink = 5;
    std::vector<double> values(PerLink * which.size(), 0.0);
    for (const std::size_t k : here)
    {
      const Link& l = links[which[k]];
      double* v = &values[PerLink * k];
      v[0] = l.factor;
      v[1] = l.error;
      v[2] = l.upper;
      v[3] = l.evaluated ? 1.0 : 0.0;
      v[4] = probes ? double(static_cast<int>((*probes)[k])) : 0.0;
    }
    for (std::int64_t HierarchyStats::*c : EstimateCounters)
    {
      values.push_back(double(mine.*c));
    }
    if (!exchange(values))
    {
      return false;
    }
    for (std::size_t k = 0; k < which.size(); ++k)
    {
      Link& l = links[which[k]];
      const double* v = &values[PerLink * k];
      l.factor = v[0];
      l.error = v[1];
      l.upper = static_cast<float>(v[2]); // a float sent as a double: exact
      l.evaluated = v[3] > 0;
      if (probes)
      {
        (*probes)[k] = static_cast<ProbeOutcome>(static_cast<int>(v[4]));
      }
    }
    std::size_t at = PerLink * which.size();
    for (std::int64_t HierarchyStats::*c : EstimateCounters)
    {
      Result.hierarchy.*c += static_cast<std::int64_t>(values[at++]);
    }
  }
  if (TheTransport.cancelled())
  {
    Result.aborted = true;
    return false;
  }
  return true;
}

// Irradiance per leaf patch from the links, senders at radiosity x (per node and channel,
// pulled up): gathered at each link's receiver, pushed down to the leaves.
void HierarchicalSolve::gatherIrradiance(const std::vector<double>& x, std::vector<double>& leafH) const
{
  const std::vector<ClusterNode>& nodes = Tree.nodes();
  std::vector<double> H(nodes.size() * Ch, 0.0);
  for (const Link& l : Links)
  {
    for (int c = 0; c < Ch; ++c)
    {
      H[l.receiver * Ch + c] += l.factor * x[l.sender * Ch + c];
    }
  }
  // Push: parents before children (ids grow downwards).
  for (std::size_t k = 1; k < nodes.size(); ++k)
  {
    for (int c = 0; c < Ch; ++c)
    {
      H[k * Ch + c] += H[nodes[k].parent * Ch + c];
    }
  }
  leafH.assign(N * Ch, 0.0);
  for (std::size_t i = 0; i < N; ++i)
  {
    const int leaf = Tree.leafOf()[i];
    for (int c = 0; c < Ch; ++c)
    {
      leafH[i * Ch + c] = H[leaf * Ch + c];
    }
  }
}

// Jacobi sweeps of gather and push-pull until the residual power, relative to the
// emitted power, is below the tolerance. Leaves the output's radiosity and irradiance in
// the result. Returns false on an abort.
bool HierarchicalSolve::sweep(int& iterations)
{
  const std::vector<Patch>& patches = TheScene.patches();
  double emitted = 0;
  for (const Patch& p : patches)
  {
    for (int c = 0; c < Ch; ++c)
    {
      emitted += p.area * p.emission[c];
    }
  }
  const double rhoMax = TheScene.maxReflectance();
  int limit = Options.maxIterations;
  if (limit <= 0)
  {
    const double sweeps = rhoMax > 0 ? std::ceil(std::log(Options.tolerance) / std::log(rhoMax)) : 1.0;
    limit = static_cast<int>(std::min(1e6, 100 + 2 * sweeps));
  }
  std::vector<double> H;
  LastChange.assign(N * Ch, 0.0);
  double residual = 1;
  for (int it = 0; it < limit; ++it)
  {
    gatherIrradiance(B, H);
    double change = 0;
    for (std::size_t i = 0; i < N; ++i)
    {
      const int leaf = Tree.leafOf()[i];
      for (int c = 0; c < Ch; ++c)
      {
        const double updated = patches[i].emission[c] + patches[i].reflectance[c] * H[i * Ch + c];
        const double d = updated - B[leaf * Ch + c];
        LastChange[i * Ch + c] = std::fabs(d);
        change += patches[i].area * std::fabs(d);
        B[leaf * Ch + c] = updated;
      }
    }
    pullUp();
    ++iterations;
    residual = emitted > 0 ? change / emitted : 0;
    Result.history.push_back({ iterations, 0.0, residual, Result.visibility.raysCast });
    if (stopAsked())
    {
      Result.aborted = true;
      return false;
    }
    if (residual <= Options.tolerance)
    {
      break;
    }
  }
  Result.residual = residual;
  Result.radiosity.assign(N * Ch, 0.0);
  Result.irradiance = H;
  for (std::size_t i = 0; i < N; ++i)
  {
    for (int c = 0; c < Ch; ++c)
    {
      Result.radiosity[i * Ch + c] = B[Tree.leafOf()[i] * Ch + c];
    }
  }
  return true;
}

// Per patch and channel: s = rho (sum over the links reaching the patch or a cluster
// holding it of error(F) * Bmax(sender)) + the last sweep's residual, then
// e = s + rho F e through the same links to 0.1%, with the rest of the geometric tail
// added. Row sums (of the factors the patch gathers through) with their errors.
void HierarchicalSolve::errors(bool clusterOnly, bool closedBound)
{
  const std::vector<Patch>& patches = TheScene.patches();
  const std::vector<ClusterNode>& nodes = Tree.nodes();
  std::vector<double> sNode(nodes.size() * Ch, 0.0), fSum(nodes.size(), 0.0), fErr(nodes.size(), 0.0);
  // In a scene proven closed, each leaf's links' factors sum to exactly 1 (the links
  // partition its senders; those dropped carry exactly nothing), so the summed signed
  // error D is known: the links' errors cannot sum below |D| (where they do, they are
  // scaled up to it), and about any radiosity c (the scene's mean here)
  //   |sum_l dF_l B_l| <= |D| |c| + sum_l |dF_l| |B_l - c|:
  // the errors' and the spreads' sums kept apart, and the errors' also about c.
  const bool about = Closed && closedBound && !clusterOnly;
  const std::size_t kept = about ? nodes.size() * Ch : 0;
  std::vector<double> sError(kept, 0.0), sErrorAbout(kept, 0.0), mean(Ch, 0.0);
  for (int c = 0; c < Ch && about; ++c)
  {
    mean[c] = B[ClusterTree::root * Ch + c];
  }
  for (const Link& l : Links)
  {
    fSum[l.receiver] += l.factor;
    fErr[l.receiver] += l.error;
    if (clusterOnly && l.leafPair)
    {
      continue;
    }
    for (int c = 0; c < Ch; ++c)
    {
      // The factor's error at the brightest member, and the members' own radiosity
      // against their average: |sum F_j B_j - F B| <= F (Bmax - Bmin).
      const double hi = Bmax[l.sender * Ch + c], lo = Bmin[l.sender * Ch + c];
      sNode[l.receiver * Ch + c] += l.error * hi + l.factor * (hi - lo);
      if (about)
      {
        sError[l.receiver * Ch + c] += l.error * hi;
        sErrorAbout[l.receiver * Ch + c] +=
          l.error * std::max(std::fabs(hi - mean[c]), std::fabs(lo - mean[c]));
      }
    }
  }
  for (std::size_t k = 1; k < nodes.size(); ++k)
  {
    fSum[k] += fSum[nodes[k].parent];
    fErr[k] += fErr[nodes[k].parent];
    for (int c = 0; c < Ch; ++c)
    {
      sNode[k * Ch + c] += sNode[nodes[k].parent * Ch + c];
      if (about)
      {
        sError[k * Ch + c] += sError[nodes[k].parent * Ch + c];
        sErrorAbout[k * Ch + c] += sErrorAbout[nodes[k].parent * Ch + c];
      }
    }
  }
  for (std::size_t k = 0; k < nodes.size() && about; ++k)
  {
    if (!nodes[k].leaf())
    {
      continue;
    }
    const double D = std::fabs(fSum[k] - 1);
    const double scale = fErr[k] > 0 ? std::max(1.0, D / fErr[k]) : 1.0;
    for (int c = 0; c < Ch; ++c)
    {
      const double spreads = sNode[k * Ch + c] - sError[k * Ch + c];
      // Links said exact whose factors still miss 1: that at the brightest.
      const double unseen = fErr[k] > 0 ? 0.0 : D * Bmax[ClusterTree::root * Ch + c];
      const double plain = scale * sError[k * Ch + c] + spreads + unseen;
      const double aboutMean = D * std::fabs(mean[c]) + scale * sErrorAbout[k * Ch + c] + spreads + unseen;
      sNode[k * Ch + c] = std::min(plain, aboutMean);
    }
  }
  std::vector<double> s(N * Ch);
  Result.rowSum.assign(N, 0.0);
  Result.rowSumError.assign(N, 0.0);
  for (std::size_t i = 0; i < N; ++i)
  {
    const int leaf = Tree.leafOf()[i];
    Result.rowSum[i] = fSum[leaf];
    Result.rowSumError[i] = fErr[leaf];
    for (int c = 0; c < Ch; ++c)
    {
      s[i * Ch + c] = patches[i].reflectance[c] * sNode[leaf * Ch + c] +
        (clusterOnly ? 0.0 : LastChange[i * Ch + c]);
    }
  }
  // e_{k+1} = s + rho G e_k from e_0 = s: every term adds, so it rises to the sum.
  std::vector<double> e = s, x(nodes.size() * Ch, 0.0), H;
  const double rhoMax = TheScene.maxReflectance();
  double tail = 0;
  for (int it = 0; it < 100000; ++it)
  {
    for (std::size_t i = 0; i < N; ++i)
    {
      for (int c = 0; c < Ch; ++c)
      {
        x[Tree.leafOf()[i] * Ch + c] = e[i * Ch + c];
      }
    }
    for (std::size_t k = nodes.size(); k-- > 0;)
    {
      if (!nodes[k].leaf())
      {
        for (int c = 0; c < Ch; ++c)
        {
          x[k * Ch + c] = (nodes[nodes[k].left].area * x[nodes[k].left * Ch + c] +
                            nodes[nodes[k].right].area * x[nodes[k].right * Ch + c]) / nodes[k].area;
        }
      }
    }
    gatherIrradiance(x, H);
    double grew = 0, total = 0;
    for (std::size_t i = 0; i < N; ++i)
    {
      for (int c = 0; c < Ch; ++c)
      {
        const double updated = s[i * Ch + c] + patches[i].reflectance[c] * H[i * Ch + c];
        grew += patches[i].area * std::fabs(updated - e[i * Ch + c]);
        total += patches[i].area * updated;
        e[i * Ch + c] = updated;
      }
    }
    if (grew <= 1e-3 * total || rhoMax >= 1)
    {
      // What further terms could add: the last growth, scattered geometrically.
      tail = total > 0 ? grew / total * rhoMax / std::max(1e-12, 1 - rhoMax) : 0;
      break;
    }
  }
  Result.radiosityError.assign(N * Ch, 0.0);
  for (std::size_t k = 0; k < N * Ch; ++k)
  {
    Result.radiosityError[k] = e[k] * (1 + tail);
  }
}

bool HierarchicalSolve::aborted()
{
  if (TheTransport.cancelled() || stopAsked())
  {
    Result.aborted = true;
  }
  return Result.aborted;
}

bool HierarchicalSolve::stopAsked()
{
  if (!Progress || Progress(Fraction))
  {
    return false;
  }
  if (Shared)
  {
    TheTransport.cancel();
    return false;
  }
  return true;
}

bool HierarchicalSolve::exchange(std::vector<double>& values)
{
  values.push_back(TheTransport.cancelled() ? 1.0 : 0.0);
  Options.distribution.sum(values.data(), values.size());
  const bool cancelled = values.back() > 0;
  values.pop_back();
  if (cancelled)
  {
    TheTransport.cancel();
    Result.aborted = true;
  }
  return !cancelled;
}

// The power error the solved links leave, relative to the radiosity power (as the front
// door reports it).
double powerError(const Scene& scene, const RadiosityResult& r)
{
  double error = 0, power = 0;
  const int ch = scene.channels();
  for (std::size_t k = 0; k < r.radiosity.size(); ++k)
  {
    const double area = scene.patches()[k / ch].area;
    error += area * r.radiosityError[k];
    power += area * r.radiosity[k];
  }
  return power > 0 ? error / power : 0;
}

void HierarchicalSolve::run()
{
  if (Shared)
  {
    // The link budget follows each process's own thread count (MemoryBudget less what
    // the threads need): rank 0's for all, or the ranks would refine differently.
    std::vector<double> budget{ Options.distribution.rank == 0 ? double(MaxLinks) : 0.0 };
    if (!exchange(budget))
    {
      return;
    }
    MaxLinks = static_cast<std::size_t>(budget[0]);
  }
  const std::vector<Patch>& patches = TheScene.patches();
  for (std::size_t i = 0; i < N; ++i)
  {
    for (int c = 0; c < Ch; ++c)
    {
      B[Tree.leafOf()[i] * Ch + c] = patches[i].emission[c];
    }
  }
  pullUp();
  HierarchyStats& stats = Result.hierarchy;
  double scale = 1;
  int tightenings = 0, iterations = 0;
  bool tightened = false;
  LinkList work{ Link{ ClusterTree::root, ClusterTree::root } };
  for (int pass = 0; pass < MaxPasses; ++pass)
  {
    Fraction = double(pass) / MaxPasses;
    if (pass > 0)
    {
      // Re-refinement against the solved radiosity: links whose bound now exceeds eps
      // give way to their children.
      // The links kept are compacted in place, in their order: a copy of them all would
      // double the links' memory at every pass.
      const double eps = epsilon(scale);
      std::size_t kept = 0;
      for (std::size_t k = 0; k < Links.size(); ++k)
      {
        const Link& l = Links[k];
        if (l.leafPair || !(energy(l, l.error) > eps))
        {
          Links[kept++] = l;
          continue;
        }
        Link again = l;
        // Two input patches cannot split: their estimate gives way to the pair integral.
        // A cluster link's estimate does not depend on the radiosity: it is kept, and the
        // link splits on it without being estimated again.
        again.leafPair = node(l.receiver).leaf() && node(l.sender).leaf();
        again.evaluated = !again.leafPair;
        work.push_back(again);
      }
      Links.resize(kept);
    }
    LinkList accepted;
    const bool split = refine(std::move(work), epsilon(scale), accepted);
    work.clear();
    if (Result.aborted)
    {
      return;
    }
    // A link sent back for refinement that could not split (budget) is evaluated again.
    if (!evaluate(accepted) || aborted())
    {
      Result.aborted = true;
      return;
    }
    ++stats.passes;
    if (!sweep(iterations))
    {
      return;
    }
    if (pass == 0)
    {
      continue; // the first solve was against emission only: refine against its answer
    }
    if (split)
    {
      tightened = false;
      continue;
    }
    errors();
    if (powerError(TheScene, Result) <= Options.targetError)
    {
      stats.targetMet = true;
      break;
    }
    // Tightening eps only replaces cluster links by finer ones: once their share of the
    // error is small against the target, what is left is the pair integrals' own error
    // (the gathering solver's too), which no refinement of links lowers.
    errors(true);
    const double clusterShare = powerError(TheScene, Result);
    errors();
    if (clusterShare <= ClusterShareOfTarget * Options.targetError)
    {
      break;
    }
    // A tightening that split nothing will not help again: what is left is the pair
    // integrals' own error (or the budget's limit).
    if (stats.stoppedByBudget || tightenings >= MaxTightenings || tightened)
    {
      break;
    }
    // The cluster links' error falls a little faster than eps (as eps^1.24 on a
    // cluttered room): one step to the share wanted, with a margin (at least fourfold, at
    // most 1024-fold), not many small ones, each a solve.
    const double goal = 0.6 * ClusterShareOfTarget * Options.targetError;
    scale *= std::clamp(std::pow(goal / clusterShare, 0.8), 1.0 / 1024, 0.25);
    ++tightenings;
    tightened = true;
  }
  errors(false, /*closedBound=*/true);
  stats.targetMet = powerError(TheScene, Result) <= Options.targetError;
  Result.iterations = iterations;
  stats.links = std::int64_t(Links.size());
  for (const Link& l : Links)
  {
    (l.leafPair ? stats.leafLinks : stats.clusterLinks) += 1;
    if (std::size_t(l.level) >= stats.linksByLevel.size())
    {
      stats.linksByLevel.resize(l.level + 1, 0);
    }
    ++stats.linksByLevel[l.level];
  }
  stats.linkBytes = Links.size() * sizeof(Link) + Pairs.size() * (sizeof(PairEntry) + 32);
  if (stats.stoppedByBudget && !stats.targetMet)
  {
    Result.warnings.push_back("the hierarchical solve's link budget (" +
      std::to_string(MaxLinks) + " links, from MemoryBudget) stopped its refinement short of "
      "TargetError: PowerErrorEstimate says how far");
  }
  else if (!stats.targetMet)
  {
    Result.warnings.push_back("the hierarchical solve stopped after " +
      std::to_string(stats.passes) + " refinement passes with its PowerErrorEstimate above "
      "TargetError");
  }
  else
  {
    Result.warnings.push_back("the hierarchical solve's refinement reached TargetError in " +
      std::to_string(stats.passes) + " passes (" + std::to_string(Links.size()) + " links)" +
      (stats.stoppedByBudget ? std::string(", though the link budget (") +
          std::to_string(MaxLinks) + ", from MemoryBudget) kept some links from splitting"
                             : std::string()));
  }
}

} // namespace

std::size_t hierarchicalLinkBytes()
{
  return sizeof(Link) + sizeof(PairEntry) + 32;
}

void solveHierarchical(const Scene& scene, const Transport& transport,
  const RadiosityOptions& options, const Executor& executor, const ProgressCallback& progress,
  RadiosityResult& result)
{
  if (options.keepFormFactors)
  {
    result.error = "the hierarchical solver keeps no form-factor matrix, so it cannot "
                   "export one: use Gathering or ProgressiveRefinement for the form-factor "
                   "export";
    return;
  }
  HierarchicalSolve solve(scene, transport, options, executor, progress, result);
  solve.run();
}

} // namespace sr
