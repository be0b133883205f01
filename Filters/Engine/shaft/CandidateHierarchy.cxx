#include "shaft/CandidateHierarchy.h"

#include <algorithm>
#include <iterator>

namespace sr
{

namespace
{

void buildBySah(const CandidateList& list, CandidateHierarchy& out)
{
  std::vector<Box> boxes;
  boxes.reserve(list.size());
  for (const Candidate& c : list)
  {
    boxes.push_back(c.box);
  }
  Bvh tree;
  tree.build(std::move(boxes), CandidateHierarchy::LeafSize);
  out.nodes = tree.nodes();
  out.order = tree.triangleOrder();
  out.root = Bvh::root;
}

void buildInListOrder(const CandidateList& list, CandidateHierarchy& out)
{
  std::vector<BvhNode>& nodes = out.nodes;
  nodes.clear();
  const int n = static_cast<int>(list.size());
  out.order.resize(n);
  for (int k = 0; k < n; ++k)
  {
    out.order[k] = k;
  }
  for (int first = 0; first < n; first += CandidateHierarchy::LeafSize)
  {
    BvhNode leaf;
    leaf.first = first;
    leaf.count = std::min(CandidateHierarchy::LeafSize, n - first);
    for (int k = first; k < first + leaf.count; ++k)
    {
      leaf.box.expand(list[k].box);
    }
    nodes.push_back(leaf);
  }
  // Pair neighbours level by level; an odd one out moves up as it is (a copy).
  std::size_t begin = 0, end = nodes.size();
  while (end - begin > 1)
  {
    for (std::size_t k = begin; k < end; k += 2)
    {
      if (k + 1 == end)
      {
        nodes.push_back(nodes[k]);
        continue;
      }
      BvhNode parent;
      parent.first = static_cast<int>(k);
      parent.count = 0;
      parent.box = nodes[k].box;
      parent.box.expand(nodes[k + 1].box);
      nodes.push_back(parent);
    }
    begin = end;
    end = nodes.size();
  }
  out.root = static_cast<int>(nodes.size()) - 1;
}

} // namespace

void buildCandidateHierarchy(const CandidateList& list, CandidateHierarchy& out)
{
  if (list.size() <= CandidateHierarchy::SahMaxCandidates)
  {
    buildBySah(list, out);
  }
  else
  {
    buildInListOrder(list, out);
  }
  std::fill(std::begin(out.cached), std::end(out.cached), -1);
  out.built = true;
}

} // namespace sr
