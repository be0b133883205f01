#include "solve/Links.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sr
{
namespace
{

constexpr double Pi = 3.14159265358979323846;

double boxDistance(const Box& a, const Box& b)
{
  double d2 = 0;
  for (int k = 0; k < 3; ++k)
  {
    const double gap = std::max({ 0.0, b.lo[k] - a.hi[k], a.lo[k] - b.hi[k] });
    d2 += gap * gap;
  }
  return std::sqrt(d2);
}

// The largest cosine a normal within `node`'s cone can make with a direction within
// `spread` of `dir` (unit): the cone's angle to the direction, less both half-angles.
double cosMax(const ClusterNode& node, const Vec3& dir, double spread)
{
  if (node.isotropic() || spread >= 0.5 * Pi)
  {
    return 1;
  }
  const double theta = std::atan2(length(cross(node.axis, dir)), dot(node.axis, dir));
  const double a = theta - node.halfAngle - spread;
  if (a <= 0)
  {
    return 1;
  }
  // Past 90 degrees every member faces away from every point of the other box. A hair of
  // margin for the rounding of the angles above: never call a grazing pair dark.
  return a >= 0.5 * Pi + 1e-9 ? 0 : std::cos(std::min(a, 0.5 * Pi));
}

} // namespace

double factorUpperBound(const ClusterNode& r, const ClusterNode& s)
{
  const double dMin = boxDistance(r.box, s.box);
  if (!(dMin > 0))
  {
    return std::numeric_limits<double>::infinity();
  }
  // Every direction from a point of r's box to a point of s's box lies within `spread`
  // of the direction between the centres: both boxes lie in spheres about their centres.
  const Vec3 between = s.box.center() - r.box.center();
  const double distance = length(between);
  const double radii = 0.5 * (r.size() + s.size());
  double spread = 0.5 * Pi;
  Vec3 dir{ 0, 0, 1 };
  if (distance > radii && distance > 0)
  {
    spread = std::asin(std::min(1.0, radii / distance)) + 1e-9;
    dir = between * (1.0 / distance);
  }
  const double cr = cosMax(r, dir, spread);
  const double cs = cosMax(s, dir * -1.0, spread);
  if (cr == 0 || cs == 0)
  {
    return 0;
  }
  return std::min(1.0, s.area * cr * cs / (Pi * dMin * dMin));
}

} // namespace sr
