#include "scene/WideBvh.h"

#include "scene/Bvh.h"

#include <limits>

namespace sr
{
namespace
{

// The WideNode of binary inner node `node`: its grandchildren, or a child itself where
// that child is a leaf. Returns the new node's index.
int collapse(const std::vector<BvhNode>& binary, const std::vector<int>& patches, int node,
  std::vector<WideNode>& out)
{
  const int index = static_cast<int>(out.size());
  out.emplace_back();
  int lanes[WideNode::Width];
  int used = 0;
  const BvhNode& n = binary[node];
  for (const int child : { n.first, n.first + 1 })
  {
    if (binary[child].isLeaf())
    {
      lanes[used++] = child;
    }
    else
    {
      lanes[used++] = binary[child].first;
      lanes[used++] = binary[child].first + 1;
    }
  }
  WideNode wide;
  constexpr double inf = std::numeric_limits<double>::infinity();
  for (int k = 0; k < WideNode::Width; ++k)
  {
    const bool live = k < used;
    const BvhNode* c = live ? &binary[lanes[k]] : nullptr;
    for (int a = 0; a < 3; ++a)
    {
      wide.lo[a][k] = live ? c->box.lo[a] : inf;
      wide.hi[a][k] = live ? c->box.hi[a] : -inf;
    }
    wide.node[k] = live ? lanes[k] : -1;
    wide.count[k] = live ? c->count : 0;
    wide.first[k] = live && c->isLeaf() ? c->first : -1;
    wide.patch[k] = -1;
    if (live && c->isLeaf() && !patches.empty())
    {
      wide.patch[k] = patches[c->first];
      for (int t = c->first + 1; t < c->first + c->count; ++t)
      {
        wide.patch[k] = patches[t] == wide.patch[k] ? wide.patch[k] : -1;
      }
    }
  }
  for (int k = 0; k < used; ++k)
  {
    if (!binary[lanes[k]].isLeaf())
    {
      wide.first[k] = collapse(binary, patches, lanes[k], out);
    }
  }
  out[index] = wide;
  return index;
}

} // namespace

void WideBvh::build(const std::vector<BvhNode>& binary, const std::vector<int>& leafPatches)
{
  nodes.clear();
  if (binary.empty() || binary[0].isLeaf())
  {
    return;
  }
  nodes.reserve(binary.size() / 2);
  collapse(binary, leafPatches, 0, nodes);
}

} // namespace sr
