// RayBox: the ray-box slab test the shadow rays use to skip hierarchy nodes and closed
// candidates (Ize, "Robust BVH Ray Traversal", JCGT 2(2), 2013).
#pragma once

#include "Box.h"
#include "Vec3.h"

#include <cmath>
#include <utility>

namespace sr
{

/// Slab test of a ray against a box, made robust by widening the far distance by a few
/// ulps (Ize 2013) so that a box never hides a triangle the ray hits. Inline: it is the
/// innermost test of every shadow ray (a fifth of a Sampled solve's time, measured).
inline bool intersectBox(const Vec3& origin, const Vec3& invDir, const Box& box, double tMin,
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
