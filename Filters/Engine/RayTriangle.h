// RayTriangle: the watertight ray-triangle test of Woop, Benthin & Wald (JCGT 2013).
// Shared edges and vertices are hit by the triangles on both sides, never by neither, so
// light cannot leak through a closed mesh.
#pragma once

#include "Vec3.h"

#include <cmath>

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
/// Inline: with the box test, the innermost work of every shadow ray.
inline bool intersectWatertight(const WatertightRay& ray, const Vec3& a, const Vec3& b,
  const Vec3& c, double tMin, double tMax, double& t)
{
  const Vec3 A = a - ray.origin, B = b - ray.origin, C = c - ray.origin;
  // Shear so the ray runs along +z; every vertex is transformed the same way whichever
  // triangle it belongs to, so a shared edge gets exactly opposite edge functions.
  const double Ax = A[ray.kx] - ray.sx * A[ray.kz], Ay = A[ray.ky] - ray.sy * A[ray.kz];
  const double Bx = B[ray.kx] - ray.sx * B[ray.kz], By = B[ray.ky] - ray.sy * B[ray.kz];
  const double Cx = C[ray.kx] - ray.sx * C[ray.kz], Cy = C[ray.ky] - ray.sy * C[ray.kz];
  double U = Cx * By - Cy * Bx;
  double V = Ax * Cy - Ay * Cx;
  double W = Bx * Ay - By * Ax;
  if (U == 0 || V == 0 || W == 0)
  {
    // On an edge in double precision: decide in extended precision, as the paper does.
    using L = long double;
    U = double(L(Cx) * L(By) - L(Cy) * L(Bx));
    V = double(L(Ax) * L(Cy) - L(Ay) * L(Cx));
    W = double(L(Bx) * L(Ay) - L(By) * L(Ax));
  }
  if ((U < 0 || V < 0 || W < 0) && (U > 0 || V > 0 || W > 0))
  {
    return false;
  }
  const double det = U + V + W;
  if (det == 0)
  {
    return false;
  }
  const double T = U * (ray.sz * A[ray.kz]) + V * (ray.sz * B[ray.kz]) + W * (ray.sz * C[ray.kz]);
  t = T / det;
  return t > tMin && t < tMax;
}

} // namespace sr
