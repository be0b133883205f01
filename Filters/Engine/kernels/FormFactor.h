// FormFactor: point-to-polygon form factor kernels (Wallace, Elmquist & Haines 1989).
#pragma once

#include "base/Vec3.h"

namespace sr
{

/// The exact form factor from a differential area at `p` with unit normal `n` to the
/// triangle (a, b, c), seen only from the front of the triangle (unit normal `front`):
/// Lambert's contour integral F = 1/(2 pi) sum_edges angle_e * dot(n, g_e), after clipping
/// the triangle to the hemisphere above p. Zero when p is behind the triangle.
double pointToTriangle(
  const Vec3& p, const Vec3& n, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& front);

/// The same for a planar convex polygon of `count` corners given relative to `p` (so
/// that p is the origin), seen only from the front (`front`). The visible fragments of
/// an occluded emitter (ExactVisibility) are such polygons.
double pointToConvexPolygon(const Vec3& n, const Vec3* corners, int count, const Vec3& front);

/// Lambert's sum over one closed planar contour of `count` corners relative to the
/// point, signed by its winding, over 2 pi, with no hemisphere clip: the caller's
/// contours lie above the point's tangent plane. A polygon with holes is the sum over its
/// outer contour and its holes, wound the other way (ShadowUnion), taken in magnitude.
double contourSum(const Vec3& n, const Vec3* corners, int count);

/// One edge's term of Lambert's formula: the angle the edge (u, v) subtends at the
/// origin, times the cosine between n and the edge plane's normal. The angle is an
/// atan2, which keeps small angles exact.
double edgeTerm(const Vec3& u, const Vec3& v, const Vec3& n);

/// The sum of edgeTerm over the closed polygon's edges, in order; where the processor has
/// AVX, four edges a step, each term the same as edgeTerm's bit for bit.
double edgeTermsSum(const Vec3* corners, int count, const Vec3& n);

/// Wallace et al.'s disk approximation for one emitter sample at `q` (unit normal
/// `nq`) standing for area `sampleArea`: cos_r cos_e A / (pi r^2 + A); zero when either
/// side faces away.
double diskFormFactor(const Vec3& p, const Vec3& n, const Vec3& q, const Vec3& nq, double sampleArea);

} // namespace sr
