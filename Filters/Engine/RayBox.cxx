// A robust ray-box slab test (Ize, JCGT 2(2), 2013).
#include "RayBox.h"

#include <cmath>
#include <utility>

namespace sr
{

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
