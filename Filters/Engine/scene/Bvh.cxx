// Binned surface-area-heuristic build (Wald 2007) into a flat node array whose two
// children always sit side by side, so a walk needs one index per node.
#include "scene/Bvh.h"

#include "scene/Scene.h"

#include <algorithm>
#include <array>

namespace sr
{
namespace
{

constexpr int BinCount = 12;
constexpr int MaxDepth = 60; // the walks use fixed stacks of 128 entries

struct Builder
{
  const std::vector<Box>& boxes;
  std::vector<Vec3> centroids;
  std::vector<int>& order;
  std::vector<BvhNode>& nodes;
  int maxLeaf;

  Box boundsOf(int first, int count) const
  {
    Box b;
    for (int k = first; k < first + count; ++k)
    {
      b.expand(boxes[order[k]]);
    }
    return b;
  }

  // Returns the split position (number of triangles going left), or 0 for "make a leaf".
  int splitBySah(int first, int count, const Box& nodeBox)
  {
    Box centroidBox;
    for (int k = first; k < first + count; ++k)
    {
      centroidBox.expand(centroids[order[k]]);
    }
    const int axis = centroidBox.longestAxis();
    const double lo = centroidBox.lo[axis], extent = centroidBox.hi[axis] - lo;
    if (!(extent > 0))
    {
      return count > maxLeaf ? count / 2 : 0; // all centroids coincide: split by count
    }
    std::array<Box, BinCount> binBox;
    std::array<int, BinCount> binCount{};
    auto binOf = [&](int tri) {
      const int b = static_cast<int>(BinCount * (centroids[tri][axis] - lo) / extent);
      return std::min(b, BinCount - 1);
    };
    for (int k = first; k < first + count; ++k)
    {
      const int b = binOf(order[k]);
      binBox[b].expand(boxes[order[k]]);
      ++binCount[b];
    }
    // Sweep from the right to get suffix areas, then from the left for the best cost.
    std::array<double, BinCount> rightArea{};
    std::array<int, BinCount> rightCount{};
    Box acc;
    int n = 0;
    for (int b = BinCount - 1; b > 0; --b)
    {
      acc.expand(binBox[b]);
      n += binCount[b];
      rightArea[b] = acc.surfaceArea();
      rightCount[b] = n;
    }
    double bestCost = std::numeric_limits<double>::infinity();
    int bestBin = -1;
    acc = Box();
    n = 0;
    for (int b = 0; b < BinCount - 1; ++b)
    {
      acc.expand(binBox[b]);
      n += binCount[b];
      if (n == 0 || rightCount[b + 1] == 0)
      {
        continue;
      }
      const double cost = acc.surfaceArea() * n + rightArea[b + 1] * rightCount[b + 1];
      if (cost < bestCost)
      {
        bestCost = cost;
        bestBin = b;
      }
    }
    const double leafCost = nodeBox.surfaceArea() * count;
    if (bestBin < 0 || (count <= maxLeaf && bestCost >= leafCost))
    {
      return count > maxLeaf ? count / 2 : 0;
    }
    auto mid = std::partition(order.begin() + first, order.begin() + first + count,
      [&](int tri) { return binOf(tri) <= bestBin; });
    return static_cast<int>(mid - (order.begin() + first));
  }

  void subdivide(int nodeIndex, int first, int count, int depth)
  {
    const Box box = boundsOf(first, count);
    nodes[nodeIndex].box = box;
    int left = count > 1 && depth < MaxDepth ? splitBySah(first, count, box) : 0;
    if (left <= 0 || left >= count)
    {
      nodes[nodeIndex].first = first;
      nodes[nodeIndex].count = count;
      return;
    }
    const int child = static_cast<int>(nodes.size());
    nodes.emplace_back();
    nodes.emplace_back();
    nodes[nodeIndex].first = child;
    nodes[nodeIndex].count = 0;
    subdivide(child, first, left, depth + 1);
    subdivide(child + 1, first + left, count - left, depth + 1);
  }
};

} // namespace

void Bvh::build(const Scene& scene, int maxLeafSize)
{
  const int n = static_cast<int>(scene.triangles().size());
  // Padding far below the self-hit offset but far above rounding keeps every box test
  // conservative for the hits the exact triangle test would report.
  const double pad = scene.selfHitOffset() * 1e-3;
  std::vector<Box> boxes(n);
  for (int t = 0; t < n; ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      boxes[t].expand(scene.vertex(t, c));
    }
    boxes[t] = boxes[t].padded(pad);
  }
  build(std::move(boxes), maxLeafSize);
  LeafTriangles.resize(n);
  for (int k = 0; k < n; ++k)
  {
    LeafTriangle& leaf = LeafTriangles[k];
    leaf.id = TriangleOrder[k];
    leaf.box = TriangleBoxes[leaf.id];
    leaf.patch = scene.triangles()[leaf.id].patch;
    for (int c = 0; c < 3; ++c)
    {
      leaf.corner[c] = scene.vertex(leaf.id, c);
    }
  }
  // For the candidate walks, which run over scenes only.
  std::vector<int> patches(n);
  for (int k = 0; k < n; ++k)
  {
    patches[k] = LeafTriangles[k].patch;
  }
  Wide.build(Nodes, patches);
}

void Bvh::build(std::vector<Box> itemBoxes, int maxLeafSize)
{
  const int n = static_cast<int>(itemBoxes.size());
  Nodes.clear();
  LeafTriangles.clear();
  Wide.nodes.clear();
  TriangleBoxes = std::move(itemBoxes);
  TriangleOrder.resize(n);
  Builder builder{ TriangleBoxes, std::vector<Vec3>(n), TriangleOrder, Nodes, std::max(1, maxLeafSize) };
  for (int t = 0; t < n; ++t)
  {
    builder.centroids[t] = TriangleBoxes[t].center();
    TriangleOrder[t] = t;
  }
  if (n == 0)
  {
    return;
  }
  Nodes.reserve(2 * n);
  Nodes.emplace_back();
  builder.subdivide(root, 0, n, 0);
}

} // namespace sr
