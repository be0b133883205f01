// ExactVisibility: the form factor from a receiver point to the part of an emitter patch
// it really sees. Each blocker of the shaft's candidate list is turned into the cone of
// directions it hides from the point (planes through the point and its edges), and that
// cone is cut out of the emitter, leaving convex visible fragments. Lambert's contour
// integral over the fragments is then exact: no emitter sampling, no bias, however near
// or grazing the blocker (formfactors.md, "Occluded, exact").
#pragma once

#include "Vec3.h"

#include <vector>

namespace sr
{

class Scene;

/// Scratch space for one thread: fragment storage that is reused from point to point.
struct ClipWorkspace
{
  std::vector<Vec3> corners;     ///< all fragments' corners, relative to the receiver point
  std::vector<int> fragments;    ///< start of each fragment in `corners`, plus an end
  std::vector<Vec3> nextCorners; ///< double buffers for one blocker's pass
  std::vector<int> nextFragments;
  std::vector<Vec3> scratchA, scratchB;
  std::vector<Vec3> blocker; ///< one blocker clipped to the slab
};

/// F(x -> visible part of patch `emitter`) for a receiver point `x` with unit normal `n`.
/// `blockers` are triangle ids that may hide part of the emitter (the expanded candidate
/// list); triangles of the emitter itself are ignored. Parts of a blocker nearer than
/// `offset` to the emitter's plane, or to the plane through x parallel to it, are left
/// out: what touches a surface does not hide it.
double visiblePointToPatch(const Scene& scene, int emitter, const Vec3& x, const Vec3& n,
  const std::vector<int>& blockers, double offset, ClipWorkspace& work);

/// The unoccluded F(x -> patch `emitter`): the sum of its triangles' exact factors.
double pointToPatch(const Scene& scene, int emitter, const Vec3& x, const Vec3& n);

} // namespace sr
