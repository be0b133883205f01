// RayBox: the ray-box slab test the shadow rays use to skip hierarchy nodes and closed
// candidates (Ize, "Robust BVH Ray Traversal", JCGT 2(2), 2013).
#pragma once

#include "base/Box.h"
#include "base/Vec3.h"

#include <cmath>
#include <utility>

namespace sr
{

/// What the slab test multiplies each far distance by: 1 + 2 gamma(3), which makes it
/// conservative under rounding (Ize 2013): a box is never missed where its contents are hit.
constexpr double SlabFarWiden = 1.0 + 2.0 * (3.0 * 1.1102230246251565e-16) / (1.0 - 3.0 * 1.1102230246251565e-16);

/// Slab test of a ray against a box, made robust by widening the far distance by a few
/// ulps (Ize 2013) so that a box never hides a triangle the ray hits. Inline: it is the
/// innermost test of every shadow ray (a fifth of a Sampled solve's time, measured).
inline bool intersectBox(const Vec3& origin, const Vec3& invDir, const Box& box, double tMin,
  double tMax, double* entry = nullptr)
{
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
    t1 *= SlabFarWiden;
    tNear = t0 > tNear ? t0 : tNear;
    tFar = t1 < tFar ? t1 : tFar;
    if (tNear > tFar)
    {
      return false;
    }
  }
  if (entry)
  {
    *entry = tNear; // where the ray enters the box: the order in which to visit boxes
  }
  return true;
}

/// Pushes the children of inner node `node` that the ray meets, the nearer last (popped
/// first): a shadow ray stops at its first hit, and a blocker near the ray's start is
/// found before the far boxes are opened. Which child is tested first never changes
/// whether a hit is found, only how soon.
template <typename Node>
inline void pushChildrenHit(const Node* nodes, const Node& node, const Vec3& origin,
  const Vec3& invDir, double tMin, double tMax, int* stack, int& top)
{
  double near0 = 0, near1 = 0;
  const bool hit0 = intersectBox(origin, invDir, nodes[node.first].box, tMin, tMax, &near0);
  const bool hit1 = intersectBox(origin, invDir, nodes[node.first + 1].box, tMin, tMax, &near1);
  if (hit0 && hit1)
  {
    stack[top++] = near0 <= near1 ? node.first + 1 : node.first;
    stack[top++] = near0 <= near1 ? node.first : node.first + 1;
  }
  else if (hit0 || hit1)
  {
    stack[top++] = hit0 ? node.first : node.first + 1;
  }
}

} // namespace sr
