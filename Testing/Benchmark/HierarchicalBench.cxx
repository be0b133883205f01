// Gathering (every pair) against the hierarchical solver as scenes grow, at default
// options, 2 threads, both solvers on each size in turn, each solve in a child process
// of its own (its peak memory its own). Three families: rooms of boxes at a constant
// density (densityRoom), the urban canopy (reflectance 0.5), and a room of four finely tessellated spheres
// (sphereRoom). A size whose estimated time (grown from the family's last two sizes as
// n^p) passes the per-solve limit or the run's budget is listed as skipped with that
// estimate. Each hierarchical answer is judged against gathering's where gathering ran,
// and against the independent Monte Carlo reference (Testing/Support/MonteCarloReference.h,
// its noise stated) where gathering did not. Usage:
//   ShaftRadiosityHierarchicalBench [--quick] [--csv FILE] [--time-limit S] [--budget S]
//     [--threads T] [--no-gathering-above N] [--reference-rays R] [scene ...]
// scenes: density:<boxes>, canopy:<facets>, spheres:<rings>, room:<boxes>:<subdivisions>
// (clutteredRoom) or scaling:<boxes> (scalingRoom); given scenes replace the families.
#include "base/Executor.h"
#include "Radiosity.h"
#include "scene/Scene.h"
#include "scene/SceneLibrary.h"

#include "BenchSupport.h"
#include "MonteCarloReference.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{

struct Args
{
  bool quick = false;
  std::string csv;
  double timeLimit = 300; // one solve
  double budget = 1320;   // the whole run
  int threads = 2;
  std::size_t gatheringLimit = 1u << 30;
  int referenceRays = 4096; // per patch and batch on average, by area; 0: no reference
  std::vector<std::string> scenes;
};

struct Family
{
  std::string name;
  std::vector<std::string> specs; // smallest first
};

// What one solve measured; plain data, so that it crosses the pipe from the child whole.
struct Solve
{
  bool ran = false, ok = false, killed = false;
  int patches = 0, passes = 0;
  double seconds = 0, peakMiB = 0, power = 0, powerErrorEstimate = 0, targetError = 0;
  long long links = 0, leafLinks = 0, clusterLinks = 0, pairIntegrals = 0;
  bool targetMet = false, stoppedByBudget = false;
  double estimate = 0; // skipped: the estimated seconds
  char why[96] = "";
};

// The Monte Carlo reference of one size, plain data as Solve.
struct Reference
{
  bool ran = false, ok = false, killed = false;
  double seconds = 0, peakMiB = 0, power = 0;
  double powerNoise = 0; ///< the power's standard error, across the batches
  double l1Noise = 0;    ///< sum A times each patch's standard error: the L1's own uncertainty
  long long rays = 0;
  char why[96] = "";
};

// The Monte Carlo reference's batches: the spread of their powers is its noise.
constexpr int ReferenceBatches = 8;

struct Size
{
  std::string family, spec;
  Solve h, g;
  double powerDiff = -1, l1Diff = -1;
  int outside = -1; ///< patches (any channel) whose difference exceeds the two solves' estimates summed
  Reference ref;    ///< where gathering did not run
  double refPowerDiff = 0, refL1 = -1; ///< the hierarchical answer against it, relative to its power
};

// The canopy reflecting half of what it gets: as the thermal benchmark has it (reflectance
// 0) the radiosity is the emission whatever the form factors, and neither solver's
// error would be seen.
sr::SceneInput reflectingCanopy(int facets)
{
  sr::SceneInput s = sr::urbanCanopy(facets);
  std::fill(s.reflectance.begin(), s.reflectance.end(), 0.5);
  return s;
}

// A scene spec read: its family's name and numbers (a room's subdivisions default to 8).
struct Spec
{
  std::string family;
  int a = 0, b = 8;
};

// Reads `spec` whole; false where it names no scene (a room's boxes count from 0, every
// other number from 1, and nothing may follow).
bool parseSpec(const std::string& spec, Spec& out)
{
  const char* c = spec.c_str();
  for (const char* family : { "density", "canopy", "spheres", "scaling", "room" })
  {
    const std::string prefix = std::string(family) + ":";
    if (spec.compare(0, prefix.size(), prefix) != 0)
      continue;
    int end = 0;
    const char* rest = c + prefix.size();
    out = Spec{ family };
    const bool room = out.family == "room";
    const int got = room ? std::sscanf(rest, "%d%n:%d%n", &out.a, &end, &out.b, &end)
                         : std::sscanf(rest, "%d%n", &out.a, &end);
    return got >= 1 && end > 0 && rest[end] == 0 && out.a >= (room ? 0 : 1) && out.b > 0;
  }
  return false;
}

