// CandidateHierarchy: a small hierarchy over one shaft's candidate list, so that a shadow
// ray walks a few boxes instead of testing every candidate in order. This is what the
// paper's "keep closed" strategy is for: in a cluttered scene the lists grow to a hundred
// items and more (1000 boxes: 117 a shaft), while each shaft serves thousands of rays, so
// one build per shaft pays many times over. Short lists stay flat (the break-even,
// measured: see Transport.cxx).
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
  int cached = -1; ///< shadow cache: the candidate that blocked the last ray, tested first
  bool built = false;
};

/// Builds `out` over `list` (the candidates' own boxes).
void buildCandidateHierarchy(const CandidateList& list, CandidateHierarchy& out);

// Shadow rays through it: occludedByCandidateHierarchy (ShadowRay.h).

} // namespace sr
