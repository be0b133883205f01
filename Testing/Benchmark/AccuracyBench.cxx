// Error against run time: what trades time for accuracy, swept on scenes with known
// answers, written as CSV (scene, family, setting, seconds, rays, points, true error,
// reported error). `./run bench-accuracy` runs it and plots the CSV.
//   ShaftRadiosityAccuracyBench [--quick] [--csv FILE] [--family TEXT] [--append]
// The per-visibility-mode families run only when asked for (--family "mode:"; ./run
// bench-accuracy does, into out/bench/accuracy_modes.csv), and so does the 200-box
// room's default solve (--family "default options"; ./run bench-accuracy appends it to
// out/bench/accuracy.csv).
// References: closed forms (white furnaces: 1 / (1 - rho)), an independent integration
// (Testing/Support/IndependentReferences.h) for the occluded pair, and for the Cornell box
// and the cluttered room, which have neither, an independent Monte Carlo solve of our own
// (Testing/Support/MonteCarloReference.h) whose standard error is written beside it.
#include "base/Executor.h"
#include "IndependentReferences.h"
#include "MonteCarloReference.h"
#include "Radiosity.h"
#include "scene/Scene.h"
#include "scene/SceneLibrary.h"
#include "transport/Transport.h"
#include "visibility/EmbreeVisibility.h"

