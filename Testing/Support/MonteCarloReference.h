// MonteCarloReference: an independent reference radiosity for scenes with no closed form
// (the Cornell box, the cluttered room, the large rooms gathering does not reach), for
// the accuracy and hierarchical benchmarks.
//
// Form factors by Monte Carlo from each patch: points spread over its
// triangles in proportion to their areas, cosine-weighted directions, and the first patch
// each ray meets from its front (a patch's back is black, as in the engine). The rays are
// Embree's closest-hit rays where the build has Embree, else a closest-hit walk of the
// engine's Bvh with its watertight ray-triangle test. That is all it shares with the
// engine: no shaft, no candidate list, no contour integral, no cone cut, no adaptive quadrature, no reciprocity. Each row sums
// to 1 less what escapes, so a closed scene conserves energy exactly; the radiosity is
// solved with that matrix by Gauss-Seidel to 1e-13.
//
// `batches` independent batches give as many unbiased estimates of the matrix; the
// spread of their solutions gives each patch's standard error (the reference's own
// uncertainty, reported beside it), and the spread of their area-weighted powers the
// power's. The per-patch errors do not give the power's: a ray one patch misses
// lands on another, so their errors cancel in large part in the sum.
#pragma once

#include "base/RayBox.h"
#include "base/RayTriangle.h"
#include "scene/Bvh.h"
#include "scene/Scene.h"

#ifdef SR_REFERENCE_EMBREE
#include "visibility/EmbreeTriangles.h"
#endif

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <thread>
#include <vector>

namespace srref
{

struct MonteCarloRadiosity
{
  int channels = 1;
  std::vector<double> radiosity;     ///< per patch and channel, from the mean matrix
  std::vector<double> standardError; ///< per patch and channel, across the batches
  /// Area-weighted power, sum of A B over patches and channels: of `radiosity`, and of
  /// each batch's own solution (independent estimates of it).
  double power = 0;
  std::vector<double> batchPower;
  /// The power's standard error: the spread of batchPower over sqrt(batches).
  double powerStandardError = 0;
  std::int64_t rays = 0;
  double seconds = 0;
};

namespace detail
{

/// splitmix64: a fast generator whose streams, seeded per patch and batch, make the
/// reference the same on any thread count.
struct SplitMix
{
  std::uint64_t state;
  double next()
  {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * (1.0 / 9007199254740992.0);
  }
};

/// The patch the ray (o, d) meets first, -1 when it escapes; triangles of `self` skipped.
/// The engine's Bvh, walked nearer child first, in doubles.
inline int firstPatchHit(
  const sr::Scene& scene, const sr::Bvh& bvh, const sr::Vec3& o, const sr::Vec3& d, int self)
{
  const sr::WatertightRay ray(o, d);
  const sr::Vec3 inv(1.0 / d.x, 1.0 / d.y, 1.0 / d.z);
  double tMax = 1e300;
  int hit = -1;
  int stack[256];
  int top = 0;
  stack[top++] = sr::Bvh::root;
  const std::vector<sr::BvhNode>& nodes = bvh.nodes();
  while (top > 0)
  {
    const sr::BvhNode& node = nodes[stack[--top]];
    if (!sr::intersectBox(o, inv, node.box, 0.0, tMax))
    {
      continue;
    }
    if (!node.isLeaf())
    {
      // Nearer child last, so that it is walked first and shortens tMax for the other.
      const sr::Vec3 toLeft = nodes[node.first].box.center() - o;
      const sr::Vec3 toRight = nodes[node.first + 1].box.center() - o;
      const bool leftFirst = sr::dot(toLeft, d) < sr::dot(toRight, d);
      stack[top++] = leftFirst ? node.first + 1 : node.first;
      stack[top++] = leftFirst ? node.first : node.first + 1;
      continue;
    }
    for (int k = node.first; k < node.first + node.count; ++k)
    {
      const int t = bvh.triangleOrder()[k];
      const int patch = scene.triangles()[t].patch;
      double th = 0;
      if (patch != self &&
        sr::intersectWatertight(ray, scene.vertex(t, 0), scene.vertex(t, 1), scene.vertex(t, 2),
          0.0, tMax, th))
      {
        tMax = th;
        hit = patch;
      }
    }
  }
  return hit;
}

/// First hits: Embree's closest-hit rays (float32) where the build has Embree (about four
/// times the rate of the engine's Bvh walk here, measured); that walk otherwise. Either shares nothing with the
/// transport's visibility.
class FirstHit
{
public:
  explicit FirstHit(const sr::Scene& scene) : TheScene(scene)
  {
#ifndef SR_REFERENCE_EMBREE
    TheBvh.build(scene);
#else
    Device = rtcNewDevice("threads=1");
    Rtc = rtcNewScene(Device);
    rtcSetSceneFlags(Rtc, RTC_SCENE_FLAG_ROBUST);
    RTCGeometry g = rtcNewGeometry(Device, RTC_GEOMETRY_TYPE_TRIANGLE);
    sr::uploadTriangles(g, scene);
    rtcCommitGeometry(g);
    rtcAttachGeometry(Rtc, g);
    rtcReleaseGeometry(g);
    rtcCommitScene(Rtc);
    // Rays leave a patch past float32 rounding of the scene's coordinates.
    Start = 1e-6 * scene.bounds().magnitude();
#endif
  }
  FirstHit(const FirstHit&) = delete;
  FirstHit& operator=(const FirstHit&) = delete;
  ~FirstHit()
  {
#ifdef SR_REFERENCE_EMBREE
    rtcReleaseScene(Rtc);
    rtcReleaseDevice(Device);
#endif
  }

