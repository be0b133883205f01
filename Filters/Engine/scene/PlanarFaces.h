// PlanarFaces: neighbouring coplanar patches merged into the one convex polygon they
// tile, for visibility only. A box side meshed 5 x 5 is then one quad: the exact cut
// subtracts one cone for it instead of 25, and the 25 cones' seams no longer split the
// emitter into strips (what cost the Cornell box two thirds of its solve).
//
// Why a face may stand in for any of its patches: a blocker hides the emitter from a
// point only where it meets a segment between the two patches of a pair, and those
// segments fill the pair's convex hull, inside the shaft. The parts of a face outside
// the shaft, which the candidate list left out, meet no such segment and hide nothing.
#pragma once

#include "base/Vec3.h"

#include <vector>

namespace sr
{

class Scene;

struct PlanarFaces
{
  std::vector<int> faceOfPatch;  ///< per patch: its face, or -1 where it stands alone
  std::vector<Vec3> corners;     ///< each face's outline: convex, in order
  std::vector<int> starts{ 0 };  ///< start of each face in `corners`, plus an end

  int size() const { return static_cast<int>(starts.size()) - 1; }
  const Vec3* outline(int face, int& count) const
  {
    count = starts[face + 1] - starts[face];
    return &corners[starts[face]];
  }
};

/// Groups the patches that have a convex outline, share a point with a neighbour, face
/// the same way in the same plane (within `offset`), and together tile a convex polygon
/// of at most `maxCorners` corners without gap or overlap (their areas add up to its
/// area). Groups that fail any test, and lone patches, are left out.
PlanarFaces mergePlanarFaces(const Scene& scene, double offset, int maxCorners);

/// Per face: the id (a solid's, say) that all its patches have in `ofPatch`, or -1 where
/// they differ.
std::vector<int> sharedByFace(const PlanarFaces& faces, const std::vector<int>& ofPatch);

} // namespace sr
