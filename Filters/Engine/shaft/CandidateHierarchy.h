// CandidateHierarchy: a small hierarchy over one shaft's candidate list, so that a shadow
// ray walks a few boxes instead of testing every candidate in order. This is what the
// paper's "keep closed" strategy is for: in a cluttered scene the lists grow to a hundred
// items and more (1000 boxes: 117 a shaft), while each shaft serves thousands of rays, so
// one build per shaft pays many times over. Short lists, and shafts that serve few rays,
// stay flat (the break-even below).
//
// The answer is the same as the flat list's, bit for bit: the same segment, the same
// conservative box test and the same watertight triangle test on every candidate the ray
// can reach; only the order of the tests differs.
#pragma once

#include "scene/Bvh.h"
#include "shaft/CandidateList.h"

#include <cstddef>
#include <vector>

namespace sr
{

struct CandidateHierarchy
{
  /// Binary tree over the list: leaves hold order[first .. first + count) (indices into
  /// the list), inner nodes have adjacent children (BvhNode::first and first + 1).
  std::vector<BvhNode> nodes;
  std::vector<int> order;
  int root = 0;
  static constexpr int LeafSize = 4;
  /// Up to this many candidates the tree is a binned-SAH BVH (better trees, 18% faster
  /// rays in the 200-box room); past it, built bottom up in the list's order (cheap).
  static constexpr std::size_t SahMaxCandidates = 64;
  /// Shadow cache: the candidates that blocked the latest rays, most recent first, tested
  /// before the tree. Several, not one: rays across a finely meshed wall hit its triangles
  /// in turn (the flat list gets the same from moving each blocker to its front).
  static constexpr int CacheSize = 4;
  int cached[CacheSize] = { -1, -1, -1, -1 };
  bool built = false;
  int raysThroughList = 0; ///< rays the flat list answered before the tree was built
};

/// The break-even, measured (ShaftRadiosityScalingBench --only ...): a list gets its tree
/// once it has 16 candidates (RadiosityOptions::candidateTreeMin) and the rays it has
/// answered flat, times its length, pass this: what the flat list has cost in box tests.
/// Counted in rays alone it could not fit both ends: in the room cut by partitions (23
/// candidates, 400 rays a shaft, most blocked by the same wall) a tree after 256 rays
/// lost 15-30% and after 1024 won 10%; in the 5000-box room (479 candidates, 400 rays)
/// 1024 rays never came and the flat lists cost a fifth more than the tree.
constexpr int CandidateTreeMinWork = 32768;

/// True when a list of `length` candidates that has answered `rays` rays flat should get
/// its tree now.
inline bool candidateTreePays(std::size_t length, int rays)
{
  return static_cast<double>(rays) * static_cast<double>(length) > CandidateTreeMinWork;
}

/// Builds `out` over `list` (the candidates' own boxes). Short lists get a binned-SAH
/// tree. Long ones are built bottom up in the list's order: the walk that made the list
/// went depth first through the scene's hierarchy, so runs of the list are already near
/// each other, and a SAH build over 480 candidates took 150 us, more than its rays saved.
void buildCandidateHierarchy(const CandidateList& list, CandidateHierarchy& out);

// Shadow rays through it: occludedByCandidateHierarchy (ShadowRay.h).

} // namespace sr
