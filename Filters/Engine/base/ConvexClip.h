// ConvexClip: one Sutherland-Hodgman step, the part of a convex polygon in front of a
// plane. The hemisphere clip of the point-to-polygon factor, the slab and cone cuts of
// the exact visibility and the mutual front clip of the contour integral all use it.
#pragma once

#include "base/Vec3.h"

namespace sr
{

/// Keeps the part of the convex polygon `in` (`count` corners) where
/// dot(normal, y) + d >= 0, writing at most `capacity` corners to `out` (count + 1 is
/// enough for a convex polygon; rounding can make a nearly flat one cross a plane more
/// than twice, hence the bound). Returns the kept corner count, 0 when fewer than 3.
inline int clipConvexPolygon(
  const Vec3* in, int count, const Vec3& normal, double d, Vec3* out, int capacity)
{
  if (count <= 0)
  {
    return 0;
  }
  int kept = 0;
  const double first = dot(normal, in[0]) + d;
  double ds = first;
  for (int i = 0; i < count; ++i)
  {
    const Vec3& s = in[i];
    const int next = i + 1 == count ? 0 : i + 1;
    const Vec3& e = in[next];
    const double de = next == 0 ? first : dot(normal, e) + d; // each corner's once
    if (ds >= 0 && kept < capacity)
    {
      out[kept++] = s;
    }
    if ((ds >= 0) != (de >= 0) && kept < capacity)
    {
      out[kept++] = s + (e - s) * (ds / (ds - de));
    }
    ds = de;
  }
  return kept >= 3 ? kept : 0;
}

/// Both sides of the plane through the origin whose dot products with the corners are
/// `d` (computed by the caller, who may have needed them already): `front` gets the part
/// where they are >= 0 and `back` the part where they are <= 0, each as the clip of that
/// side would give it, bit for bit. A null `back` asks for the front only.
inline void splitConvexPolygonByDots(const Vec3* in, const double* d, int count, Vec3* front,
  int& frontCount, Vec3* back, int& backCount, int capacity)
{
  frontCount = backCount = 0;
  for (int i = 0; i < count; ++i)
  {
    const int next = i + 1 == count ? 0 : i + 1;
    const Vec3 &s = in[i], &e = in[next];
    const double ds = d[i], de = d[next];
    const double bs = -ds, be = -de; // what dot(-normal, y) gives, exactly
    if (ds >= 0 && frontCount < capacity)
    {
      front[frontCount++] = s;
    }
    if ((ds >= 0) != (de >= 0) && frontCount < capacity)
    {
      front[frontCount++] = s + (e - s) * (ds / (ds - de));
    }
    if (!back)
    {
      continue;
    }
    if (bs >= 0 && backCount < capacity)
    {
      back[backCount++] = s;
    }
    if ((bs >= 0) != (be >= 0) && backCount < capacity)
    {
      back[backCount++] = s + (e - s) * (bs / (bs - be));
    }
  }
  frontCount = frontCount >= 3 ? frontCount : 0;
  backCount = backCount >= 3 ? backCount : 0;
}

/// Both sides of the plane dot(normal, y) = 0 in one pass: `front` gets what
/// clipConvexPolygon(in, count, normal, 0, ...) keeps and `back` what it keeps for
/// -normal, bit for bit, from one dot product per corner instead of two. At most
/// MaxSplitCorners corners are read.
constexpr int MaxSplitCorners = 72;
inline void splitConvexPolygon(const Vec3* in, int count, const Vec3& normal, Vec3* front,
  int& frontCount, Vec3* back, int& backCount, int capacity)
{
  double d[MaxSplitCorners];
  count = count < MaxSplitCorners ? count : MaxSplitCorners;
  for (int i = 0; i < count; ++i)
  {
    d[i] = dot(normal, in[i]);
  }
  splitConvexPolygonByDots(in, d, count, front, frontCount, back, backCount, capacity);
}

} // namespace sr
