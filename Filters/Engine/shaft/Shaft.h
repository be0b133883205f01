// Shaft: the volume between two reference boxes (Haines & Wallace 1991, "Forming the
// Testing Structure"): the extent box of both, whittled down by the plane set that joins
// the boxes' edges across every culled edge of the extent box.
#pragma once

#include "base/Box.h"
#include "scene/Scene.h"
#include "scene/WideBvh.h"

#include <array>

namespace sr
{

/// One plane of the plane set: points p with dot(normal, p) + d > slack are outside.
/// Planes joining the boxes have a zero normal component on one axis (each is a line in
/// the other two) and slack = the shaft's tolerance. A reference plane (a patch's own
/// plane) has slack = minus half the tolerance: what lies behind the patch, on it, or
/// less than half the tolerance in front of it is outside (shadow segments are trimmed
/// to stay a full tolerance in front, see makeShadowSegment).
struct ShaftPlane
{
  Vec3 normal; ///< unit length
  double d = 0;
  double slack = 0;
  int nearCorner = 0; ///< Box::corner index most inside this plane (tested for "outside")
  int farCorner = 0;  ///< Box::corner index most outside this plane (tested for "inside")
};

struct Shaft
{
  Box referenceA, referenceB; ///< the two reference boxes (emitter, receiver)
  Box extent;                 ///< the extent box holding both
  Box grownExtent;            ///< the extent box widened by the tolerance (the first test)
  std::array<ShaftPlane, 10> planes{}; ///< up to 8 joining planes, then reference planes
  int planeCount = 0;                  ///< all planes in use
  int joiningPlaneCount = 0;           ///< the first ones: those formShaft made
  /// Slack added to every test so that rounding never calls outside what touches the
  /// shaft: candidate lists stay conservative, so every visibility mode agrees.
  double tolerance = 0;
};

enum class Overlap
{
  Outside,     ///< cannot meet any segment between the reference boxes
  Overlapping, ///< may meet some
  Inside,      ///< lies wholly inside the shaft
};

/// Part 1 of the paper: forms the shaft between boxes `a` and `b`: any two reference
/// items, such as two clusters of patches (their candidate list then leaves out every
/// member: buildCandidateList with ReferencePatches). `tolerance` (a length) widens it by
/// that much on every side.
Shaft formShaft(const Box& a, const Box& b, double tolerance = 0);

/// Adds a reference item's own plane (the paper's "extra planes"): a one-sided planar
/// patch sees nothing on or behind its plane, so nothing there can block its rays. The
/// plane passes through `onPlane` with the patch's unit front normal `front`.
void addReferencePlane(Shaft& shaft, const Vec3& front, const Vec3& onPlane);

/// The shaft the radiosity solve uses between two patches: formShaft on their reference
/// boxes, widened by the scene's self-hit offset, plus both patches' own planes.
Shaft formPatchShaft(const Patch& emitter, const Patch& receiver, double tolerance);

/// Classifies an axis-aligned box against the shaft (exact box tests of the paper:
/// extent box first, then the nearest corner per plane, the farthest for "inside").
Overlap classifyBox(const Shaft& shaft, const Box& box);

/// classifyBox on two boxes at once (a node's two children), two lanes of one vector
/// register: the same products and sums in the same order, so the same answers, bit for
/// bit. The walks spend most of their time here.
void classifyBoxPair(const Shaft& shaft, const Box& a, const Box& b, Overlap out[2]);

/// classifyBox on the four child boxes of a wide node at once, in the four lanes of one
/// AVX register where the processor has AVX (else lane by lane): the same products and
/// sums in the same order as classifyBox, so the same classes. An unused lane (an empty
/// box) is Outside.
void classifyBoxQuad(const Shaft& shaft, const WideNode& node, Overlap out[WideNode::Width]);

/// True when point p lies in the shaft (within its tolerance).
bool shaftContains(const Shaft& shaft, const Vec3& p);

} // namespace sr
