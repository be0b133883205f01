// Building the candidate list (Haines & Wallace 1991, "Creating the Candidate List"):
// the "overlap open" strategy with closed nodes kept when fully inside, and, in lists for
// shadow rays alone, overlapping leaves kept closed too.
#include "shaft/CandidateList.h"

#include "scene/Bvh.h"
#include "scene/Scene.h"

#include <cassert>

namespace sr
{
namespace
{

// "Outside?" for a triangle: outside the grown extent box, or all three corners beyond
// one plane of the set (tighter than its box, and as cheap). The box's own plane tests
// add nothing: a box beyond a plane has every corner of its triangle beyond it too (the
// box's nearest corner is below each corner on every axis the plane's normal weighs, the
// box's padding only widens it, and rounding keeps that order). The corners decide even
// when the box is inside: a patch plane's slack is negative (minus half the tolerance),
// so a small triangle lying within half the tolerance in front of a patch has its box
// inside the shaft and every corner beyond that plane. No shadow segment reaches it (they
// stay a full tolerance in front of both patches), nor any exact cut (it clips blockers
// to the same band), so it is dropped.
bool triangleOutside(const Shaft& shaft, const LeafTriangle& triangle)
{
  if (!triangle.box.overlaps(shaft.grownExtent))
  {
    return true;
  }
  for (int k = 0; k < shaft.planeCount; ++k)
  {
    const ShaftPlane& plane = shaft.planes[k];
    if (dot(plane.normal, triangle.corner[0]) + plane.d > plane.slack &&
      dot(plane.normal, triangle.corner[1]) + plane.d > plane.slack &&
      dot(plane.normal, triangle.corner[2]) + plane.d > plane.slack)
    {
      return true;
    }
  }
  return false;
}

// The full class, for the walk's record (the inspection filter): Outside exactly when
// triangleOutside says so, else its box's Inside or Overlapping.
Overlap classifyTriangle(const Shaft& shaft, const LeafTriangle& triangle)
{
  return triangleOutside(shaft, triangle) ? Overlap::Outside : classifyBox(shaft, triangle.box);
}

// Every triangle under hierarchy node `node`, in leaf order.
void appendSubtreeTriangles(const Bvh& bvh, int node, std::vector<int>& out)
{
  const BvhNode& n = bvh.nodes()[node];
  if (n.isLeaf())
  {
    for (int k = n.first; k < n.first + n.count; ++k)
    {
      out.push_back(bvh.triangleOrder()[k]);
    }
    return;
  }
  appendSubtreeTriangles(bvh, n.first, out);
  appendSubtreeTriangles(bvh, n.first + 1, out);
}

bool enclosesReference(const Shaft& shaft, const Box& box)
{
  return box.contains(shaft.referenceA) || box.contains(shaft.referenceB);
}

struct WalkEntry
{
  int node;
  int depth;
  Overlap overlap; ///< classified with its sibling, before the push
};

// A leaf the ray list keeps closed: not around a reference box (every ray would enter
// it) and free of reference triangles (a leaf holding only those would make an empty
// shaft look occupied). `patch` is the one patch of all its triangles where known
// (WideNode::patch), else -1: then the triangles are read.
bool keepsLeafClosed(const Shaft& shaft, const Bvh& bvh, const Box& box, int first, int count,
  int patch, int excludeA, int excludeB)
{
  if (enclosesReference(shaft, box))
  {
    return false;
  }
  if (patch >= 0)
  {
    return patch != excludeA && patch != excludeB;
  }
  for (int k = first; k < first + count; ++k)
  {
    const int patch = bvh.leafTriangles()[k].patch;
    if (patch == excludeA || patch == excludeB)
    {
      return false;
    }
  }
  return true;
}

// An open leaf's triangle goes on the list unless it is a reference patch's or outside.
bool keepsTriangle(const Shaft& shaft, const LeafTriangle& tri, int excludeA, int excludeB)
{
  return tri.patch != excludeA && tri.patch != excludeB && !triangleOutside(shaft, tri);
}

int walkHierarchy(const Shaft& shaft, const Bvh& bvh, int excludeA, int excludeB, bool closeLeaves,
  CandidateList& out, std::vector<VisitedItem>* visited)
{
  out.clear();
  if (bvh.nodes().empty())
  {
    return 0;
  }
  int classified = 0;
  const std::vector<BvhNode>& nodes = bvh.nodes();
  assert(bvh.leafTriangles().size() == bvh.triangleOrder().size()); // built over a scene
  auto keepObject = [&](const LeafTriangle& tri, int depth) {
    const bool reference = tri.patch == excludeA || tri.patch == excludeB;
    if (visited)
    {
      const Overlap overlap = reference ? Overlap::Overlapping : classifyTriangle(shaft, tri);
      visited->push_back({ { Candidate::Object, tri.id, tri.box }, overlap, reference, depth });
    }
    if (keepsTriangle(shaft, tri, excludeA, excludeB))
    {
      out.push_back({ Candidate::Object, tri.id, tri.box });
    }
  };
  // Depth-first walk from the root ("overlap open", inside nodes kept closed).
  // Children are classified in pairs as their parent opens (classifyBoxPair), and
  // pushed whatever their class, so that the visit (and its record) keeps its order.
  WalkEntry stack[128];
  int top = 0;
  stack[top++] = { Bvh::root, 0, classifyBox(shaft, nodes[Bvh::root].box) };
  while (top > 0)
  {
    const WalkEntry entry = stack[--top];
    const BvhNode& node = nodes[entry.node];
    const Overlap overlap = entry.overlap;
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
        Overlap children[2];
        classifyBoxPair(shaft, nodes[node.first].box, nodes[node.first + 1].box, children);
        stack[top++] = { node.first + 1, entry.depth + 1, children[1] };
        stack[top++] = { node.first, entry.depth + 1, children[0] };
      }
      continue;
    }
    if (closeLeaves && keepsLeafClosed(shaft, bvh, node.box, node.first, node.count, -1, excludeA, excludeB))
    {
      out.push_back({ Candidate::Leaf, entry.node, node.box });
      continue;
    }
    for (int k = node.first; k < node.first + node.count; ++k)
    {
      keepObject(bvh.leafTriangles()[k], entry.depth + 1);
    }
  }
  return classified;
}

