// Silhouette: the cone of directions a closed convex solid hides from a point outside it,
// as the planes through the point and the solid's silhouette edges. The solid's front
// faces hide exactly that cone together (a ray that meets the solid enters it through one
// of them), so the cut subtracts one cone instead of every front face's: a tessellated
// sphere's hundreds of faces become a few dozen planes, and the slivers where the faces'
// cones meet are gone. Where the emitter's plane cuts the solid, the cone is that of its
// part in front (SolidClip): a ray to the emitter ends in that plane.
#pragma once

#include "base/Vec3.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace sr
{

struct ConvexSolid;

/// A solid's planes against a triangle of points (SilhouetteScratch::region): those with
/// every corner clearly on one side are on that side for every point of the triangle (a
/// plane's distance is affine), so a point's scan reads only the others, and the creases
/// that can be on its silhouette.
struct RegionSides
{
  const ConvexSolid* solid = nullptr;
  unsigned region = 0;           ///< the region's stamp it was made for
  bool inFront = false;          ///< one plane has every corner in front by more than the margin
  double margin = 0;
  std::vector<char> side;        ///< per plane: in front (for the unsure ones, the last point's)
  std::vector<int> unsure;       ///< planes with corners on both sides, or near one
  std::vector<int> creases;      ///< in order: on the silhouette of every point, or by an unsure plane
};

/// Scratch space for silhouettePlanes, kept between points: which planes the current
/// point has been tested against, and the loop found.
struct SilhouetteScratch
{
  /// Per plane, in front or not: the walk's (stamp << 1) | front, for the planes it read
  /// at its current point; the scan's 0 or 1 for every plane (no stamp is 0).
  std::vector<unsigned> side;
  unsigned stamp = 0;
  std::vector<int> loop;
  std::int64_t walks = 0; ///< silhouettes found by walking the crease graph
  std::int64_t scans = 0; ///< by reading every crease (near-degenerate points)
  std::int64_t clipped = 0; ///< silhouettes of a solid cut by the emitter's plane
  /// The triangle every point to come lies in, while `inRegion` (a quadrature element:
  /// ReceiverQuadrature sets it around its points), with a stamp per triangle; the scan
  /// keeps each solid's planes against it (a few solids at a time).
  Vec3 region[3];
  bool inRegion = false;
  unsigned regionStamp = 0;
  static constexpr int RegionSolids = 4;
  RegionSides regionSides[RegionSolids];
  int nextRegionSides = 0;
};

/// Sets the triangle that the points to come lie in (see SilhouetteScratch), or forgets it.
void enterRegion(SilhouetteScratch& scratch, const Vec3& a, const Vec3& b, const Vec3& c);
void leaveRegion(SilhouetteScratch& scratch);

/// A solid cut by the emitter's plane dot(normal, p) = offset, kept on the side the
/// point is on (its positive side): a ray from the point to the emitter ends in the plane,
/// so only that part can stop it, and its silhouette is that of the cut solid. Which
/// creases reach that side, and which planes cross the cut (their lines in it are the cut
/// face's edges). Computed per solid and emitter plane (clipSolid), and kept by the
/// workspace while that plane's points are cut.
struct SolidClip
{
  const ConvexSolid* solid = nullptr; ///< for the workspace's cache, with the plane and margin
  double margin = 0;
  Vec3 normal;
  double offset = 0;
  bool usable = false;
  std::vector<char> creaseAbove; ///< per crease: an end on the positive side
  std::vector<int> crossing;     ///< planes with creases' ends on both sides
  std::vector<double> heights;   ///< scratch: per crease graph vertex
};

/// Fills `clip` for `solid` and the plane; clip.usable is false where an end of a crease
/// lies within `margin` of the plane (whether it is cut would be unsure), or nothing of
/// the solid lies on its positive side.
void clipSolid(const ConvexSolid& solid, const Vec3& normal, double offset, double margin, SolidClip& clip);

/// Writes to `planes` (relative to `x`: each passes through the origin, not normalised)
/// the planes through x and each silhouette edge of `solid` seen from x: the creases
/// between a plane x is in front of and one it is on or behind (those seen end-on left
/// out: they bound nothing). Each is oriented so that the solid's centre lies on its
/// negative side: the hidden cone is where all are negative (the exact cut's
/// convention). Returns how many, or -1 where the solid has no creases, x is not in front
/// of any of its planes by more than `margin`, or there are more than `capacity`.
///
/// Reads every crease (scanSilhouettePlanes) or walks the crease graph
/// (walkSilhouettePlanes) by the solid's size: the same planes either way.
///
/// With `clip` (usable, and x on its positive side), the silhouette of the solid's part
/// on that side: the silhouette creases that reach it, and the planes through x and the
/// edges of the cut face that border a plane x is in front of (the cut face itself faces
/// away from x). Then -1 also where x lies within `margin` of a plane that crosses the cut.
int silhouettePlanes(const ConvexSolid& solid, const Vec3& x, double margin,
  SilhouetteScratch& scratch, Vec3* planes, int capacity, const SolidClip* clip = nullptr);

/// Past this many planes the walk is faster. Measured per point around latitude-longitude
/// spheres: at 288 planes the scan took 0.98 us and the walk 1.12, at 1,152 planes 3.1
/// and 2.3, at 4,608 planes 12.2 and 4.8 (its silhouette is 151 creases long).
constexpr std::size_t SilhouetteWalkPlanes = 512;

/// By testing every plane and every crease; the planes in the creases' order.
int scanSilhouettePlanes(const ConvexSolid& solid, const Vec3& x, double margin,
  SilhouetteScratch& scratch, Vec3* planes, int capacity, const SolidClip* clip = nullptr);

/// By walking the crease graph (CreaseGraph.h); the planes in an order that depends on x
/// alone. Where x is within `margin` of a plane the walk reads (rounding could then
/// split the planes in front of x into two patches), or the descent to the silhouette
/// stalls, it scans instead.
int walkSilhouettePlanes(const ConvexSolid& solid, const Vec3& x, double margin,
  SilhouetteScratch& scratch, Vec3* planes, int capacity, const SolidClip* clip = nullptr);

} // namespace sr
