// RayBox: the ray-box slab test the shadow rays use to skip hierarchy nodes and closed
// candidates (Ize, "Robust BVH Ray Traversal", JCGT 2(2), 2013).
#pragma once

#include "Box.h"
#include "Vec3.h"

namespace sr
{

/// Slab test of a ray against a box, made robust by widening the far distance by a few
/// ulps (Ize 2013) so that a box never hides a triangle the ray hits.
bool intersectBox(const Vec3& origin, const Vec3& invDir, const Box& box, double tMin,
  double tMax);

} // namespace sr
