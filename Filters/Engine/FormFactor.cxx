#include "FormFactor.h"

#include <cmath>

namespace sr
{
namespace
{

constexpr double Pi = 3.14159265358979323846;

// One edge's term of Lambert's formula: angle subtended at the origin by edge (u, v),
// times the cosine between n and the edge plane's normal. atan2 keeps small angles exact.
double edgeTerm(const Vec3& u, const Vec3& v, const Vec3& n)
{
  const Vec3 c = cross(u, v);
  const double s = length(c);
  if (s == 0)
  {
    return 0;
  }
  return std::atan2(s, dot(u, v)) * dot(n, c) / s;
}

} // namespace

double pointToTriangle(
  const Vec3& p, const Vec3& n, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& front)
{
  if (dot(front, p - a) <= 0)
  {
    return 0; // behind the emitter: one-sided emitters send nothing backwards
  }
  // Clip the triangle (relative to p) to the half-space dot(n, x) >= 0 (Sutherland-Hodgman;
  // a triangle clipped by one plane has at most four corners).
  const Vec3 in[3] = { a - p, b - p, c - p };
  Vec3 poly[4];
  int count = 0;
  for (int i = 0; i < 3; ++i)
  {
    const Vec3& s = in[i];
    const Vec3& e = in[(i + 1) % 3];
    const double ds = dot(n, s), de = dot(n, e);
    if (ds >= 0)
    {
      poly[count++] = s;
    }
    if ((ds >= 0) != (de >= 0))
    {
      poly[count++] = s + (e - s) * (ds / (ds - de));
    }
  }
  if (count < 3)
  {
    return 0;
  }
  double sum = 0;
  for (int i = 0; i < count; ++i)
  {
    sum += edgeTerm(poly[i], poly[(i + 1) % count], n);
  }
  return std::fabs(sum) / (2 * Pi);
}

double diskFormFactor(const Vec3& p, const Vec3& n, const Vec3& q, const Vec3& nq, double sampleArea)
{
  const Vec3 d = q - p;
  const double r2 = dot(d, d);
  if (r2 == 0)
  {
    return 0;
  }
  const double r = std::sqrt(r2);
  const double cosR = dot(n, d) / r, cosE = -dot(nq, d) / r;
  if (cosR <= 0 || cosE <= 0)
  {
    return 0;
  }
  return cosR * cosE * sampleArea / (Pi * r2 + sampleArea);
}

} // namespace sr
