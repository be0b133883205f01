// ShadowUnion: the exact cut for a crowded pair. From one receiver point, every blocker
// casts a convex shadow on the emitter's plane; the visible emitter is the emitter less
// the union of those shadows, a polygon with holes that Clipper (Angus Johnson's
// polygon clipping library, Boost licence) computes in integer coordinates, robustly
// however many shadows overlap. Lambert's contour integral over its outer and hole
// contours is then the point's factor. The cost grows as s log s in the number of
// shadows s, where cutting them out one by one (ExactVisibility's fragments) grows with
// the fragments each cut leaves, about s^2 for a finely meshed blocker.
#pragma once

#include "base/Vec3.h"

#include <memory>

namespace sr
{

class ShadowUnion
{
public:
  ShadowUnion();
  ~ShadowUnion();
  /// Scratch space: a copy starts empty.
  ShadowUnion(const ShadowUnion&);
  ShadowUnion& operator=(const ShadowUnion&);

  /// Starts a point: `emitter` is a convex polygon of `count` corners relative to the
  /// point, on the plane of unit normal `normal`, already clipped to the point's
  /// hemisphere. Its plane gets a 2D frame and an integer grid fine enough that
  /// rounding moves a corner by about 1e-9 of the emitter's size.
  void begin(const Vec3* emitter, int count, const Vec3& normal);
  /// Adds the shadow of a blocker: a convex polygon relative to the point, lying on the
  /// emitter's plane within the emitter's cone from the point.
  void addShadow(const Vec3* shadow, int count);
  /// F(point with unit normal n -> the emitter less every shadow added).
  double visibleFactor(const Vec3& n);

private:
  struct Impl;
  std::unique_ptr<Impl> Data;
};

} // namespace sr