// The scene a spec names (parseSpec's, already checked).
sr::SceneInput sceneOf(const std::string& spec)
{
  Spec s;
  parseSpec(spec, s);
  if (s.family == "room")
    return sr::clutteredRoom(s.a, s.b);
  if (s.family == "density")
    return sr::densityRoom(s.a);
  if (s.family == "canopy")
    return reflectingCanopy(s.a);
  if (s.family == "spheres")
    return sr::sphereRoom(s.a);
  return sr::scalingRoom(s.a);
}

double since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// What the parent needs of an answer for the area-weighted difference and each patch's
// coverage without the scene: `weighted` gets A_k b_k per patch and channel, then A_k
// times b_k's error (0 past the end of `error`). Returns the sum of the first half.
double weigh(const sr::Scene& scene, const std::vector<double>& b, const std::vector<double>& error,
  std::vector<double>& weighted)
{
  const int ch = scene.channels();
  double sum = 0;
  for (std::size_t k = 0; k < b.size(); ++k)
  {
    weighted.push_back(scene.patches()[k / ch].area * b[k]);
    sum += weighted.back();
  }
  for (std::size_t k = 0; k < b.size(); ++k)
    weighted.push_back(scene.patches()[k / ch].area * (k < error.size() ? error[k] : 0.0));
  return sum;
}

// In the child: scene to answer, `weighted` as weigh() gives it.
Solve solveHere(const Args& a, const std::string& spec, sr::SolverKind kind, std::vector<double>& weighted)
{
  Solve s;
  s.ran = true;
  const sr::Scene scene = srbench::build(sceneOf(spec));
  sr::Executor executor;
  executor.threads = a.threads;
  sr::RadiosityOptions options;
  options.solver = kind;
  const auto t0 = std::chrono::steady_clock::now();
  const sr::RadiosityResult r = sr::solveRadiosity(scene, options, executor);
  s.seconds = since(t0);
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  s.peakMiB = u.ru_maxrss / 1024.0; // kilobytes on Linux
  s.ok = r.ok;
  s.patches = static_cast<int>(scene.patches().size());
  s.powerErrorEstimate = r.powerErrorEstimate;
  s.targetError = options.targetError;
  const sr::HierarchyStats& h = r.hierarchy;
  const bool hier = kind == sr::SolverKind::Hierarchical;
  s.links = h.links, s.leafLinks = h.leafLinks, s.clusterLinks = h.clusterLinks, s.passes = h.passes;
  s.pairIntegrals = hier ? h.leafPairIntegrations : r.visibility.pairs;
  s.stoppedByBudget = h.stoppedByBudget;
  s.targetMet = r.ok && r.powerErrorEstimate <= options.targetError;
  s.power = weigh(scene, r.radiosity, r.radiosityError, weighted);
  return s;
}

bool readAll(int fd, void* data, std::size_t bytes)
{
  char* p = static_cast<char*>(data);
  while (bytes > 0)
  {
    const ssize_t got = read(fd, p, bytes);
    if (got <= 0)
      return false;
    p += got, bytes -= std::size_t(got);
  }
  return true;
}

bool writeAll(int fd, const void* data, std::size_t bytes)
{
  const char* p = static_cast<const char*>(data);
  while (bytes > 0)
  {
    const ssize_t put = write(fd, p, bytes);
    if (put <= 0)
      return false;
    p += put, bytes -= std::size_t(put);
  }
  return true;
}

// In the child: the Monte Carlo reference of the scene, `weighted` as weigh() gives it,
// the reference's standard error for the error.
Reference referenceHere(const Args& a, const std::string& spec, std::vector<double>& weighted)
{
  Reference r;
  r.ran = true;
  const sr::Scene scene = srbench::build(sceneOf(spec));
  const srref::MonteCarloRadiosity mc = srref::monteCarloRadiosity(
    scene, a.referenceRays, ReferenceBatches, a.threads, 7, srref::RaySpread::ByArea);
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  r.peakMiB = u.ru_maxrss / 1024.0;
  r.ok = mc.power > 0;
  r.seconds = mc.seconds, r.power = mc.power, r.powerNoise = mc.powerStandardError, r.rays = mc.rays;
  weigh(scene, mc.radiosity, mc.standardError, weighted);
  for (std::size_t k = weighted.size() / 2; k < weighted.size(); ++k)
    r.l1Noise += weighted[k];
  r.l1Noise /= r.power > 0 ? r.power : 1;
  return r;
}

