// Silhouette: the cone of directions a closed convex solid hides from a point outside it,
// as the planes through the point and the solid's silhouette edges. The solid's front
// faces hide exactly that cone together (a ray that meets the solid enters it through one
// of them), so where the whole solid lies between the point and an emitter's plane the
// cut subtracts one cone instead of every front face's: a tessellated sphere's hundreds
// of faces become a few dozen planes, and the slivers where the faces' cones meet are
// gone.
#pragma once

#include "base/Vec3.h"

#include <vector>

namespace sr
{

struct ConvexSolid;

/// Writes to `planes` (relative to `x`: each passes through the origin, not normalised)
/// the planes through x and each silhouette edge of `solid` seen from x: the creases
/// between a plane x is in front of and one it is on or behind (those seen end-on left
/// out: they bound nothing). Each is oriented so that
/// the solid's centre lies on its negative side: the hidden cone is where all are
/// negative (the exact cut's convention). Returns how many, or -1 where the solid has no
/// creases, x is not in front of any of its planes by more than `margin`, or there are
/// more than `capacity`. `front` is scratch space.
int silhouettePlanes(const ConvexSolid& solid, const Vec3& x, double margin,
  std::vector<char>& front, Vec3* planes, int capacity);

} // namespace sr
