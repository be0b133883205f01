// Shadow rays three ways. All three use the same watertight triangle test on the same
// segment, and every pruning step (box, shaft) is conservative, so they agree exactly.
#include "visibility/ShadowRay.h"

#include "base/RayBox.h"
#include "base/RayTriangle.h"
#include "scene/Bvh.h"
#include "scene/Scene.h"
#include "shaft/CandidateHierarchy.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace sr
{
namespace
{

struct PreparedRay
{
  WatertightRay ray;
  Vec3 invDir;
  const ShadowSegment& segment;

  explicit PreparedRay(const ShadowSegment& s)
    : ray(s.origin, s.dir)
    , segment(s)
  {
    for (int a = 0; a < 3; ++a)
    {
      invDir[a] = s.dir[a] != 0 ? 1.0 / s.dir[a] : std::numeric_limits<double>::infinity();
    }
  }
};

bool hitsTriangle(const Scene& scene, const PreparedRay& r, int triangle)
{
  const int patch = scene.triangles()[triangle].patch;
  if (patch == r.segment.excludeA || patch == r.segment.excludeB)
  {
    return false;
  }
  double t;
  return intersectWatertight(r.ray, scene.vertex(triangle, 0), scene.vertex(triangle, 1),
    scene.vertex(triangle, 2), r.segment.tMin, r.segment.tMax, t);
}

// The same test on the hierarchy's own copy of the triangle (consecutive in leaf order).
bool hitsTriangle(const PreparedRay& r, const LeafTriangle& triangle)
{
  if (triangle.patch == r.segment.excludeA || triangle.patch == r.segment.excludeB)
  {
    return false;
  }
  double t;
  return intersectWatertight(r.ray, triangle.corner[0], triangle.corner[1], triangle.corner[2],
    r.segment.tMin, r.segment.tMax, t);
}

// The triangles of leaf `leaf`, in leaf order.
bool hitsLeaf(const Bvh& bvh, const PreparedRay& r, const BvhNode& leaf)
{
  for (int k = leaf.first; k < leaf.first + leaf.count; ++k)
  {
    if (hitsTriangle(r, bvh.leafTriangles()[k]))
    {
      return true;
    }
  }
  return false;
}

// Ordinary any-hit traversal of the subtree under `start`, whose box the caller has
// found the ray to meet (a closed candidate's box is its node's).
bool hitsSubtree(const Bvh& bvh, const PreparedRay& r, int start)
{
  const std::vector<BvhNode>& nodes = bvh.nodes();
  const ShadowSegment& s = r.segment;
  int stack[128];
  int top = 0;
  stack[top++] = start;
  while (top > 0)
  {
    const BvhNode& node = nodes[stack[--top]]; // its box is met (tested before the push)
    if (node.isLeaf())
    {
      if (hitsLeaf(bvh, r, node))
      {
        return true;
      }
    }
    else
    {
      pushChildrenHit(nodes.data(), node, s.origin, r.invDir, s.tMin, s.tMax, stack, top);
    }
  }
  return false;
}

// A candidate whose box the ray meets: its triangle, its closed leaf's triangles read
// straight from the leaf (the most common blocker of a ray list, so no stack), or its
// closed node's subtree.
bool hitsMetCandidate(const Scene& scene, const Bvh& bvh, const PreparedRay& r, const Candidate& c)
{
  switch (c.kind)
  {
    case Candidate::Object:
      return hitsTriangle(scene, r, c.index);
    case Candidate::Leaf:
      return hitsLeaf(bvh, r, bvh.nodes()[c.index]);
    default:
      return hitsSubtree(bvh, r, c.index);
  }
}

} // namespace

ShadowSegment makeShadowSegment(
  const Vec3& from, const Vec3& to, double selfHitOffset, int excludeA, int excludeB)
{
  ShadowSegment s;
  s.origin = from;
  s.dir = to - from;
  s.excludeA = excludeA;
  s.excludeB = excludeB;
  const double len = length(s.dir);
  const double trim = len > 0 ? selfHitOffset / len : 1.0;
  s.tMin = trim;
  s.tMax = 1.0 - trim; // an empty interval when the points nearly touch: nothing blocks
  return s;
}

ShadowSegment makeShadowSegment(const Vec3& from, const Vec3& fromNormal, const Vec3& to,
  const Vec3& toNormal, double selfHitOffset, int excludeA, int excludeB)
{
  ShadowSegment s = makeShadowSegment(from, to, selfHitOffset, excludeA, excludeB);
  // Distance from the start plane grows as t * dot(n, dir): trim where it is below the
  // offset (a grazing ray is trimmed longer). Likewise at the end.
  const double rise = dot(fromNormal, s.dir), fall = -dot(toNormal, s.dir);
  if (!(rise > 0 && fall > 0))
  {
    s.tMin = s.tMax = 0; // not facing: nothing to test
    return s;
  }
  s.tMin = std::fmax(s.tMin, selfHitOffset / rise);
  s.tMax = std::fmin(s.tMax, 1.0 - selfHitOffset / fall);
  return s;
}

bool occludedByAllObjects(const Scene& scene, const ShadowSegment& s)
{
  if (!(s.tMin < s.tMax))
  {
    return false;
  }
  const PreparedRay r(s);
  const int n = static_cast<int>(scene.triangles().size());
  for (int tri = 0; tri < n; ++tri)
  {
    if (hitsTriangle(scene, r, tri))
    {
      return true;
    }
  }
  return false;
}

bool occludedByHierarchy(const Scene& scene, const Bvh& bvh, const ShadowSegment& s)
{
  if (!(s.tMin < s.tMax) || bvh.nodes().empty())
  {
    return false;
  }
  const PreparedRay r(s);
  return intersectBox(s.origin, r.invDir, bvh.nodes()[Bvh::root].box, s.tMin, s.tMax) &&
    hitsSubtree(bvh, r, Bvh::root);
}

bool occludedByCandidates(
  const Scene& scene, const Bvh& bvh, CandidateList& list, const ShadowSegment& s)
{
  if (!(s.tMin < s.tMax))
  {
    return false;
  }
  const PreparedRay r(s);
  const std::size_t n = list.size();
  for (std::size_t k = 0; k < n; ++k)
  {
    const Candidate& c = list[k];
    // The item's box is tested first: most candidates are near the ray, not on it, and
    // the slab test is cheaper than the triangle test (and conservative, so exact).
    if (!intersectBox(s.origin, r.invDir, c.box, s.tMin, s.tMax))
    {
      continue;
    }
    if (hitsMetCandidate(scene, bvh, r, c))
    {
      std::rotate(list.begin(), list.begin() + k, list.begin() + k + 1); // shadow cache
      return true;
    }
  }
  return false;
}

namespace
{

bool hitsCandidate(
  const Scene& scene, const Bvh& bvh, const PreparedRay& r, const Candidate& c)
{
  if (!intersectBox(r.segment.origin, r.invDir, c.box, r.segment.tMin, r.segment.tMax))
  {
    return false;
  }
  return hitsMetCandidate(scene, bvh, r, c);
}

} // namespace

bool occludedByCandidateHierarchy(const Scene& scene, const Bvh& bvh, const CandidateList& list,
  CandidateHierarchy& hierarchy, const ShadowSegment& s)
{
  if (!(s.tMin < s.tMax) || list.empty())
  {
    return false;
  }
  const PreparedRay r(s);
  // Shadow cache: neighbouring rays of a shaft are mostly blocked by the same few items.
  int* cache = hierarchy.cached;
  constexpr int C = CandidateHierarchy::CacheSize;
  for (int c = 0; c < C && cache[c] >= 0; ++c)
  {
    if (hitsCandidate(scene, bvh, r, list[cache[c]]))
    {
      std::rotate(cache, cache + c, cache + c + 1); // most recent first
      return true;
    }
  }
  const std::vector<BvhNode>& nodes = hierarchy.nodes;
  if (!intersectBox(s.origin, r.invDir, nodes[hierarchy.root].box, s.tMin, s.tMax))
  {
    return false;
  }
  int stack[128];
  int top = 0;
  stack[top++] = hierarchy.root;
  while (top > 0)
  {
    const BvhNode& node = nodes[stack[--top]]; // its box is met (tested before the push)
    if (!node.isLeaf())
    {
      pushChildrenHit(nodes.data(), node, s.origin, r.invDir, s.tMin, s.tMax, stack, top);
      continue;
    }
    for (int k = node.first; k < node.first + node.count; ++k)
    {
      const int item = hierarchy.order[k];
      if (std::find(cache, cache + C, item) == cache + C && hitsCandidate(scene, bvh, r, list[item]))
      {
        std::copy_backward(cache, cache + C - 1, cache + C); // evict the oldest
        cache[0] = item;
        return true;
      }
    }
  }
  return false;
}

} // namespace sr
