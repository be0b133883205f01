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

// cosMax and cosMin of `node`'s cone against directions within `spread` of `dir`.
void cosRange(const ClusterNode& node, const Vec3& dir, double spread, double& hi, double& lo)
{
  if (node.isotropic() || spread >= 0.5 * Pi)
  {
    hi = 1;
    lo = 0;
    return;
  }
  const double theta = std::atan2(length(cross(node.axis, dir)), dot(node.axis, dir));
  hi = std::cos(std::clamp(theta - node.halfAngle - spread, 0.0, 0.5 * Pi));
  lo = std::cos(std::clamp(theta + node.halfAngle + spread, 0.0, 0.5 * Pi));
}

// The direction between the boxes' centres and the angle every box-to-box direction
// stays within (pi / 2 when the spheres about the boxes meet: nothing bounded).
double directionSpread(const ClusterNode& r, const ClusterNode& s, Vec3& dir)
{
  const Vec3 between = s.box.center() - r.box.center();
  const double distance = length(between);
  const double radii = 0.5 * (r.size() + s.size());
  dir = Vec3{ 0, 0, 1 };
  if (distance > radii && distance > 0)
  {
    dir = between * (1.0 / distance);
    return std::asin(std::min(1.0, radii / distance)) + 1e-9;
  }
  return 0.5 * Pi;
}

} // namespace

double orientationSpread(const ClusterNode& r, const ClusterNode& s)
{
  Vec3 dir;
  const double spread = directionSpread(r, s, dir);
  double hr, lr, hs, ls;
  cosRange(r, dir, spread, hr, lr);
  cosRange(s, dir * -1.0, spread, hs, ls);
  const double a = hr > 0 ? 1 - lr / hr : 1, b = hs > 0 ? 1 - ls / hs : 1;
  return std::clamp(std::max(a, b), 0.0, 1.0);
}

double factorUpperBound(const ClusterNode& r, const ClusterNode& s)
{
  const double dMin = boxDistance(r.box, s.box);
  if (!(dMin > 0))
  {
    return std::numeric_limits<double>::infinity();
  }
  // Every direction from a point of r's box to a point of s's box lies within `spread`
  // of the direction between the centres: both boxes lie in spheres about their centres.
  Vec3 dir;
  const double spread = directionSpread(r, s, dir);
  const double cr = cosMax(r, dir, spread);
  const double cs = cosMax(s, dir * -1.0, spread);
  if (cr == 0 || cs == 0)
  {
    return 0;
  }
  return std::min(1.0, s.area * cr * cs / (Pi * dMin * dMin));
}

} // namespace sr