  int operator()(const sr::Vec3& o, const sr::Vec3& d, int self) const
  {
#ifdef SR_REFERENCE_EMBREE
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    float tnear = static_cast<float>(Start);
    for (int tries = 0; tries < 4; ++tries)
    {
      RTCRayHit rh;
      rh.ray.org_x = static_cast<float>(o.x);
      rh.ray.org_y = static_cast<float>(o.y);
      rh.ray.org_z = static_cast<float>(o.z);
      rh.ray.dir_x = static_cast<float>(d.x);
      rh.ray.dir_y = static_cast<float>(d.y);
      rh.ray.dir_z = static_cast<float>(d.z);
      rh.ray.tnear = tnear;
      rh.ray.tfar = 1e30f;
      rh.ray.mask = ~0u;
      rh.ray.flags = 0;
      rh.ray.time = 0;
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(Rtc, &context, &rh);
      if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID)
      {
        return -1;
      }
      const int patch = TheScene.triangles()[rh.hit.primID].patch;
      if (patch != self)
      {
        return patch;
      }
      tnear = rh.ray.tfar * 1.0001f + static_cast<float>(Start); // met itself: go on
    }
    return -1;
#else
    return firstPatchHit(TheScene, TheBvh, o, d, self);
#endif
  }

private:
  const sr::Scene& TheScene;
  sr::Bvh TheBvh;
#ifdef SR_REFERENCE_EMBREE
  RTCDevice Device = nullptr;
  RTCScene Rtc = nullptr;
  double Start = 0;
#endif
};

/// Row i of one batch's matrix, from about `raysPerPatch` rays: F(i -> j) added to
/// row[j], which starts at zero, and each j it makes nonzero appended to `touched`.
inline void monteCarloRow(const sr::Scene& scene, const FirstHit& firstHit, int i,
  std::int64_t raysPerPatch, std::uint64_t seed, std::vector<double>& row, std::vector<int>& touched)
{
  // A Kronecker (R4) lattice, shifted at random per patch and batch (Cranley-Patterson):
  // each batch stays unbiased, and the lattice covers the 4-d space of (point, direction)
  // more evenly than independent samples (measured: half the standard error per second).
  SplitMix random{ seed * 0x100000001B3ull + static_cast<std::uint64_t>(i) };
  const double phi = 1.1673039782614187; // x^5 = x + 1
  const double step[4] = { 1 / phi, 1 / (phi * phi), 1 / (phi * phi * phi), 1 / (phi * phi * phi * phi) };
  double q[4] = { random.next(), random.next(), random.next(), random.next() };
  const sr::Patch& p = scene.patches()[i];
  const sr::Vec3 n = p.normal;
  const sr::Vec3 helper = std::fabs(n.x) < 0.6 ? sr::Vec3(1, 0, 0) : sr::Vec3(0, 1, 0);
  const sr::Vec3 u = sr::normalize(sr::cross(helper, n)), v = sr::cross(n, u);
  for (int t = p.firstTriangle; t < p.firstTriangle + p.triangleCount; ++t)
  {
    const sr::Vec3 &a = scene.vertex(t, 0), &b = scene.vertex(t, 1), &c = scene.vertex(t, 2);
    const double share = 0.5 * sr::length(sr::cross(b - a, c - a)) / p.area;
    const std::int64_t count = std::max<std::int64_t>(1, std::llround(share * raysPerPatch));
    const double weight = share / count;
    for (std::int64_t k = 0; k < count; ++k)
    {
      for (int d = 0; d < 4; ++d)
      {
        q[d] += step[d];
        q[d] -= q[d] >= 1 ? 1 : 0;
      }
      const double s = std::sqrt(q[0]);
      const sr::Vec3 x = a * (1 - s) + b * (s * (1 - q[1])) + c * (s * q[1]);
      const double r = std::sqrt(q[2]), phi = 2 * 3.14159265358979323846 * q[3];
      const sr::Vec3 dir = u * (r * std::cos(phi)) + v * (r * std::sin(phi)) +
        n * std::sqrt(std::max(0.0, 1 - q[2]));
      const int hit = firstHit(x + n * scene.selfHitOffset(), dir, i);
      // A patch met from behind (the inside of a box standing on the floor) is one-sided:
      // it sends nothing that way, as in the engine.
      if (hit >= 0 && sr::dot(dir, scene.patches()[hit].normal) < 0)
      {
        if (row[hit] == 0)
        {
          touched.push_back(hit);
        }
        row[hit] += weight;
      }
    }
  }
}

/// A matrix by rows, each holding its nonzero entries in ascending column order: a row
/// has at most as many as its rays, so scenes of tens of thousands of patches fit where
/// the n x n matrix would not. Summed in that order, a row gives what the full row gives,
/// bit for bit (the zeros it leaves out add nothing).
struct SparseRows
{
  std::vector<std::vector<int>> column;
  std::vector<std::vector<double>> value;
  explicit SparseRows(int n) : column(n), value(n) {}
};

/// Row `i` taken from the scratch `row` (nonzero at `touched`, which is emptied) into
/// `batch`, and added over `batches` into `mean`, both in ascending column order; `row`
/// is left zero.
inline void keepRow(int i, std::vector<double>& row, std::vector<int>& touched, int batches,
  SparseRows& batch, SparseRows& mean)
{
  std::sort(touched.begin(), touched.end());
  // A ray of zero weight (a degenerate triangle's) leaves its entry zero, to be touched again.
  touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
  std::vector<int>& bc = batch.column[i];
  std::vector<double>& bv = batch.value[i];
  bc.assign(touched.begin(), touched.end());
  bv.resize(touched.size());
  for (std::size_t k = 0; k < touched.size(); ++k)
  {
    bv[k] = row[touched[k]];
    row[touched[k]] = 0;
  }
  touched.clear();
  std::vector<int> mc;
  std::vector<double> mv;
  mc.reserve(mean.column[i].size() + bc.size());
  mv.reserve(mc.capacity());
  std::size_t a = 0, b = 0;
  const std::vector<int>& oc = mean.column[i];
  const std::vector<double>& ov = mean.value[i];
  while (a < oc.size() || b < bc.size())
  {
    if (b == bc.size() || (a < oc.size() && oc[a] < bc[b]))
    {
      mc.push_back(oc[a]), mv.push_back(ov[a]), ++a;
    }
    else if (a == oc.size() || bc[b] < oc[a])
    {
      mc.push_back(bc[b]), mv.push_back(0.0 + bv[b] / batches), ++b;
    }
    else
    {
      mc.push_back(oc[a]), mv.push_back(ov[a] + bv[b] / batches), ++a, ++b;
    }
  }
  mean.column[i].swap(mc);
  mean.value[i].swap(mv);
}

/// Gauss-Seidel on B = E + rho F B, per channel, to a relative change of 1e-13.
inline std::vector<double> solve(const sr::Scene& scene, const SparseRows& F)
{
  const int n = static_cast<int>(scene.patches().size()), channels = scene.channels();
  std::vector<double> B(static_cast<std::size_t>(n) * channels, 0.0);
  for (int c = 0; c < channels; ++c)
  {
    for (int sweep = 0; sweep < 100000; ++sweep)
    {
      double change = 0, size = 0;
      for (int i = 0; i < n; ++i)
      {
        const sr::Patch& p = scene.patches()[i];
        double gathered = 0;
        const std::vector<int>& column = F.column[i];
        const std::vector<double>& value = F.value[i];
        for (std::size_t k = 0; k < column.size(); ++k)
        {
          gathered += value[k] * B[column[k] * channels + c];
        }
        const double b = p.emission[c] + p.reflectance[c] * gathered;
        change = std::max(change, std::fabs(b - B[i * channels + c]));
        size = std::max(size, std::fabs(b));
        B[i * channels + c] = b;
      }
      if (change <= 1e-13 * size)
      {
        break;
      }
    }
  }
  return B;
}

} // namespace detail

