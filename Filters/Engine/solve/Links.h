// Links: the light one cluster gathers from another in the hierarchical solve
// (Hanrahan, Salzman and Aupperle 1991; clusters after Smits, Arvo and Greenberg 1994).
// A link (receiver R, sender S) carries an estimate of F(R -> S), the factor every point
// of R is taken to see S with, and a bound of how far any point of R may be from it.
//
// The bound holds for every point of R, occluded or not (occlusion only lowers a factor):
//   F(x -> S) <= A_S cosMax_R cosMax_S / (pi d_min^2), at most 1,
// with d_min the distance between the two boxes and cosMax the largest cosine any member
// normal (inside its node's normal cone) can make with any direction between the boxes.
// The lower bound is 0: a cluster's members may face away from S or shadow one another,
// so no cluster link can promise any light: the worst error is max(upper - estimate,
// estimate). A link whose bound already moves too little energy is kept on the bound
// alone; the others are estimated from samples (LinkEstimate.h), whose error
// estimate (spread over receiver points and sender halves, orientation spread, ray
// statistics; never above the worst error) decides whether they split.
#pragma once

#include "scene/ClusterTree.h"

#include <cmath>
#include <cstdint>
#include <limits>

namespace sr
{

// 32 bytes: the solve holds tens of millions of links, and MemoryBudget counts them. The
// bound is a float rounded up (boundAsStored): it decides splits, clamps the estimate and
// caps its error (the worst error, the orientation term), and rounded up it is still a
// bound, looser by a float's rounding at most.
struct Link
{
  int receiver = -1; ///< cluster node
  int sender = -1;   ///< cluster node
  double factor = 0; ///< estimate of F(receiver -> sender)
  double error = 0;  ///< bound of |F(x -> sender) - factor| for any point x of the receiver
  float upper = 0;   ///< bound of F(x -> sender) for any point x of the receiver
  std::uint16_t level = 0; ///< splits from the root's self-link (depth of receiver + sender)
  bool leafPair = false;   ///< both ends input patches: the transport's pair integral
  bool evaluated = false;  ///< factor and error known
};
static_assert(sizeof(Link) == 32, "a link's size is what MemoryBudget counts it at");

/// The float nearest `bound` from above (infinity past the float range): what Link::upper
/// holds, so that it never says less than the bound it stores.
inline float boundAsStored(double bound)
{
  constexpr float Infinity = std::numeric_limits<float>::infinity();
  if (std::fabs(bound) > double(std::numeric_limits<float>::max()))
  {
    return bound < 0 ? -Infinity : Infinity; // past the float range: no bound
  }
  const float f = static_cast<float>(bound);
  return static_cast<double>(f) < bound ? std::nextafter(f, Infinity) : f;
}

/// The unoccluded bound of F(x -> s) over points x of r (see above); infinite when the
/// boxes touch or overlap (the bound says nothing: split), 0 when orientation alone
/// proves that no member of one faces any member of the other.
double factorUpperBound(const ClusterNode& r, const ClusterNode& s);

/// How much the factor may change with the members' orientations alone, relative: the
/// larger over the two ends of 1 - cosMin / cosMax over the normal cone and the directions
/// between the boxes (0 for two small far patches, 1 for an isotropic cluster or boxes
/// too close to bound the directions).
double orientationSpread(const ClusterNode& r, const ClusterNode& s);

} // namespace sr
