// ClusterShaftProof: a cluster link whose every shadow ray stopped, proven dark. One
// polygon among the shaft's candidates (a merged planar face, a patch's outline or a
// triangle) that crosses every segment between the two clusters' boxes closes the shaft:
// no member of one then sees any point of any member of the other, and the link carries
// exactly no light, with no error. Without the proof the rays' rule of three stands for
// the light they might have missed, an error that splitting the link does not shrink
// (each child keeps the same share of its own bound).
//
// The proof is FullyBlocked's (blocksEverySegment) with each box's eight corners
// standing for its members, whose points all lie in the corners' convex hull; the
// blocker's plane must pass strictly between the boxes, at least the self-hit offset
// from either (as FullyBlocked asks of two patches).
#pragma once

#include "base/Box.h"
#include "base/Vec3.h"
#include "shaft/CandidateList.h"

#include <vector>

namespace sr
{

class Bvh;
class Scene;

/// Scratch space for one thread.
struct ClusterProofScratch
{
  std::vector<int> triangles, seen;
  std::vector<Vec3> receiverCorners, senderCorners;
};

/// True when one polygon of what `list` (built for `shaft`) stands for crosses every
/// segment from box `receiver` to box `sender`. `senderPatch` is any patch of the
/// sender (its own face cannot hide it). False, the safe answer, otherwise.
bool clusterShaftClosed(const Scene& scene, const Bvh& bvh, const Shaft& shaft,
  const CandidateList& list, const Box& receiver, const Box& sender, int senderPatch,
  ClusterProofScratch& scratch);

} // namespace sr
