// Polygon2: points and small convex polygons in a plane, for the proofs and bounds that
// work in a plane's own coordinates (FullyBlocked.cxx's union test, Sampling.cxx's share
// of an element outside its dark hull).
#pragma once

#include <algorithm>
#include <cmath>

namespace sr
{

struct Point2
{
  double u = 0, v = 0;
};

// A small convex polygon in the plane, counter-clockwise. Fixed storage: the proof runs
// for every shaft with coplanar blockers, and heap traffic was most of its cost.
struct Polygon2
{
  static constexpr int MaxCorners = 32;
  Point2 p[MaxCorners];
  int n = 0;
  bool push(const Point2& q)
  {
    if (n == MaxCorners)
    {
      return false;
    }
    p[n++] = q;
    return true;
  }
};

/// The distance from a to b.
inline double distanceBetween(const Point2& a, const Point2& b)
{
  return std::sqrt((b.u - a.u) * (b.u - a.u) + (b.v - a.v) * (b.v - a.v));
}

// > 0 when c lies to the left of the line from a to b.
inline double turn(const Point2& a, const Point2& b, const Point2& c)
{
  return (b.u - a.u) * (c.v - a.v) - (b.v - a.v) * (c.u - a.u);
}

// Andrew's monotone chain over `points` (sorted here): the convex hull, counter-clockwise,
// without collinear corners. False when it would not fit.
inline bool convexHull(Point2* points, int count, Polygon2& hull)
{
  std::sort(points, points + count,
    [](const Point2& a, const Point2& b) { return a.u < b.u || (a.u == b.u && a.v < b.v); });
  hull.n = 0;
  if (count < 3)
  {
    return false;
  }
  Point2 chain[2 * Polygon2::MaxCorners + 2];
  int k = 0;
  auto add = [&](const Point2& q, int lower) {
    while (k >= lower && turn(chain[k - 2], chain[k - 1], q) <= 0)
    {
      --k;
    }
    if (k == 2 * Polygon2::MaxCorners + 2)
    {
      return false;
    }
    chain[k++] = q;
    return true;
  };
  for (int i = 0; i < count; ++i)
  {
    if (!add(points[i], 2))
    {
      return false;
    }
  }
  const int lower = k + 1;
  for (int i = count - 2; i >= 0; --i)
  {
    if (!add(points[i], lower))
    {
      return false;
    }
  }
  for (int i = 0; i + 1 < k; ++i)
  {
    if (!hull.push(chain[i]))
    {
      return false;
    }
  }
  return hull.n >= 3;
}

/// The area of a convex polygon, counter-clockwise (a fan of turns from its first corner).
inline double polygonArea(const Polygon2& polygon)
{
  double twice = 0;
  for (int i = 1; i + 1 < polygon.n; ++i)
  {
    twice += turn(polygon.p[0], polygon.p[i], polygon.p[i + 1]);
  }
  return 0.5 * twice;
}

} // namespace sr
