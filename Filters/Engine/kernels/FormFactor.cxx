#include "kernels/FormFactor.h"

#include "base/ArcTangent.h"
#include "base/ConvexClip.h"

#include <algorithm>
#include <cmath>
#include <vector>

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
  return fastAtan2(s, dot(u, v)) * dot(n, c) / s;
}

} // namespace

double pointToConvexPolygon(const Vec3& n, const Vec3* in, int count, const Vec3& front)
{
  if (count < 3 || dot(front, in[0]) >= 0)
  {
    return 0; // behind the emitter: one-sided emitters send nothing backwards
  }
  // Clip (relative to p, the origin) to the point's hemisphere, dot(n, x) >= 0. Wholly
  // in front (the common case), the clip would copy the corners unchanged: summed as
  // they are, without the copy and the zero-initialised stack array it goes to.
  constexpr int MaxCorners = 64;
  count = std::min(count, MaxCorners);
  bool inFront = true;
  for (int i = 0; i < count && inFront; ++i)
  {
    inFront = dot(n, in[i]) >= 0;
  }
  if (inFront)
  {
    double sum = 0;
    for (int i = 0; i < count; ++i)
    {
      sum += edgeTerm(in[i], in[i + 1 == count ? 0 : i + 1], n);
    }
    return std::fabs(sum) / (2 * Pi);
  }
  // Room for the clip's one extra corner and its rounding; small polygons on the stack.
  Vec3 small[16];
  thread_local std::vector<Vec3> large(MaxCorners + 2);
  Vec3* poly = count + 2 <= 16 ? small : large.data();
  const int kept = clipConvexPolygon(in, count, n, 0, poly, count + 2 <= 16 ? 16 : MaxCorners + 2);
  if (kept == 0)
  {
    return 0;
  }
  double sum = 0;
  for (int i = 0; i < kept; ++i)
  {
    sum += edgeTerm(poly[i], poly[(i + 1) % kept], n);
  }
  return std::fabs(sum) / (2 * Pi);
}

double pointToTriangle(
  const Vec3& p, const Vec3& n, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& front)
{
  const Vec3 in[3] = { a - p, b - p, c - p };
  return pointToConvexPolygon(n, in, 3, front);
}

double contourSum(const Vec3& n, const Vec3* corners, int count)
{
  double sum = 0;
  for (int i = 0; i < count; ++i)
  {
    sum += edgeTerm(corners[i], corners[i + 1 == count ? 0 : i + 1], n);
  }
  return sum / (2 * Pi);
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