// `work` (a Solve or a Reference and the weighted answers) in a child, killed (SIGALRM)
// at `killAfter` seconds: an estimate that was too low must not eat the run's budget.
template <class Result, class Work>
Result runChild(double killAfter, Work work, std::vector<double>& weighted)
{
  int fd[2];
  Result s;
  if (pipe(fd) != 0)
    return s;
  std::fflush(stdout);
  const pid_t pid = fork();
  if (pid == 0)
  {
    close(fd[0]);
    alarm(unsigned(killAfter) + 1);
    std::vector<double> w;
    const Result mine = work(w);
    const std::size_t n = w.size();
    const bool sent = writeAll(fd[1], &mine, sizeof mine) && writeAll(fd[1], &n, sizeof n) &&
      writeAll(fd[1], w.data(), n * sizeof(double));
    _exit(sent ? 0 : 1);
  }
  close(fd[1]);
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t n = 0;
  bool got = readAll(fd[0], &s, sizeof s) && readAll(fd[0], &n, sizeof n);
  weighted.assign(got ? n : 0, 0.0);
  got = got && readAll(fd[0], weighted.data(), n * sizeof(double));
  close(fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (!got)
  {
    s = Result();
    s.killed = WIFSIGNALED(status);
    s.ran = !s.killed; // a failure is a result; a kill is not
    s.seconds = since(t0);
    std::snprintf(s.why, sizeof s.why, "%s after %.0f s", s.killed ? "killed" : "failed", s.seconds);
  }
  return s;
}

} // namespace

