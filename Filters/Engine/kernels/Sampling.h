// Sampling: where on a patch visibility and form factors are evaluated.
// Receiver sample points are Gauss points of each of the patch's triangles (so the
// patch average is a proper quadrature); emitter samples are stratified points.
#pragma once

#include "base/Vec3.h"

#include <vector>

namespace sr
{

class Scene;

struct SamplePoint
{
  Vec3 position;
  double weight; ///< fraction of the patch area it stands for (weights sum to 1)
};

/// Receiver sample points of `patch`: `perTriangle` symmetric quadrature points of each
/// triangle (1, 3, 6 or 7; Dunavant 1985, exact to degree 1, 2, 4, 5).
std::vector<SamplePoint> receiverSamplePoints(const Scene& scene, int patch, int perTriangle);

/// Emitter samples of `patch`: `count` points, stratified over the patch by area, each
/// weighted 1/count.
std::vector<SamplePoint> emitterSamples(const Scene& scene, int patch, int count);

/// One cell of an emitter split into equal sub-triangles, with its centre (the target
/// of the cell's shadow ray in the Sampled estimator).
struct EmitterCell
{
  Vec3 a, b, c, centre;
  /// The cell's corners as points of its triangle's lattice, numbered over the patch:
  /// cells that share one are neighbours (SampledFactor's cell error).
  int corner[3];
};

/// The emitter's triangles each split into m x m equal sub-triangles, m the smallest with
/// at least `atLeast` cells in all. `latticePoints`, where given, gets the number of
/// corner ids the cells use.
std::vector<EmitterCell> emitterCells(const Scene& scene, int patch, int atLeast, int* latticePoints = nullptr);

/// The quadrature rule of `perTriangle` points (barycentric a, b, c and weight).
struct QuadratureRule
{
  int count = 0;
  const double (*points)[4] = nullptr;
};
QuadratureRule quadratureRule(int perTriangle);

/// True when `perTriangle` is a supported quadrature size.
bool isSupportedReceiverSampleCount(int perTriangle);

/// How far in from each corner, as a fraction of the way to the centroid, the corners of
/// an element cut along contact lines are read: the factor there is the limit from
/// inside the element. A corner on a contact line (the edge of a block's footprint,
/// ContactLines.h) lies in the plane of the block's side, which hides nothing from a
/// point in it: read on the line, it saw light that no point of the footprint gets.
constexpr double CornerInset = 1e-4;

/// `corner` moved `inset` of the way towards `centroid`.
Vec3 insetCorner(const Vec3& corner, const Vec3& centroid, double inset);

/// The share of a triangle's area outside the convex hull of the points that `rule` and
/// the rule on each of its four midpoint quarters integrate, together with the corners
/// marked dark (a, b, c in order, each moved `inset` of the way to the centroid). Where
/// all those points are dark and the umbra is convex, it holds their hull: light can
/// reach only that share of the triangle.
double shareOutsideDarkHull(const QuadratureRule& rule, const bool (&darkCorner)[3], double inset = 0);

} // namespace sr