// The same walk over the four-wide hierarchy (WideBvh.h), for the lists the solver casts
// through and cuts: a node's four children are classified at once as it opens, and
// pushed with their classes, so that they are handled in the binary walk's depth-first
// order. It skips the binary hierarchy's middle level, so where the binary walk would
// keep a node closed (inside the shaft), this one may keep its children instead: the
// same triangles in the same order, in an entry more. Nothing it keeps is outside where
// the binary walk's is not (a child of an outside node is outside: its box lies in its
// parent's, and the rounded dot products grow with the corner).
struct WideEntry
{
  int node; ///< a WideNode
  int lane;
  Overlap overlap;
};

int walkWide(const Shaft& shaft, const Bvh& bvh, int excludeA, int excludeB, bool closeLeaves,
  CandidateList& out)
{
  const std::vector<WideNode>& wide = bvh.wide().nodes;
  const BvhNode& root = bvh.nodes()[Bvh::root];
  int classified = 1;
  const Overlap rootOverlap = classifyBox(shaft, root.box);
  if (rootOverlap == Overlap::Outside)
  {
    return classified;
  }
  if (rootOverlap == Overlap::Inside && !enclosesReference(shaft, root.box))
  {
    out.push_back({ Candidate::Node, Bvh::root, root.box });
    return classified;
  }
  // At most three pending siblings a level, and 30 wide levels (the binary build stops
  // at depth 60): 256 entries are ample.
  WideEntry stack[4 * 64];
  int top = 0;
  auto open = [&](int index) {
    const WideNode& node = wide[index];
    Overlap lanes[WideNode::Width];
    classifyBoxQuad(shaft, node, lanes);
    for (int k = WideNode::Width - 1; k >= 0; --k)
    {
      classified += node.node[k] >= 0 ? 1 : 0;
      if (lanes[k] != Overlap::Outside)
      {
        stack[top++] = { index, k, lanes[k] };
      }
    }
  };
  open(0);
  while (top > 0)
  {
    const WideEntry entry = stack[--top];
    const WideNode& node = wide[entry.node];
    const int k = entry.lane;
    const Box box = node.box(k);
    if (node.count[k] == 0)
    {
      if (entry.overlap == Overlap::Inside && !enclosesReference(shaft, box))
      {
        out.push_back({ Candidate::Node, node.node[k], box });
      }
      else
      {
        open(node.first[k]);
      }
      continue;
    }
    const int first = node.first[k], count = node.count[k];
    if (closeLeaves && keepsLeafClosed(shaft, bvh, box, first, count, node.patch[k], excludeA, excludeB))
    {
      out.push_back({ Candidate::Leaf, node.node[k], box });
      continue;
    }
    for (int t = first; t < first + count; ++t)
    {
      const LeafTriangle& tri = bvh.leafTriangles()[t];
      if (keepsTriangle(shaft, tri, excludeA, excludeB))
      {
        out.push_back({ Candidate::Object, tri.id, tri.box });
      }
    }
  }
  return classified;
}

