#include "visibility/ShadowUnion.h"

#include "kernels/FormFactor.h"

#include <polyclipping/clipper.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace sr
{

struct ShadowUnion::Impl
{
  Vec3 origin, u, v;  ///< the frame on the emitter's plane, relative to the point
  double scale = 1;   ///< grid steps per unit length
  ClipperLib::Path emitter, shadow;
  ClipperLib::Paths shadows, visible;
  ClipperLib::Clipper clipper;
  std::vector<Vec3> contour;

  ClipperLib::IntPoint onGrid(const Vec3& p) const
  {
    const Vec3 d = p - origin;
    return { static_cast<ClipperLib::cInt>(std::llround(dot(d, u) * scale)),
      static_cast<ClipperLib::cInt>(std::llround(dot(d, v) * scale)) };
  }
  Vec3 offGrid(const ClipperLib::IntPoint& q) const
  {
    return origin + u * (static_cast<double>(q.X) / scale) + v * (static_cast<double>(q.Y) / scale);
  }
};

ShadowUnion::ShadowUnion()
  : Data(new Impl)
{
}

ShadowUnion::~ShadowUnion() = default;

ShadowUnion::ShadowUnion(const ShadowUnion&)
  : Data(new Impl)
{
}

ShadowUnion& ShadowUnion::operator=(const ShadowUnion&)
{
  return *this;
}

void ShadowUnion::begin(const Vec3* emitter, int count, const Vec3& normal)
{
  Impl& d = *Data;
  d.origin = emitter[0];
  // The longest edge from the first corner gives the frame's first axis: never a
  // degenerate one for a polygon of positive area.
  Vec3 axis;
  double extent = 0;
  for (int i = 1; i < count; ++i)
  {
    const Vec3 e = emitter[i] - emitter[0];
    if (dot(e, e) > dot(axis, axis))
    {
      axis = e;
    }
  }
  d.u = axis / length(axis);
  d.v = cross(normal, d.u);
  for (int i = 1; i < count; ++i)
  {
    const Vec3 e = emitter[i] - emitter[0];
    extent = std::max({ extent, std::fabs(dot(e, d.u)), std::fabs(dot(e, d.v)) });
  }
  // 2^50 steps across: rounding then moves a corner by 1e-15 of the emitter's size, as
  // double precision would. Shadows stay inside the emitter's box but for rounding, well
  // within Clipper's 2^62 (its products then exact in 128 bits).
  d.scale = extent > 0 ? 1125899906842624.0 / extent : 1;
  d.emitter.clear();
  for (int i = 0; i < count; ++i)
  {
    d.emitter.push_back(d.onGrid(emitter[i]));
  }
  d.shadows.clear();
}

void ShadowUnion::addShadow(const Vec3* shadow, int count)
{
  Impl& d = *Data;
  d.shadow.clear();
  for (int i = 0; i < count; ++i)
  {
    d.shadow.push_back(d.onGrid(shadow[i]));
  }
  // One orientation for all: under the non-zero rule a shadow wound the other way would
  // cancel the one it overlaps instead of adding to it.
  if (!ClipperLib::Orientation(d.shadow))
  {
    std::reverse(d.shadow.begin(), d.shadow.end());
  }
  d.shadows.push_back(d.shadow);
}

double ShadowUnion::visibleFactor(const Vec3& n)
{
  Impl& d = *Data;
  d.clipper.Clear();
  d.clipper.AddPath(d.emitter, ClipperLib::ptSubject, true);
  d.clipper.AddPaths(d.shadows, ClipperLib::ptClip, true);
  d.visible.clear();
  d.clipper.Execute(ClipperLib::ctDifference, d.visible, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  // Outer contours and holes come wound oppositely: their signed sums subtract.
  double sum = 0;
  for (const ClipperLib::Path& path : d.visible)
  {
    d.contour.clear();
    for (const ClipperLib::IntPoint& q : path)
    {
      d.contour.push_back(d.offGrid(q));
    }
    sum += contourSum(n, d.contour.data(), static_cast<int>(d.contour.size()));
  }
  return std::fabs(sum);
}

} // namespace sr
