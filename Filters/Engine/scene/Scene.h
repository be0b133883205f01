// Scene: the engine's view of the input. A *patch* is one input polygon (one VTK cell);
// it is triangulated on the way in, and the triangles are the *objects* the hierarchy
// holds and shadow rays test. Radiometry (emission, reflectance) lives on patches.
#pragma once

#include "base/Box.h"
#include "base/Vec3.h"
#include "scene/ClosedSolids.h"
#include "scene/PlanarFaces.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace sr
{

/// What a caller hands in: points, polygons (one patch each) and per-polygon radiometry.
struct SceneInput
{
  std::vector<Vec3> points;
  std::vector<std::vector<std::int64_t>> polygons; ///< point ids, any planar polygon
  int channels = 1;                                 ///< 1 (grey) or 3 (RGB)
  std::vector<double> emission;    ///< polygons.size() * channels, >= 0
  std::vector<double> reflectance; ///< polygons.size() * channels, in [0, 1)
  /// Per polygon, or empty for none: 1 marks an obstruction (View3D's obstruction-only
  /// surface), which blocks light from both sides but takes no part in the exchange: no
  /// radiosity, no form factor to or from it, no row or column in an export. Its
  /// emission and reflectance are not read.
  std::vector<char> obstruction;
};

struct Triangle
{
  std::array<int, 3> v; ///< point ids
  int patch;            ///< owning patch
};

struct Patch
{
  int inputCell = -1;     ///< index into SceneInput::polygons
  int firstTriangle = 0;  ///< triangles [firstTriangle, firstTriangle + triangleCount)
  int triangleCount = 0;
  double area = 0;
  Vec3 normal;            ///< unit, from the polygon's winding (right hand rule)
  Vec3 centroid;          ///< area-weighted
  Box box;                ///< the patch's reference box
  std::array<double, 3> emission{ 0, 0, 0 };
  std::array<double, 3> reflectance{ 0, 0, 0 };
  bool obstruction = false; ///< blocks only (SceneInput::obstruction)
};

/// Why an input cell did not become a patch.
enum class SkipReason
{
  TooFewPoints,
  ZeroArea,
};

struct SkippedCell
{
  int inputCell;
  SkipReason reason;
};

class Scene
{
public:
  /// Validates and triangulates. On failure returns false and sets `error`; the scene is
  /// then empty. Degenerate cells are not errors: they are skipped and listed.
  bool build(const SceneInput& input, std::string& error);

  int channels() const { return Channels; }
  const std::vector<Vec3>& points() const { return Points; }
  const std::vector<Triangle>& triangles() const { return Triangles; }
  const std::vector<Patch>& patches() const { return Patches; }
  const std::vector<SkippedCell>& skipped() const { return Skipped; }
  /// Patch index of each input cell, -1 where skipped.
  const std::vector<int>& patchOfCell() const { return PatchOfCell; }
  const Box& bounds() const { return Bounds; }
  /// The largest reflectance of any patch in any channel (what bounds the transport's
  /// amplification, 1 / (1 - rho max)).
  double maxReflectance() const { return MaxReflectance; }

  /// Distance below which two points count as the same surface: a billionth of the
  /// scene's size, or the rounding of its coordinates where that is larger, so it is
  /// right for millimetres and kilometres alike, and far from the origin.
  double selfHitOffset() const { return SelfHitOffset; }

  const Vec3& vertex(int triangle, int corner) const { return Corners[triangle][corner]; }

  /// The patch's outline as one planar convex polygon (at most MaxOutlineCorners corners,
  /// in order), or nullptr with `count` 0 where the patch is concave, warped or larger:
  /// the exact visibility then cuts and integrates it as one polygon, not as triangles
  /// whose shared diagonal would split every fragment in two.
  const Vec3* outline(int patch, int& count) const
  {
    count = OutlineStart[patch + 1] - OutlineStart[patch];
    return count > 0 ? &OutlineCorners[OutlineStart[patch]] : nullptr;
  }
  static constexpr int MaxOutlineCorners = 6;

  /// The patch's boundary as one planar simple polygon of any number of corners (in
  /// order, repeated corners dropped), or nullptr with `count` 0 where it has a convex
  /// outline (above), is warped, crosses or touches itself, encloses another area than
  /// its triangles, or has more than 16,384 corners. The contour integral runs over it
  /// instead of over every pair of triangles, whose shared edges would only cancel
  /// (ContourIntegral.h).
  const Vec3* boundary(int patch, int& count) const
  {
    count = BoundaryStart[patch + 1] - BoundaryStart[patch];
    return count > 0 ? &BoundaryCorners[BoundaryStart[patch]] : nullptr;
  }

  /// The convex hull of a boundary's corners (above), in its winding, or nullptr with
  /// `count` 0 where the patch has no boundary. Every segment from the patch lies in
  /// the hull of this and the other end, so the exact cut's element hulls take it
  /// (a few corners for a comb of thousands) instead of every triangle.
  const Vec3* cornerHull(int patch, int& count) const
  {
    count = HullStart[patch + 1] - HullStart[patch];
    return count > 0 ? &HullCorners[HullStart[patch]] : nullptr;
  }

  /// Coplanar neighbouring patches merged into the convex polygons they tile: what the
  /// exact visibility cuts out instead of their patches one by one (PlanarFaces.h).
  const PlanarFaces& planarFaces() const { return Faces; }

  /// The closed, outward-wound surfaces among the patches (ClosedSolids.h): whose faces
  /// seen from behind the exact visibility may leave out.
  const ClosedSolids& closedSolids() const { return Solids; }

private:
  int Channels = 1;
  std::vector<Vec3> Points;
  std::vector<Triangle> Triangles;
  std::vector<std::array<Vec3, 3>> Corners; ///< per triangle: one cache line, no indirection
  std::vector<Patch> Patches;
  std::vector<SkippedCell> Skipped;
  std::vector<int> PatchOfCell;
  Box Bounds;
  double SelfHitOffset = 0;
  double MaxReflectance = 0;
  std::vector<Vec3> OutlineCorners;
  std::vector<int> OutlineStart{ 0 }; ///< per patch, plus an end
  std::vector<Vec3> BoundaryCorners;
  std::vector<int> BoundaryStart{ 0 }; ///< per patch, plus an end
  std::vector<Vec3> HullCorners;
  std::vector<int> HullStart{ 0 }; ///< per patch, plus an end
  PlanarFaces Faces;
  ClosedSolids Solids;
};

/// Splits a planar polygon (convex or concave, given in order) into triangles by ear
/// clipping in its own plane. Returns index triples into `polygon`.
std::vector<std::array<int, 3>> triangulatePolygon(const std::vector<Vec3>& polygon);

} // namespace sr
