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

#include "Bvh.h"
#include "CandidateList.h"

namespace sr
{

struct CandidateHierarchy
{
  Bvh tree;        ///< over the candidates' boxes; its items are indices into the list
  /// Shadow cache: the candidates that blocked the latest rays, most recent first, tested
  /// before the tree. Several, not one: rays across a finely meshed wall hit its triangles
  /// in turn (the flat list gets the same from moving each blocker to its front).
  static constexpr int CacheSize = 4;
  int cached[CacheSize] = { -1, -1, -1, -1 };
  bool built = false;
  int raysThroughList = 0; ///< rays the flat list answered before the tree was built
};

/// The break-even, measured (ShaftRadiosityScalingBench --only ...): a list gets its tree
/// once it has 16 candidates (RadiosityOptions::candidateTreeMin) and has answered this
/// many rays flat. Built at once, or after 256 rays, the tree lost 15-30% in the room cut
/// by partitions (400 rays a shaft, most blocked by the same wall); after 1024 rays it
/// is 10% ahead there and 18% ahead in the 200-box room (2000 rays a shaft).
constexpr int CandidateTreeMinRays = 1024;

/// Builds `out` over `list` (the candidates' own boxes).
void buildCandidateHierarchy(const CandidateList& list, CandidateHierarchy& out);

// Shadow rays through it: occludedByCandidateHierarchy (ShadowRay.h).

} // namespace sr
