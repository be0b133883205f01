#include "solve/ClusterShaftProof.h"

#include "scene/PlanarFaces.h"
#include "scene/Scene.h"
#include "shaft/FullyBlocked.h"

#include <algorithm>
#include <limits>

namespace sr
{
namespace
{

void boxCorners(const Box& box, std::vector<Vec3>& out)
{
  out.clear();
  for (int k = 0; k < 8; ++k)
  {
    out.push_back(box.corner(k));
  }
}

// The blocker's plane stands for the boxes' planes too, through a corner of each, each
// facing the other box: what the proof reads of them is how far every crossing stays from
// the boxes.
bool closesBetween(const Vec3* polygon, int count, const Vec3& across,
  const ClusterProofScratch& scratch, double margin)
{
  Vec3 normal = areaVector(polygon, count);
  const double len = length(normal);
  if (!(len > 0))
  {
    return false;
  }
  normal = normal / len;
  if (dot(normal, across) < 0)
  {
    normal = -normal;
  }
  return blocksEverySegment(polygon, count, scratch.receiverCorners, normal,
    scratch.senderCorners, -normal, margin);
}

} // namespace

bool clusterShaftClosed(const Scene& scene, const Bvh& bvh, const Shaft& shaft,
  const CandidateList& list, const ConvexSolids& solids, const LinkMembers& members,
  const Box& receiver, const Box& sender, int senderPatch, ClusterProofScratch& scratch,
  bool* bySolid)
{
  scratch.triangles.clear();
  appendListTriangles(shaft, bvh, list, scratch.triangles);
  return boxesSeparated(scene, scratch.triangles, solids, members, receiver, sender, senderPatch,
    scratch, bySolid);
}

bool boxesSeparated(const Scene& scene, const std::vector<int>& triangles,
  const ConvexSolids& solids, const LinkMembers& members, const Box& receiver, const Box& sender,
  int senderPatch, ClusterProofScratch& scratch, bool* bySolid)
{
  if (bySolid)
  {
    *bySolid = false;
  }
  if (triangles.empty())
  {
    return false;
  }
  boxCorners(receiver, scratch.receiverCorners);
  boxCorners(sender, scratch.senderCorners);
  const Vec3 across = sender.center() - receiver.center();
  const PlanarFaces& faces = scene.planarFaces();
  const int senderFace = faces.faceOfPatch[senderPatch];
  // Each blocker once: a triangle stands for its patch's merged face where it has one,
  // else for its patch's outline (a blocker whole, whatever part the list holds), else
  // for itself.
  const std::size_t faceCount = std::size_t(std::max(0, faces.size()));
  const std::size_t solidCount = std::size_t(std::max(0, solids.size()));
  if (scratch.proof == std::numeric_limits<unsigned>::max() ||
    scratch.patchSeen.size() != scene.patches().size() || scratch.faceSeen.size() != faceCount ||
    scratch.solidSeen.size() != solidCount)
  {
    // First use, another scene, or the stamps used up. A stamp left from another scene of
    // the same sizes is older than this proof's, so it marks nothing seen.
    scratch.faceSeen.assign(faceCount, 0);
    scratch.patchSeen.assign(scene.patches().size(), 0);
    scratch.solidSeen.assign(solidCount, 0);
    scratch.proof = 0;
  }
  const unsigned stamp = ++scratch.proof;
  scratch.solids.clear();
  for (const int t : triangles)
  {
    const int patch = scene.triangles()[t].patch;
    const int solid = solids.solidOfPatch.empty() ? -1 : solids.solidOfPatch[patch];
    if (solid >= 0 && scratch.solidSeen[solid] != stamp)
    {
      scratch.solidSeen[solid] = stamp;
      scratch.solids.push_back(solid);
    }
    const int face = faces.faceOfPatch[patch];
    if (patch == senderPatch || (face >= 0 && face == senderFace))
    {
      continue;
    }
    unsigned& seen = face >= 0 ? scratch.faceSeen[face] : scratch.patchSeen[patch];
    if (seen == stamp)
    {
      continue;
    }
    seen = stamp;
    int count = 0;
    const Vec3* outline = face >= 0 ? faces.outline(face, count) : scene.outline(patch, count);
    Vec3 corners[3];
    if (!outline)
    {
      corners[0] = scene.vertex(t, 0);
      corners[1] = scene.vertex(t, 1);
      corners[2] = scene.vertex(t, 2);
      outline = corners;
      count = 3;
    }
    if (closesBetween(outline, count, across, scratch, scene.selfHitOffset()))
    {
      return true;
    }
  }
  // No one polygon: a solid's faces together (a building between a street and a wall).
  for (const int solid : scratch.solids)
  {
    const ConvexSolid& c = solids.solids[solid];
    // A face of the solid among the members lies in both boxes: apart from them, none is.
    const bool apart = !c.box.overlaps(receiver) && !c.box.overlaps(sender);
    if ((apart || std::none_of(c.patches.begin(), c.patches.end(), [&](int p) { return members.holds(p); })) &&
      meetsEverySegmentBetween(c, receiver, sender, scene.selfHitOffset()))
    {
      if (bySolid)
      {
        *bySolid = true;
      }
      return true;
    }
  }
  return false;
}

} // namespace sr
