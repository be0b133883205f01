#include "visibility/ElementBlockers.h"

#include "base/Box.h"
#include "scene/Scene.h"
#include "shaft/FullyBlocked.h"

#include <algorithm>
#include <cmath>

namespace sr
{
namespace
{

// Adds `axis` (any length) when the hull lies wholly on one side of the plane through
// `origin` normal to it: a face of the hull, or near enough to one to separate well.
// Any direction would be a valid separating axis; only supporting ones are worth the
// test per blocker.
void addSupportingAxis(ElementHull& hull, Vec3 axis, const Vec3& origin, double tolerance)
{
  const double len = length(axis);
  if (!(len > 0) || hull.count >= ElementHull::MaxAxes)
  {
    return;
  }
  // Most candidates have corners well on both sides: found on the unnormalised axis,
  // often by the second or third corner, they are dropped before the division. The
  // margin (twice the tolerance) is orders above the rounding of either form, so every
  // axis dropped here would have been dropped below, and the kept ones are unchanged.
  const double clear = 2 * tolerance * len;
  bool above = false, below = false;
  for (const std::vector<Vec3>* set : { &hull.triangle, &hull.target })
  {
    for (const Vec3& p : *set)
    {
      const double s = dot(axis, p - origin);
      above = above || s > clear;
      below = below || s < -clear;
      if (above && below)
      {
        return;
      }
    }
  }
  axis = axis / len;
  double lo = 1e300, hi = -1e300;
  for (const std::vector<Vec3>* set : { &hull.triangle, &hull.target })
  {
    for (const Vec3& p : *set)
    {
      const double s = dot(axis, p - origin);
      lo = std::min(lo, s);
      hi = std::max(hi, s);
    }
  }
  if (hi <= tolerance)
  {
    hull.axes[hull.count] = axis;
    hull.top[hull.count++] = hi + dot(axis, origin);
  }
  else if (lo >= -tolerance)
  {
    hull.axes[hull.count] = -axis;
    hull.top[hull.count++] = -lo - dot(axis, origin);
  }
}

// Faces through an edge (a, b) of one set and a corner of the other.
void addEdgeFaces(ElementHull& hull, const Vec3& a, const Vec3& b, const std::vector<Vec3>& other,
  double tolerance)
{
  for (const Vec3& c : other)
  {
    addSupportingAxis(hull, cross(b - a, c - a), a, tolerance);
  }
}

// True when the plane of the polygon has every corner of the hull on one side of it, or
// within `margin` of it: the polygon can cross no segment of the hull (what grazes it
// within the offset does not count, as for the pair).
bool hullOnOneSide(const ElementHull& hull, const Vec3* polygon, int count, double margin)
{
  Vec3 normal = areaVector(polygon, count);
  const double len = length(normal);
  if (!(len > 0))
  {
    return false;
  }
  normal = normal / len;
  bool above = false, below = false;
  for (const std::vector<Vec3>* set : { &hull.triangle, &hull.target })
  {
    for (const Vec3& p : *set)
    {
      const double h = dot(normal, p - polygon[0]);
      above = above || h > margin;
      below = below || h < -margin;
    }
  }
  return !(above && below);
}

} // namespace

bool outsideHull(const ElementHull& hull, const Vec3* polygon, int count, double margin)
{
  for (int k = 0; k < hull.count; ++k)
  {
    double low = 1e300;
    for (int j = 0; j < count; ++j)
    {
      low = std::min(low, dot(hull.axes[k], polygon[j]));
    }
    if (low >= hull.top[k] - margin)
    {
      return true;
    }
  }
  return hullOnOneSide(hull, polygon, count, margin);
}

namespace
{

// Corners of patch `patch`: its convex outline (one piece) where it has one, else the
// hull of its boundary's corners (one piece: the hull of the pair is the same), else its
// triangles (pieces of 3).
void patchCorners(const Scene& scene, int patch, std::vector<Vec3>& out, int& group)
{
  int count = 0;
  const Vec3* convex = scene.outline(patch, count);
  if (convex == nullptr)
  {
    convex = scene.cornerHull(patch, count);
  }
  if (convex != nullptr)
  {
    out.assign(convex, convex + count);
    group = count;
    return;
  }
  const Patch& p = scene.patches()[patch];
  out.clear();
  for (int t = p.firstTriangle; t < p.firstTriangle + p.triangleCount; ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      out.push_back(scene.vertex(t, c));
    }
  }
  group = 3;
}

// The separating planes of conv(hull.triangle, hull.target), both already set.
void formHullAxes(ElementHull& hull)
{
  hull.count = 0;
  Box box;
  for (const std::vector<Vec3>* set : { &hull.triangle, &hull.target })
  {
    for (const Vec3& p : *set)
    {
      box.expand(p);
    }
  }
  // The extent box first: the cheapest and often enough.
  for (int axis = 0; axis < 3; ++axis)
  {
    Vec3 n;
    n[axis] = 1;
    hull.axes[hull.count] = n;
    hull.top[hull.count++] = box.hi[axis];
    hull.axes[hull.count] = -n;
    hull.top[hull.count++] = -box.lo[axis];
  }
  // Rounding of the cross products, relative to the hull's size.
  const double tolerance = 1e-9 * length(box.hi - box.lo);
  // Faces through an edge of one side's pieces and a corner of the other's.
  auto edgesAgainst = [&](const std::vector<Vec3>& side, int group, const std::vector<Vec3>& other) {
    for (std::size_t first = 0; first + group <= side.size(); first += group)
    {
      for (int k = 0; k < group; ++k)
      {
        addEdgeFaces(hull, side[first + k], side[first + (k + 1) % group], other, tolerance);
      }
    }
  };
  edgesAgainst(hull.triangle, hull.triangleGroup, hull.target);
  edgesAgainst(hull.target, hull.targetGroup, hull.triangle);
}

} // namespace

void setElementTarget(const Scene& scene, int patch, ElementHull& hull)
{
  hull.targetNormal = scene.patches()[patch].normal;
  patchCorners(scene, patch, hull.target, hull.targetGroup);
}

void formElementHull(const Vec3 (&triangle)[3], const Vec3& triangleNormal, ElementHull& hull)
{
  hull.triangle.assign(triangle, triangle + 3);
  hull.triangleGroup = 3;
  hull.triangleNormal = triangleNormal;
  formHullAxes(hull);
}

void formPairHull(const Scene& scene, int patch, ElementHull& hull)
{
  hull.triangleNormal = scene.patches()[patch].normal;
  patchCorners(scene, patch, hull.triangle, hull.triangleGroup);
  formHullAxes(hull);
}

ElementView cullBlockers(const ElementHull& hull, const BlockerPolygons& all, double margin,
  BlockerPolygons& kept)
{
  kept.clear();
  for (int b = 0; b < all.size(); ++b)
  {
    const int first = all.starts[b];
    const int count = all.starts[b + 1] - first;
    const Vec3* polygon = &all.corners[first];
    if (outsideHull(hull, polygon, count, margin))
    {
      continue;
    }
    if (blocksEverySegment(polygon, count, hull.triangle, hull.triangleNormal, hull.target,
          hull.targetNormal, margin))
    {
      return ElementView::Dark;
    }
    kept.add(all, b);
  }
  return kept.size() == 0 ? ElementView::Lit : ElementView::Partial;
}

} // namespace sr
