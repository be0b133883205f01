// ElementBlockers: the blockers that matter to one quadrature element of a pair.
//
// A pair's blockers are gathered once for the shaft between its two whole patches. One
// small triangle of the integrated side sees the target through a much thinner volume,
// the convex hull of the triangle and the target, which most of those blockers miss.
// Cutting only the blockers that can reach that hull out of the emitter makes every
// receiver point of the element cheaper, and a blocker that crosses every segment of it
// makes the element dark without evaluating a single point (FullyBlocked.h).
//
// The culling is exact in the direction that matters: a blocker is dropped only when a
// plane separates it from the hull (within the scene's self-hit offset, as the pair's
// own "touching is not blocking" proof does), so no segment of the element can cross
// it. A blocker kept may still miss the hull; the point cut then finds nothing to cut.
#pragma once

#include "base/Vec3.h"
#include "visibility/ExactVisibility.h"

#include <vector>

namespace sr
{

class Scene;

/// Separating planes of one element's hull: conv(triangle, target polygon).
struct ElementHull
{
  static constexpr int MaxAxes = 80;
  Vec3 axes[MaxAxes];  ///< unit normals; the hull lies on their negative side...
  double top[MaxAxes]; ///< ...up to here: max over the hull's corners of dot(axis, p)
  int count = 0;
  std::vector<Vec3> triangle, target; ///< the hull's corners, for blocksEverySegment
  int triangleGroup = 3; ///< integrated-side corners per convex piece (a whole patch: see formPairHull)
  int targetGroup = 3; ///< target corners per convex piece: its outline whole, or triangles
  Vec3 triangleNormal, targetNormal;
};

/// Sets the hull's target, once per pair: patch `patch` of `scene`, as its convex outline
/// where it has one, else as its triangles.
void setElementTarget(const Scene& scene, int patch, ElementHull& hull);

/// Builds the separating planes of the hull of `triangle` (3 corners, normal
/// `triangleNormal`) and the target set by setElementTarget.
void formElementHull(const Vec3 (&triangle)[3], const Vec3& triangleNormal, ElementHull& hull);

/// The same for a whole pair: the hull of patch `patch` (its outline, or its triangles)
/// and the target. Every segment between the two patches lies in it.
void formPairHull(const Scene& scene, int patch, ElementHull& hull);

/// True when a plane separates the convex polygon from the hull, within `margin`: no
/// segment of the hull can cross it.
bool outsideHull(const ElementHull& hull, const Vec3* polygon, int count, double margin);

enum class ElementView
{
  Lit,     ///< no blocker can reach the hull: every point sees the whole target
  Dark,    ///< one blocker crosses every segment of the hull: the element's factor is 0
  Partial, ///< `kept` holds the blockers that may reach the hull
};

/// Copies the blockers of `all` that no plane separates from the hull into `kept`, and
/// says whether the element is lit, dark or neither. `margin` is the self-hit offset.
ElementView cullBlockers(const ElementHull& hull, const BlockerPolygons& all, double margin,
  BlockerPolygons& kept);

} // namespace sr
