// EmbreeComparison (target ShaftRadiosityEmbreeBench): the engine's shadow-ray visibility
// against Intel Embree 3 on exactly the rays a radiosity solve casts. Plain engine, no VTK.
//
//   ShaftRadiosityEmbreeBench [--repeats N] [--stride K] [--quick]
//
// The workload: for every K-th emitter patch i (i = 0, K, 2K, ...; K = 1 is every patch),
// the shadow rays the solver casts for row i under the Sampled estimator in Hierarchy
// mode (the default options otherwise: 4 emitter cells, 3 receiver points a triangle,
// exact kernel), every ray the sampled solve needs where no shaft culls one, recorded by
// the engine itself (sr::TransportProbe::shadowSegments, the segments pairFormFactor
// casts). The default Exact estimator cuts the blockers out of the emitter and casts no
// ray on these scenes, so it has no shadow ray to compare. Checked against
// Transport::formFactorsTo in Hierarchy mode, which must report as many rays; a scene
// whose workload is empty or differs fails the run.
//
// One thread. Every method answers the same segment set; the methods run interleaved,
// N times, and the table shows medians. Shared machines are noisy: compare the ratios.
//   Hierarchy   sr::occludedByHierarchy per segment (traversal from the root)
//   Shaft       the Shaft mode as the solver answers a pair's segments: its shaft, the
//               shaft's proofs, candidate hierarchy and the row's shadow cache, timed
//               whole (TransportProbe::shaftSegmentsBlocked)
//   Flat lists  per pair formPatchShaft + buildCandidateList (timed), then
//               sr::occludedByCandidates per segment: the paper's plain candidate list
//   Embree 1    rtcOccluded1 per segment, tnear/tfar = the segment's tMin/tMax, the
//               segment's unnormalized direction; double -> float conversion timed
//   Embree 16   rtcOccluded16 over 16 consecutive segments (same pair, mostly)
//   Embree 1M   rtcOccluded1M over each pair's segments (coherent context flag)
//   Embree excl rtcOccluded1 with a geometry filter rejecting the two reference patches'
//               triangles (the engine never tests them); run once, for agreement only
// Agreement is counted against Hierarchy (which AllObjects matches bit for bit: checked
// on every 97th segment, the naive reference being slow). Embree works in float32.
#include "base/Executor.h"
#include "BenchSupport.h"
#include "Radiosity.h"
#include "scene/Bvh.h"
#include "scene/SceneLibrary.h"
#include "shaft/CandidateList.h"
#include "shaft/Shaft.h"
#include "transport/TransportProbe.h"
#include "visibility/EmbreeTriangles.h"
#include "visibility/ShadowRay.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace
{

using srbench::build;
using srbench::median;

using Clock = std::chrono::steady_clock;

// Default emitter strides (--quick: every 64th row). Every row would hold about 100 M
// segments of the Cornell box and 550 M of the room under Sampled, 7 and 40 GB: every
// 8th and 16th row keep them at 12 M and 36 M (the run peaks at 4.8 GB).
constexpr int defaultCornellStride = 8;
constexpr int defaultRoomStride = 16;

double secondsSince(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}



// --- The workload: the solver's rays ---------------------------------------------------

struct PairRays
{
  int emitter, receiver;
  std::size_t first, count; // into Workload::segments
};

struct Workload
{
  std::vector<sr::ShadowSegment> segments; // grouped by pair, pairs in solver order
  std::vector<PairRays> pairs;             // pairs that cast at least one ray
  std::vector<int> emitters;
  std::int64_t pairsConsidered = 0, backFacingPairs = 0;
};

// The solver's own shadow segments: for every emitter row i, every receiver j != i that
// is not back-facing (Transport::backFacing), the segments Transport::pairFormFactor(i, j)
// casts (TransportProbe::shadowSegments): under Sampled, from the adaptive receiver points
// to the emitter cells.
Workload generate(const sr::Scene& scene, const sr::RadiosityOptions& options, int stride)
{
  const int n = static_cast<int>(scene.patches().size());
  const sr::Transport transport(scene, sr::transportOptions(options));
  const sr::TransportProbe probe(transport);
  Workload w;
  for (int i = 0; i < n; i += stride)
  {
    w.emitters.push_back(i);
    for (int j = 0; j < n; ++j)
    {
      if (j == i)
      {
        continue;
      }
      ++w.pairsConsidered;
      if (sr::Transport::backFacing(scene, i, j))
      {
        ++w.backFacingPairs;
        continue;
      }
      PairRays pair{ i, j, w.segments.size(), 0 };
      probe.shadowSegments(i, j, w.segments);
      pair.count = w.segments.size() - pair.first;
      if (pair.count > 0)
      {
        w.pairs.push_back(pair);
      }
    }
  }
  return w;
}

// --- Embree -----------------------------------------------------------------------------

// The reference patches' triangles are rejected by a geometry filter: each ray carries
// its segment's index in RTCRay::id, and the filter looks the two patch ids up.
struct ExcludeContext
{
  RTCIntersectContext context; // first: Embree hands this pointer back to the filter
  const int* patchOfTriangle;
  const sr::ShadowSegment* segments;
};

void excludeReferencePatches(const RTCFilterFunctionNArguments* args)
{
  const ExcludeContext* c = reinterpret_cast<const ExcludeContext*>(args->context);
  for (unsigned k = 0; k < args->N; ++k)
  {
    if (args->valid[k] != -1)
    {
      continue;
    }
    const sr::ShadowSegment& s = c->segments[RTCRayN_id(args->ray, args->N, k)];
    const int patch = c->patchOfTriangle[RTCHitN_primID(args->hit, args->N, k)];
    if (patch == s.excludeA || patch == s.excludeB)
    {
      args->valid[k] = 0;
    }
  }
}

RTCScene buildEmbreeScene(RTCDevice device, const sr::Scene& scene, bool withFilter)
{
  RTCScene es = rtcNewScene(device);
  rtcSetSceneFlags(es, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(es, RTC_BUILD_QUALITY_HIGH);
  RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  rtcSetGeometryBuildQuality(g, RTC_BUILD_QUALITY_HIGH);
  sr::uploadTriangles(g, scene);
  if (withFilter)
  {
    rtcSetGeometryOccludedFilterFunction(g, excludeReferencePatches);
  }
  rtcCommitGeometry(g);
  rtcAttachGeometry(es, g);
  rtcReleaseGeometry(g);
  rtcCommitScene(es);
  return es;
}

// An empty segment (tMax <= tMin: its points do not face each other, or nearly touch) is
// no ray: the engine answers it "not blocked" untested, and so does every Embree run here,
// as sr::EmbreeVisibility does (Embree would hit a face touching its start at t = 0).
inline bool empty(const sr::ShadowSegment& s)
{
  return !(s.tMin < s.tMax);
}

// An Embree scene released when it goes out of scope, on every return.
struct OwnedScene
{
  RTCScene scene;
  ~OwnedScene() { rtcReleaseScene(scene); }
  operator RTCScene() const { return scene; }
};

inline void toRay(const sr::ShadowSegment& s, unsigned id, RTCRay& ray)
{
  ray.org_x = static_cast<float>(s.origin.x);
  ray.org_y = static_cast<float>(s.origin.y);
  ray.org_z = static_cast<float>(s.origin.z);
  ray.tnear = static_cast<float>(s.tMin);
  ray.dir_x = static_cast<float>(s.dir.x);
  ray.dir_y = static_cast<float>(s.dir.y);
  ray.dir_z = static_cast<float>(s.dir.z);
  ray.time = 0;
  ray.tfar = static_cast<float>(s.tMax);
  ray.mask = 0xFFFFFFFFu;
  ray.id = id;
  ray.flags = 0;
}

// --- The methods ------------------------------------------------------------------------

using Answers = std::vector<char>; // 1 = occluded, per segment

double runHierarchy(const sr::Scene& scene, const sr::Bvh& bvh, const Workload& w, Answers& out)
{
  out.assign(w.segments.size(), 0);
  const Clock::time_point start = Clock::now();
  for (std::size_t k = 0; k < w.segments.size(); ++k)
  {
    out[k] = sr::occludedByHierarchy(scene, bvh, w.segments[k]) ? 1 : 0;
  }
  return secondsSince(start);
}

struct ShaftCounts
{
  std::int64_t rays = 0, shafts = 0, empty = 0, candidates = 0;
};

// The paper's plain algorithm: per pair formPatchShaft + buildCandidateList, then
// occludedByCandidates per segment (an empty list answers every segment "visible").
double runFlatLists(const sr::Scene& scene, const sr::Bvh& bvh, const Workload& w, Answers& out, ShaftCounts& counts)
{
  out.assign(w.segments.size(), 0);
  counts = ShaftCounts();
  sr::CandidateList list;
  const double offset = scene.selfHitOffset();
  const Clock::time_point start = Clock::now();
  for (const PairRays& p : w.pairs)
  {
    // As Transport forms it: from the target (excludeA) to the integrated side (excludeB).
    const sr::ShadowSegment& s = w.segments[p.first];
    const sr::Shaft shaft = sr::formPatchShaft(scene.patches()[s.excludeA], scene.patches()[s.excludeB], offset);
    sr::buildCandidateList(shaft, bvh, scene, s.excludeA, s.excludeB, list);
    ++counts.shafts;
    counts.candidates += static_cast<std::int64_t>(list.size());
    if (list.empty())
    {
      ++counts.empty;
      continue; // fully visible: no ray
    }
    counts.rays += static_cast<std::int64_t>(p.count);
    for (std::size_t k = p.first; k < p.first + p.count; ++k)
    {
      out[k] = sr::occludedByCandidates(scene, bvh, list, w.segments[k]) ? 1 : 0;
    }
  }
  return secondsSince(start);
}

// Shaft mode as the solver answers: each pair's shaft, its proofs, candidate hierarchy
// and the shadow cache of the row's recent pairs (TransportProbe::shaftSegmentsBlocked),
// the cache emptied at each row as formFactorsTo starts it.
double runShaftMode(const sr::Transport& shaftMode, const Workload& w, Answers& out, sr::VisibilityStats& stats)
{
  out.assign(w.segments.size(), 0);
  stats = sr::VisibilityStats();
  const sr::TransportProbe probe(shaftMode);
  sr::PairScratch scratch;
  std::vector<sr::ShadowSegment> segments;
  std::vector<char> blocked;
  int row = -1;
  const Clock::time_point start = Clock::now();
  for (const PairRays& p : w.pairs)
  {
    if (p.emitter != row)
    {
      scratch.visibility.forgetEarlierPairs();
      row = p.emitter;
    }
    segments.assign(w.segments.begin() + p.first, w.segments.begin() + p.first + p.count);
    probe.shaftSegmentsBlocked(segments, scratch, blocked, stats);
    std::copy(blocked.begin(), blocked.end(), out.begin() + p.first);
  }
  return secondsSince(start);
}

// An intersect context for `es`: with the reference-patch filter when it was built with one.
ExcludeContext makeContext(const std::vector<int>& patchOfTriangle, const Workload& w, bool coherent)
{
  ExcludeContext c;
  rtcInitIntersectContext(&c.context);
  if (coherent)
  {
    c.context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  }
  c.patchOfTriangle = patchOfTriangle.data();
  c.segments = w.segments.data();
  return c;
}

double runEmbree1(RTCScene es, const std::vector<int>& patchOfTriangle, const Workload& w, Answers& out)
{
  out.assign(w.segments.size(), 0);
  ExcludeContext c = makeContext(patchOfTriangle, w, false);
  const Clock::time_point start = Clock::now();
  for (std::size_t k = 0; k < w.segments.size(); ++k)
  {
    if (empty(w.segments[k]))
    {
      continue;
    }
    RTCRay ray;
    toRay(w.segments[k], static_cast<unsigned>(k), ray);
    rtcOccluded1(es, &c.context, &ray);
    out[k] = ray.tfar < 0 ? 1 : 0; // set to -inf on a hit
  }
  return secondsSince(start);
}

// No filter: the segment trimmed at both ends by a float-safe `offset` (a length) instead.
double runEmbree1Trimmed(RTCScene es, const Workload& w, double offset, Answers& out)
{
  out.assign(w.segments.size(), 0);
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  const Clock::time_point start = Clock::now();
  for (std::size_t k = 0; k < w.segments.size(); ++k)
  {
    sr::ShadowSegment s = w.segments[k];
    const double dt = offset / sr::length(s.dir);
    s.tMin += dt;
    s.tMax -= dt;
    if (empty(s))
    {
      continue;
    }
    RTCRay ray;
    toRay(s, static_cast<unsigned>(k), ray);
    rtcOccluded1(es, &context, &ray);
    out[k] = ray.tfar < 0 ? 1 : 0;
  }
  return secondsSince(start);
}

double runEmbree16(RTCScene es, const std::vector<int>& patchOfTriangle, const Workload& w, Answers& out)
{
  out.assign(w.segments.size(), 0);
  ExcludeContext c = makeContext(patchOfTriangle, w, true);
  alignas(64) RTCRay16 rays;
  alignas(64) int valid[16];
  const std::size_t n = w.segments.size();
  const Clock::time_point start = Clock::now();
  for (std::size_t base = 0; base < n; base += 16)
  {
    const std::size_t m = std::min<std::size_t>(16, n - base);
    for (std::size_t l = 0; l < 16; ++l)
    {
      if (l >= m)
      {
        valid[l] = 0;
        continue;
      }
      const sr::ShadowSegment& s = w.segments[base + l];
      valid[l] = empty(s) ? 0 : -1;
      rays.org_x[l] = static_cast<float>(s.origin.x);
      rays.org_y[l] = static_cast<float>(s.origin.y);
      rays.org_z[l] = static_cast<float>(s.origin.z);
      rays.tnear[l] = static_cast<float>(s.tMin);
      rays.dir_x[l] = static_cast<float>(s.dir.x);
      rays.dir_y[l] = static_cast<float>(s.dir.y);
      rays.dir_z[l] = static_cast<float>(s.dir.z);
      rays.time[l] = 0;
      rays.tfar[l] = static_cast<float>(s.tMax);
      rays.mask[l] = 0xFFFFFFFFu;
      rays.id[l] = static_cast<unsigned>(base + l);
      rays.flags[l] = 0;
    }
    rtcOccluded16(valid, es, &c.context, &rays);
    for (std::size_t l = 0; l < m; ++l)
    {
      out[base + l] = valid[l] && rays.tfar[l] < 0 ? 1 : 0;
    }
  }
  return secondsSince(start);
}

double runEmbree1M(RTCScene es, const std::vector<int>& patchOfTriangle, const Workload& w, Answers& out)
{
  out.assign(w.segments.size(), 0);
  ExcludeContext c = makeContext(patchOfTriangle, w, true);
  std::vector<RTCRay> rays;
  const Clock::time_point start = Clock::now();
  for (const PairRays& p : w.pairs)
  {
    rays.resize(p.count);
    std::size_t live = 0;
    for (std::size_t k = 0; k < p.count; ++k)
    {
      if (!empty(w.segments[p.first + k]))
      {
        toRay(w.segments[p.first + k], static_cast<unsigned>(p.first + k), rays[live++]);
      }
    }
    rtcOccluded1M(es, &c.context, rays.data(), static_cast<unsigned>(live), sizeof(RTCRay));
    for (std::size_t k = 0; k < live; ++k)
    {
      out[rays[k].id] = rays[k].tfar < 0 ? 1 : 0;
    }
  }
  return secondsSince(start);
}

struct Disagreement
{
  std::int64_t extraHits = 0;   // occluded here, free for the engine
  std::int64_t missedHits = 0;  // free here, occluded for the engine
  std::int64_t total() const { return extraHits + missedHits; }
};

Disagreement compare(const Answers& a, const Answers& reference)
{
  Disagreement d;
  for (std::size_t k = 0; k < a.size(); ++k)
  {
    d.extraHits += (a[k] && !reference[k]) ? 1 : 0;
    d.missedHits += (!a[k] && reference[k]) ? 1 : 0;
  }
  return d;
}

std::int64_t occludedCount(const Answers& a)
{
  std::int64_t n = 0;
  for (char c : a)
  {
    n += c;
  }
  return n;
}

// --- One scene --------------------------------------------------------------------------

// The options whose rays are compared: the defaults (Shaft, exact kernel, 4 x 3 samples)
// under the Sampled estimator, the one that answers visibility by shadow rays.
sr::RadiosityOptions sampledOptions()
{
  sr::RadiosityOptions options;
  options.estimator = sr::VisibilityEstimator::Sampled;
  return options;
}

// Returns false where there is nothing honest to compare: no segment, or a workload that
// is not the solver's.
bool compare(const char* name, const sr::Scene& scene, int stride, int repeats, RTCDevice device)
{
  // The rays are the Hierarchy mode's: every ray the sampled solve needs where no shaft
  // culls any (Shaft mode casts none in a pair whose shaft proves it unblocked).
  const sr::RadiosityOptions options = sampledOptions();
  sr::RadiosityOptions hierarchy = options;
  hierarchy.visibility = sr::VisibilityMode::Hierarchy;
  const Clock::time_point genStart = Clock::now();
  const Workload w = generate(scene, hierarchy, stride);
  const double genSeconds = secondsSince(genStart);

  // Our hierarchy (built the way Transport builds it) and Embree's, timed.
  std::vector<double> bvhBuild, embreeBuild;
  sr::Bvh bvh;
  for (int r = 0; r < repeats; ++r)
  {
    Clock::time_point t0 = Clock::now();
    sr::Bvh b;
    b.build(scene);
    bvhBuild.push_back(secondsSince(t0));
    if (r == 0)
    {
      bvh = b;
    }
    t0 = Clock::now();
    RTCScene es = buildEmbreeScene(device, scene, true);
    embreeBuild.push_back(secondsSince(t0));
    rtcReleaseScene(es);
  }
  const OwnedScene es{ buildEmbreeScene(device, scene, true) };       // with the reference-patch filter
  const OwnedScene esPlain{ buildEmbreeScene(device, scene, false) }; // without
  std::vector<int> patchOfTriangle(scene.triangles().size());
  for (std::size_t t = 0; t < patchOfTriangle.size(); ++t)
  {
    patchOfTriangle[t] = scene.triangles()[t].patch;
  }

  // The generator against the engine: same rays, shafts, empty shafts per emitter row.
  std::int64_t shaftSolveRays = 0;
  {
    sr::Executor one;
    one.threads = 1;
    sr::Transport th(scene, sr::transportOptions(hierarchy)), ts(scene, sr::transportOptions(options));
    sr::VisibilityStats sh, ss;
    std::vector<float> row, error;
    for (int i : w.emitters)
    {
      th.formFactorsTo(i, row, error, sh, one);
      ts.formFactorsTo(i, row, error, ss, one);
    }
    Answers a;
    ShaftCounts c;
    runFlatLists(scene, bvh, w, a, c);
    // The workload must be the Hierarchy solve's rays. Shaft mode casts fewer: none where a
    // shaft, its proofs or the row's shadow cache answer a pair.
    shaftSolveRays = ss.raysCast;
    const bool same = sh.raysCast == static_cast<std::int64_t>(w.segments.size()) &&
      ss.raysCast <= sh.raysCast && sh.pairs == w.pairsConsidered && sh.backFacingPairs == w.backFacingPairs;
    std::printf("\n%s: generator check against sr::Transport (%zu emitter rows): Hierarchy rays %lld, "
                "generated %zu; the Shaft solve's own rays %lld (%lld shafts built), the flat lists' %lld: %s\n",
      name, w.emitters.size(), (long long)sh.raysCast, w.segments.size(), (long long)ss.raysCast,
      (long long)ss.shaftsBuilt, (long long)c.rays, same ? "identical" : "MISMATCH");
    if (!same || w.segments.empty())
    {
      std::printf("%s: %s, no timing compared\n", name,
        same ? "the solver casts no shadow ray here" : "the workload is not the solver's");
      return false;
    }
  }

  enum { H, S, F, E1, E16, E1M, Methods };
  std::vector<double> seconds[Methods];
  Answers answers[Methods];
  ShaftCounts shaftCounts;
  sr::VisibilityStats shaftStats;
  const sr::Transport shaftMode(scene, sr::transportOptions(options));
  for (int r = 0; r < repeats; ++r)
  {
    seconds[H].push_back(runHierarchy(scene, bvh, w, answers[H]));
    seconds[S].push_back(runShaftMode(shaftMode, w, answers[S], shaftStats));
    seconds[F].push_back(runFlatLists(scene, bvh, w, answers[F], shaftCounts));
    seconds[E1].push_back(runEmbree1(es, patchOfTriangle, w, answers[E1]));
    seconds[E16].push_back(runEmbree16(es, patchOfTriangle, w, answers[E16]));
    seconds[E1M].push_back(runEmbree1M(es, patchOfTriangle, w, answers[E1M]));
  }
  if (shaftStats.raysCast != shaftSolveRays)
  {
    std::printf("%s: the Shaft mode replayed %lld rays where its solve casts %lld: MISMATCH, no timing compared\n",
      name, (long long)shaftStats.raysCast, (long long)shaftSolveRays);
    return false;
  }
  // Once, for agreement: no filter (is "the segment is trimmed off both planes" enough in
  // float?), and no filter with both ends trimmed by a float-safe 1e-5 of the scene size.
  Answers plain, trimmed;
  const double plainSeconds = runEmbree1(esPlain, patchOfTriangle, w, plain);
  const double floatOffset = 1e4 * scene.selfHitOffset();
  const double trimmedSeconds = runEmbree1Trimmed(esPlain, w, floatOffset, trimmed);

  // AllObjects on a sample: the engine's own modes must agree bit for bit.
  std::int64_t allChecked = 0, allDiffer = 0;
  for (std::size_t k = 0; k < w.segments.size(); k += 97)
  {
    ++allChecked;
    allDiffer += (sr::occludedByAllObjects(scene, w.segments[k]) ? 1 : 0) != answers[H][k] ? 1 : 0;
  }

  const double rays = static_cast<double>(w.segments.size());
  std::printf("\n### %s: %zu patches, %zu triangles; emitter stride %d (%zu rows), "
              "%zu pairs casting rays; %d run(s), medians\n\n",
    name, scene.patches().size(), scene.triangles().size(), stride, w.emitters.size(), w.pairs.size(),
    repeats);
  const long long emptySegments =
    static_cast<long long>(std::count_if(w.segments.begin(), w.segments.end(), empty));
  std::printf("Segments: %zu (%lld occluded for the engine; %lld empty, answered \"not blocked\" untested by "
              "every method); generated in %.2f s. Structure build: engine BVH %.4f s, Embree scene (high "
              "quality, robust, 1 thread) %.4f s.\n\n",
    w.segments.size(), (long long)occludedCount(answers[H]), emptySegments, genSeconds, median(bvhBuild),
    median(embreeBuild));
  std::printf("| method | rays traced | seconds | Mrays/s (segments / s) | disagreements with Hierarchy (extra hits / missed hits) |\n");
  std::printf("|---|---|---|---|---|\n");
  auto row = [&](const char* method, std::int64_t traced, double s, const Answers& a) {
    const Disagreement d = compare(a, answers[H]);
    std::printf("| %s | %lld | %.3f | %.2f | %lld (%lld / %lld) |\n", method, (long long)traced, s,
      rays / s * 1e-6, (long long)d.total(), (long long)d.extraHits, (long long)d.missedHits);
  };
  row("Hierarchy (sr::occludedByHierarchy)", static_cast<std::int64_t>(rays), median(seconds[H]), answers[H]);
  row("Shaft (the Shaft mode: shafts, proofs, candidate hierarchies, shadow cache)", shaftStats.raysCast,
    median(seconds[S]), answers[S]);
  row("Shaft, flat candidate lists (shaft + list + occludedByCandidates)", shaftCounts.rays, median(seconds[F]),
    answers[F]);
  row("Embree rtcOccluded1", static_cast<std::int64_t>(rays), median(seconds[E1]), answers[E1]);
  row("Embree rtcOccluded16 (16 consecutive segments)", static_cast<std::int64_t>(rays), median(seconds[E16]), answers[E16]);
  row("Embree rtcOccluded1M (one stream per pair)", static_cast<std::int64_t>(rays), median(seconds[E1M]), answers[E1M]);
  row("Embree rtcOccluded1, no filter (1 run; wrong answers)", static_cast<std::int64_t>(rays), plainSeconds, plain);
  row("Embree rtcOccluded1, no filter, ends trimmed 1e-5 x scene size (1 run)", static_cast<std::int64_t>(rays), trimmedSeconds, trimmed);
  std::printf("\nEmbree rows: reference patches rejected by a geometry filter (as the engine never tests them) "
              "unless the row says otherwise. Shaft mode: %lld shafts built, %lld empty, %lld closed by one "
              "blocker, %lld pairs answered by the shadow cache. Flat lists: %lld shafts, %lld empty, mean "
              "candidates %.1f. AllObjects vs Hierarchy on every 97th segment: %lld of %lld differ.\n",
    (long long)shaftStats.shaftsBuilt, (long long)shaftStats.shaftsEmpty, (long long)shaftStats.shaftsFullyBlocked,
    (long long)shaftStats.pairsAnsweredByShadowCache, (long long)shaftCounts.shafts, (long long)shaftCounts.empty,
    shaftCounts.shafts ? double(shaftCounts.candidates) / double(shaftCounts.shafts) : 0.0,
    (long long)allDiffer, (long long)allChecked);
  const double best = std::min({ median(seconds[E1]), median(seconds[E16]), median(seconds[E1M]) });
  std::printf("Embree rtcOccluded1 / Shaft: %.2fx; best Embree / Shaft: %.2fx; Embree rtcOccluded1 / Hierarchy: %.2fx "
              "(above 1: the engine is faster)\n",
    median(seconds[E1]) / median(seconds[S]), best / median(seconds[S]), median(seconds[E1]) / median(seconds[H]));
  return true;
}

} // namespace

int main(int argc, char** argv)
{
  int repeats = 5, roomStride = 0, cornellStride = 0;
  bool quick = false;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--repeats") && i + 1 < argc)
    {
      repeats = std::max(1, std::atoi(argv[++i]));
    }
    else if (!std::strcmp(argv[i], "--stride") && i + 1 < argc)
    {
      roomStride = cornellStride = std::max(1, std::atoi(argv[++i]));
    }
    else if (!std::strcmp(argv[i], "--quick"))
    {
      quick = true;
    }
    else
    {
      std::fprintf(stderr, "usage: %s [--repeats N] [--stride K] [--quick]\n", argv[0]);
      return 2;
    }
  }
  if (quick)
  {
    repeats = 1;
  }
  if (roomStride == 0)
  {
    roomStride = quick ? 64 : defaultRoomStride;
    cornellStride = quick ? 64 : defaultCornellStride;
  }
  RTCDevice device = rtcNewDevice("threads=1");
  if (!device)
  {
    std::fprintf(stderr, "rtcNewDevice failed: %d\n", static_cast<int>(rtcGetDeviceError(nullptr)));
    return 1;
  }
  std::printf("ShaftRadiosityEmbreeBench: 1 thread, Embree %d.%d.%d, the rays of the Sampled estimator "
              "(4 emitter cells, 3 receiver samples per triangle, exact kernel; the default Exact estimator "
              "casts none on these scenes; what whole solves cost at equal error, Exact against Sampled with each "
              "visibility mode, Embree's included: accuracy-modes.md)\n",
    RTC_VERSION_MAJOR, RTC_VERSION_MINOR, RTC_VERSION_PATCH);
  const sr::Scene cornell = build(sr::cornellBox(8));
  bool compared = compare("Cornell box (subdivisions 8)", cornell, cornellStride, repeats, device);
  const sr::Scene room = build(sr::clutteredRoom(200, 3, 1));
  compared = compare("Cluttered room (200 boxes, walls 3x3)", room, roomStride, repeats, device) && compared;
  rtcReleaseDevice(device);
  return compared ? 0 : 1;
}
