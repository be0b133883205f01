// RayTriangle: the watertight ray-triangle test of Woop, Benthin & Wald (JCGT 2013).
// Shared edges and vertices are hit by the triangles on both sides, never by neither, so
// light cannot leak through a closed mesh.
#pragma once

#include "base/Vec3.h"

namespace sr
{

/// Precomputed per-ray data (the shear that maps the ray to the +z axis).
struct WatertightRay
{
  Vec3 origin;
  int kx = 0, ky = 1, kz = 2;
  double sx = 0, sy = 0, sz = 0;
  explicit WatertightRay(const Vec3& origin, const Vec3& dir);
};

/// Returns true and the ray parameter `t` when the ray hits triangle (a, b, c) with t in
/// the open interval (tMin, tMax). Either winding counts (shadow rays see both sides).
bool intersectWatertight(const WatertightRay& ray, const Vec3& a, const Vec3& b,
  const Vec3& c, double tMin, double tMax, double& t);

} // namespace sr
