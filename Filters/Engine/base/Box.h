// Box: an axis-aligned bounding box, the only bounding volume the hierarchy and the
// shaft use (the paper's box tests are exact, sphere tests only conservative).
#pragma once

#include "base/Vec3.h"

#include <algorithm>
#include <limits>

namespace sr
{

struct Box
{
  Vec3 lo{ std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
    std::numeric_limits<double>::infinity() };
  Vec3 hi{ -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
    -std::numeric_limits<double>::infinity() };

  Box() = default;
  Box(const Vec3& l, const Vec3& h) : lo(l), hi(h) {}

  bool empty() const { return lo.x > hi.x || lo.y > hi.y || lo.z > hi.z; }
  void expand(const Vec3& p) { lo = vmin(lo, p); hi = vmax(hi, p); }
  void expand(const Box& b) { lo = vmin(lo, b.lo); hi = vmax(hi, b.hi); }
  Vec3 diagonal() const { return hi - lo; }
  Vec3 center() const { return (lo + hi) * 0.5; }
  double surfaceArea() const
  {
    if (empty())
    {
      return 0;
    }
    const Vec3 d = diagonal();
    return 2 * (d.x * d.y + d.y * d.z + d.z * d.x);
  }
  int longestAxis() const
  {
    const Vec3 d = diagonal();
    return d.x >= d.y && d.x >= d.z ? 0 : (d.y >= d.z ? 1 : 2);
  }
  // Largest absolute coordinate: the scale that floating-point offsets must follow.
  double magnitude() const
  {
    double m = 0;
    for (int a = 0; a < 3; ++a)
    {
      m = std::max({ m, std::fabs(lo[a]), std::fabs(hi[a]) });
    }
    return m;
  }
  // Bitwise, not short-circuit: six compares cost less than the branches that guess
  // which fails first, on the walks' millions of boxes.
  bool contains(const Box& b) const
  {
    return (lo.x <= b.lo.x) & (lo.y <= b.lo.y) & (lo.z <= b.lo.z) & (hi.x >= b.hi.x) &
      (hi.y >= b.hi.y) & (hi.z >= b.hi.z);
  }
  bool overlaps(const Box& b) const
  {
    return (lo.x <= b.hi.x) & (lo.y <= b.hi.y) & (lo.z <= b.hi.z) & (hi.x >= b.lo.x) &
      (hi.y >= b.lo.y) & (hi.z >= b.lo.z);
  }
  Vec3 corner(int i) const
  {
    const Vec3* side[2] = { &lo, &hi }; // indexing, not branching: corners are hot in shafts
    return { side[i & 1]->x, side[(i >> 1) & 1]->y, side[(i >> 2) & 1]->z };
  }
  Box padded(double eps) const { return { lo - Vec3{ eps, eps, eps }, hi + Vec3{ eps, eps, eps } }; }
};

} // namespace sr
