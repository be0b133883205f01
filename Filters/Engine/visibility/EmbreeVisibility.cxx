#include "visibility/EmbreeVisibility.h"

#include "scene/Scene.h"
#include "visibility/ShadowRay.h"

#include <chrono>
#include <string>
#include <vector>

#ifdef SR_WITH_EMBREE
#include "visibility/EmbreeTriangles.h"

#include <embree3/rtcore.h>
#endif

namespace sr
{

#ifdef SR_WITH_EMBREE

namespace
{

// Each ray carries in RTCRay::id the index of its segment in the call's array; the
// filter looks up the segment's two reference patches there. Embree hands the context
// pointer back to the filter, so the context must come first.
struct ExcludeContext
{
  RTCIntersectContext context;
  const int* patchOfTriangle;
  const ShadowSegment* segments;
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
    const ShadowSegment& s = c->segments[RTCRayN_id(args->ray, args->N, k)];
    const int patch = c->patchOfTriangle[RTCHitN_primID(args->hit, args->N, k)];
    if (patch == s.excludeA || patch == s.excludeB)
    {
      args->valid[k] = 0;
    }
  }
}

ExcludeContext makeContext(const int* patchOfTriangle, const ShadowSegment* segments)
{
  ExcludeContext c;
  rtcInitIntersectContext(&c.context);
  c.patchOfTriangle = patchOfTriangle;
  c.segments = segments;
  return c;
}

} // namespace

struct EmbreeVisibility::Impl
{
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::vector<int> patchOfTriangle;
  ~Impl()
  {
    if (scene)
    {
      rtcReleaseScene(scene);
    }
    if (device)
    {
      rtcReleaseDevice(device);
    }
  }
};

bool EmbreeVisibility::available()
{
  return true;
}

EmbreeVisibility::EmbreeVisibility(const Scene& scene, int threads)
  : TheImpl(new Impl)
{
  const auto start = std::chrono::steady_clock::now();
  const std::string config = "threads=" + std::to_string(threads > 0 ? threads : 0);
  TheImpl->device = rtcNewDevice(config.c_str());
  if (!TheImpl->device)
  {
    Error = "Embree could not create a device (error " +
      std::to_string(static_cast<int>(rtcGetDeviceError(nullptr))) + ")";
    return;
  }
  RTCScene es = rtcNewScene(TheImpl->device);
  rtcSetSceneFlags(es, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(es, RTC_BUILD_QUALITY_HIGH);
  RTCGeometry g = rtcNewGeometry(TheImpl->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  rtcSetGeometryBuildQuality(g, RTC_BUILD_QUALITY_HIGH);
  const std::size_t nt = scene.triangles().size();
  if (!uploadTriangles(g, scene))
  {
    rtcReleaseGeometry(g);
    rtcReleaseScene(es);
    Error = "Embree could not allocate the scene's " + std::to_string(nt) + " triangles";
    return;
  }
  TheImpl->patchOfTriangle.resize(nt);
  for (std::size_t t = 0; t < nt; ++t)
  {
    TheImpl->patchOfTriangle[t] = scene.triangles()[t].patch;
  }
  rtcSetGeometryOccludedFilterFunction(g, excludeReferencePatches);
  rtcCommitGeometry(g);
  rtcAttachGeometry(es, g);
  rtcReleaseGeometry(g);
  rtcCommitScene(es);
  if (rtcGetDeviceError(TheImpl->device) != RTC_ERROR_NONE)
  {
    rtcReleaseScene(es);
    Error = "Embree could not build the scene";
    return;
  }
  TheImpl->scene = es;
  BuildSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

EmbreeVisibility::~EmbreeVisibility() = default;

bool EmbreeVisibility::occluded(const ShadowSegment& s) const
{
  if (!(s.tMin < s.tMax))
  {
    return false; // an empty segment, as the exact modes answer it: nothing to test
  }
  ExcludeContext c = makeContext(TheImpl->patchOfTriangle.data(), &s);
  RTCRay ray;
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
  ray.id = 0;
  ray.flags = 0;
  rtcOccluded1(TheImpl->scene, &c.context, &ray);
  return ray.tfar < 0; // Embree sets tfar to -inf on a hit
}

namespace
{

// One packet of W lanes (RTCRay4, RTCRay8 or RTCRay16): `count` segments, the rest
// masked off, and so are empty segments (tMax <= tMin: the points do not face each other
// or nearly touch), which the exact modes answer "not blocked" without a test. Embree
// would take an empty interval at t = 0 and hit a face touching the ray's start there.
template <int W, typename Packet, typename Occluded>
void occludedPacket(RTCScene scene, ExcludeContext& c, const ShadowSegment* s, int count,
  bool* blocked, Occluded occluded)
{
  alignas(64) int valid[W];
  alignas(64) Packet rays;
  for (int k = 0; k < W; ++k)
  {
    const bool inPacket = k < count;
    const ShadowSegment& q = s[inPacket ? k : 0];
    valid[k] = inPacket && q.tMin < q.tMax ? -1 : 0;
    rays.org_x[k] = static_cast<float>(q.origin.x);
    rays.org_y[k] = static_cast<float>(q.origin.y);
    rays.org_z[k] = static_cast<float>(q.origin.z);
    rays.tnear[k] = static_cast<float>(q.tMin);
    rays.dir_x[k] = static_cast<float>(q.dir.x);
    rays.dir_y[k] = static_cast<float>(q.dir.y);
    rays.dir_z[k] = static_cast<float>(q.dir.z);
    rays.time[k] = 0;
    rays.tfar[k] = static_cast<float>(q.tMax);
    rays.mask[k] = 0xFFFFFFFFu;
    rays.id[k] = static_cast<unsigned>(inPacket ? k : 0);
    rays.flags[k] = 0;
  }
  occluded(valid, scene, &c.context, &rays);
  for (int k = 0; k < count; ++k)
  {
    blocked[k] = valid[k] != 0 && rays.tfar[k] < 0;
  }
}

} // namespace

void EmbreeVisibility::occluded(const ShadowSegment* s, int count, bool* blocked) const
{
  ExcludeContext c = makeContext(TheImpl->patchOfTriangle.data(), s);
  c.context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT; // one receiver point's rays
  // The narrowest packet that holds them: a receiver point often has only 4 emitter
  // cells, and a packet of 16 with 4 live lanes costs nearly what 16 rays do.
  if (count <= 4)
  {
    occludedPacket<4, RTCRay4>(TheImpl->scene, c, s, count, blocked, rtcOccluded4);
  }
  else if (count <= 8)
  {
    occludedPacket<8, RTCRay8>(TheImpl->scene, c, s, count, blocked, rtcOccluded8);
  }
  else
  {
    occludedPacket<16, RTCRay16>(TheImpl->scene, c, s, count, blocked, rtcOccluded16);
  }
}

#else // no Embree in this build

struct EmbreeVisibility::Impl
{
};

bool EmbreeVisibility::available()
{
  return false;
}

EmbreeVisibility::EmbreeVisibility(const Scene&, int)
  : Error("this build has no Embree (install Debian's libembree-dev and rebuild)")
{
}

EmbreeVisibility::~EmbreeVisibility() = default;

bool EmbreeVisibility::occluded(const ShadowSegment&) const
{
  return false;
}

void EmbreeVisibility::occluded(const ShadowSegment*, int count, bool* blocked) const
{
  for (int k = 0; k < count; ++k)
  {
    blocked[k] = false;
  }
}

#endif

} // namespace sr
