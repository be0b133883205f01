// Watertight ray-triangle intersection (Woop, Benthin & Wald, JCGT 2(1), 2013) and a
// robust ray-box slab test (Ize, JCGT 2(2), 2013).
#include "RayTriangle.h"

#include "Box.h"

#include <cmath>
#include <utility>

namespace sr
{

WatertightRay::WatertightRay(const Vec3& o, const Vec3& dir)
  : origin(o)
{
  // The dominant axis becomes z; swapping x and y when it points backwards keeps the
  // triangle's winding, so edge functions keep their sign convention.
  const double ax = std::fabs(dir.x), ay = std::fabs(dir.y), az = std::fabs(dir.z);
  kz = ax >= ay && ax >= az ? 0 : (ay >= az ? 1 : 2);
  kx = (kz + 1) % 3;
  ky = (kx + 1) % 3;
  if (dir[kz] < 0)
  {
    std::swap(kx, ky);
  }
  sx = dir[kx] / dir[kz];
  sy = dir[ky] / dir[kz];
  sz = 1.0 / dir[kz];
}

bool intersectWatertight(const WatertightRay& ray, const Vec3& a, const Vec3& b,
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

bool intersectBox(const Vec3& origin, const Vec3& invDir, const Box& box, double tMin,
  double tMax)
{
  // Widening each far distance by 1 + 2 gamma(3) makes the slab test conservative under
  // rounding (Ize 2013): a box is never missed where its contents are hit.
  constexpr double widen = 1.0 + 2.0 * (3.0 * 1.1102230246251565e-16) / (1.0 - 3.0 * 1.1102230246251565e-16);
  double tNear = tMin, tFar = tMax;
  for (int axis = 0; axis < 3; ++axis)
  {
    if (std::isinf(invDir[axis]))
    {
      // Parallel to this slab: inside it or never.
      if (origin[axis] < box.lo[axis] || origin[axis] > box.hi[axis])
      {
        return false;
      }
      continue;
    }
    double t0 = (box.lo[axis] - origin[axis]) * invDir[axis];
    double t1 = (box.hi[axis] - origin[axis]) * invDir[axis];
    if (t0 > t1)
    {
      std::swap(t0, t1);
    }
    t1 *= widen;
    tNear = t0 > tNear ? t0 : tNear;
    tFar = t1 < tFar ? t1 : tFar;
    if (tNear > tFar)
    {
      return false;
    }
  }
  return true;
}

} // namespace sr
