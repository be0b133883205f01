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
// from either (as FullyBlocked asks of two patches). Where no one polygon does, a convex
// solid the candidates belong to (a building) may: every segment between the corners
// meeting it proves the same of every segment between the boxes (ConvexSolids.h).
#pragma once

#include "base/Box.h"
#include "base/Vec3.h"
#include "scene/ConvexSolids.h"
#include "shaft/CandidateList.h"

#include <vector>

namespace sr
{

class Bvh;
class Scene;

/// The two clusters' members: a patch's position in the cluster tree's member order, and
/// each cluster's range of positions (a solid whose own face is a member cannot close it).
struct LinkMembers
{
  const std::vector<int>* position = nullptr;
  int receiverFirst = 0, receiverCount = 0, senderFirst = 0, senderCount = 0;
  /// Without positions every patch counts as a member: no solid can close the link.
  bool holds(int patch) const
  {
    if (!position)
    {
      return true;
    }
    const int at = (*position)[patch];
    return (at >= receiverFirst && at < receiverFirst + receiverCount) ||
      (at >= senderFirst && at < senderFirst + senderCount);
  }
};

/// Scratch space for one thread.
struct ClusterProofScratch
{
  std::vector<int> triangles, solids;
  /// Per merged face, patch and solid: the proof that last saw it, so that each blocker is
  /// tried once in time linear in the list. Sized to the scene on first use: keep one
  /// scratch a thread for a whole solve.
  std::vector<unsigned> faceSeen, patchSeen, solidSeen;
  unsigned proof = 0;
  std::vector<Vec3> receiverCorners, senderCorners;
};

/// True when one polygon of what `list` (built for `shaft`) stands for crosses every
/// segment from box `receiver` to box `sender`, or one convex solid among `solids` that
/// the list's triangles belong to, none of whose faces is among `members`, meets every
/// such segment. `senderPatch` is any patch of the sender (its own face cannot hide it).
/// False, the safe answer, otherwise. `bySolid`, where given, says which proof held.
bool clusterShaftClosed(const Scene& scene, const Bvh& bvh, const Shaft& shaft,
  const CandidateList& list, const ConvexSolids& solids, const LinkMembers& members,
  const Box& receiver, const Box& sender, int senderPatch, ClusterProofScratch& scratch,
  bool* bySolid = nullptr);

/// The proof itself, over the blockers `triangles` stand for (clusterShaftClosed's, or
/// any others that may hold the one polygon or solid: those the segment between the
/// boxes' centres meets, since whatever crosses every segment crosses that one).
/// `triangles` may be `scratch.triangles`.
bool boxesSeparated(const Scene& scene, const std::vector<int>& triangles,
  const ConvexSolids& solids, const LinkMembers& members, const Box& receiver, const Box& sender,
  int senderPatch, ClusterProofScratch& scratch, bool* bySolid = nullptr);

} // namespace sr
