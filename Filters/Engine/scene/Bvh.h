// Bvh: the bounding volume hierarchy over the scene's triangles (binned SAH, flattened
// into one array so that a walk touches memory in order). Its nodes are the paper's
// bounding-volume *items*; its triangles are the *objects*.
#pragma once

#include "base/Box.h"
#include "scene/WideBvh.h"

#include <vector>

namespace sr
{

class Scene;

struct BvhNode
{
  Box box;
  int first = 0; ///< leaf: first entry of Bvh::triangleOrder; inner: index of left child
  int count = 0; ///< leaf: number of triangles (> 0); inner: 0 (right child = first + 1)
  bool isLeaf() const { return count > 0; }
};

/// A triangle as the walks read it, stored in leaf order (Bvh::leafTriangles): the walks
/// and the shadow rays then read one leaf's triangles from consecutive memory. Looked up
/// by id in the scene, the patch id and the corners were a third of a candidate walk's
/// time in the room of 5000 boxes (cache misses, measured with perf).
struct LeafTriangle
{
  Box box;      ///< as triangleBoxes()[id]
  Vec3 corner[3]; ///< as Scene::vertex(id, c)
  int id = -1;  ///< triangle id
  int patch = -1;
};

class Bvh
{
public:
  /// Builds over every triangle of `scene`. Leaves hold at most `maxLeafSize` triangles.
  void build(const Scene& scene, int maxLeafSize = 2);
  /// Builds over arbitrary items given by their boxes; triangleOrder() and
  /// triangleBoxes() then refer to those items.
  void build(std::vector<Box> itemBoxes, int maxLeafSize);

  const std::vector<BvhNode>& nodes() const { return Nodes; }
  /// Triangle ids in leaf order: leaf n holds triangleOrder[first .. first+count).
  const std::vector<int>& triangleOrder() const { return TriangleOrder; }
  /// Box of each triangle, by triangle id (slightly padded, see Bvh.cxx).
  const std::vector<Box>& triangleBoxes() const { return TriangleBoxes; }
  /// leafTriangles()[k] is triangle triangleOrder()[k]; empty for a build over boxes.
  const std::vector<LeafTriangle>& leafTriangles() const { return LeafTriangles; }
  /// The same hierarchy four children a node, for the candidate walks (WideBvh.h).
  const WideBvh& wide() const { return Wide; }
  static constexpr int root = 0;

private:
  std::vector<BvhNode> Nodes;
  std::vector<int> TriangleOrder;
  std::vector<Box> TriangleBoxes;
  std::vector<LeafTriangle> LeafTriangles;
  WideBvh Wide;
};

} // namespace sr
