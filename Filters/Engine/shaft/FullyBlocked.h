// FullyBlocked: a shaft that one convex blocker, or several convex blockers in one plane,
// close completely. Then every segment between the two patches crosses a blocker, the
// form factor is exactly 0, and no ray is cast and no receiver point integrated (a
// partition wall between two rooms).
//
// Why the corners suffice: with the two patches strictly on opposite sides of the
// blocker's plane, the crossing point of segment (a, b) is, for a fixed a, a projective
// image of b, which maps convex sets to convex sets; so every crossing point lies in the
// convex hull of the crossings of the corner-to-corner segments. If those all lie inside
// the convex blocker, so do all the others.
//
// The solver trims a segment to where it is more than the self-hit offset in front of
// both patches, and the exact cut drops what of a blocker lies within that offset of
// the two planes: so the crossings must also keep that distance, or a grazing pair that
// the rays or the cut see as lit (its segments trimmed to nothing) would be called dark.
// Bounds on the crossing's fraction along each segment and on the patches' heights in
// front of each other give that distance for every segment at once.
#pragma once

#include "base/Vec3.h"

#include <vector>

namespace sr
{

/// True when every segment from a point of conv(`a`) to a point of conv(`b`) crosses the
/// convex polygon `blocker` (`count` corners, in order) at least `margin` inside its
/// edges and more than `margin` from the planes of `a` and `b` (through their first
/// corner, unit normals `aNormal` and `bNormal`, each facing the other set). False,
/// the safe answer, for a blocker of more than 16 corners.
bool blocksEverySegment(const Vec3* blocker, int count, const std::vector<Vec3>& a,
  const Vec3& aNormal, const std::vector<Vec3>& b, const Vec3& bNormal, double margin);

/// The same for several convex polygons in one plane (unit `normal`), which no one of
/// them closes but together they do: a
/// wall of three slabs around a door, meshed as separate boxes. The crossings' hull,
/// widened by `margin`, must be covered by the polygons' union: cut out of it polygon by
/// polygon, it may leave only slivers narrower than 1e-10 of the largest distance of a
/// blocker corner or a crossing from the first blocker corner, the rounding along the
/// lines where two polygons meet. (A gap that narrow between two blockers would be
/// called closed: a ray through it is a matter of rounding in any mode. Where the
/// polygons share their corners, the watertight test hits one of them. A polygon that is
/// a merged face stands for triangles that may leave its plane by up to the self-hit
/// offset, as for the single blocker above.)
/// `spread` bounds every corner's distance from the plane through the first corner (the
/// rounding of a mesh built by interpolation): the proof then widens the crossings by
/// what that moves them, and refuses where that nears its sliver limit.
bool coplanarBlockersCloseEverySegment(const std::vector<const Vec3*>& polygons,
  const std::vector<int>& counts, const Vec3& normal, double spread, const std::vector<Vec3>& a,
  const Vec3& aNormal, const std::vector<Vec3>& b, const Vec3& bNormal, double margin);

} // namespace sr
