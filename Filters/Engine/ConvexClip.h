// ConvexClip: one Sutherland-Hodgman step, the part of a convex polygon in front of a
// plane. The hemisphere clip of the point-to-polygon factor, the slab and cone cuts of
// the exact visibility and the mutual front clip of the contour integral all use it.
#pragma once

#include "Vec3.h"

namespace sr
{

/// Keeps the part of the convex polygon `in` (`count` corners) where
/// dot(normal, y) + d >= 0, writing at most `capacity` corners to `out` (count + 1 is
/// enough for a convex polygon; rounding can make a nearly flat one cross a plane more
/// than twice, hence the bound). Returns the kept corner count, 0 when fewer than 3.
inline int clipConvexPolygon(
  const Vec3* in, int count, const Vec3& normal, double d, Vec3* out, int capacity)
{
  int kept = 0;
  for (int i = 0; i < count; ++i)
  {
    const Vec3& s = in[i];
    const Vec3& e = in[(i + 1) % count];
    const double ds = dot(normal, s) + d, de = dot(normal, e) + d;
    if (ds >= 0 && kept < capacity)
    {
      out[kept++] = s;
    }
    if ((ds >= 0) != (de >= 0) && kept < capacity)
    {
      out[kept++] = s + (e - s) * (ds / (ds - de));
    }
  }
  return kept >= 3 ? kept : 0;
}

} // namespace sr
