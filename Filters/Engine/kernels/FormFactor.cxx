#include "kernels/FormFactor.h"

#include "base/ArcTangent.h"
#include "base/ConvexClip.h"
#include "base/CpuFeatures.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace sr
{
namespace
{

constexpr double Pi = 3.14159265358979323846;

#if SR_X86_VECTORS
const QuadMask Magnitude = { 0x7fffffffffffffffLL, 0x7fffffffffffffffLL, 0x7fffffffffffffffLL,
  0x7fffffffffffffffLL };

// fastAtan2(s, d) in four lanes for s > 0: its general path (base/ArcTangent.h) with the
// same arithmetic in the same order, its comparisons as selections and its table read a
// lane at a time, so that each lane is fastAtan2's value bit for bit. The lanes whose
// value fastAtan2 takes from the C library (NaN, infinities, either magnitude from 1e300,
// the larger below 1e-290) and those with s = 0 are set in `special`, and their value
// here is meaningless.
__attribute__((target("avx"), always_inline)) inline Quad fourAtan2Avx(const Quad& s, const Quad& d, QuadMask& special)
{
  const Quad ay = s, ax = (Quad)((QuadMask)d & Magnitude);
  const Quad big = ay < ax ? ax : ay, small = ax < ay ? ax : ay;
  const Quad zero = { 0, 0, 0, 0 };
  special = ~((ay < 1e300) & (ax < 1e300) & (big >= 1e-290)) | (s == zero);
  const Quad ratio = small / big * double(detail::AtanNodeCount) + 0.5;
  int k[4];
  for (int l = 0; l < 4; ++l)
  {
    k[l] = special[l] ? 0 : static_cast<int>(ratio[l]);
  }
  const Quad c = { k[0] * (1.0 / detail::AtanNodeCount), k[1] * (1.0 / detail::AtanNodeCount),
    k[2] * (1.0 / detail::AtanNodeCount), k[3] * (1.0 / detail::AtanNodeCount) };
  const Quad t = (small - c * big) / (big + c * small);
  const Quad u = t * t;
  const Quad p = u * (-1.0 / 3 + u * (1.0 / 5 + u * (-1.0 / 7 + u * (1.0 / 9))));
  const Quad nodeHi = { detail::AtanNodes[k[0]].hi, detail::AtanNodes[k[1]].hi, detail::AtanNodes[k[2]].hi,
    detail::AtanNodes[k[3]].hi };
  const Quad nodeLo = { detail::AtanNodes[k[0]].lo, detail::AtanNodes[k[1]].lo, detail::AtanNodes[k[2]].lo,
    detail::AtanNodes[k[3]].lo };
  Quad hi = nodeHi, lo = t + (nodeLo + t * p);
  const Quad one = { 1, 1, 1, 1 };
  const Quad steep = ay > ax ? one : zero;
  const Quad flip = 1 - 2 * steep;
  hi = steep * detail::HalfPi + flip * hi;
  lo = steep * detail::HalfPiLo + flip * lo;
  const Quad left = d < zero ? one : zero;
  const Quad mirror = 1 - 2 * left;
  hi = left * detail::Pi + mirror * hi;
  lo = left * detail::PiLo + mirror * lo;
  // copysign(hi + lo, s) with s > 0: the magnitude.
  return (Quad)((QuadMask)(hi + lo) & Magnitude);
}

// Four edges' terms at once, edgeTerm's arithmetic lane by lane in its order, so that
// every term is edgeTerm's bit for bit. The terms of edges first to first + 3
// (cyclically: lanes past the last edge repeat the first ones) go to out[0..3]; the
// returned lane bits name those left to edgeTerm (fourAtan2Avx's special lanes: zero
// length or seen end-on, or magnitudes the table does not take).
__attribute__((target("avx"))) int fourEdgeTermsAvx(
  const Vec3* corners, int count, int first, const Vec3& n, double* out)
{
  Quad ux, uy, uz, vx, vy, vz;
  for (int l = 0; l < 4; ++l)
  {
    const int i = (first + l) % count, j = i + 1 == count ? 0 : i + 1;
    ux[l] = corners[i].x, uy[l] = corners[i].y, uz[l] = corners[i].z;
    vx[l] = corners[j].x, vy[l] = corners[j].y, vz[l] = corners[j].z;
  }
  const Quad cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
  const Quad s = __builtin_ia32_sqrtpd256(cx * cx + cy * cy + cz * cz);
  const Quad d = ux * vx + uy * vy + uz * vz;
  QuadMask special;
  const Quad angle = fourAtan2Avx(s, d, special);
  const Quad term = angle * (n.x * cx + n.y * cy + n.z * cz) / s;
  __builtin_memcpy(out, &term, sizeof term);
  return laneBits(special);
}

double edgeTermsSumAvx(const Vec3* corners, int count, const Vec3& n)
{
  double sum = 0;
  for (int first = 0; first < count; first += 4)
  {
    double four[4];
    const int special = fourEdgeTermsAvx(corners, count, first, n, four);
    for (int l = 0; l < 4 && first + l < count; ++l)
    {
      const int i = first + l;
      sum += special & (1 << l) ? edgeTerm(corners[i], corners[i + 1 == count ? 0 : i + 1], n) : four[l];
    }
  }
  return sum;
}
#endif

} // namespace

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

double edgeTermsSum(const Vec3* corners, int count, const Vec3& n)
{
#if SR_X86_VECTORS
  if (haveAvx() && count > 0)
  {
    return edgeTermsSumAvx(corners, count, n);
  }
#endif
  double sum = 0;
  for (int i = 0; i < count; ++i)
  {
    sum += edgeTerm(corners[i], corners[i + 1 == count ? 0 : i + 1], n);
  }
  return sum;
}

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
    return std::fabs(edgeTermsSum(in, count, n)) / (2 * Pi);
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
  return std::fabs(edgeTermsSum(poly, kept, n)) / (2 * Pi);
}

double pointToTriangle(
  const Vec3& p, const Vec3& n, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& front)
{
  const Vec3 in[3] = { a - p, b - p, c - p };
  return pointToConvexPolygon(n, in, 3, front);
}

double contourSum(const Vec3& n, const Vec3* corners, int count)
{
  return edgeTermsSum(corners, count, n) / (2 * Pi);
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
