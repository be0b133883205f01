// LinkEstimate: a cluster link's factor and error, estimated from samples of its two ends
// (HierarchicalSolver.h says where it is used).
// - Receiver points: an input patch's four (or three) points at 1/sqrt(3) of the way
//   from its centroid to its corners (the 2 x 2 Gauss rule on a parallelogram), its
//   centroid's factor against them the quadrature's error; a cluster's member centroids
//   (all of a small cluster, up to MaxEnumerated, else 4), each standing for the whole
//   receiver (the push-down gives every member the same light), their spread the error.
// - Sender members: every member of a small cluster (up to MaxEnumerated), exact; else
//   4 of them standing for all by area, the disagreement of their two halves the error.
//   A lone sender patch is aimed at through its four points, a member through its centroid.
// - Members not sampled may see anything their orientations allow: the orientation spread
//   times the bound. Visibility: none where the shaft is empty; else the rays' statistics
//   (the rule of three where all rays agree), through the candidate list of the paper's
//   shaft between the two clusters' boxes.
// The estimate is first made open (no shaft, no rays): a link whose open error already
// splits it is not estimated further, and most near links are, so that no shaft is
// formed for them. A link whose samples see nothing, every pair of its members facing
// away, carries nothing; one whose rays all stopped, where one blocker or one convex solid
// is proven to stop every other (ClusterShaftProof), carries nothing, with no error.
#pragma once

#include "base/RadiosityTypes.h"
#include "shaft/CandidateList.h"
#include "solve/ClusterShaftProof.h"
#include "solve/Links.h"

#include <functional>
#include <vector>

namespace sr
{

class Bvh;
class ClusterTree;
struct ClusterNode;
struct ConvexSolids;
class Scene;
struct Shaft;

/// What a link's open estimate decided.
enum class ProbeOutcome : char
{
  Whole,           ///< kept: estimated whole, through its shaft
  SplitOnGeometry, ///< its open estimate already errs too much: it splits
  FacingAway,      ///< every pair of its members faces away: dropped
};

/// A thread's scratch for link estimates: the shaft's candidate list, its reference
/// items, and the proof's stamps (sized to the scene: keep one a thread for a solve).
struct LinkEstimateScratch
{
  CandidateList list;
  ReferencePatches refs;
  ClusterProofScratch proof;
};

class LinkEstimator
{
public:
  /// `memberPosition`: per patch, where it is in the tree's member order.
  LinkEstimator(const Scene& scene, const ClusterTree& tree, const Bvh& hierarchy,
    const ConvexSolids& solids, const std::vector<int>& memberPosition);

  /// Sets the link's factor and error (its bound `upper` set already). With `probe` (and
  /// then `splitsOpen`, which it needs), the open estimate first: where `splitsOpen` says
  /// its error splits the link, the link keeps that estimate, not evaluated, and `probe`
  /// says so; every pair facing away is said the same way. Without `probe`, the link is
  /// estimated whole and evaluated.
  void estimate(Link& link, LinkEstimateScratch& scratch, HierarchyStats& stats,
    const std::function<bool(const Link&)>& splitsOpen = {}, ProbeOutcome* probe = nullptr) const;

private:
  struct Samples;

  /// The receiver points, the sender members and the unoccluded factors between them.
  void sample(const Link& link, Samples& out) const;
  /// Whether every member of r faces away from every member of s (Transport::backFacing).
  bool everyPairFacesAway(const ClusterNode& r, const ClusterNode& s) const;
  /// The factor and error from the samples, through the candidate list (open where it is
  /// empty). `geometryOnly`: a probe, nothing counted or evaluated.
  void assess(const Samples& in, const Shaft& shaft, LinkEstimateScratch& scratch, Link& link,
    HierarchyStats& stats, bool geometryOnly) const;
  /// The paper's shaft between the two boxes and its candidate list into `scratch`.
  void walkShaft(const Link& link, Shaft& shaft, LinkEstimateScratch& scratch) const;

  const Scene& TheScene;
  const ClusterTree& Tree;
  const Bvh& Hierarchy;
  const ConvexSolids& Solids;
  const std::vector<int>& MemberPosition;
};

} // namespace sr
