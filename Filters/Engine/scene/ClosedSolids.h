// ClosedSolids: the scene's closed surfaces, the boundaries of solids (a box, a
// tessellated sphere): connected sets of patches whose every edge two triangles share,
// once each way, with normals pointing out of the solid they enclose.
//
// Why: a segment between two points outside a solid that meets it first crosses a face
// from outside, one facing the segment's start. A face seen from behind only ever cuts
// segments that one of the solid's front faces has already cut, so the exact visibility
// may leave it out, where nothing of the pair lies inside the solid's box: every pair's cut
// keeps about half its polygons.
//
// Edges are matched by position, not by point id: meshes often repeat a corner on every
// face. A surface with a gap, a T-junction, an inconsistent winding or inward normals is
// not a solid here, and all its faces stay blockers.
#pragma once

#include "base/Box.h"

#include <vector>

namespace sr
{

class Scene;
struct PlanarFaces;

struct ClosedSolids
{
  std::vector<int> solidOfPatch; ///< per patch: its solid, or -1
  std::vector<int> solidOfFace;  ///< per planar face: the solid of all its patches, or -1
  std::vector<Box> boxes;        ///< per solid: the box of its patches
  int size() const { return static_cast<int>(boxes.size()); }
};

ClosedSolids findClosedSolids(const Scene& scene, const PlanarFaces& faces);

/// The scene's triangles in connected surfaces, joined across edges that two triangles
/// share once each way (matched by position). A component is closed when every one of
/// its edges is so shared; its signed volume is positive for outward normals.
struct SurfaceComponents
{
  std::vector<int> ofTriangle; ///< per triangle: its component
  std::vector<char> closed;    ///< per component
  std::vector<double> volume;  ///< per component: the signed volume it encloses
  std::vector<int> welded;     ///< per scene point: weldedPointIds, as the edges were matched
  int size() const { return static_cast<int>(closed.size()); }
};

SurfaceComponents surfaceComponents(const Scene& scene);

/// Per scene point: the smallest id of the points at the same position (meshes often
/// repeat a corner on every face; edges are matched by position).
std::vector<int> weldedPointIds(const Scene& scene);

} // namespace sr