namespace
{

using Pick = const Solve& (*)(const Size&);
const Solve& hierOf(const Size& s) { return s.h; }
const Solve& gatherOf(const Size& s) { return s.g; }

// Least-squares slope of log seconds against log patches over the solves that ran.
double fitExponent(const std::vector<Size>& done, const std::string& family, Pick pick, int& points)
{
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  points = 0;
  for (const Size& s : done)
  {
    const Solve& v = pick(s);
    if (s.family != family || !v.ran || !v.ok || v.seconds <= 0)
      continue;
    const double x = std::log(double(v.patches)), y = std::log(v.seconds);
    sx += x, sy += y, sxx += x * x, sxy += x * y, ++points;
  }
  const double d = points * sxx - sx * sx;
  return points >= 2 && d > 0 ? (points * sxy - sx * sy) / d : 0;
}

// The time at `patches`, grown from the family's last two solves that ran as n^p (one
// solve: p = 2, every pair); 0 when none ran yet.
double estimateSeconds(const std::vector<Size>& done, const std::string& family, Pick pick, int patches)
{
  std::vector<const Solve*> ran;
  for (const Size& s : done)
    if (s.family == family && ((pick(s).ran && pick(s).ok) || pick(s).killed))
      ran.push_back(&pick(s)); // a killed solve's time: a lower bound, still a point
  if (ran.empty())
    return 0;
  const Solve& last = *ran.back();
  double p = 2;
  if (ran.size() >= 2)
  {
    const Solve& before = *ran[ran.size() - 2];
    p = std::log(last.seconds / before.seconds) / std::log(double(last.patches) / before.patches);
  }
  return last.seconds * std::pow(double(patches) / last.patches, std::max(p, 1.0));
}

// Whether a child estimated at `est` seconds, `spent` into the run, may not start: past the
// per-solve limit or what is left of the run's budget, said in `why`.
bool pastLimitOrBudget(const Args& a, double est, double spent, char (&why)[96])
{
  if (est > a.timeLimit)
    std::snprintf(why, sizeof why, "past the %.0f s limit", a.timeLimit);
  else if (spent + est > a.budget)
    std::snprintf(why, sizeof why, "past what is left of the run's %.0f s budget", a.budget);
  else
    return false;
  return true;
}

// When a child that started `spent` into the run is killed: at twice the limit, or once
// the budget is spent (a minute at least).
double killAfter(const Args& a, double spent)
{
  return std::min(2 * a.timeLimit, std::max(a.budget - spent, 60.0));
}

// Runs one solver on one size, or says why not (the estimate past the limit or the budget).
Solve measureOrSkip(const Args& a, const std::vector<Size>& done, const Size& size, Pick pick,
  sr::SolverKind kind, int patches, double spent, std::vector<double>& weighted)
{
  const double est = estimateSeconds(done, size.family, pick, patches);
  Solve s;
  s.patches = patches;
  s.estimate = est;
  if (kind == sr::SolverKind::Gathering && std::size_t(patches) > a.gatheringLimit)
    std::snprintf(s.why, sizeof s.why, "above --no-gathering-above");
  else if (!pastLimitOrBudget(a, est, spent, s.why))
    s = runChild<Solve>(killAfter(a, spent),
      [&](std::vector<double>& w) { return solveHere(a, size.spec, kind, w); }, weighted);
  if (!s.ran)
    s.patches = patches;
  return s;
}

// Where the hierarchical solve ran and gathering did not, the Monte Carlo reference, or
// why not: an earlier one was killed (a larger scene would be too), or its time, grown
// from the last reference's rays a second, passes the limit or what is left of the budget.
Reference referenceOrSkip(const Args& a, const std::vector<Size>& done, const Size& size, double spent,
  std::vector<double>& weighted)
{
  Reference r;
  if (a.referenceRays <= 0 || !size.h.ok || size.g.ok)
    return r;
  double rate = 0;
  for (const Size& s : done)
  {
    if (s.ref.killed)
    {
      std::snprintf(r.why, sizeof r.why, "skipped (the reference of %s was killed)", s.spec.c_str());
      return r;
    }
    if (s.ref.ok && s.ref.seconds > 0)
      rate = s.ref.rays / s.ref.seconds;
  }
  const double est = rate > 0 ? double(size.h.patches) * a.referenceRays * ReferenceBatches / rate : 0;
  char why[96];
  if (pastLimitOrBudget(a, est, spent, why))
  {
    std::snprintf(r.why, sizeof r.why, "skipped (estimated %.0f s, %s)", est, why);
    return r;
  }
  return runChild<Reference>(killAfter(a, spent),
    [&](std::vector<double>& w) { return referenceHere(a, size.spec, w); }, weighted);
}

// The hierarchical answer against the reference: power and area-weighted differences,
// relative to the reference's power.
void compareWithReference(Size& s, const std::vector<double>& wh, const std::vector<double>& wr)
{
  if (!s.h.ok || !s.ref.ok || wh.size() != wr.size() || wh.size() % 2 != 0)
    return;
  double l1 = 0;
  for (std::size_t k = 0; k < wh.size() / 2; ++k)
    l1 += std::abs(wh[k] - wr[k]);
  s.refPowerDiff = (s.h.power - s.ref.power) / s.ref.power;
  s.refL1 = l1 / s.ref.power;
}

// The two answers patch by patch: the first half of each vector A b, the second A times
// the error estimate. A patch is outside where the two differ by more than both solves'
// estimates together (each may err by its own).
void compare(Size& s, const std::vector<double>& wh, const std::vector<double>& wg)
{
  if (!s.h.ok || !s.g.ok || wh.size() != wg.size() || wh.size() % 2 != 0 || s.g.power <= 0)
    return;
  const std::size_t n = wh.size() / 2;
  const std::size_t ch = s.h.patches > 0 ? n / std::size_t(s.h.patches) : 1;
  double l1 = 0;
  s.outside = 0;
  for (std::size_t i = 0; i * ch < n; ++i)
  {
    bool out = false;
    for (std::size_t k = i * ch; k < (i + 1) * ch && k < n; ++k)
    {
      const double d = std::abs(wh[k] - wg[k]);
      l1 += d;
      out = out || d > wh[n + k] + wg[n + k];
    }
    s.outside += out ? 1 : 0;
  }
  s.powerDiff = (s.h.power - s.g.power) / s.g.power;
  s.l1Diff = l1 / s.g.power;
}

std::string seconds(const Solve& s)
{
  char b[128];
  if (s.ran && s.ok)
    std::snprintf(b, sizeof b, "%.2f", s.seconds);
  else if (s.killed || s.ran)
    std::snprintf(b, sizeof b, "%s", s.why);
  else if (s.estimate > 0)
    std::snprintf(b, sizeof b, "skipped (estimated %.0f s, %s)", s.estimate, s.why);
  else
    std::snprintf(b, sizeof b, "skipped (%s)", s.why);
  return b;
}

std::string estimateCell(const Solve& s)
{
  if (!s.ran || !s.ok)
    return "-";
  char b[48];
  std::snprintf(b, sizeof b, "%.2e %s", s.powerErrorEstimate, s.targetMet ? "(met)" : "(missed)");
  return b;
}

void printHeader(const Args& a)
{
  std::printf("ShaftRadiosityHierarchicalBench: Gathering against Hierarchical at default options "
              "(TargetError 1e-3), %d threads, each solve in its own process; limit %.0f s a solve, "
              "%.0f s the run%s\n\n", a.threads, a.timeLimit, a.budget, a.quick ? "; --quick" : "");
  std::printf("| family | scene | patches | gathering s | hierarchical s | gathering / hierarchical | "
              "peak MiB gathering | peak MiB hierarchical | links (leaf/cluster) | pair integrals "
              "hierarchical | pair integrals gathering | power difference | area-weighted difference | "
              "patches outside the two estimates | "
              "PowerErrorEstimate gathering (<= TargetError) | PowerErrorEstimate hierarchical | passes | "
              "hierarchical against the Monte Carlo reference, where gathering did not run |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
}

std::string links(const Solve& h)
{
  if (!h.ok)
    return "-";
  return std::to_string(h.links) + " (" + std::to_string(h.leafLinks) + "/" + std::to_string(h.clusterLinks) + ")";
}

// The reference's cell: the hierarchical power and area-weighted differences against it,
// each beside the reference's own noise, and what the reference cost.
std::string referenceCell(const Size& s)
{
  char b[256] = "-";
  if (s.ref.ok && s.refL1 >= 0)
    std::snprintf(b, sizeof b, "power %+.2e (its noise %.1e); area-weighted %.2e (its noise %.1e); %.2e rays, %.0f s, %.0f MiB",
      s.refPowerDiff, s.ref.powerNoise / s.ref.power, s.refL1, s.ref.l1Noise, double(s.ref.rays), s.ref.seconds,
      s.ref.peakMiB);
  else if (s.ref.ran || s.ref.killed || s.ref.why[0])
    std::snprintf(b, sizeof b, "%s", s.ref.why[0] ? s.ref.why : "failed");
  return b;
}

void printRow(const Size& s)
{
  auto num = [](double v, const char* fmt) {
    char b[48] = "-";
    if (v >= 0 || std::string(fmt) == "%+.2e")
      std::snprintf(b, sizeof b, fmt, v);
    return std::string(b);
  };
  const bool both = s.h.ok && s.g.ok;
  const bool diff = s.l1Diff >= 0;
  std::printf("| %s | %s | %d | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n",
    s.family.c_str(), s.spec.c_str(), s.h.patches, seconds(s.g).c_str(), seconds(s.h).c_str(),
    both ? num(s.g.seconds / s.h.seconds, "%.2f").c_str() : "-",
    s.g.ok ? num(s.g.peakMiB, "%.0f").c_str() : "-", s.h.ok ? num(s.h.peakMiB, "%.0f").c_str() : "-",
    links(s.h).c_str(), s.h.ok ? num(double(s.h.pairIntegrals), "%.0f").c_str() : "-",
    s.g.ok ? num(double(s.g.pairIntegrals), "%.0f").c_str() : "-",
    diff ? num(s.powerDiff, "%+.2e").c_str() : "-", diff ? num(s.l1Diff, "%.2e").c_str() : "-",
    diff ? (std::to_string(s.outside) + " of " + std::to_string(s.h.patches)).c_str() : "-",
    estimateCell(s.g).c_str(), estimateCell(s.h).c_str(), s.h.ok ? std::to_string(s.h.passes).c_str() : "-",
    referenceCell(s).c_str());
  std::fflush(stdout);
}

void writeCsv(const std::string& path, const std::vector<Size>& done)
{
  FILE* f = std::fopen(path.c_str(), "w");
  if (!f)
  {
    std::fprintf(stderr, "cannot write %s\n", path.c_str());
    std::exit(1);
  }
  std::fprintf(f, "family,scene,solver,patches,status,seconds,estimated_s,peak_mib,links,pair_integrals,"
                  "power_difference,area_weighted_difference,patches_outside,power_error_estimate,target_error,target_met,"
                  "reference_power_difference,reference_power_noise,reference_area_weighted_difference,"
                  "reference_area_weighted_noise,reference_rays,reference_seconds\n");
  for (const Size& s : done)
  {
    for (int k = 0; k < 2; ++k)
    {
      const Solve& v = k ? s.h : s.g;
      const char* status = v.ran ? (v.ok ? "ran" : "failed") : "skipped";
      std::fprintf(f, "%s,%s,%s,%d,%s,%.4f,%.1f,%.1f,%lld,%lld,%.4e,%.4e,%d,%.4e,%.1e,%d,", s.family.c_str(),
        s.spec.c_str(), k ? "hierarchical" : "gathering", v.patches, status, v.ok ? v.seconds : 0.0,
        v.estimate, v.peakMiB, v.links, v.pairIntegrals, s.powerDiff, s.l1Diff, s.outside, v.powerErrorEstimate,
        v.targetError, v.targetMet ? 1 : 0);
      // The reference judges the hierarchical answer: on its row, empty elsewhere.
      if (k && s.ref.ok && s.refL1 >= 0)
        std::fprintf(f, "%.4e,%.4e,%.4e,%.4e,%lld,%.1f\n", s.refPowerDiff, s.ref.powerNoise / s.ref.power, s.refL1,
          s.ref.l1Noise, s.ref.rays, s.ref.seconds);
      else
        std::fprintf(f, ",,,,,\n");
    }
  }
  std::fclose(f);
  std::printf("wrote %s\n", path.c_str());
}

std::vector<Family> families(const Args& a)
{
  if (!a.scenes.empty())
    return { { "given", a.scenes } };
  std::vector<Family> f = {
    { "density room", { "density:40", "density:200", "density:1000", "density:2000", "density:4500", "density:8000",
      "density:16000" } },
    { "urban canopy", { "canopy:500", "canopy:2000", "canopy:8000", "canopy:22000" } },
    { "sphere room", { "spheres:6", "spheres:12", "spheres:24", "spheres:48" } },
  };
  if (a.quick)
    for (Family& x : f)
      x.specs.resize(1);
  return f;
}

// Size by size across the families (the smallest of every family first), so that the
// budget cuts the largest sizes, not a whole family.
std::vector<Size> runAll(const Args& a)
{
  const std::vector<Family> fams = families(a);
  std::vector<Size> done;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t level = 0;; ++level)
  {
    bool any = false;
    for (const Family& f : fams)
    {
      if (level >= f.specs.size())
        continue;
      any = true;
      Size s;
      s.family = f.name, s.spec = f.specs[level];
      const int patches = static_cast<int>(sceneOf(s.spec).polygons.size());
      std::vector<double> wh, wg, wr;
      s.h = measureOrSkip(a, done, s, hierOf, sr::SolverKind::Hierarchical, patches, since(t0), wh);
      s.g = measureOrSkip(a, done, s, gatherOf, sr::SolverKind::Gathering, patches, since(t0), wg);
      compare(s, wh, wg);
      s.ref = referenceOrSkip(a, done, s, since(t0), wr);
      compareWithReference(s, wh, wr);
      printRow(s);
      done.push_back(s);
    }
    if (!any)
      return done;
  }
}

std::vector<std::string> familyNames(const std::vector<Size>& done)
{
  std::vector<std::string> names;
  for (const Size& s : done)
    if (names.empty() || names.back() != s.family)
      if (std::find(names.begin(), names.end(), s.family) == names.end())
        names.push_back(s.family);
  return names;
}

// Per family: the fitted exponents and, size by size, how many times faster the
// hierarchical solver was (below 1: slower).
void printGrowth(const std::vector<Size>& done)
{
  std::printf("\nGrowth, least-squares slope of log seconds against log patches over the sizes each "
              "solver ran (time ~ patches^p):\n\n");
  for (const std::string& f : familyNames(done))
  {
    int ng = 0, nh = 0;
    const double pg = fitExponent(done, f, gatherOf, ng), ph = fitExponent(done, f, hierOf, nh);
    std::string speed;
    for (const Size& s : done)
    {
      if (s.family != f || !s.h.ok || !s.g.ok)
        continue;
      char b[96];
      const double r = s.g.seconds / s.h.seconds;
      std::snprintf(b, sizeof b, "%s%d patches %.2fx %s", speed.empty() ? "" : ", ", s.h.patches,
        r >= 1 ? r : 1 / r, r >= 1 ? "faster" : "slower");
      speed += b;
    }
    auto p = [](double v, int n) {
      char b[48] = "not fitted (fewer than 2 sizes ran)";
      if (n >= 2)
        std::snprintf(b, sizeof b, "p = %.2f over %d sizes", v, n);
      return std::string(b);
    };
    std::printf("- %s: gathering %s, hierarchical %s; hierarchical against gathering: %s.\n", f.c_str(),
      p(pg, ng).c_str(), p(ph, nh).c_str(), speed.empty() ? "no size where both ran" : speed.c_str());
  }
}

// The size of `family` whose patch count is nearest `n` (in log), or null when none is
// within 1.5x of it: a target about n patches says nothing of a scene far from n.
const Size* nearest(const std::vector<Size>& done, const std::string& family, double n)
{
  const Size* best = nullptr;
  auto off = [n](const Size& s) { return std::abs(std::log(s.h.patches / n)); };
  for (const Size& s : done)
    if (s.family == family && (!best || off(s) < off(*best)))
      best = &s;
  return best && off(*best) <= std::log(1.5) ? best : nullptr;
}

const char* verdict(bool met) { return met ? "met" : "missed"; }

void printTenfold(const std::vector<Size>& done, const std::string& room)
{
  const Size* s = nearest(done, room, 2000);
  if (s && s->h.ok && s->g.ok)
  {
    const double r = s->g.seconds / s->h.seconds;
    std::printf("- A ~2 000-patch room at least 10x faster than gathering: %s (%d patches, %.2fx).\n",
      verdict(r >= 10), s->h.patches, r);
  }
  else
    std::printf("- A ~2 000-patch room at least 10x faster than gathering: not measured.\n");
}

// The hierarchical peak memory at `patches`, grown from the family's last two solves that
// ran as n^q (one solve: q = 1); 0 when none ran.
double estimateMiB(const std::vector<Size>& done, const std::string& family, int patches)
{
  std::vector<const Solve*> ran;
  for (const Size& s : done)
    if (s.family == family && s.h.ran && s.h.ok)
      ran.push_back(&s.h);
  if (ran.empty())
    return 0;
  const Solve& last = *ran.back();
  double q = 1;
  if (ran.size() >= 2)
    q = std::log(last.peakMiB / ran[ran.size() - 2]->peakMiB) / std::log(double(last.patches) / ran[ran.size() - 2]->patches);
  return last.peakMiB * std::pow(double(patches) / last.patches, std::max(q, 0.0));
}

// Each family's size nearest 30 000 patches (within 1.5x), measured or estimated.
void printThirtyThousand(const std::vector<Size>& done)
{
  for (const std::string& f : familyNames(done))
  {
    const Size* s = nearest(done, f, 3e4);
    if (!s)
    {
      std::printf("- ~30 000 patches under 2 minutes on %s: not measured (no size near it).\n", f.c_str());
      continue;
    }
    const bool ran = s->h.ran && s->h.ok;
    const double t = ran ? s->h.seconds : s->h.estimate;
    std::printf("- ~30 000 patches under 2 minutes on 2 cores, %s: %s%s (%d patches, %s %.0f s).\n", f.c_str(),
      t > 0 ? verdict(t <= 120) : "not measured", ran || t <= 0 ? "" : " (estimated)", s->h.patches,
      ran ? "measured" : "estimated", t);
  }
}

void printHundredThousand(const std::vector<Size>& done, const std::string& room)
{
  const Size* s = nearest(done, room, 1e5);
  if (!s)
  {
    std::printf("- 1e5 patches under 10 minutes and 4 GiB: not measured (no %s size near it).\n", room.c_str());
    return;
  }
  const bool ran = s->h.ran && s->h.ok;
  const double t = ran ? s->h.seconds : s->h.estimate;
  const double mib = ran ? s->h.peakMiB : estimateMiB(done, room, s->h.patches);
  std::printf("- 1e5 patches under 10 minutes and 4 GiB (%s, %d patches): time %s (%s %.0f s), memory %s "
              "(%s %.0f MiB).\n", room.c_str(), s->h.patches, t > 0 ? verdict(t <= 600) : "not measured",
    ran ? "measured" : "estimated", t, mib > 0 ? verdict(mib <= 4096) : "not measured",
    ran ? "measured" : "estimated", mib);
}

// The hierarchical exponent over the sizes run between 1e4 and 1e5 patches (a little
// wider: the families' sizes do not land on the ends).
void printGrowthTarget(const std::vector<Size>& done)
{
  for (const std::string& f : familyNames(done))
  {
    std::vector<Size> inRange;
    for (const Size& s : done)
      if (s.family == f && s.h.patches >= 7000 && s.h.patches <= 1.5e5)
        inRange.push_back(s);
    int n = 0, all = 0;
    const double p = fitExponent(inRange, f, hierOf, n), q = fitExponent(done, f, hierOf, all);
    if (n >= 2)
      std::printf("- Time no faster than patches^1.3 between 1e4 and 1e5, %s: %s (p = %.2f over %d sizes).\n",
        f.c_str(), verdict(p <= 1.3), p, n);
    else
      std::printf("- Time no faster than patches^1.3 between 1e4 and 1e5, %s: not measured (fewer than 2 "
                  "sizes ran there; p = %.2f over the %d sizes that ran).\n", f.c_str(), q, all);
  }
}

// Wherever both ran: the power difference within TargetError, and every patch within the
// two estimates.
void printAccuracy(const std::vector<Size>& done)
{
  int both = 0, outside = 0, patches = 0;
  double worst = 0, target = 0;
  for (const Size& s : done)
  {
    if (s.l1Diff < 0)
      continue;
    ++both;
    worst = std::max(worst, std::abs(s.powerDiff));
    target = s.h.targetError;
    outside += s.outside;
    patches += s.h.patches;
  }
  if (both == 0)
  {
    std::printf("- Hierarchical and gathering agree within TargetError in power: not measured.\n");
    return;
  }
  std::printf("- Hierarchical and gathering agree within TargetError in power, wherever both ran: %s "
              "(largest power difference %.2e over %d sizes).\n", verdict(worst <= target), worst, both);
  std::printf("- Every patch's difference within the two solves' estimates: %s (%d of %d patches "
              "outside).\n", verdict(outside == 0), outside, patches);
}

// Where gathering did not run: the hierarchical power within TargetError of the Monte
// Carlo reference, allowing twice the reference's noise; a reference whose noise is above
// a third of TargetError cannot tell.
void printReferenceAccuracy(const std::vector<Size>& done)
{
  for (const Size& s : done)
  {
    if (!s.ref.ok || s.refL1 < 0)
    {
      if (s.ref.ran || s.ref.killed || s.ref.why[0])
        std::printf("- %s (%d patches), where gathering did not run: the hierarchical power against the Monte "
                    "Carlo reference: not measured (%s).\n", s.spec.c_str(), s.h.patches,
          s.ref.why[0] ? s.ref.why : "the reference failed");
      continue;
    }
    const double noise = s.ref.powerNoise / s.ref.power, target = s.h.targetError;
    const bool judged = noise <= target / 3;
    std::printf("- %s (%d patches), where gathering did not run: the hierarchical power within TargetError of the "
                "Monte Carlo reference, allowing twice its noise: %s (difference %+.2e, the reference's noise %.1e).\n",
      s.spec.c_str(), s.h.patches,
      judged ? verdict(std::abs(s.refPowerDiff) <= target + 2 * noise) : "not judged (the reference's noise is "
        "above a third of TargetError)", s.refPowerDiff, noise);
  }
}

// The urban scene of about 22 000 facets in under 10 minutes, each solver.
void printUrban(const std::vector<Size>& done)
{
  const Size* s = nearest(done, "urban canopy", 22000);
  if (!s)
  {
    std::printf("- The urban scene of ~22 000 facets under 10 minutes on 2 cores: not measured.\n");
    return;
  }
  auto one = [](const Solve& v) {
    char b[96];
    if (v.ran && v.ok)
      std::snprintf(b, sizeof b, "%s (measured %.0f s)", verdict(v.seconds <= 600), v.seconds);
    else if (v.estimate > 0)
      std::snprintf(b, sizeof b, "%s (estimated %.0f s)", verdict(v.estimate <= 600), v.estimate);
    else
      std::snprintf(b, sizeof b, "not measured");
    return std::string(b);
  };
  std::printf("- The urban scene of ~22 000 facets under 10 minutes on 2 cores (%d facets): hierarchical %s, "
              "gathering %s.\n", s->h.patches, one(s->h).c_str(), one(s->g).c_str());
}

void printTargets(const std::vector<Size>& done)
{
  std::printf("\nThe project's targets for the hierarchical solver (estimates grown from the last two sizes "
              "measured):\n\n");
  const std::string room = "density room";
  printTenfold(done, room);
  printThirtyThousand(done);
  printHundredThousand(done, room);
  printGrowthTarget(done);
  printUrban(done);
  printAccuracy(done);
  printReferenceAccuracy(done);
}

const char* const Usage =
  "usage: ShaftRadiosityHierarchicalBench [--quick] [--csv FILE] [--time-limit S] [--budget S]\n"
  "  [--threads T] [--no-gathering-above N] [--reference-rays R] [scene ...]\n"
  "--reference-rays: rays per patch in each of the Monte Carlo reference's 8 batches, on\n"
  "  average (by area; 0: no reference), where the hierarchical solve ran and gathering did not\n"
  "scenes: density:<boxes>, canopy:<facets>, spheres:<rings>, room:<boxes>[:<subdivisions>],\n"
  "  scaling:<boxes>\n";

Args parse(int argc, char** argv)
{
  Args a;
  for (int k = 1; k < argc; ++k)
  {
    const std::string arg = argv[k];
    const bool more = k + 1 < argc;
    if (arg == "--quick")
      a.quick = true;
    else if (arg == "--csv" && more)
      a.csv = argv[++k];
    else if (arg == "--time-limit" && more)
      a.timeLimit = std::atof(argv[++k]);
    else if (arg == "--budget" && more)
      a.budget = std::atof(argv[++k]);
    else if (arg == "--threads" && more)
      a.threads = std::atoi(argv[++k]);
    else if (arg == "--no-gathering-above" && more)
      a.gatheringLimit = std::strtoul(argv[++k], nullptr, 10);
    else if (arg == "--reference-rays" && more)
      a.referenceRays = std::atoi(argv[++k]);
    else if (arg == "--help" || arg == "-h")
    {
      std::printf("%s", Usage);
      std::exit(0);
    }
    else if (Spec spec; parseSpec(arg, spec))
      a.scenes.push_back(arg);
    else
    {
      std::fprintf(stderr, "%s: %s is not an option or a scene\n%s", argv[0], arg.c_str(), Usage);
      std::exit(2);
    }
  }
  if (!(a.timeLimit > 0) || !(a.budget > 0) || a.threads < 0 || a.referenceRays < 0)
  {
    std::fprintf(stderr, "%s: --time-limit and --budget take positive numbers, --threads and "
      "--reference-rays one from 0 (every core; no reference)\n%s", argv[0], Usage);
    std::exit(2);
  }
  return a;
}

} // namespace

int main(int argc, char** argv)
{
  const Args a = parse(argc, argv);
  printHeader(a);
  const std::vector<Size> done = runAll(a);
  printGrowth(done);
  if (a.scenes.empty())
    printTargets(done);
  if (!a.csv.empty())
    writeCsv(a.csv, done);
  for (const Size& s : done)
    if ((s.h.ran && !s.h.ok) || (s.g.ran && !s.g.ok && !s.g.killed))
      return 1;
  return 0;
}
