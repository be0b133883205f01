// ConvexSolids: the scene's convex solids, such as a building (walls and roof on the
// ground, its floor left out) or a box or a tessellated sphere, as the planes that bound
// them. What they are for: a segment that passes through a solid's interior is blocked,
// and by convexity, when every segment between the corners of two boxes passes through a
// convex solid, so does every segment between the boxes. A cluster link a solid stands
// across carries no light, proven with 64 segments.
//
// Found from the mesh alone: triangles joined across convex (or flat) edges, matched by
// position, consistently wound (a shared edge runs one way in each). A set of them is a
// solid when
// - every vertex of it lies on or behind every one of its planes (convex, outward
//   normals),
// - its open edges, if any, all lie in one plane with the whole set behind it: at most one
//   face (the floor) is missing, and a segment through the interior cannot enter and leave
//   through that one plane, so it crosses one of the faces that are there;
// - no other triangle of the scene meets it but along an edge (from inside, a segment
//   could leave through the missing face; a patch lying on a face sees out unblocked).
// A solid of many planes (a tessellated sphere) is tested through the ball inscribed in
// it, a convex part of it: the segments that meet the ball meet the solid.
#pragma once

#include "base/Box.h"
#include "base/Vec3.h"
#include "scene/CreaseGraph.h"

#include <vector>

namespace sr
{

class Bvh;
class Scene;

struct ConvexSolid
{
  std::vector<Vec3> normals;   ///< unit, outward
  std::vector<double> offsets; ///< inside: dot(normals[k], x) <= offsets[k]
  Box box;
  std::vector<int> patches; ///< its faces
  Vec3 centre;        ///< its vertices' mean
  double radius = 0;  ///< of the ball about the centre inside every plane
  /// The missing face's plane (an index into normals and offsets), or -1 for a closed
  /// solid: a segment from a point beyond that plane may enter through the missing face.
  int openPlane = -1;
  /// A closed solid's edges between two of its planes (indices into normals): seen from
  /// a point outside, those between a plane the point is in front of and one it is behind
  /// are its silhouette (Silhouette.h), a loop the graph lets it walk. Empty for a solid
  /// with a missing face, or with a triangle of no area (no plane to name).
  CreaseGraph creaseGraph;
};

/// True when no point of the convex polygon `corners` lies inside the solid nor can reach
/// it through its missing face: every corner lies in front of one of its planes by more
/// than `margin`, and none beyond its open plane by more than `margin`. A segment between
/// two such polygons that passes through the solid then enters it through a face that
/// faces the segment's start (its plane has the start in front), up to the margin: from
/// a corner up to `margin` beyond the open plane, segments that graze it may enter
/// through the missing face, light of the margin's relative order.
bool outsideAndOnTheFloorSide(const ConvexSolid& solid, const Vec3* corners, int count, double margin);

/// Solids of more planes are tested through their inscribed ball.
constexpr int PlaneTestLimit = 32;

struct ConvexSolids
{
  std::vector<int> solidOfPatch; ///< per patch: its solid, or -1
  /// Per merged planar face (Scene::planarFaces): the solid all its patches bound, or -1.
  std::vector<int> solidOfFace;
  std::vector<ConvexSolid> solids;
  int size() const { return static_cast<int>(solids.size()); }
};

/// The convex solids among the scene's patches; `bvh` over the scene's triangles finds
/// what touches one.
ConvexSolids findConvexSolids(const Scene& scene, const Bvh& bvh);

/// True when every segment between a corner of box `a` and a corner of box `b` meets
/// the solid widened by `margin` (of up to PlaneTestLimit planes; beyond, the inscribed
/// ball less the margin). Then, by convexity, every segment between the boxes does, and
/// is blocked, but for those that only touch the solid or pass within the margin of it:
/// - those that only touch it lie in a plane through one of its edges or faces. A set
///   of them of any measure lies in the plane of both its ends' patches (the ground a
///   building stands on, a row of walls in line), which send nothing along it;
/// - those within the margin (the self-hit offset, the distance below which the engine
///   counts two points as one surface) carry light of that relative order: a billionth;
/// - those that end on the solid's own faces the caller must exclude (no face of the
///   solid among the boxes' members).
/// Shrinking the solid by the margin instead would refuse the touching ones, the rows
/// of walls in line among them. Empty or non-finite boxes prove nothing.
bool meetsEverySegmentBetween(const ConvexSolid& solid, const Box& a, const Box& b, double margin);

} // namespace sr
