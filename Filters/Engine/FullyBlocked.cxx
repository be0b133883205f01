#include "FullyBlocked.h"

#include <algorithm>
#include <cmath>

namespace sr
{

namespace
{

// The smallest height of `points` in front of the plane through `origin` with `normal`.
double lowest(const std::vector<Vec3>& points, const Vec3& origin, const Vec3& normal)
{
  double low = 1e300;
  for (const Vec3& p : points)
  {
    low = std::min(low, dot(normal, p - origin));
  }
  return low;
}

} // namespace

bool blocksEverySegment(const Vec3* blocker, int count, const std::vector<Vec3>& a,
  const Vec3& aNormal, const std::vector<Vec3>& b, const Vec3& bNormal, double margin)
{
  constexpr int MaxCorners = 16; // the solver's blockers have at most 6
  if (count < 3 || count > MaxCorners || a.empty() || b.empty())
  {
    return false;
  }
  Vec3 normal = areaVector(blocker, count);
  const double len = length(normal);
  if (!(len > 0))
  {
    return false;
  }
  normal = normal / len;
  auto height = [&](const Vec3& p) { return dot(normal, p - blocker[0]); };
  // Which side a is on; b must be wholly on the other.
  const double sideA = height(a[0]) > 0 ? 1.0 : -1.0;
  double lowA = 1e300, highA = 0, lowB = 1e300, highB = 0;
  for (const Vec3& p : a)
  {
    const double h = sideA * height(p);
    if (!(h > margin))
    {
      return false;
    }
    lowA = std::min(lowA, h);
    highA = std::max(highA, h);
  }
  for (const Vec3& q : b)
  {
    const double h = -sideA * height(q);
    if (!(h > margin))
    {
      return false;
    }
    lowB = std::min(lowB, h);
    highB = std::max(highB, h);
  }
  // A segment from x (in a) crosses at the fraction t = h(x) / (h(x) + h(y)) of its
  // length, at least lowA / (highA + highB) from either end; its distance to b's plane
  // there is (1 - t) times x's height in front of b, and to the plane through x
  // parallel to b's, t times it (and the same from b's side).
  const double fraction = std::min(lowA, lowB) / (highA + highB);
  const double apart = std::min(lowest(a, b[0], bNormal), lowest(b, a[0], aNormal));
  if (!(fraction * apart > margin))
  {
    return false;
  }
  // Each corner-to-corner crossing inside every edge. `normal` came from the corners'
  // own winding, so the polygon turns counter-clockwise about it and cross(normal, edge)
  // points inward.
  Vec3 inward[MaxCorners];
  double reach[MaxCorners]; // margin times the inward vector's length
  for (int k = 0; k < count; ++k)
  {
    inward[k] = cross(normal, blocker[k + 1 == count ? 0 : k + 1] - blocker[k]);
    reach[k] = margin * length(inward[k]);
  }
  for (const Vec3& p : a)
  {
    const double hp = height(p);
    for (const Vec3& q : b)
    {
      const double hq = height(q);
      const Vec3 x = p + (q - p) * (hp / (hp - hq));
      for (int k = 0; k < count; ++k)
      {
        if (!(dot(inward[k], x - blocker[k]) > reach[k]))
        {
          return false;
        }
      }
    }
  }
  return true;
}

} // namespace sr
