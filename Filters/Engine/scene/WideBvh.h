// WideBvh: the scene's binary hierarchy collapsed to four children a node, each node's
// child boxes stored axis by axis (structure of arrays), so that a shaft classifies all
// four in the lanes of one vector register (classifyBoxQuad). The candidate walks use it:
// half the nodes to pop, and four boxes for one pass over the plane set. The children
// are the binary hierarchy's own nodes (grandchildren of the collapsed one), so every
// candidate the walk keeps names a node or a leaf of the binary hierarchy (Bvh), whose
// rays and subtrees stay as they are.
#pragma once

#include "base/Box.h"

#include <vector>

namespace sr
{

struct BvhNode;

struct WideNode
{
  static constexpr int Width = 4;
  /// Child boxes: lo[axis][lane], hi[axis][lane]. An unused lane holds an empty box
  /// (lo = +inf, hi = -inf), which every test calls outside.
  double lo[3][Width], hi[3][Width];
  int node[Width];  ///< the child's id in the binary hierarchy (-1: unused lane)
  int first[Width]; ///< leaf: its first entry of Bvh::triangleOrder; inner: its WideNode
  int count[Width]; ///< leaf: its triangle count (> 0); inner child or unused: 0
  /// leaf: the patch all its triangles belong to, or -1 when they are of several (the
  /// walk's reference test then reads no triangle); inner child or unused: -1
  int patch[Width];
  Box box(int lane) const
  {
    return Box(Vec3(lo[0][lane], lo[1][lane], lo[2][lane]), Vec3(hi[0][lane], hi[1][lane], hi[2][lane]));
  }
};

/// The lanes of `node` whose boxes the ray (origin, 1 / direction as `invDir`) meets
/// within [tMin, tMax] (tMin <= tMax), one bit a lane: exactly what intersectBox
/// (base/RayBox.h) says of each used lane's box, four at once where the processor has
/// AVX. (With tMin > tMax, a ray parallel to all three slabs would differ: intersectBox
/// compares the two distances only on an axis it crosses.)
int laneBoxesHit(const WideNode& node, const Vec3& origin, const Vec3& invDir, double tMin, double tMax);

struct WideBvh
{
  /// nodes[0] holds the children of the binary root's children (or of the root itself
  /// where a child is a leaf); empty when the binary root is a leaf.
  std::vector<WideNode> nodes;
  /// `leafPatches[k]`: the patch of the k-th triangle in leaf order (empty: no patches).
  void build(const std::vector<BvhNode>& binary, const std::vector<int>& leafPatches = {});
};

} // namespace sr
