// The candidate list for reference items of many patches: the two-patch walk of
// CandidateList.cxx, then every other reference patch's triangles taken off the list.
#include "shaft/CandidateList.h"

#include "scene/Bvh.h"
#include "scene/Scene.h"

namespace sr
{
namespace
{

/// Takes the triangles of a set of reference patches off a candidate list that the
/// walk built with only two of them excluded.
class ReferenceExclusion
{
public:
  ReferenceExclusion(const Bvh& bvh, const Scene& scene, const ReferencePatches& patches)
    : Hierarchy(bvh)
    , TheScene(scene)
    , Patches(patches)
  {
  }

  bool isReferenceTriangle(int tri) const
  {
    return Patches.count(TheScene.triangles()[tri].patch) > 0;
  }

  bool holdsReference(int node) const
  {
    const BvhNode& n = Hierarchy.nodes()[node];
    if (n.isLeaf())
    {
      for (int k = n.first; k < n.first + n.count; ++k)
      {
        if (isReferenceTriangle(Hierarchy.triangleOrder()[k]))
        {
          return true;
        }
      }
      return false;
    }
    return holdsReference(n.first) || holdsReference(n.first + 1);
  }

  /// Filters `list` in place; with `visited` (the walk's record), appends what it did.
  void apply(CandidateList& list, std::vector<VisitedItem>* visited) const
  {
    std::vector<int> nodeDepth;
    if (visited)
    {
      markRecord(*visited, nodeDepth);
    }
    CandidateList out;
    for (const Candidate& c : list)
    {
      if (c.kind == Candidate::Object)
      {
        if (!isReferenceTriangle(c.index))
        {
          out.push_back(c);
        }
      }
      else if (holdsReference(c.index))
      {
        open(c.index, visited ? nodeDepth[c.index] : 0, out, visited);
      }
      else
      {
        out.push_back(c);
      }
    }
    list.swap(out);
  }

private:
  // Marks the record's reference triangles, and notes each node's depth in it.
  void markRecord(std::vector<VisitedItem>& visited, std::vector<int>& nodeDepth) const
  {
    nodeDepth.assign(Hierarchy.nodes().size(), 0);
    for (VisitedItem& v : visited)
    {
      if (v.item.kind == Candidate::Node)
      {
        nodeDepth[v.item.index] = v.depth;
      }
      else if (isReferenceTriangle(v.item.index))
      {
        v.reference = true;
      }
    }
  }

  // `node` is inside the shaft (its parent was) and holds a reference triangle.
  void open(int node, int depth, CandidateList& out, std::vector<VisitedItem>* visited) const
  {
    const BvhNode& n = Hierarchy.nodes()[node];
    if (n.isLeaf())
    {
      for (int k = n.first; k < n.first + n.count; ++k)
      {
        const int tri = Hierarchy.triangleOrder()[k];
        const Candidate item{ Candidate::Object, tri, Hierarchy.triangleBoxes()[tri] };
        const bool ref = isReferenceTriangle(tri);
        if (visited)
        {
          visited->push_back({ item, Overlap::Inside, ref, depth + 1 });
        }
        if (!ref)
        {
          out.push_back(item);
        }
      }
      return;
    }
    for (int child : { n.first, n.first + 1 })
    {
      const Candidate item{ Candidate::Node, child, Hierarchy.nodes()[child].box };
      if (visited)
      {
        visited->push_back({ item, Overlap::Inside, false, depth + 1 });
      }
      if (holdsReference(child))
      {
        open(child, depth + 1, out, visited);
      }
      else
      {
        out.push_back(item);
      }
    }
  }

  const Bvh& Hierarchy;
  const Scene& TheScene;
  const ReferencePatches& Patches;
};

} // namespace

int buildCandidateList(const Shaft& shaft, const Bvh& bvh, const Scene& scene,
  const ReferencePatches& references, CandidateList& out, std::vector<VisitedItem>* visited)
{
  auto it = references.begin();
  const int first = it != references.end() ? *it++ : -1;
  const int second = it != references.end() ? *it : -1;
  const int classified = buildCandidateList(shaft, bvh, scene, first, second, out, visited);
  if (references.size() > 2)
  {
    ReferenceExclusion(bvh, scene, references).apply(out, visited);
  }
  return classified;
}

} // namespace sr
