// ShaftPolyhedron: the shaft as explicit geometry, for looking at it. The shaft is a
// convex volume (Haines & Wallace 1991, "Forming the Testing Structure"): its extent box
// intersected with the inside half-space of every plane of the plane set. Clipping the
// extent box by those half-spaces gives a closed convex polyhedron whose faces each come
// from one extent-box face or one plane; for two boxes it is their convex hull.
#pragma once

#include "base/Vec3.h"
#include "shaft/Shaft.h"

#include <vector>

namespace sr
{

struct ShaftPolyhedronFace
{
  enum Source : int
  {
    ExtentFace = 0, ///< a face of the extent box; index 0..5 = -x, +x, -y, +y, -z, +z
    Plane = 1,      ///< a plane of the plane set; index into Shaft::planes
  };
  std::vector<int> loop; ///< vertex ids, counter-clockwise seen from outside
  Source source = ExtentFace;
  int index = 0;
  Vec3 normal;   ///< unit, outward
  double d = 0;  ///< plane offset: dot(normal, p) + d = 0 on the face, > 0 outside
};

struct ShaftPolyhedron
{
  std::vector<Vec3> vertices;
  std::vector<ShaftPolyhedronFace> faces;
  bool empty() const { return faces.empty(); }
};

/// The shaft as a closed convex polyhedron: the extent box clipped by every plane of the
/// plane set. The shaft's tolerance is not drawn (the tests accept points up to that far
/// outside it; widening by a few ulps would only turn edges into slivers). Planes that
/// cut nothing (they only touch the polyhedron) give no face. An empty extent box gives
/// an empty polyhedron; a flat one (two coplanar reference boxes) a slab as thick as the
/// tolerance (or a few ulps of the scene's scale) on each side.
ShaftPolyhedron shaftPolyhedron(const Shaft& shaft);

/// Volume of a closed polyhedron with outward faces (divergence theorem).
double polyhedronVolume(const ShaftPolyhedron& polyhedron);

} // namespace sr