/// How a batch's rays are spread over the patches.
enum class RaySpread
{
  PerPatch, ///< the same number from every patch
  /// In proportion to each patch's area, the same number in all (at least a sixteenth
  /// of the mean per patch): the area-weighted power's noise comes from the rows of
  /// the large patches, which the boxes of a cluttered room leave with few rays when
  /// every patch has the same number.
  ByArea
};

/// The reference: `batches` independent batches of `raysPerPatch` rays per patch on
/// average (spread as `spread` says), on `threads` threads (0: one per core).
inline MonteCarloRadiosity monteCarloRadiosity(const sr::Scene& scene, int raysPerPatch,
  int batches, int threads, std::uint64_t seed = 7, RaySpread spread = RaySpread::PerPatch)
{
  threads = threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const auto start = std::chrono::steady_clock::now();
  const int n = static_cast<int>(scene.patches().size());
  const detail::FirstHit firstHit(scene);
  MonteCarloRadiosity out;
  out.channels = scene.channels();
  std::vector<std::int64_t> rays(n, raysPerPatch);
  if (spread == RaySpread::ByArea)
  {
    double area = 0;
    for (const sr::Patch& p : scene.patches())
    {
      area += p.area;
    }
    for (int i = 0; i < n; ++i)
    {
      const double share = scene.patches()[i].area / area;
      rays[i] = std::max<std::int64_t>(
        std::max(1, raysPerPatch / 16), std::llround(share * n * double(raysPerPatch)));
    }
  }
  detail::SparseRows mean(n);
  std::vector<std::vector<double>> solutions;
  for (int s = 0; s < batches; ++s)
  {
    detail::SparseRows F(n);
    std::vector<std::thread> pool;
    // Rows taken in turn as threads come free (their costs differ by the rays): each
    // row's stream depends on the patch and batch alone, not on which thread takes it.
    std::atomic<int> next{ 0 };
    for (int w = 0; w < threads; ++w)
    {
      pool.emplace_back([&] {
        std::vector<double> row(n, 0.0);
        std::vector<int> touched;
        for (int i = next++; i < n; i = next++)
        {
          detail::monteCarloRow(scene, firstHit, i, rays[i], seed + s, row, touched);
          detail::keepRow(i, row, touched, batches, F, mean);
        }
      });
    }
    for (std::thread& t : pool)
    {
      t.join();
    }
    solutions.push_back(detail::solve(scene, F));
  }
  out.radiosity = detail::solve(scene, mean);
  const auto powerOf = [&](const std::vector<double>& B) {
    double sum = 0;
    for (std::size_t k = 0; k < B.size(); ++k)
    {
      sum += scene.patches()[k / out.channels].area * B[k];
    }
    return sum;
  };
  out.power = powerOf(out.radiosity);
  double meanPower = 0, powerVariance = 0;
  for (const std::vector<double>& b : solutions)
  {
    out.batchPower.push_back(powerOf(b));
    meanPower += out.batchPower.back() / batches;
  }
  for (const double p : out.batchPower)
  {
    powerVariance += batches > 1 ? (p - meanPower) * (p - meanPower) / (batches - 1) : 0;
  }
  out.powerStandardError = std::sqrt(powerVariance / batches);
  out.standardError.assign(out.radiosity.size(), 0.0);
  for (std::size_t k = 0; k < out.radiosity.size() && batches > 1; ++k)
  {
    double m = 0, var = 0;
    for (const std::vector<double>& b : solutions)
    {
      m += b[k] / batches;
    }
    for (const std::vector<double>& b : solutions)
    {
      var += (b[k] - m) * (b[k] - m) / (batches - 1);
    }
    out.standardError[k] = std::sqrt(var / batches);
  }
  for (const std::int64_t r : rays)
  {
    out.rays += r * batches;
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

} // namespace srref