#include <chrono>
#include <utility>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace
{

struct Setting
{
  std::string family, label;
  sr::RadiosityOptions options;
  bool heavy = false; ///< minutes on the reference scenes: swept on the small ones only
};

std::vector<Setting> all(bool quick);

std::string number(double value)
{
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

/// The settings swept: all of them but the per-mode families (a figure of their own, by
/// --family "mode:"), or the families whose name contains `only`.
std::vector<Setting> settings(bool quick, const std::string& only)
{
  std::vector<Setting> out;
  for (const Setting& s : all(quick))
  {
    const bool perMode = s.family.find(" mode: ") != std::string::npos;
    if (only.empty() ? !perMode : s.family.find(only) != std::string::npos)
    {
      out.push_back(s);
    }
  }
  return out;
}

std::vector<Setting> all(bool quick)
{
  std::vector<Setting> out;
  for (const double t : { 1e-1, 3e-2, 1e-2, 3e-3, 1e-3 })
  {
    Setting s{ "Exact: TargetError (depth 6)", "TargetError=" + number(t), {} };
    s.options.targetError = t;
    s.options.maxSubdivision = 6;
    s.heavy = t < 3e-3;
    out.push_back(s);
  }
  for (const int d : { 1, 2, 3, 4, 5 })
  {
    Setting s{ "Exact: maxSubdivision (TargetError 1e-4)", "maxSubdivision=" + std::to_string(d), {} };
    s.options.targetError = 1e-4;
    s.options.maxSubdivision = d;
    s.heavy = d > 4;
    out.push_back(s);
  }
  for (const int n : { 4, 16, 64, 256 })
  {
    Setting s{ "Sampled: EmitterSamples (depth 3)", "EmitterSamples=" + std::to_string(n), {} };
    s.options.estimator = sr::VisibilityEstimator::Sampled;
    s.options.emitterSamples = n;
    s.heavy = n > 64;
    out.push_back(s);
  }
  for (const int r : { 1, 3, 7 })
  {
    Setting s{ "Exact: ReceiverSamples (defaults)", "ReceiverSamples=" + std::to_string(r), {} };
    s.options.receiverSamples = r;
    out.push_back(s);
  }
  for (const int n : { 4, 16, 64 })
  {
    // Wallace et al.'s disk approximation per emitter sample (with rays): the kernel the
    // classic ray-traced radiosity codes use.
    Setting s{ "Disk kernel: EmitterSamples (depth 3)", "EmitterSamples=" + std::to_string(n), {} };
    s.options.kernel = sr::FormFactorKernel::Disk;
    s.options.emitterSamples = n;
    s.heavy = n > 16;
    out.push_back(s);
  }
  for (const double t : { 1e-2, 1e-3, 1e-5, 1e-7 })
  {
    Setting s{ "Exact: solver tolerance (defaults)", "tolerance=" + number(t), {} };
    s.options.tolerance = t;
    out.push_back(s);
  }
  // Time to the same error per visibility mode: "what a user feels". The modes
  // answer every shadow query alike (Embree to float32 rounding), so the curves differ
  // in time only; under Exact the rays are few, under Sampled they are the cost.
  // Selected together by --family "mode:".
  std::vector<std::pair<std::string, sr::VisibilityMode>> modes = {
    { "Hierarchy", sr::VisibilityMode::Hierarchy }, { "Shaft", sr::VisibilityMode::Shaft } };
  if (sr::EmbreeVisibility::available())
  {
    modes.push_back({ "Embree", sr::VisibilityMode::Embree });
  }
  for (const auto& mode : modes)
  {
    for (const int n : { 4, 16, 64 })
    {
      Setting s{ mode.first + " mode: Sampled (EmitterSamples)", "EmitterSamples=" + std::to_string(n), {} };
      s.options.visibility = mode.second;
      s.options.estimator = sr::VisibilityEstimator::Sampled;
      s.options.emitterSamples = n;
      out.push_back(s);
    }
    for (const double t : { 1e-1, 1e-2, 1e-3 })
    {
      Setting s{ mode.first + " mode: Exact (TargetError)", "TargetError=" + number(t), {} };
      s.options.visibility = mode.second;
      s.options.targetError = t;
      out.push_back(s);
    }
  }
  if (quick)
  {
    std::vector<Setting> few;
    for (std::size_t k = 0; k < out.size(); k += 3)
    {
      few.push_back(out[k]);
    }
    return few;
  }
  return out;
}

double seconds(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// 4. The cluttered room at 200 boxes: clutter dense enough that many pairs have many
/// blockers (crowded pairs among them), where a shortcut in the visibility would show.
/// One solve at the default options (minutes on one thread: a sweep is out of reach),
/// judged on the area-weighted power, sum A B, against the Monte Carlo reference: that
/// is the quantity the reference pins down best (its per-patch noise is many times
/// larger), so it is where a small bias of the solve can be seen at all. The reference
/// spreads its rays by area, which cuts the power's noise about fourfold at the same
/// rays here (measured at 1,024 rays per patch: 9.9e-4 against 3.9e-3 for the same
/// rays from every patch); 8,192 per patch on average keep it under 5e-4 (2.3e-4
/// measured). Selected by --family "default options" only (as the per-mode families
/// are by "mode:"): ./run bench-accuracy runs it as a step of its own.
void clutteredRoom200(bool quick, const sr::Executor& executor, std::FILE* f)
{
  sr::Scene scene;
  std::string error;
  scene.build(sr::clutteredRoom(200, 3, 1), error);
  const int patches = static_cast<int>(scene.patches().size());
  const std::string name = "cluttered room 200 boxes " + std::to_string(patches) + " patches";
  const int rays = quick ? 1 << 13 : 1 << 15, batches = 16;
  const srref::MonteCarloRadiosity ref =
    srref::monteCarloRadiosity(scene, rays, batches, 0, 7, srref::RaySpread::ByArea);
  const int channels = scene.channels();
  double uncertainty = 0;
  for (std::size_t k = 0; k < ref.radiosity.size(); ++k)
  {
    uncertainty += scene.patches()[k / channels].area * ref.standardError[k];
  }
  const double noise = ref.powerStandardError / ref.power;

  const sr::RadiosityResult res = sr::solveRadiosity(scene, sr::RadiosityOptions{}, executor);
  double power = 0, off = 0;
  for (std::size_t k = 0; k < ref.radiosity.size(); ++k)
  {
    const double area = scene.patches()[k / channels].area;
    power += area * res.radiosity[k];
    off += area * std::fabs(res.radiosity[k] - ref.radiosity[k]);
  }
  const double difference = (power - ref.power) / ref.power;
  // Two standard errors: a solve without bias lands within them 19 times in 20.
  const double multiple = 2;
  const sr::VisibilityStats& v = res.visibility;
  std::printf("\n%s at the default options (RadiosityOptions{}) against the Monte Carlo "
              "reference:\n\n", name.c_str());
  std::printf("| quantity | value |\n|---|---|\n");
  std::printf("| patches | %d |\n", patches);
  std::printf("| reference | %lld rays (%d per patch on average, by area, in each of %d "
              "batches), %.1f s on all cores |\n",
    (long long)ref.rays, rays, batches, ref.seconds);
  std::printf("| reference's power noise: standard error of sum A B, relative (the %d "
              "batches' powers' spread / sqrt(%d)) | %.2g |\n",
    batches, batches, noise);
  std::printf("| solve | %.1f s on %d thread%s |\n", res.solveSeconds, executor.threads,
    executor.threads == 1 ? "" : "s");
  std::printf("| power, (ours - reference) / reference | %+.2g |\n", difference);
  std::printf("| agrees within its noise: abs difference <= %g x noise | %s (%.2g x noise) |\n",
    multiple, std::fabs(difference) <= multiple * noise ? "yes" : "**no**",
    std::fabs(difference) / noise);
  std::printf("| L1: sum A abs(B - B_ref) / sum A B_ref | %.2g (the reference's own "
              "uncertainty: %.2g) |\n",
    off / ref.power, uncertainty / ref.power);
  std::printf("| PowerErrorEstimate | %.2g (covers the power difference: %s) |\n",
    res.powerErrorEstimate, std::fabs(difference) <= res.powerErrorEstimate ? "yes" : "**no**");
  std::printf("| CrowdedPairs | %lld |\n", (long long)v.crowdedPairs);
  std::printf("| PairsAtDepthLimit (PairsShortOfTarget) | %lld of %lld facing pairs |\n",
    (long long)v.pairsShortOfTarget(), (long long)(v.pairs - v.backFacingPairs));
  std::printf("| warnings | %zu |\n\n", res.warnings.size());
  for (const std::string& w : res.warnings)
  {
    std::printf("warning: %s\n", w.c_str());
  }
  std::fprintf(f, "%s,Monte Carlo (ours),Exact: default options,defaults,%.6g,%lld,%lld,%.6g,"
                  "%.6g,%.6g\n",
    name.c_str(), res.solveSeconds, (long long)v.raysCast, (long long)v.pointEvaluations,
    off / ref.power, res.powerErrorEstimate, uncertainty / ref.power);
  std::fflush(f);
}

} // namespace

int main(int argc, char** argv)
{
  bool quick = false, append = false;
  std::string csv = "out/bench/accuracy.csv", only;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--quick"))
    {
      quick = true;
    }
    else if (!std::strcmp(argv[i], "--csv") && i + 1 < argc)
    {
      csv = argv[++i];
    }
    else if (!std::strcmp(argv[i], "--family") && i + 1 < argc)
    {
      only = argv[++i];
    }
    else if (!std::strcmp(argv[i], "--append"))
    {
      append = true;
    }
  }
  // --family TEXT: only the families whose name contains TEXT; --append: add to the CSV.
  std::FILE* f = std::fopen(csv.c_str(), append ? "a" : "w");
  if (!f)
  {
    std::fprintf(stderr, "cannot write %s\n", csv.c_str());
    return 1;
  }
  if (!append)
  {
    std::fprintf(f, "scene,reference,family,setting,seconds,rays,points,true_error,"
                    "reported_error,reference_error\n");
  }
  sr::Executor executor;
  executor.threads = 1;

  // 1. One occluded pair: F(receiver -> emitter), blocker 0.1 above the receiver.
  {
    const srref::Rect b{ 0.25, 0.75, 0.25, 0.75 };
    const double ref = srref::occludedParallelReference(b, 0.1, 1000);
    sr::SceneInput in;
    const double e[1] = { 1 }, r[1] = { 0.5 };
    sr::appendGrid(in, { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, 1, 1, e, r);
    sr::appendGrid(in, { 0, 0, 1 }, { 0, 1, 1 }, { 1, 1, 1 }, { 1, 0, 1 }, 1, 1, e, r);
    sr::appendGrid(in, { b.x0, b.y0, 0.1 }, { b.x1, b.y0, 0.1 }, { b.x1, b.y1, 0.1 }, { b.x0, b.y1, 0.1 }, 1, 1, e, r);
    sr::Scene scene;
    std::string error;
    scene.build(in, error);
    for (const Setting& s : settings(quick, only))
    {
      const auto start = std::chrono::steady_clock::now();
      const sr::Transport t(scene, sr::transportOptions(s.options));
      sr::PairScratch scratch;
      sr::VisibilityStats stats;
      const sr::PairFactor p = t.pairFormFactor(1, 0, t.pairTolerance(), scratch, stats);
      std::fprintf(f, "occluded pair,independent integration,%s,%s,%.6g,%lld,%lld,%.6g,%.6g,0\n",
        s.family.c_str(), s.label.c_str(), seconds(start), (long long)stats.raysCast,
        (long long)stats.pointEvaluations, std::fabs(p.value - ref) / ref, p.error / ref);
    }
  }
  // 2. White furnaces: empty room and cluttered room, exact 1 / (1 - rho).
  struct Furnace
  {
    const char* name;
    double rho;
    int boxes, walls;
  };
  const Furnace furnaces[] = { { "empty furnace rho 0.99", 0.99, 0, 4 },
    { "cluttered furnace rho 0.9", 0.9, 3, 3 }, { "cluttered furnace rho 0.99", 0.99, 3, 3 } };
  for (const Furnace& fu : furnaces)
  {
    if (quick && fu.boxes > 0 && fu.rho > 0.9)
    {
      continue;
    }
    sr::Scene scene;
    std::string error;
    scene.build(sr::clutteredFurnace(fu.rho, 0.01, fu.boxes, fu.walls), error);
    for (const Setting& s : settings(quick, only))
    {
      const sr::RadiosityResult res = sr::solveRadiosity(scene, s.options, executor);
      double worst = 0;
      for (std::size_t p = 0; p < scene.patches().size(); ++p)
      {
        worst = std::fmax(worst, std::fabs(res.radiosity[p] * (1 - fu.rho) - 1));
      }
      std::fprintf(f, "%s,closed form,%s,%s,%.6g,%lld,%lld,%.6g,%.6g,0\n", fu.name,
        s.family.c_str(), s.label.c_str(), res.solveSeconds, (long long)res.visibility.raysCast,
        (long long)res.visibility.pointEvaluations, worst, res.errorEstimate);
      std::fflush(f);
    }
  }
  // 3. No closed form: the Cornell box and a cluttered room against the Monte Carlo
  // reference. True error: area-weighted, sum A |B - B_ref| / sum A B_ref over patches
  // and channels (a worst patch would measure the reference's noise); reported: the
  // solver's power error estimate, the same measure.
  struct Reference
  {
    const char* name;
    sr::SceneInput input;
  };
  const Reference scenes[] = { { "Cornell box 154 patches", sr::cornellBox(4) },
    { "cluttered room 40 boxes", sr::clutteredRoom(40, 4) } };
  std::vector<Setting> swept;
  for (const Setting& s : settings(quick, only))
  {
    if (!s.heavy)
    {
      swept.push_back(s);
    }
  }
  for (const Reference& sc : scenes)
  {
    if (swept.empty())
    {
      break; // nothing to judge against it: no reference
    }
    sr::Scene scene;
    std::string error;
    scene.build(sc.input, error);
    const int rays = quick ? 1 << 14 : 1 << 18;
    const srref::MonteCarloRadiosity ref = srref::monteCarloRadiosity(scene, rays, 8, 0);
    double power = 0, uncertainty = 0;
    const int channels = scene.channels();
    for (std::size_t k = 0; k < ref.radiosity.size(); ++k)
    {
      const double area = scene.patches()[k / channels].area;
      power += area * ref.radiosity[k];
      uncertainty += area * ref.standardError[k];
    }
    std::printf("%s: Monte Carlo reference, %lld rays, %.1f s, standard error %.2g\n", sc.name,
      (long long)ref.rays, ref.seconds, uncertainty / power);
    for (const Setting& s : swept)
    {
      const sr::RadiosityResult res = sr::solveRadiosity(scene, s.options, executor);
      double off = 0;
      for (std::size_t k = 0; k < ref.radiosity.size(); ++k)
      {
        off += scene.patches()[k / channels].area * std::fabs(res.radiosity[k] - ref.radiosity[k]);
      }
      std::fprintf(f, "%s,Monte Carlo (ours),%s,%s,%.6g,%lld,%lld,%.6g,%.6g,%.6g\n", sc.name,
        s.family.c_str(), s.label.c_str(), res.solveSeconds, (long long)res.visibility.raysCast,
        (long long)res.visibility.pointEvaluations, off / power, res.powerErrorEstimate,
        uncertainty / power);
      std::fflush(f);
    }
  }
  // 4. The 200-box room at the default options, only when asked for (clutteredRoom200).
  if (!only.empty() && std::string("Exact: default options").find(only) != std::string::npos)
  {
    clutteredRoom200(quick, executor, f);
  }
  std::fclose(f);
  std::printf("wrote %s\n", csv.c_str());
  return 0;
}
