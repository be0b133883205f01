// ClusterTree: a binary hierarchy over the scene's patches, the clusters of a
// hierarchical solve (Smits, Arvo and Greenberg 1994). Each leaf is one input patch; each
// node holds a contiguous range of a permutation of the patch ids, its box, its area and
// a cone that holds every member's normal (isotropic where no cone under 90 degrees
// does): what bounds the light a cluster can send or receive without looking inside it.
#pragma once

#include "base/Box.h"
#include "base/Vec3.h"

#include <vector>

namespace sr
{

class Scene;

struct ClusterNode
{
  Box box;             ///< holds every member's box
  double area = 0;     ///< sum of the members' areas
  Vec3 axis;           ///< the normal cone's axis (unit; zero when isotropic)
  /// Half-angle of the normal cone in radians: every member normal lies within it of the
  /// axis. Above pi / 2 the cone says nothing and the node counts as isotropic (pi).
  double halfAngle = 0;
  int first = 0;       ///< members: ClusterTree::members()[first .. first + count)
  int count = 0;
  int left = -1;       ///< children, -1 for a leaf
  int right = -1;
  int parent = -1;
  int depth = 0;       ///< the root is 0
  bool leaf() const { return left < 0; }
  bool isotropic() const { return halfAngle > 1.5707963267948966; }
  /// The length of the box's diagonal: which side of a link is split.
  double size() const { return length(box.diagonal()); }
};

class ClusterTree
{
public:
  /// Builds over every patch of `scene` down to single patches: members whose normals
  /// spread more than 30 degrees split into two groups of orientation where those differ
  /// by more than that, the others at the median of their centroids along the longest
  /// axis of their centroids' box. Deterministic.
  void build(const Scene& scene);

  const std::vector<ClusterNode>& nodes() const { return Nodes; }
  /// Patch ids in leaf order.
  const std::vector<int>& members() const { return Members; }
  /// The leaf node of each patch.
  const std::vector<int>& leafOf() const { return LeafOf; }
  static constexpr int root = 0;

  /// Each patch's cluster at depth `level` (its leaf where that is shallower), numbered
  /// 0, 1, ... in leaf order: what a user colours by to see the hierarchy.
  std::vector<int> clustersAtLevel(int level) const;

private:
  int buildNode(const Scene& scene, int first, int count, int parent, int depth);
  /// Reorders Members[first, first + count) into the two children's ranges; returns the
  /// first one's size.
  int orientationSplit(const Scene& scene, int first, int count, const ClusterNode& node);
  int medianSplit(const Scene& scene, int first, int count);
  std::vector<ClusterNode> Nodes;
  std::vector<int> Members;
  std::vector<int> LeafOf;
};

} // namespace sr
