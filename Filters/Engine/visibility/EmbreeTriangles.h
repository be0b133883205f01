// EmbreeTriangles: the scene's triangles into an Embree 3 triangle geometry, three float
// vertices each in the scene's own corner order (Scene::vertex), so that Embree's primID
// is the scene's triangle id. Header-only, for the files that already include Embree
// (EmbreeVisibility.cxx, the Embree benchmark, the Monte Carlo reference).
#pragma once

#include "scene/Scene.h"

#include <embree3/rtcore.h>

#include <cstddef>

namespace sr
{

/// Fills `g`'s vertex and index buffers; false when Embree could not allocate them.
inline bool uploadTriangles(RTCGeometry g, const Scene& scene)
{
  const std::size_t nt = scene.triangles().size();
  float* v = static_cast<float*>(rtcSetNewGeometryBuffer(
    g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 3 * nt));
  unsigned* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
    g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), nt));
  if (!v || !idx)
  {
    return false;
  }
  for (std::size_t t = 0; t < nt; ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      const Vec3& p = scene.vertex(static_cast<int>(t), c);
      v[9 * t + 3 * c + 0] = static_cast<float>(p.x);
      v[9 * t + 3 * c + 1] = static_cast<float>(p.y);
      v[9 * t + 3 * c + 2] = static_cast<float>(p.z);
      idx[3 * t + c] = static_cast<unsigned>(3 * t + c);
    }
  }
  return true;
}

} // namespace sr