int walk(const Shaft& shaft, const Bvh& bvh, int excludeA, int excludeB, bool closeLeaves,
  CandidateList& out)
{
  if (bvh.wide().nodes.empty())
  {
    return walkHierarchy(shaft, bvh, excludeA, excludeB, closeLeaves, out, nullptr);
  }
  out.clear();
  return walkWide(shaft, bvh, excludeA, excludeB, closeLeaves, out);
}

} // namespace

int buildCandidateList(const Shaft& shaft, const Bvh& bvh, const Scene& /*scene*/, int excludeA,
  int excludeB, CandidateList& out, std::vector<VisitedItem>* visited)
{
  // The recorded walk is the binary one, node by node, whose classes the inspection
  // filters draw; the solver's lists come from the four-wide walk.
  return visited ? walkHierarchy(shaft, bvh, excludeA, excludeB, false, out, visited)
                 : walk(shaft, bvh, excludeA, excludeB, false, out);
}

int buildRayCandidateList(
  const Shaft& shaft, const Bvh& bvh, int excludeA, int excludeB, CandidateList& out)
{
  return walk(shaft, bvh, excludeA, excludeB, true, out);
}

bool standsForAnyTriangle(const Shaft& shaft, const Bvh& bvh, const CandidateList& list)
{
  for (const Candidate& c : list)
  {
    if (c.kind != Candidate::Leaf)
    {
      return true;
    }
    const BvhNode& leaf = bvh.nodes()[c.index];
    for (int k = leaf.first; k < leaf.first + leaf.count; ++k)
    {
      if (!triangleOutside(shaft, bvh.leafTriangles()[k]))
      {
        return true;
      }
    }
  }
  return false;
}

void appendListTriangles(const Shaft& shaft, const Bvh& bvh, const CandidateList& list,
  std::vector<int>& out)
{
  for (const Candidate& c : list)
  {
    if (c.kind == Candidate::Object)
    {
      out.push_back(c.index);
      continue;
    }
    const BvhNode& node = bvh.nodes()[c.index];
    if (c.kind == Candidate::Leaf)
    {
      // What the open walk would have kept of this leaf, in the same order.
      for (int k = node.first; k < node.first + node.count; ++k)
      {
        if (!triangleOutside(shaft, bvh.leafTriangles()[k]))
        {
          out.push_back(bvh.leafTriangles()[k].id);
        }
      }
      continue;
    }
    appendSubtreeTriangles(bvh, c.index, out);
  }
}

} // namespace sr
