// Building the candidate list (Haines & Wallace 1991, "Creating the Candidate List"):
// the "overlap open" strategy with closed nodes kept when fully inside.
#include "CandidateList.h"

#include "Bvh.h"
#include "Scene.h"

namespace sr
{
namespace
{

bool isReference(const Scene& scene, int triangle, int excludeA, int excludeB)
{
  const int patch = scene.triangles()[triangle].patch;
  return patch == excludeA || patch == excludeB;
}

// A triangle is outside when its box is, or when all three corners lie beyond one plane
// of the set (tighter than its box, and as cheap).
Overlap classifyTriangle(const Shaft& shaft, const Scene& scene, const Box& box, int triangle)
{
  const Overlap byBox = classifyBox(shaft, box);
  if (byBox != Overlap::Overlapping)
  {
    return byBox;
  }
  for (int k = 0; k < shaft.planeCount; ++k)
  {
    const ShaftPlane& plane = shaft.planes[k];
    bool allOutside = true;
    for (int c = 0; c < 3 && allOutside; ++c)
    {
      allOutside = dot(plane.normal, scene.vertex(triangle, c)) + plane.d > plane.slack;
    }
    if (allOutside)
    {
      return Overlap::Outside;
    }
  }
  return Overlap::Overlapping;
}

bool enclosesReference(const Shaft& shaft, const Box& box)
{
  return box.contains(shaft.referenceA) || box.contains(shaft.referenceB);
}

struct WalkEntry
{
  int node;
  int depth;
};

} // namespace

int buildCandidateList(const Shaft& shaft, const Bvh& bvh, const Scene& scene, int excludeA,
  int excludeB, CandidateList& out, std::vector<VisitedItem>* visited)
{
  out.clear();
  if (bvh.nodes().empty())
  {
    return 0;
  }
  int classified = 0;
  const std::vector<BvhNode>& nodes = bvh.nodes();
  auto keepObject = [&](int tri, int depth) {
    const bool reference = isReference(scene, tri, excludeA, excludeB);
    const Overlap overlap =
      reference ? Overlap::Overlapping : classifyTriangle(shaft, scene, bvh.triangleBoxes()[tri], tri);
    if (visited)
    {
      visited->push_back({ { Candidate::Object, tri, bvh.triangleBoxes()[tri] }, overlap, reference, depth });
    }
    if (!reference && overlap != Overlap::Outside)
    {
      out.push_back({ Candidate::Object, tri, bvh.triangleBoxes()[tri] });
    }
  };
  // Depth-first walk from the root ("overlap open", inside nodes kept closed).
  WalkEntry stack[128];
  int top = 0;
  stack[top++] = { Bvh::root, 0 };
  while (top > 0)
  {
    const WalkEntry entry = stack[--top];
    const BvhNode& node = nodes[entry.node];
    const Overlap overlap = classifyBox(shaft, node.box);
    ++classified;
    if (visited)
    {
      visited->push_back({ { Candidate::Node, entry.node, node.box }, overlap, false, entry.depth });
    }
    if (overlap == Overlap::Outside)
    {
      continue;
    }
    if (!node.isLeaf())
    {
      // A node fully inside stays closed: one box test may spare all its objects. A node
      // around a reference box would be entered by every ray, so it is opened instead.
      if (overlap == Overlap::Inside && !enclosesReference(shaft, node.box))
      {
        out.push_back({ Candidate::Node, entry.node, node.box });
      }
      else
      {
        stack[top++] = { node.first + 1, entry.depth + 1 };
        stack[top++] = { node.first, entry.depth + 1 };
      }
      continue;
    }
    for (int k = node.first; k < node.first + node.count; ++k)
    {
      keepObject(bvh.triangleOrder()[k], entry.depth + 1);
    }
  }
  return classified;
}

} // namespace sr
