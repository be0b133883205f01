#include "scene/ClusterTree.h"

#include "scene/Scene.h"

#include <algorithm>
#include <cmath>

namespace sr
{
namespace
{

constexpr double Pi = 3.14159265358979323846;

// The angle between two unit vectors, robust near 0 and pi.
double angleBetween(const Vec3& a, const Vec3& b)
{
  return std::atan2(length(cross(a, b)), dot(a, b));
}

// Members facing apart are split by orientation first: two groups of normals (2-means,
// seeded by the normal farthest from the axis and the one farthest from that), where the
// node's cone is wider than MinSplitAngle and the groups' mean normals lie more than that
// apart. A cluster of one orientation bounds its light far more tightly (a building's
// wall and its roof see a street quite differently): on the 1832-patch canopy 12% less
// time, 6% on the 7662-patch one, 2% on the sphere room, the same on the box room.
constexpr double MinSplitAngle = Pi / 6;

} // namespace

int ClusterTree::orientationSplit(const Scene& scene, int first, int count, const ClusterNode& node)
{
  const std::vector<Patch>& patches = scene.patches();
  if (!(node.halfAngle > MinSplitAngle))
  {
    return medianSplit(scene, first, count);
  }
  const Vec3 from = length(node.axis) > 0 ? node.axis : patches[Members[first]].normal;
  auto farthest = [&](const Vec3& v) {
    int best = Members[first];
    double lowest = 2;
    for (int k = first; k < first + count; ++k)
    {
      const double d = dot(patches[Members[k]].normal, v);
      if (d < lowest)
      {
        lowest = d;
        best = Members[k];
      }
    }
    return patches[best].normal;
  };
  Vec3 a = farthest(from), b = farthest(a);
  auto nearerA = [&](int m) { return dot(patches[m].normal, a) >= dot(patches[m].normal, b); };
  for (int round = 0; round < 4; ++round)
  {
    Vec3 sumA{ 0, 0, 0 }, sumB{ 0, 0, 0 };
    for (int k = first; k < first + count; ++k)
    {
      const Patch& p = patches[Members[k]];
      if (nearerA(Members[k]))
      {
        sumA = sumA + p.normal * p.area;
      }
      else
      {
        sumB = sumB + p.normal * p.area;
      }
    }
    a = length(sumA) > 0 ? sumA * (1.0 / length(sumA)) : a;
    b = length(sumB) > 0 ? sumB * (1.0 / length(sumB)) : b;
  }
  const int inA = static_cast<int>(
    std::count_if(Members.begin() + first, Members.begin() + first + count, nearerA));
  if (inA == 0 || inA == count || !(angleBetween(a, b) > MinSplitAngle))
  {
    return medianSplit(scene, first, count);
  }
  std::stable_partition(Members.begin() + first, Members.begin() + first + count, nearerA);
  return inA;
}

int ClusterTree::medianSplit(const Scene& scene, int first, int count)
{
  const std::vector<Patch>& patches = scene.patches();
  Box centroids;
  for (int k = first; k < first + count; ++k)
  {
    centroids.expand(patches[Members[k]].centroid);
  }
  const int axis = centroids.longestAxis();
  const int half = count / 2;
  // Ties broken by patch id: the same tree on every run and platform.
  std::nth_element(Members.begin() + first, Members.begin() + first + half,
    Members.begin() + first + count, [&](int a, int b) {
      const double ca = patches[a].centroid[axis], cb = patches[b].centroid[axis];
      return ca < cb || (ca == cb && a < b);
    });
  return half;
}

void ClusterTree::build(const Scene& scene)
{
  const int n = static_cast<int>(scene.patches().size());
  Nodes.clear();
  Members.resize(n);
  LeafOf.assign(n, -1);
  for (int i = 0; i < n; ++i)
  {
    Members[i] = i;
  }
  Nodes.reserve(n > 0 ? 2 * n - 1 : 0);
  if (n > 0)
  {
    buildNode(scene, 0, n, -1, 0);
  }
}

int ClusterTree::buildNode(const Scene& scene, int first, int count, int parent, int depth)
{
  const std::vector<Patch>& patches = scene.patches();
  const int id = static_cast<int>(Nodes.size());
  Nodes.emplace_back();
  {
    ClusterNode& node = Nodes[id];
    node.first = first;
    node.count = count;
    node.parent = parent;
    node.depth = depth;
    Vec3 normalSum{ 0, 0, 0 };
    for (int k = first; k < first + count; ++k)
    {
      const Patch& p = patches[Members[k]];
      node.box.expand(p.box);
      node.area += p.area;
      normalSum = normalSum + p.normal * p.area;
    }
    // The cone: the area-weighted mean normal as axis, the widest member as half-angle
    // (not the smallest cone, but it holds every member, which is all the bounds need).
    const double sumLength = length(normalSum);
    if (count == 1)
    {
      node.axis = patches[Members[first]].normal;
      node.halfAngle = 0;
    }
    else if (sumLength > 1e-9 * node.area)
    {
      node.axis = normalSum * (1.0 / sumLength);
      double widest = 0;
      for (int k = first; k < first + count; ++k)
      {
        widest = std::max(widest, angleBetween(node.axis, patches[Members[k]].normal));
      }
      // Rounding of the normals and of atan2: a hair wider, so no member falls outside.
      node.halfAngle = widest + 1e-9;
      if (node.halfAngle > 0.5 * Pi)
      {
        node.halfAngle = Pi;
      }
    }
    else
    {
      node.axis = Vec3{ 0, 0, 0 };
      node.halfAngle = Pi;
    }
  }
  if (count == 1)
  {
    LeafOf[Members[first]] = id;
    return id;
  }
  const int half = orientationSplit(scene, first, count, Nodes[id]);
  const int left = buildNode(scene, first, half, id, depth + 1);
  const int right = buildNode(scene, first + half, count - half, id, depth + 1);
  Nodes[id].left = left;
  Nodes[id].right = right;
  return id;
}

std::vector<int> ClusterTree::clustersAtLevel(int level) const
{
  std::vector<int> number(Nodes.size(), -1), out(LeafOf.size(), 0);
  int next = 0;
  for (const int patch : Members) // leaf order: numbers grow along the tree
  {
    int n = LeafOf[patch];
    while (Nodes[n].depth > level)
    {
      n = Nodes[n].parent;
    }
    if (number[n] < 0)
    {
      number[n] = next++;
    }
    out[patch] = number[n];
  }
  return out;
}

} // namespace sr
