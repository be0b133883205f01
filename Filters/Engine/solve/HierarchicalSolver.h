// HierarchicalSolver: radiosity over links between clusters of patches (Hanrahan,
// Salzman and Aupperle 1991, with the clusters of Smits, Arvo and Greenberg 1994), the
// paper's shafts between the clusters' boxes deciding their visibility.
//
// - The hierarchy: ClusterTree (scene/), one leaf per input patch.
// - Links refined from the root's self-link (self-links always split): a link (R, S)
//   whose energy bound A_R * upper(F) * Bmax_S exceeds eps splits its larger node (by box
//   diagonal), where eps = TargetError * (1 - rhoMax) * (sum A B) / (patches), tightened
//   while the solved PowerErrorEstimate stays above TargetError and the estimated links'
//   share of it is not yet small (what is left then is the pair integrals' own error,
//   the gathering solver's). A link is first estimated open (no shaft, no rays): one
//   whose error is too large even so splits at once, and most near links do, so no shaft
//   is formed for them. A kept link is estimated whole (LinkEstimate.h) from receiver
//   points (an input patch's 2 x 2 Gauss points, a cluster's member centroids) and
//   sender members (all of a small cluster), exact point-to-patch factors, shadow rays
//   through the candidate list of the shaft between the two boxes (none when it is
//   empty); its error from the quadrature, the sampling, the members' orientations and
//   radiosity spread, and the rays. Where every ray stopped and one blocker is proven to
//   cross every segment between the two boxes (ClusterShaftProof), the link carries
//   nothing and is dropped. A link
//   between two input patches whose estimate errs too much is the transport's pair
//   integral (pairFormFactor at pairTolerance, the gathering solver's), computed once per
//   unordered pair and used both ways by reciprocity.
// - The solve: Jacobi sweeps of gather over links and push-pull (irradiance pushed to the
//   leaves, radiosity pulled up as area averages, and as maxima for the bound), to the
//   solver tolerance; then the links are refined again against the solved radiosity,
//   until no link splits, the target holds, or the link budget stops it (a warning says
//   which).
// - The error per patch: each link's factor error times its sender's largest member
//   radiosity, pushed down, plus the last sweep's residual, carried through the same
//   link transport to convergence.
// Deterministic: links are made in a fixed order and evaluated in parallel each into its
// own slot; the sweeps run on one thread.
#pragma once

#include "base/RadiosityTypes.h"
#include "scene/Scene.h"

#include <cstddef>

namespace sr
{

class Executor;
class Transport;

void solveHierarchical(const Scene& scene, const Transport& transport,
  const RadiosityOptions& options, const Executor& executor, const ProgressCallback& progress,
  RadiosityResult& result);

/// Bytes one link takes, with its share of the pair cache: what the link budget divides
/// the memory the budget leaves (RadiosityOptions::formFactorCacheBytes as the front door
/// sets it) by.
std::size_t hierarchicalLinkBytes();

} // namespace sr
