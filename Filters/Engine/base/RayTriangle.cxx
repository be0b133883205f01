// Watertight ray-triangle intersection (Woop, Benthin & Wald, JCGT 2(1), 2013).
#include "base/RayTriangle.h"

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

} // namespace sr
