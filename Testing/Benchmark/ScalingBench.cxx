// ShaftRadiosityScalingBench: visibility modes against scene size. Plain engine.
//
//   ShaftRadiosityScalingBench [--repeats N] [--rows K] [--quick] [--per-query] [--break-even] [--only NAME] [--csv FILE]
//
// A full solve of 30 000 patches is 4.5e8 pairs; the benchmark measures instead what one
// progressive shot costs, on K emitter rows per scene (the lights first, then patches
// evenly spaced by id), each row every receiver's form factor to that emitter with its
// shadow rays (Transport::formFactorsTo). Every mode answers the same rows, interleaved,
// N times; tables show medians. Visibility seconds are thread time in shafts, lists and
// rays; total seconds are wall time of the rows plus the set-up (the engine's BVH, and
// Embree's scene in Embree mode).
//
// Estimators: `Sampled` (4 emitter cells a point: rays in every mode, the modes compared
// per query on the same rays) and the default `Exact` (blockers cut out exactly, crowded
// pairs by the union of their shadows: no ray is cast, so the modes differ only in how
// they find each pair's blockers).
#include "BenchSupport.h"
#include "base/Executor.h"
#include "Radiosity.h"
#include "scene/Bvh.h"
#include "scene/SceneLibrary.h"
#include "shaft/CandidateHierarchy.h"
#include "shaft/CandidateList.h"
#include "shaft/Shaft.h"
#include "transport/TransportProbe.h"
#include "visibility/EmbreeVisibility.h"
#include "visibility/ShadowRay.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace
{

using srbench::build;
using srbench::median;

struct Measure
{
  sr::VisibilityStats stats;
  std::vector<double> visibility, total;
};

double seconds(std::chrono::steady_clock::time_point since)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

double peakMiB()
{
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0; // kilobytes on Linux
}

// The lights first (what progressive refinement shoots first), then evenly spaced ids.
std::vector<int> chooseRows(const sr::Scene& scene, int k)
{
  std::vector<int> rows;
  std::set<int> taken;
  const int n = static_cast<int>(scene.patches().size());
  for (int p = 0; p < n && static_cast<int>(rows.size()) < std::max(1, k / 4); ++p)
  {
    if (scene.patches()[p].emission[0] > 0)
    {
      rows.push_back(p);
      taken.insert(p);
    }
  }
  for (int i = 0; static_cast<int>(rows.size()) < std::min(k, n); ++i)
  {
    const int p = static_cast<int>((static_cast<long long>(i) * 7919) % n); // spread, repeatable
    if (taken.insert(p).second)
    {
      rows.push_back(p);
    }
  }
  return rows;
}

void runRows(const sr::Scene& scene, const std::vector<int>& rows, sr::VisibilityMode mode,
  sr::VisibilityEstimator estimator, int threads, Measure& m, int treeMin = 16)
{
  sr::RadiosityOptions options;
  options.candidateTreeMin = treeMin;
  options.visibility = mode;
  options.estimator = estimator;
  sr::Executor ex;
  ex.threads = threads;
  const auto start = std::chrono::steady_clock::now();
  const sr::Transport transport(scene, sr::transportOptions(options));
  if (!transport.error().empty())
  {
    std::fprintf(stderr, "%s\n", transport.error().c_str());
    std::exit(1);
  }
  sr::VisibilityStats stats;
  std::vector<float> row, error;
  for (int e : rows)
  {
    transport.formFactorsTo(e, row, error, stats, ex);
  }
  m.total.push_back(seconds(start));
  m.visibility.push_back(stats.seconds);
  m.stats = stats;
}

struct Csv
{
  std::FILE* file = nullptr;
};

struct Variant
{
  std::string label;
  sr::VisibilityMode mode;
  int treeMin;
};

const int Flat = 1 << 30; // a candidate list never long enough for its own hierarchy

std::vector<Variant> defaultVariants()
{
  std::vector<Variant> v = { { "Hierarchy", sr::VisibilityMode::Hierarchy, 16 },
    { "Shaft, flat lists (before)", sr::VisibilityMode::Shaft, Flat },
    { "Shaft", sr::VisibilityMode::Shaft, 16 } };
  if (sr::EmbreeVisibility::available())
  {
    v.push_back({ "Embree", sr::VisibilityMode::Embree, 16 });
  }
  return v;
}

void table(const char* name, const sr::Scene& scene, const std::vector<int>& rows,
  sr::VisibilityEstimator estimator, int repeats, int threads, Csv& csv,
  const std::vector<Variant>& variants = defaultVariants())
{
  std::vector<Measure> m(variants.size());
  for (int r = 0; r < repeats; ++r)
  {
    for (std::size_t k = 0; k < variants.size(); ++k)
    {
      runRows(scene, rows, variants[k].mode, estimator, threads, m[k], variants[k].treeMin);
    }
  }
  const char* est = estimator == sr::VisibilityEstimator::Sampled ? "Sampled" : "Exact";
  std::printf("\n#### %s: %zu patches, %zu triangles, %zu rows, %s estimator, %d thread(s), "
              "medians of %d\n\n", name, scene.patches().size(), scene.triangles().size(),
    rows.size(), est, threads, repeats);
  std::printf("| mode | rays | points | shafts built | empty | fully blocked | mean candidates | walk nodes per shaft | visibility s | total s | visibility / Shaft's |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  double shaftVis = 0;
  for (std::size_t k = 0; k < variants.size(); ++k)
  {
    if (variants[k].label == "Shaft")
    {
      shaftVis = median(m[k].visibility);
    }
  }
  for (std::size_t k = 0; k < variants.size(); ++k)
  {
    const sr::VisibilityStats& s = m[k].stats;
    const double walk = s.shaftsBuilt > 0 ? double(s.walkNodes) / double(s.shaftsBuilt) : 0;
    std::printf("| %s | %lld | %lld | %lld | %lld | %lld | %.1f | %.1f | %.3f | %.3f | %.2f |\n", variants[k].label.c_str(),
      (long long)s.raysCast, (long long)s.pointEvaluations, (long long)s.shaftsBuilt,
      (long long)s.shaftsEmpty, (long long)s.shaftsFullyBlocked, s.meanCandidates(),
      walk, median(m[k].visibility), median(m[k].total), shaftVis > 0 ? median(m[k].visibility) / shaftVis : 0.0);
    if (csv.file)
    {
      std::fprintf(csv.file, "\"%s\",%zu,\"%s\",%s,%d,%zu,%lld,%lld,%lld,%.3f,%.3f,%.6f,%.6f,%lld,%lld\n", name,
        scene.patches().size(), variants[k].label.c_str(), est, threads, rows.size(),
        (long long)s.raysCast, (long long)s.shaftsBuilt, (long long)s.shaftsEmpty,
        s.meanCandidates(), walk, median(m[k].visibility), median(m[k].total),
        (long long)s.shaftsFullyBlocked, (long long)s.pointEvaluations);
      std::fflush(csv.file);
    }
  }
  std::printf("\nprocess peak memory so far: %.0f MiB\n", peakMiB());
  std::fflush(stdout);
}


// --- Per query on the same rays ---------------------------------------------------------
//
// The rows' shadow segments, pair by pair, as the solver casts them (Transport::
// shadowSegments, Sampled estimator), each pair answered by every method in turn. Only
// the visibility is timed: Shaft's time includes forming the pair's shaft, its candidate
// list and (by the break-even of CandidateHierarchy.h) its candidate hierarchy; Embree's,
// the float conversion.

enum Method
{
  MHierarchy,
  MShaftFlat,
  MShaftNoCache,
  MShaft,
  MEmbree1,
  MEmbree16,
  MethodCount
};

const char* methodName(int m)
{
  static const char* names[] = { "Hierarchy", "Shaft, flat lists (before)",
    "Shaft, no shadow cache across pairs", "Shaft",
    "Embree rtcOccluded1", "Embree rtcOccluded16 (the Embree mode)" };
  return names[m];
}

struct ReplayTotals
{
  double seconds[MethodCount] = {};
  std::int64_t rays[MethodCount] = {};
  std::int64_t disagree[MethodCount] = {};
  std::int64_t shafts = 0, empty = 0, candidates = 0, walkNodes = 0, segments = 0, blocked = 0;
  std::int64_t touched = 0, closed = 0; ///< Shaft's pairs answered by a proof, no ray cast
  std::int64_t cached = 0; ///< Shaft's pairs whose rays the shadow cache answered, no shaft
  std::vector<char> answers; ///< Shaft's, the latest pair's
  double lastHierarchy = 0, lastShaft = 0; ///< the latest pair's seconds
};

// `recent`: Shaft's shadow cache of the latest pairs as the solver would find it at this
// pair (the pairs before it replayed once); `after` gets it as this pair leaves it.
void replayPair(const sr::Scene& scene, const sr::Bvh& bvh, const sr::EmbreeVisibility* embree,
  const sr::Transport& proofs, const sr::Transport& proofsNoCache,
  const std::vector<sr::ShadowSegment>& segs, sr::CandidateList& flatList,
  sr::CandidateHierarchy& tree, std::vector<char>& truth, const sr::RowShadowCache& recent,
  sr::RowShadowCache& after, ReplayTotals& t)
{
  using Clock = std::chrono::steady_clock;
  static sr::PairScratch proofScratch; // the benchmark runs on one thread
  const std::size_t n = segs.size();
  truth.assign(n, 0);
  Clock::time_point start = Clock::now();
  for (std::size_t k = 0; k < n; ++k)
  {
    truth[k] = sr::occludedByHierarchy(scene, bvh, segs[k]) ? 1 : 0;
  }
  t.lastHierarchy = seconds(start);
  t.seconds[MHierarchy] += t.lastHierarchy;
  t.rays[MHierarchy] += static_cast<std::int64_t>(n);
  t.segments += static_cast<std::int64_t>(n);
  for (char b : truth)
  {
    t.blocked += b;
  }
  // As Transport forms it: from the target (excludeA) to the integrated side (excludeB).
  const int a = segs[0].excludeA, b = segs[0].excludeB;
  // Shaft as the product: Transport's own shaft, list, proofs and shadow cache, all timed
  // (TransportProbe::shaftSegmentsBlocked, the way pairFormFactor asks its rays); and the same
  // without the shadow cache across pairs (every pair walks its shaft first).
  auto replayShaft = [&](int m, const sr::Transport& transport, sr::PairScratch& scratch,
                       sr::VisibilityStats& st) {
    start = Clock::now();
    sr::TransportProbe(transport).shaftSegmentsBlocked(segs, scratch, t.answers, st);
    const double pairSeconds = seconds(start);
    std::int64_t off = 0;
    for (std::size_t k = 0; k < n; ++k)
    {
      off += t.answers[k] != truth[k] ? 1 : 0;
    }
    t.seconds[m] += pairSeconds;
    t.disagree[m] += off;
    t.rays[m] += st.raysCast;
    return pairSeconds;
  };
  {
    proofScratch.visibility.cache.recent = recent;
    sr::VisibilityStats st;
    t.lastShaft = replayShaft(MShaft, proofs, proofScratch, st);
    after = proofScratch.visibility.cache.recent;
    t.shafts += st.shaftsBuilt;
    t.empty += st.shaftsEmpty;
    t.touched += st.shaftsOnlyTouched;
    t.closed += st.shaftsFullyBlocked;
    t.cached += st.pairsAnsweredByShadowCache;
    t.candidates += st.candidates;
    t.walkNodes += st.walkNodes;
  }
  {
    static sr::PairScratch scratch;
    sr::VisibilityStats st;
    replayShaft(MShaftNoCache, proofsNoCache, scratch, st);
  }
  {
    // The flat lists of before: the shaft and list alone.
    start = Clock::now();
    const sr::Shaft shaft = sr::formPatchShaft(scene.patches()[a], scene.patches()[b], scene.selfHitOffset());
    sr::buildCandidateList(shaft, bvh, scene, a, b, flatList);
    std::int64_t off = 0;
    if (!flatList.empty())
    {
      for (std::size_t k = 0; k < n; ++k)
      {
        off += sr::occludedByCandidates(scene, bvh, flatList, segs[k]) != (truth[k] != 0) ? 1 : 0;
      }
      t.rays[MShaftFlat] += static_cast<std::int64_t>(n);
    }
    else
    {
      for (char bk : truth)
      {
        off += bk; // an empty shaft answers "visible" for every ray
      }
    }
    t.seconds[MShaftFlat] += seconds(start);
    t.disagree[MShaftFlat] += off;
  }
  if (!embree)
  {
    return;
  }
  std::int64_t off1 = 0, off16 = 0;
  start = Clock::now();
  for (std::size_t k = 0; k < n; ++k)
  {
    off1 += embree->occluded(segs[k]) != (truth[k] != 0) ? 1 : 0;
  }
  t.seconds[MEmbree1] += seconds(start);
  constexpr int P = sr::EmbreeVisibility::PacketSize;
  bool blocked[P];
  start = Clock::now();
  for (std::size_t first = 0; first < n; first += P)
  {
    const int count = static_cast<int>(std::min<std::size_t>(P, n - first));
    embree->occluded(&segs[first], count, blocked);
    for (int k = 0; k < count; ++k)
    {
      off16 += blocked[k] != (truth[first + k] != 0) ? 1 : 0;
    }
  }
  t.seconds[MEmbree16] += seconds(start);
  t.rays[MEmbree1] += static_cast<std::int64_t>(n);
  t.rays[MEmbree16] += static_cast<std::int64_t>(n);
  t.disagree[MEmbree1] += off1;
  t.disagree[MEmbree16] += off16;
}

void replayTable(const char* name, const sr::Scene& scene, const std::vector<int>& rows,
  int repeats, Csv& csv)
{
  sr::RadiosityOptions options;
  options.visibility = sr::VisibilityMode::Hierarchy;
  options.estimator = sr::VisibilityEstimator::Sampled;
  const sr::Transport transport(scene, sr::transportOptions(options));
  const sr::TransportProbe probe(transport);
  sr::RadiosityOptions shaftOptions = options;
  shaftOptions.visibility = sr::VisibilityMode::Shaft;
  const sr::Transport proofs(scene, sr::transportOptions(shaftOptions)); // what Shaft mode proves before rays
  sr::RadiosityOptions noCacheOptions = shaftOptions;
  noCacheOptions.shadowCacheSize = 0;
  const sr::Transport proofsNoCache(scene, sr::transportOptions(noCacheOptions));
  sr::Bvh bvh;
  bvh.build(scene);
  std::unique_ptr<sr::EmbreeVisibility> embree;
  if (sr::EmbreeVisibility::available())
  {
    embree.reset(new sr::EmbreeVisibility(scene, 1));
  }
  std::vector<ReplayTotals> runs(repeats);
  std::vector<sr::ShadowSegment> segs;
  sr::CandidateList list;
  sr::CandidateHierarchy tree;
  std::vector<char> truth;
  sr::RowShadowCache recent, after; // Shaft's shadow cache before and after each pair
  double shaftBest = 0, bestOfBoth = 0;
  const int n = static_cast<int>(scene.patches().size());
  for (int e : rows)
  {
    recent = sr::RowShadowCache(); // each row starts empty, as formFactorsTo's scratch does
    for (int j = 0; j < n; ++j)
    {
      if (j == e || sr::Transport::backFacing(scene, e, j))
      {
        continue;
      }
      segs.clear();
      probe.shadowSegments(e, j, segs);
      if (segs.empty())
      {
        continue;
      }
      // One untimed pass first, so that every method finds the pair's data in cache (else
      // whichever runs second after another shaft method would find its walk warm).
      ReplayTotals warmUp;
      replayPair(scene, bvh, embree.get(), proofs, proofsNoCache, segs, list, tree, truth, recent, after, warmUp);
      double hierarchy = 1e300, shaft = 1e300;
      for (ReplayTotals& t : runs) // interleaved: every repeat of every method on this pair
      {
        replayPair(scene, bvh, embree.get(), proofs, proofsNoCache, segs, list, tree, truth, recent, after, t);
        hierarchy = std::min(hierarchy, t.lastHierarchy);
        shaft = std::min(shaft, t.lastShaft);
      }
      // The best any break-even rule ("skip the shaft where it cannot pay") could do:
      // each pair by the faster of the two, each timed by its best repeat (the noise of
      // one run would flatter the choice).
      shaftBest += shaft;
      bestOfBoth += std::min(shaft, hierarchy);
      recent = after;
    }
  }
  const ReplayTotals& t0 = runs[0];
  std::printf("\n#### %s, per query: %lld segments (%.0f%% blocked) of %zu rows, 1 thread, medians of %d\n\n",
    name, (long long)t0.segments, 100.0 * double(t0.blocked) / double(std::max<std::int64_t>(1, t0.segments)),
    rows.size(), repeats);
  std::printf("Shaft: %lld pairs answered by the shadow cache of recent blockers (no shaft); %lld shafts, "
              "%lld empty, %lld only touched and %lld closed by one blocker (no rays), "
              "%.1f candidates and %.1f walk nodes a shaft, %.0f segments a shaft built.\n\n",
    (long long)t0.cached, (long long)t0.shafts, (long long)t0.empty, (long long)t0.touched, (long long)t0.closed,
    double(t0.candidates) / double(std::max<std::int64_t>(1, t0.shafts)),
    double(t0.walkNodes) / double(std::max<std::int64_t>(1, t0.shafts)),
    double(t0.segments) / double(std::max<std::int64_t>(1, t0.shafts)));
  std::printf("| method | rays traced | seconds | Mrays/s (segments / s) | disagreements with Hierarchy | seconds / Shaft's |\n");
  std::printf("|---|---|---|---|---|---|\n");
  auto med = [&](int m) {
    std::vector<double> v;
    for (const ReplayTotals& t : runs)
    {
      v.push_back(t.seconds[m]);
    }
    return median(v);
  };
  for (int m = 0; m < MethodCount; ++m)
  {
    if (!embree && m >= MEmbree1)
    {
      continue;
    }
    std::printf("| %s | %lld | %.3f | %.2f | %lld | %.2f |\n", methodName(m), (long long)t0.rays[m], med(m),
      double(t0.segments) / med(m) / 1e6, (long long)t0.disagree[m], med(m) / med(MShaft));
    if (csv.file)
    {
      std::fprintf(csv.file, "\"%s\",%zu,\"%s\",replay,1,%zu,%lld,%lld,%lld,%.3f,%.3f,%.6f,%.6f\n", name,
        scene.patches().size(), methodName(m), rows.size(), (long long)t0.rays[m], (long long)t0.shafts,
        (long long)t0.empty, double(t0.candidates) / double(std::max<std::int64_t>(1, t0.shafts)),
        double(t0.walkNodes) / double(std::max<std::int64_t>(1, t0.shafts)), med(m), med(m));
      std::fflush(csv.file);
    }
  }
  std::printf("\nEach pair by the faster of Hierarchy and Shaft, each at its best of %d repeats "
              "(the best any break-even rule could do): %.3f s against Shaft's %.3f s, %.2f.\n",
    repeats, bestOfBoth, shaftBest, bestOfBoth / std::max(1e-300, shaftBest));
  std::fflush(stdout);
}

// The break-even of the candidate hierarchy: lists from how long get one.
void breakEven(const char* name, const sr::Scene& scene, const std::vector<int>& rows,
  int repeats, Csv& csv)
{
  std::vector<Variant> v;
  for (int t : { 4, 8, 16, 32, 64 })
  {
    v.push_back({ "Shaft, tree from " + std::to_string(t), sr::VisibilityMode::Shaft, t });
  }
  v.push_back({ "Shaft", sr::VisibilityMode::Shaft, 16 });
  table(name, scene, rows, sr::VisibilityEstimator::Sampled, repeats, 1, csv, v);
}

} // namespace

int main(int argc, char** argv)
{
  int repeats = 3, rows = 16;
  bool quick = false, study = false, perQueryOnly = false;
  const char* only = nullptr;
  Csv csv;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--repeats") && i + 1 < argc)
    {
      repeats = std::max(1, std::atoi(argv[++i]));
    }
    else if (!std::strcmp(argv[i], "--rows") && i + 1 < argc)
    {
      rows = std::max(1, std::atoi(argv[++i]));
    }
    else if (!std::strcmp(argv[i], "--csv") && i + 1 < argc)
    {
      csv.file = std::fopen(argv[++i], "w");
      if (!csv.file)
      {
        std::fprintf(stderr, "cannot write %s\n", argv[i]);
        return 2;
      }
      std::fprintf(csv.file, "scene,patches,mode,estimator,threads,rows,rays,shafts,empty,"
                             "mean_candidates,walk_nodes_per_shaft,visibility_s,total_s,"
                             "fully_blocked,points\n");
    }
    else if (!std::strcmp(argv[i], "--quick"))
    {
      quick = true;
    }
    else if (!std::strcmp(argv[i], "--only") && i + 1 < argc)
    {
      only = argv[++i]; // scenes whose name contains this
    }
    else if (!std::strcmp(argv[i], "--per-query"))
    {
      perQueryOnly = true; // the replay tables alone, no whole-pair tables
    }
    else if (!std::strcmp(argv[i], "--break-even"))
    {
      study = true;
    }
    else if (!std::strcmp(argv[i], "--threads"))
    {
      ++i; // ./run bench passes the other benchmarks' arguments; threads are fixed here
    }
    else
    {
      std::fprintf(stderr, "usage: %s [--repeats N] [--rows K] [--quick] [--per-query] [--break-even] [--only NAME] [--csv FILE]\n", argv[0]);
      return 2;
    }
  }
  if (quick)
  {
    repeats = 1;
    rows = 2;
  }
  std::printf("ShaftRadiosityScalingBench: %d rows per scene, medians of %d interleaved runs\n", rows, repeats);
  struct Case
  {
    const char* name;
    sr::SceneInput input;
  };
  std::vector<Case> cases;
  cases.push_back({ "open ground, 6 objects", sr::openGround(6, 24) });
  cases.push_back({ "partitioned room, 3 partitions", sr::partitionedRoom(3, 12) });
  cases.push_back({ "scaling room, 200 boxes", sr::scalingRoom(200) });
  cases.push_back({ "scaling room, 1000 boxes", sr::scalingRoom(1000) });
  if (!quick)
  {
    cases.push_back({ "scaling room, 5000 boxes", sr::scalingRoom(5000) });
  }
  for (const Case& c : cases)
  {
    if (only && !std::strstr(c.name, only))
    {
      continue;
    }
    const sr::Scene scene = build(c.input);
    // The largest scene gets half the rows (each costs about 15 times a small one's).
    const int sceneRows = scene.patches().size() > 20000 ? std::max(1, rows / 2) : rows;
    const std::vector<int> chosen = chooseRows(scene, sceneRows);
    if (study)
    {
      if (std::strstr(c.name, "room"))
      {
        breakEven(c.name, scene, chosen, repeats, csv);
      }
      continue;
    }
    replayTable(c.name, scene, chosen, repeats, csv);
    if (perQueryOnly)
    {
      continue;
    }
    // What a user feels: the default estimator, whole pairs (exact cuts, kernels, rays).
    std::vector<Variant> user = defaultVariants();
    user.erase(user.begin() + 1); // flat lists: the per-query table has them
    table(c.name, scene, chosen, sr::VisibilityEstimator::Exact, repeats, 1, csv, user);
    if (std::strstr(c.name, "1000 boxes"))
    {
      // 1 thread against 2, whole pairs, both estimators.
      for (int threads : { 1, 2 })
      {
        table(c.name, scene, chosen, sr::VisibilityEstimator::Sampled, repeats, threads, csv, user);
      }
      table(c.name, scene, chosen, sr::VisibilityEstimator::Exact, repeats, 2, csv, user);
    }
  }
  if (csv.file)
  {
    std::fclose(csv.file);
  }
  return 0;
}
