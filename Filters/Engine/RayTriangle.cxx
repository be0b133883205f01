// Watertight ray-triangle intersection (Woop, Benthin & Wald, JCGT 2(1), 2013).
#include "RayTriangle.h"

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

} // namespace sr
