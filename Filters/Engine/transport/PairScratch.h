// PairScratch: the per-thread scratch one pair is integrated in, reused from pair to pair
// (one per chunk of a parallel loop), grouped by the piece that owns each part.
#pragma once

#include "transport/PairVisibility.h"
#include "transport/ReceiverQuadrature.h"

namespace sr
{

struct PairScratch
{
  /// PairVisibility's: the candidate list, the blockers, the proofs, the shadow cache.
  VisibilityScratch visibility;
  /// ReceiverQuadrature's: the elements and the exact cut's per-element blockers.
  QuadratureScratch quadrature;
};

} // namespace sr
