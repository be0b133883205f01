// What a thermal engineer with a View3D model sees: the view factors of every facet of
// an urban canopy (SceneLibrary's urbanCanopy) in ViewFactors mode (unit emission, no
// reflection, the kept matrix), written as Matrix Market; time to the file, peak memory,
// and the matrix's reciprocity, row sums and error against a tight run on sample rows.
// With VIEW3D=/path/to/View3D, View3D runs on the same mesh (written as .vs3), one
// thread each side, and its factors are compared. Usage:
//   ShaftRadiosityThermalBench [--quick] [--sizes N,N,...] [--threads T]
//     [--also-threads T2] [--time-limit SECONDS] [--out DIR] [--no-view3d-above N]
// Each size runs in a child process of its own, so that its peak memory is its own.
// --also-threads times the same scene to the same file once more on T2 threads, in a
// child of its own: View3D is compared on one thread, the 10-minute target is on 2 cores.
#include "Radiosity.h"
#include "output/FormFactorExport.h"
#include "scene/SceneLibrary.h"
#include "scene/View3DInput.h"
#include "transport/Transport.h"

#include "BenchSupport.h"

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

namespace
{

struct Args
{
  std::vector<int> sizes{ 2000, 5000, 22000 };
  int threads = 1;
  int alsoThreads = 0;      // > 0: the time to the file once more on this many threads
  double timeLimit = 1200;  // seconds a size may take, ours or View3D's
  std::string out = "out/bench/thermal";
  std::string view3d;       // $VIEW3D
  int view3dAbove = 1 << 30; // larger sizes leave View3D out
};

// What one size measured; plain data, so that it crosses the pipe from the child whole.
struct Row
{
  int asked = 0, patches = 0;
  double seconds = 0, peakMiB = 0, matrixMiB = 0;
  long long nonzeros = 0;
  double reciprocity = 0, worstRowSum = 0;
  long long rowsOver = 0;
  double tightWorst = 0, tightMean = 0;
  bool viewRan = false;
  char viewNote[96] = "";
  double viewSeconds = 0, viewPeakMiB = 0;
  double viewRowWorst = 0, viewRowMean = 0, viewSumWorst = 0, viewSumMean = 0;
  double viewTightWorst = 0, viewTightMean = 0;
  double alsoSeconds = -1, alsoPeakMiB = -1; // on Args::alsoThreads threads
};

double since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double peakMiB(int who)
{
  rusage u{};
  getrusage(who, &u);
  return u.ru_maxrss / 1024.0; // kilobytes on Linux
}

// The mesh as View3D input: every point a vertex, every polygon a surface, in the
// scene's order, so that surface k is patch k - 1. Emissivity 0.999 stands for our 1
// (View3D replaces anything above it), and emit=0 leaves it out of the factors anyway.
void writeVs3(const sr::SceneInput& s, const std::string& path)
{
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f)
  {
    std::fprintf(stderr, "cannot write %s\n", path.c_str());
    std::exit(1);
  }
  std::fprintf(f, "T urban canopy, %zu facets\nC eps=1e-4 encl=0 list=0 emit=0 out=0\nF 3\n",
    s.polygons.size());
  for (std::size_t k = 0; k < s.points.size(); ++k)
  {
    std::fprintf(f, "V %zu %.9g %.9g %.9g\n", k + 1, s.points[k][0], s.points[k][1], s.points[k][2]);
  }
  for (std::size_t k = 0; k < s.polygons.size(); ++k)
  {
    const auto& p = s.polygons[k];
    std::fprintf(f, "S %zu %lld %lld %lld %lld 0 0 0.999 f%zu\n", k + 1, (long long)p[0] + 1,
      (long long)p[1] + 1, (long long)p[2] + 1, p.size() > 3 ? (long long)p[3] + 1 : 0LL, k + 1);
  }
  std::fprintf(f, "End of data\n");
  std::fclose(f);
}

// The writer checked by the engine's own .vs3 reader: every facet read back as a surface.
void checkVs3(const std::string& path, std::size_t facets)
{
  std::ifstream in(path);
  sr::View3DInput input;
  std::string error;
  if (!sr::readView3DInput(in, input, error) || input.surfaces.size() != facets)
  {
    std::fprintf(stderr, "%s does not read back: %s\n", path.c_str(), error.c_str());
    std::exit(1);
  }
}

