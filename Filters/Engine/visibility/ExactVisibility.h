// ExactVisibility: the form factor from a receiver point to the part of an emitter patch
// it really sees. Each blocker of the shaft's candidate list is turned into the cone of
// directions it hides from the point (planes through the point and its edges), and that
// cone is cut out of the emitter, leaving convex visible fragments. Lambert's contour
// integral over the fragments is then exact: no emitter sampling, no bias, however near
// or grazing the blocker (formfactors.md, "Occluded, exact").
#pragma once

#include "base/Vec3.h"
#include "visibility/ShadowUnion.h"
#include "visibility/Silhouette.h"

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace sr
{

class Scene;
struct ConvexSolids;

/// The blockers of one pair as convex polygons, in scene coordinates: a whole planar
/// convex patch as its outline (one cone, no seam along its diagonal), other triangles
/// one by one. Gathered once per pair, read for every receiver point.
struct BlockerPolygons
{
  std::vector<Vec3> corners;
  std::vector<int> starts{ 0 }; ///< start of each polygon in `corners`, plus an end
  /// Unit normal of each polygon's plane, from its whole fan (zero for a degenerate one):
  /// the cut reads it at every receiver point, and a slab-clipped piece has the same.
  std::vector<Vec3> normals;
  /// The closed solid each polygon bounds (Scene::closedSolids), or -1.
  std::vector<int> solids;
  /// The convex solid each polygon bounds (ConvexSolids, as gathered), or -1.
  std::vector<int> convex;
  /// gatherBlockerPolygons: the first polygon that is a merged planar face (they come
  /// last). Before it, patch outlines and single triangles.
  int firstFace = 0;
  /// The solids `convex` refers to, where the polygons were gathered with them: a point's
  /// cut then takes a closed solid's silhouette for all its faces (Silhouette.h). Copied
  /// with each polygon taken from another set.
  const ConvexSolids* convexSolids = nullptr;
  /// How many polygons bound a solid that has a silhouette (ConvexSolid::creaseGraph): where
  /// none does, the cut looks for none.
  int silhouetted = 0;
  int size() const { return static_cast<int>(starts.size()) - 1; }
  void clear();
  /// Appends a polygon, its normal computed.
  void add(const Vec3* polygon, int count, int solid = -1, int convexSolid = -1);
  /// Appends polygon `b` of `from`, its normal copied.
  void add(const BlockerPolygons& from, int b);
  /// Whether convex solid `convexSolid` (or -1) of `convexSolids` has creases.
  bool hasSilhouette(int convexSolid) const;
};

/// Groups the blocker triangles `triangles` (ids, any order) into polygons, leaving out
/// those of patch `emitter`. `sorted` is scratch space. With `convex`, each polygon
/// records the convex solid it bounds.
void gatherBlockerPolygons(const Scene& scene, const std::vector<int>& triangles, int emitter,
  std::vector<int>& sorted, BlockerPolygons& out, const ConvexSolids* convex = nullptr);

/// Reorders `polygons` largest first, by area over squared distance from `viewpoint`:
/// cut first, a big blocker hides the whole emitter from many points at once (no other
/// blocker is then read) and leaves fewer fragments for the rest to cut. Measured on the
/// Cornell box: 3.7% fewer instructions in all. `order` and `spare` are scratch space.
void orderLargestFirst(BlockerPolygons& polygons, const Vec3& viewpoint,
  std::vector<std::pair<double, int>>& order, BlockerPolygons& spare);

/// Scratch space for one thread: fragment storage that is reused from point to point.
struct ClipWorkspace
{
  std::vector<Vec3> corners;     ///< all fragments' corners, relative to the receiver point
  std::vector<int> fragments;    ///< start of each fragment in `corners`, plus an end
  std::vector<Vec3> nextCorners; ///< double buffers for one blocker's pass
  std::vector<int> nextFragments;
  /// Room for one polygon and what rounding can add to it. Kept here, not on the stack:
  /// Vec3's zero-initialisation of stack arrays cost a fifth of the whole solve.
  static constexpr int MaxCorners = 66;
  Vec3 rest[2][MaxCorners], piece[MaxCorners], low[MaxCorners], clipped[MaxCorners];
  /// One point's emitter corners and edge planes, one blocker's corners (all relative to
  /// the point) and its cone's planes; zero-initialised at every point, on the stack,
  /// they took an eighth of the cut's own time.
  static constexpr int MaxPolygonCorners = 8;
  Vec3 emitter[MaxPolygonCorners], view[MaxPolygonCorners], blocker[MaxPolygonCorners],
    cone[MaxPolygonCorners];
  /// The crowded cut's: the emitter within the point's hemisphere, its edge planes, and
  /// the union of the shadows.
  Vec3 hemisphere[MaxCorners], edges[MaxCorners];
  ShadowUnion shadows;
  /// The boundary cut's: the boundary relative to the point, its part in the shadows'
  /// extent (two buffers for the clips), and the shadows before the union takes them.
  std::vector<Vec3> ring, inExtent[2], shadowCorners;
  std::vector<int> shadowStarts, shadowGroup;
  std::vector<std::array<double, 4>> shadowBoxes, groupBoxes;
  /// One point's silhouettes: per solid met among the blockers, its id, its planes'
  /// start in `silhouette` and their count (-1: cut face by face); per blocker, whether a
  /// silhouette stands for it. A silhouette's cut grows what is left of a fragment by a
  /// corner a plane: its buffers grow to fit.
  std::vector<Vec3> silhouette;
  std::vector<int> silhouetteSolid, silhouetteStart, silhouetteCount;
  std::vector<char> silhouetteCovers;
  SilhouetteScratch silhouetteScratch;
  /// Solids cut by an emitter's plane (one per emitter polygon), for the points of one
  /// pair: the most recent.
  SolidClip solidClips[16];
  int nextSolidClip = 0;
  std::vector<Vec3> silhouetteRest[2], silhouettePiece;
  std::vector<double> silhouetteDots;
  /// Silhouettes cut with this workspace so far (each solid at each point once).
  std::int64_t silhouetteCuts = 0;
};

/// Blocker polygons past which a point's cut takes the union of their shadows
/// (ShadowUnion) instead of cutting them out one by one: both are exact, and past a few
/// dozen the fragments the one-by-one cut leaves cost more than the union.
constexpr int MaxFragmentCutBlockers = 48;

/// How a point's cut is made: by the blockers' count (MaxFragmentCutBlockers, a closed
/// convex solid wholly between the point and the emitter counting once, as its
/// silhouette), or, for tests that hold one to the other, always one way: fragments
/// (silhouettes too), the union of the shadows, or fragments face by face.
enum class CutMethod
{
  ByCount,
  Fragments,
  ShadowUnion,
  FaceByFace
};

/// F(x -> visible part of patch `emitter`) for a receiver point `x` with unit normal `n`.
/// `blockers` may hide part of the emitter (the pair's candidate list, gathered). Parts
/// of a blocker nearer than `offset` to the emitter's plane, or to the plane through x
/// parallel to it, are left out: what touches a surface does not hide it. (A convex
/// solid cut as its silhouette keeps such a layer, but a solid with a vertex within
/// `offset` of the emitter's plane is cut face by face.)
double visiblePointToPatch(const Scene& scene, int emitter, const Vec3& x, const Vec3& n,
  const BlockerPolygons& blockers, double offset, ClipWorkspace& work,
  CutMethod method = CutMethod::ByCount);

/// The unoccluded F(x -> patch `emitter`): the sum of its triangles' exact factors.
double pointToPatch(const Scene& scene, int emitter, const Vec3& x, const Vec3& n);

} // namespace sr
