#include "scene/WideBvh.h"

#include "base/CpuFeatures.h"
#include "base/RayBox.h"
#include "scene/Bvh.h"

#include <cmath>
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

int laneBoxesHitByLane(const WideNode& node, const Vec3& origin, const Vec3& invDir, double tMin, double tMax)
{
  int bits = 0;
  for (int k = 0; k < WideNode::Width; ++k)
  {
    bits |= node.node[k] >= 0 && intersectBox(origin, invDir, node.box(k), tMin, tMax) ? 1 << k : 0;
  }
  return bits;
}

#if SR_X86_VECTORS
// intersectBox's arithmetic lane by lane, in the same order (its comparisons as
// selections, so that a NaN goes where the scalar test sends it), the per-axis early
// exits folded into one test at the end: the running near distance only grows and the
// far one only shrinks, so they cross at the end if and only if they crossed on the way.
// Compiled for AVX alone, and called only where the processor has it.
__attribute__((target("avx"))) int laneBoxesHitAvx(
  const WideNode& node, const Vec3& origin, const Vec3& invDir, double tMin, double tMax)
{
  Quad tNear = { tMin, tMin, tMin, tMin }, tFar = { tMax, tMax, tMax, tMax };
  QuadMask live = { node.node[0] >= 0 ? -1 : 0, node.node[1] >= 0 ? -1 : 0, node.node[2] >= 0 ? -1 : 0,
    node.node[3] >= 0 ? -1 : 0 };
  for (int axis = 0; axis < 3; ++axis)
  {
    Quad lo, hi;
    __builtin_memcpy(&lo, node.lo[axis], sizeof(Quad));
    __builtin_memcpy(&hi, node.hi[axis], sizeof(Quad));
    const double o = origin[axis], inv = invDir[axis];
    if (std::isinf(inv))
    {
      live &= ~((o < lo) | (o > hi)); // parallel to this slab: inside it or never
      continue;
    }
    Quad t0 = (lo - o) * inv, t1 = (hi - o) * inv;
    const QuadMask swap = t0 > t1;
    const Quad near = swap ? t1 : t0, far = (swap ? t0 : t1) * SlabFarWiden;
    tNear = near > tNear ? near : tNear;
    tFar = far < tFar ? far : tFar;
  }
  live &= ~(tNear > tFar);
  return laneBits(live);
}
#endif

} // namespace

int laneBoxesHit(const WideNode& node, const Vec3& origin, const Vec3& invDir, double tMin, double tMax)
{
#if SR_X86_VECTORS
  if (haveAvx())
  {
    return laneBoxesHitAvx(node, origin, invDir, tMin, tMax);
  }
#endif
  return laneBoxesHitByLane(node, origin, invDir, tMin, tMax);
}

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