sr::RadiosityOptions viewFactorOptions(double targetError)
{
  sr::RadiosityOptions o;
  o.targetError = targetError;
  o.keepFormFactors = true;
  return o;
}

// Reciprocity, row sums and nonzeros of the kept matrix M = A_i F_ij (its stored
// entries: the others are zero, and so is their mirror where reciprocity holds; an
// entry whose mirror is missing is compared against 0 from its own row).
void matrixChecks(const sr::Scene& scene, const sr::SparseMatrix& m, Row& r)
{
  const std::size_t n = scene.patches().size();
  double biggest = 0, asym = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    double sum = 0;
    for (std::size_t k = m.rowBegin(i); k < m.rowEnd(i); ++k)
    {
      const double v = m.value[k];
      r.nonzeros += v != 0;
      biggest = std::max(biggest, std::abs(v));
      asym = std::max(asym, std::abs(v - double(m.at(m.column[k], i))));
      sum += v;
    }
    sum /= scene.patches()[i].area;
    r.worstRowSum = std::max(r.worstRowSum, sum);
    r.rowsOver += sum > 1 + 1e-6;
  }
  r.reciprocity = biggest > 0 ? asym / biggest : 0;
}

// Row i of a matrix, written out whole into the vector.
using DenseRow = std::function<void(std::size_t, std::vector<float>&)>;

DenseRow rowsOf(const sr::SparseMatrix& m)
{
  return [&m](std::size_t i, std::vector<float>& row) { m.denseRow(i, row); };
}

DenseRow rowsOf(const std::vector<float>& m, std::size_t n)
{
  return [&m, n](std::size_t i, std::vector<float>& row) {
    row.assign(m.begin() + static_cast<std::ptrdiff_t>(i * n), m.begin() + static_cast<std::ptrdiff_t>((i + 1) * n));
  };
}

// 20 rows spread over the patches from a TargetError 1e-5 transport: row i is
// Fref_ij = A_j Fref(j -> i) / A_i.
struct Reference
{
  std::vector<int> rows;
  std::vector<std::vector<double>> f;
};

Reference tightRows(const sr::Scene& scene, const sr::Executor& executor)
{
  const int n = static_cast<int>(scene.patches().size()), rows = std::min(20, n);
  sr::Transport transport(scene, sr::transportOptions(viewFactorOptions(1e-5)));
  std::vector<float> column, error;
  sr::VisibilityStats stats;
  Reference ref;
  for (int k = 0; k < rows; ++k)
  {
    const int i = static_cast<int>((static_cast<long long>(k) * n) / rows);
    transport.formFactorsTo(i, column, error, stats, executor);
    std::vector<double> row(n);
    for (int j = 0; j < n; ++j)
      row[j] = scene.patches()[j].area * double(column[j]) / scene.patches()[i].area;
    ref.rows.push_back(i);
    ref.f.push_back(std::move(row));
  }
  return ref;
}

// Over the reference rows: sum_j |F_ij - Fref_ij| / sum_j Fref_ij, worst and mean, with
// F_ij = m(i, j) / scale_i (scale: the areas for the kept matrix, 1 for View3D's).
void tightError(const Reference& ref, const DenseRow& m, const std::vector<double>& scale,
  double& worst, double& mean)
{
  const std::size_t n = scale.size();
  std::vector<float> row;
  for (std::size_t k = 0; k < ref.rows.size(); ++k)
  {
    const std::size_t i = ref.rows[k];
    m(i, row);
    double diff = 0, sum = 0;
    for (std::size_t j = 0; j < n; ++j)
    {
      diff += std::abs(row[j] / scale[i] - ref.f[k][j]);
      sum += ref.f[k][j];
    }
    const double rel = sum > 0 ? diff / sum : 0;
    worst = std::max(worst, rel);
    mean += rel / ref.rows.size();
  }
}

// View3D's text output (header, areas, n rows of F(i -> j), emissivities): the rows.
bool readView3DOutput(const std::string& path, std::size_t n, std::vector<float>& f)
{
  std::FILE* in = std::fopen(path.c_str(), "r");
  char header[256];
  if (!in || !std::fgets(header, sizeof header, in))
  {
    if (in)
      std::fclose(in);
    return false;
  }
  f.assign(n * n, 0);
  float skip = 0;
  bool ok = true;
  for (std::size_t k = 0; k < n && ok; ++k)
    ok = std::fscanf(in, "%f", &skip) == 1;
  for (std::size_t k = 0; k < n * n && ok; ++k)
    ok = std::fscanf(in, "%f", &f[k]) == 1;
  std::fclose(in);
  return ok;
}

// Runs View3D in `dir` (it writes View3D.log where it runs), stopped by a CPU limit.
// Its wall time and peak memory from wait4; false with the reason in r.viewNote.
bool runView3D(const Args& a, const std::string& dir, Row& r)
{
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0)
  {
    const rlim_t cpu = static_cast<rlim_t>(a.timeLimit);
    const rlimit limit{ cpu, cpu };
    setrlimit(RLIMIT_CPU, &limit);
    if (chdir(dir.c_str()) != 0)
      _exit(126);
    // Its progress goes to a file: the table is on our standard output.
    std::FILE* log = std::freopen("view3d.stdout", "w", stdout);
    if (!log || dup2(fileno(stdout), STDERR_FILENO) < 0)
      _exit(126);
    execl(a.view3d.c_str(), a.view3d.c_str(), "canopy.vs3", "view3d.txt", static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  rusage u{};
  wait4(pid, &status, 0, &u);
  r.viewSeconds = since(t0);
  r.viewPeakMiB = u.ru_maxrss / 1024.0;
  if (WIFSIGNALED(status) && WTERMSIG(status) == SIGXCPU)
  {
    std::snprintf(r.viewNote, sizeof r.viewNote, "View3D stopped at the %.0f s limit", a.timeLimit);
    return false;
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
  {
    std::snprintf(r.viewNote, sizeof r.viewNote, "View3D failed (status %d)", status);
    return false;
  }
  return true;
}

// Per row i: sum_j |F_ij - G_ij| (G View3D's) and |sum_j F_ij - sum_j G_ij|, worst and mean.
void compareView3D(const sr::Scene& scene, const sr::SparseMatrix& m, const std::vector<float>& g, Row& r)
{
  const std::size_t n = scene.patches().size();
  std::vector<float> row;
  for (std::size_t i = 0; i < n; ++i)
  {
    const double ai = scene.patches()[i].area;
    m.denseRow(i, row);
    double l1 = 0, ours = 0, theirs = 0;
    for (std::size_t j = 0; j < n; ++j)
    {
      const double f = row[j] / ai;
      l1 += std::abs(f - g[i * n + j]);
      ours += f;
      theirs += g[i * n + j];
    }
    r.viewRowWorst = std::max(r.viewRowWorst, l1);
    r.viewRowMean += l1 / n;
    r.viewSumWorst = std::max(r.viewSumWorst, std::abs(ours - theirs));
    r.viewSumMean += std::abs(ours - theirs) / n;
  }
}

void view3DSide(const Args& a, const sr::Scene& scene, const sr::SparseMatrix& m,
  const Reference& ref, const std::string& dir, Row& r)
{
  if (a.view3d.empty())
  {
    std::snprintf(r.viewNote, sizeof r.viewNote, "View3D not given: comparison skipped");
    return;
  }
  if (r.patches > a.view3dAbove)
  {
    std::snprintf(r.viewNote, sizeof r.viewNote, "View3D not run above %d facets", a.view3dAbove);
    return;
  }
  std::vector<float> g;
  if (!runView3D(a, dir, r))
    return;
  if (!readView3DOutput(dir + "/view3d.txt", scene.patches().size(), g))
  {
    std::snprintf(r.viewNote, sizeof r.viewNote, "View3D's output did not read back");
    return;
  }
  r.viewRan = true;
  compareView3D(scene, m, g, r);
  tightError(ref, rowsOf(g, scene.patches().size()), std::vector<double>(scene.patches().size(), 1.0),
    r.viewTightWorst, r.viewTightMean);
}

// The view factors of `scene` to a Matrix Market file at `path`; exits on failure.
sr::RadiosityResult solveToFile(const sr::Scene& scene, const sr::Executor& executor,
  const std::string& path, int facets)
{
  const sr::RadiosityResult result = sr::solveRadiosity(scene, viewFactorOptions(1e-3), executor);
  std::string error;
  if (!result.ok || !sr::writeFormFactors(path, sr::FormFactorFormat::MatrixMarket,
                      sr::formFactorPatches(scene, 0), result.areaFormFactors, false, error))
  {
    std::fprintf(stderr, "%d facets: %s%s\n", facets, result.error.c_str(), error.c_str());
    std::exit(1);
  }
  return result;
}

// The same size once more, in a child of its own, on Args::alsoThreads threads: the
// time from the mesh to the file and the peak memory, nothing else.
Row timeAlso(const Args& a, int facets)
{
  Row r;
  const sr::SceneInput input = sr::urbanCanopy(facets);
  sr::Executor executor;
  executor.threads = a.alsoThreads;
  const auto t0 = std::chrono::steady_clock::now();
  const sr::Scene scene = srbench::build(input);
  solveToFile(scene, executor, a.out + "/" + std::to_string(facets) + "/canopy-threads.mtx", facets);
  r.alsoSeconds = since(t0);
  r.alsoPeakMiB = peakMiB(RUSAGE_SELF);
  return r;
}

// One size, in the child: scene to Matrix Market file (timed, peak memory taken there),
// then the checks and View3D, whose memory the peak above does not include.
Row measure(const Args& a, int facets)
{
  Row r;
  r.asked = facets;
  const std::string dir = a.out + "/" + std::to_string(facets);
  mkdir(dir.c_str(), 0777);
  const sr::SceneInput input = sr::urbanCanopy(facets);
  writeVs3(input, dir + "/canopy.vs3");
  checkVs3(dir + "/canopy.vs3", input.polygons.size());
  sr::Executor executor;
  executor.threads = a.threads;
  const auto t0 = std::chrono::steady_clock::now();
  const sr::Scene scene = srbench::build(input);
  const sr::RadiosityResult result = solveToFile(scene, executor, dir + "/canopy.mtx", facets);
  r.seconds = since(t0);
  r.peakMiB = peakMiB(RUSAGE_SELF);
  r.matrixMiB = double(result.matrixBytes) / 1048576.0;
  r.patches = static_cast<int>(scene.patches().size());
  matrixChecks(scene, result.areaFormFactors, r);
  const Reference ref = tightRows(scene, executor);
  std::vector<double> areas;
  for (const sr::Patch& p : scene.patches())
    areas.push_back(p.area);
  tightError(ref, rowsOf(result.areaFormFactors), areas, r.tightWorst, r.tightMean);
  view3DSide(a, scene, result.areaFormFactors, ref, dir, r);
  return r;
}

bool runChild(const std::function<Row()>& measure, Row& r)
{
  int fd[2];
  if (pipe(fd) != 0)
    return false;
  std::fflush(stdout);
  const pid_t pid = fork();
  if (pid == 0)
  {
    close(fd[0]);
    const Row row = measure();
    const bool sent = write(fd[1], &row, sizeof row) == static_cast<ssize_t>(sizeof row);
    _exit(sent ? 0 : 1);
  }
  close(fd[1]);
  const bool got = read(fd[0], &r, sizeof r) == static_cast<ssize_t>(sizeof r);
  close(fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return got && WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

double physicalMiB()
{
  return double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGE_SIZE)) / 1048576.0;
}

// Why a size is not run, from the sizes measured: time grows as n^p (p from the last
// two, else 2: every pair), memory per pair as measured. Empty when it is run.
std::string skipReason(const Args& a, const std::vector<Row>& done, int facets, double& seconds, double& mib)
{
  if (done.empty())
    return "";
  const Row& last = done.back();
  double p = 2;
  if (done.size() >= 2)
  {
    const Row& before = done[done.size() - 2];
    p = std::log(last.seconds / before.seconds) / std::log(double(last.patches) / before.patches);
  }
  // The canopy's own patch count, not the one asked for: the plots come in whole numbers.
  const double grow = double(sr::urbanCanopy(facets).polygons.size()) / last.patches;
  seconds = last.seconds * std::pow(grow, p);
  mib = last.peakMiB * grow * grow;
  char why[160] = "";
  if (seconds > a.timeLimit)
    std::snprintf(why, sizeof why, "estimated %.0f s (time growing as n^%.2f) past the %.0f s limit",
      seconds, p, a.timeLimit);
  else if (mib > 0.8 * physicalMiB())
    std::snprintf(why, sizeof why, "estimated %.0f MiB past 80%% of the %.0f MiB memory", mib, physicalMiB());
  return why;
}

void printHeader(const Args& a)
{
  std::printf("ShaftRadiosityThermalBench: urban canopy, ViewFactors mode (emission 1, reflectance 0, "
              "TargetError 1e-3), %d thread(s); View3D eps=1e-4, 1 thread; limit %.0f s a size\n\n",
    a.threads, a.timeLimit);
  if (!a.view3d.empty())
    std::printf("View3D: %s (its own build, outside this project)\n\n", a.view3d.c_str());
  std::printf("| facets asked | patches | seconds to .mtx | peak MiB | stored matrix MiB | nonzeros | reciprocity error | "
              "worst row sum | rows > 1+1e-6 | tight L1/row sum worst (mean), 20 rows | View3D seconds | "
              "View3D peak MiB | ours / View3D time | View3D tight L1/row sum worst (mean) | "
              "row L1 diff worst (mean) | row sum diff worst (mean) |");
  if (a.alsoThreads > 0)
    std::printf(" seconds to .mtx on %d threads | peak MiB on %d threads |", a.alsoThreads, a.alsoThreads);
  std::printf("\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|%s\n",
    a.alsoThreads > 0 ? "---|---|" : "");
}

void printRow(const Args& a, const Row& r)
{
  std::printf("| %d | %d | %.2f | %.0f | %.1f | %lld | %.2e | %.6f | %lld | %.2e (%.2e) | ", r.asked, r.patches,
    r.seconds, r.peakMiB, r.matrixMiB, r.nonzeros, r.reciprocity, r.worstRowSum, r.rowsOver, r.tightWorst, r.tightMean);
  if (r.viewRan)
    std::printf("%.2f | %.0f | %.3f | %.2e (%.2e) | %.2e (%.2e) | %.2e (%.2e) |", r.viewSeconds,
      r.viewPeakMiB, r.seconds / r.viewSeconds, r.viewTightWorst, r.viewTightMean, r.viewRowWorst,
      r.viewRowMean, r.viewSumWorst, r.viewSumMean);
  else
    std::printf("%s | - | - | - | - | - |", r.viewNote);
  if (a.alsoThreads > 0)
    std::printf(" %.2f | %.0f |", r.alsoSeconds, r.alsoPeakMiB);
  std::printf("\n");
  std::fflush(stdout);
}

// The project's targets against what was measured (or estimated, for a size skipped).
struct Estimate
{
  int facets = 0;
  double seconds = 0, mib = 0;
};

void printTargets(const Args& a, const std::vector<Row>& done, const std::vector<Estimate>& skipped)
{
  std::printf("\nTargets (22,000 facets under 600 s on 2 cores and under 1 GiB; at least 5x View3D's "
              "speed, 1 thread each):\n\n");
  for (const Row& r : done)
  {
    const double dense = 4.0 * r.patches * double(r.patches) / 1048576.0;
    std::printf("- %d patches: %.1f s on %d thread(s)%s, peak %.0f MiB (the stored matrix %.1f MiB, "
                "where its dense floats alone would take %.0f MiB)", r.patches, r.seconds, a.threads,
      a.threads == 1 ? " (2 cores at best half)" : "", r.peakMiB, r.matrixMiB, dense);
    if (r.alsoSeconds > 0)
      std::printf("; on %d threads %.1f s at a peak of %.0f MiB%s", a.alsoThreads, r.alsoSeconds,
        r.alsoPeakMiB, r.asked < 22000 ? "" : a.alsoThreads > 2 ? " (more than 2 threads: not the target's)"
          : r.alsoSeconds <= 600 && r.alsoPeakMiB <= 1024 ? ", within the 600 s and 1 GiB targets"
                                                           : ", missing the 600 s or 1 GiB target");
    if (r.viewRan)
      std::printf("; View3D / ours %.2fx, %s the 5x target", r.viewSeconds / r.seconds,
        r.viewSeconds >= 5 * r.seconds ? "meets" : "misses");
    std::printf(".\n");
  }
  for (const Estimate& e : skipped)
  {
    // An estimate within a tenth of the target says neither: it moves that much between runs.
    const double ofTarget = e.seconds / (a.threads == 1 ? 2 : 1) / 600;
    std::printf("- %d facets: not run; estimated %.0f s on %d thread(s) and %.0f MiB from the measured "
                "growth: %s the 600 s target at twice the speed on 2 cores, %s the 1 GiB target.\n",
      e.facets, e.seconds, a.threads, e.mib,
      ofTarget > 1.1 ? "misses" : ofTarget < 0.9 ? "may meet" : "is about at (within the estimate's noise)",
      e.mib > 1024 ? "misses" : "may meet");
  }
}

// Why the targets are missed, from the same measurements: the growth in time, the
// matrix's bytes, and the accuracy each side bought for its time.
void printWhy(const std::vector<Row>& done, int largest)
{
  if (done.size() < 2)
    return;
  const Row &a = done[done.size() - 2], &b = done.back();
  const double p = std::log(b.seconds / a.seconds) / std::log(double(b.patches) / a.patches);
  const double n = sr::urbanCanopy(largest).polygons.size();
  std::printf("\nWhy: every one of the n(n-1)/2 pairs that the cluster shafts do not settle "
              "first (blocks of pairs hidden from each other, field data PairsInHiddenBlocks) is "
              "integrated, so time grows as n^%.2f (%d to %d patches)", p, a.patches, b.patches);
  // The largest size asked was skipped: how far past the last one run it lies.
  if (n > 1.05 * b.patches)
    std::printf(" and the %d-facet run would take about %.0f times the %d-patch one", largest,
      std::pow(n / b.patches, p), b.patches);
  std::printf("; the matrix kept and written holds only its non-zero entries (%.1f%% of the "
              "%d x %d at %d patches: %.1f MiB with their errors and column indices, where the "
              "dense floats alone would take %.0f MiB).",
    100.0 * double(b.nonzeros) / (double(b.patches) * b.patches), b.patches, b.patches, b.patches,
    b.matrixMiB, 4.0 * b.patches * double(b.patches) / 1048576.0);
  if (b.viewRan && b.tightMean > 0)
    std::printf(" At the same time View3D's rows lie %.1f times further from the tight rows than ours "
                "(mean L1 over the row sum): the time goes into accuracy (TargetError 1e-3 against "
                "View3D's eps 1e-4 and six printed decimals), not speed.",
      b.viewTightMean / b.tightMean);
  std::printf("\n");
}

Args parse(int argc, char** argv)
{
  Args a;
  if (const char* v = std::getenv("VIEW3D"))
    a.view3d = v;
  for (int k = 1; k < argc; ++k)
  {
    const std::string arg = argv[k];
    const bool more = k + 1 < argc;
    if (arg == "--quick")
      a.sizes = { 2000 };
    else if (arg == "--sizes" && more)
    {
      a.sizes.clear();
      for (const char* p = argv[++k]; *p; p += *p == ',')
        a.sizes.push_back(static_cast<int>(std::strtol(p, const_cast<char**>(&p), 10)));
    }
    else if (arg == "--threads" && more)
      a.threads = std::atoi(argv[++k]);
    else if (arg == "--also-threads" && more)
      a.alsoThreads = std::atoi(argv[++k]);
    else if (arg == "--time-limit" && more)
      a.timeLimit = std::atof(argv[++k]);
    else if (arg == "--out" && more)
      a.out = argv[++k];
    else if (arg == "--no-view3d-above" && more)
      a.view3dAbove = std::atoi(argv[++k]);
    else
    {
      std::fprintf(stderr, "unknown argument %s\n", arg.c_str());
      std::exit(2);
    }
  }
  return a;
}

} // namespace

int main(int argc, char** argv)
{
  const Args a = parse(argc, argv);
  const std::string mk = "mkdir -p '" + a.out + "'";
  if (std::system(mk.c_str()) != 0)
    return 1;
  printHeader(a);
  std::vector<Row> done;
  std::vector<Estimate> skipped;
  for (int facets : a.sizes)
  {
    double seconds = 0, mib = 0;
    const std::string why = skipReason(a, done, facets, seconds, mib);
    if (!why.empty())
    {
      std::printf("| %d | - | skipped: %s (about %.0f MiB) | - | - | - | - | - | - | - | - | - | - | - | - | - |%s\n",
        facets, why.c_str(), mib, a.alsoThreads > 0 ? " - | - |" : "");
      skipped.push_back({ facets, seconds, mib });
      continue;
    }
    Row r, also;
    if (!runChild([&] { return measure(a, facets); }, r) ||
      (a.alsoThreads > 0 && !runChild([&] { return timeAlso(a, facets); }, also)))
    {
      std::fprintf(stderr, "%d facets: the measuring process failed\n", facets);
      return 1;
    }
    r.alsoSeconds = also.alsoSeconds;
    r.alsoPeakMiB = also.alsoPeakMiB;
    printRow(a, r);
    done.push_back(r);
  }
  printTargets(a, done, skipped);
  printWhy(done, *std::max_element(a.sizes.begin(), a.sizes.end()));
  return 0;
}
