#include "solve/LinkEstimate.h"

#include "kernels/FormFactor.h"
#include "scene/Bvh.h"
#include "scene/ClusterTree.h"
#include "scene/ConvexSolids.h"
#include "scene/Scene.h"
#include "shaft/Shaft.h"
#include "transport/Transport.h"
#include "visibility/ShadowRay.h"

#include <algorithm>
#include <cmath>

namespace sr
{
namespace
{

// Member pairs sampled per side of a cluster link's estimate.
constexpr int SamplesPerSide = 4;
// Sender clusters of up to this many members are summed whole (a box's six faces).
constexpr int MaxEnumerated = 8;

// A patch's sample points for a link estimate: its first SamplesPerSide distinct
// corners pulled toward the centroid by 1 / sqrt(3) (the 2 x 2 Gauss points of a
// parallelogram). Returns how many; 0 for a patch without triangles.
int patchSamplePoints(const Scene& scene, const Patch& p, Vec3 (&out)[SamplesPerSide])
{
  int found = 0;
  for (int t = p.firstTriangle; t < p.firstTriangle + p.triangleCount && found < SamplesPerSide; ++t)
  {
    for (int c = 0; c < 3 && found < SamplesPerSide; ++c)
    {
      const Vec3& v = scene.vertex(t, c);
      bool seen = false;
      for (int q = 0; q < found; ++q)
      {
        const Vec3 d = out[q] - v;
        seen = seen || dot(d, d) == 0;
      }
      if (!seen)
      {
        out[found++] = v;
      }
    }
  }
  for (int q = 0; q < found; ++q)
  {
    out[q] = p.centroid + (out[q] - p.centroid) * 0.57735026918962576;
  }
  return found;
}

} // namespace

struct LinkEstimator::Samples
{
  // Receiver points: position, normal, patch, weight.
  Vec3 px[MaxEnumerated], pn[MaxEnumerated];
  int pid[MaxEnumerated];
  double pw[MaxEnumerated];
  int kr = 0;
  Vec3 centre; ///< a lone receiver patch's centroid
  // Sender members.
  int ps[MaxEnumerated];
  int ks = 0;
  bool enumerated = false;
  /// The unoccluded factors from each receiver point to each sender member.
  double kernel[MaxEnumerated][MaxEnumerated];
  /// A lone receiver patch: its centroid's factor to the sampled members (the 1-point rule).
  double atCentre = 0;
  /// Every member of both ends sampled.
  bool complete = false;
  /// No sample sees any member.
  bool seesNothing = true;
};

LinkEstimator::LinkEstimator(const Scene& scene, const ClusterTree& tree, const Bvh& hierarchy,
  const ConvexSolids& solids, const std::vector<int>& memberPosition)
  : TheScene(scene)
  , Tree(tree)
  , Hierarchy(hierarchy)
  , Solids(solids)
  , MemberPosition(memberPosition)
{
}

bool LinkEstimator::everyPairFacesAway(const ClusterNode& r, const ClusterNode& s) const
{
  for (int a = r.first; a < r.first + r.count; ++a)
  {
    for (int b = s.first; b < s.first + s.count; ++b)
    {
      if (!Transport::backFacing(TheScene, Tree.members()[a], Tree.members()[b]))
      {
        return false;
      }
    }
  }
  return true;
}

void LinkEstimator::sample(const Link& link, Samples& out) const
{
  const ClusterNode& r = Tree.nodes()[link.receiver];
  const ClusterNode& s = Tree.nodes()[link.sender];
  const std::vector<Patch>& patches = TheScene.patches();
  const std::vector<int>& members = Tree.members();
  out.kr = 0;
  if (r.leaf())
  {
    const int id = members[r.first];
    const Patch& p = patches[id];
    out.centre = p.centroid;
    Vec3 points[SamplesPerSide];
    const int found = patchSamplePoints(TheScene, p, points);
    for (int q = 0; q < found; ++q)
    {
      out.px[out.kr] = points[q];
      out.pn[out.kr] = p.normal;
      out.pid[out.kr] = id;
      out.pw[out.kr] = 1;
      ++out.kr;
    }
  }
  else
  {
    out.kr = r.count <= MaxEnumerated ? r.count : SamplesPerSide;
    for (int t = 0; t < out.kr; ++t)
    {
      const int id = members[r.first + int((2 * std::int64_t(t) + 1) * r.count / (2 * out.kr))];
      out.px[t] = patches[id].centroid;
      out.pn[t] = patches[id].normal;
      out.pid[t] = id;
      out.pw[t] = patches[id].area;
    }
  }
  out.enumerated = s.count <= MaxEnumerated;
  out.ks = out.enumerated ? s.count : std::min(s.count, SamplesPerSide);
  for (int t = 0; t < out.ks; ++t)
  {
    out.ps[t] = out.enumerated ? members[s.first + t]
                               : members[s.first + int((2 * std::int64_t(t) + 1) * s.count / (2 * out.ks))];
  }
  auto toMember = [&](const Vec3& x, const Vec3& n, const Patch& pb) {
    double f = 0;
    for (int t = pb.firstTriangle; t < pb.firstTriangle + pb.triangleCount; ++t)
    {
      f += pointToTriangle(x, n, TheScene.vertex(t, 0), TheScene.vertex(t, 1),
        TheScene.vertex(t, 2), pb.normal);
    }
    return f;
  };
  // The unoccluded factors, once for the open estimate and the whole one alike.
  for (int a = 0; a < out.kr; ++a)
  {
    for (int b = 0; b < out.ks; ++b)
    {
      out.kernel[a][b] = toMember(out.px[a], out.pn[a], patches[out.ps[b]]);
    }
  }
  out.atCentre = 0;
  if (r.leaf())
  {
    const Patch& p = patches[members[r.first]];
    for (int b = 0; b < out.ks; ++b)
    {
      out.atCentre += toMember(out.centre, p.normal, patches[out.ps[b]]);
    }
  }
  out.complete = out.enumerated && (r.leaf() || out.kr == r.count);
  out.seesNothing = true;
  for (int a = 0; a < out.kr; ++a)
  {
    for (int b = 0; b < out.ks; ++b)
    {
      out.seesNothing = out.seesNothing && !(out.kernel[a][b] > 0);
    }
  }
}

void LinkEstimator::assess(const Samples& in, const Shaft& shaft, LinkEstimateScratch& scratch,
  Link& link, HierarchyStats& stats, bool geometryOnly) const
{
  const ClusterNode& r = Tree.nodes()[link.receiver];
  const ClusterNode& s = Tree.nodes()[link.sender];
  const std::vector<Patch>& patches = TheScene.patches();
  const std::vector<int>& members = Tree.members();
  CandidateList& list = scratch.list; // the rays reorder it (the blocker that last hit first)
  const bool open = list.empty();
  int cast = 0, visible = 0;
  double sampledSender = 0, halfArea[2] = { 0, 0 };
  for (int b = 0; b < in.ks; ++b)
  {
    sampledSender += patches[in.ps[b]].area;
    halfArea[b & 1] += patches[in.ps[b]].area;
  }
  const double toAll = s.area / sampledSender;
  // A lone sender's ray targets: its points as the receiver's (or its centroid).
  Vec3 tx[SamplesPerSide];
  int nt = 0;
  if (s.leaf())
  {
    const Patch& p = patches[members[s.first]];
    nt = patchSamplePoints(TheScene, p, tx);
    if (nt == 0)
    {
      tx[nt++] = p.centroid;
    }
  }
  double sum = 0, weight = 0, unoccluded = 0, half[2] = { 0, 0 };
  double perPoint[MaxEnumerated];
  for (int a = 0; a < in.kr; ++a)
  {
    double toSender = 0, toHalf[2] = { 0, 0 }, open0 = 0;
    for (int b = 0; b < in.ks; ++b)
    {
      const Patch& pb = patches[in.ps[b]];
      double f = in.kernel[a][b];
      open0 += f;
      if (f > 0 && !open)
      {
        // A lone sender patch is aimed at through its own four points (more rays, a
        // tighter visible fraction); a member of a cluster through its centroid.
        const int targets = s.leaf() ? nt : 1;
        int through = 0;
        for (int q = 0; q < targets; ++q)
        {
          ++cast;
          const ShadowSegment seg = makeShadowSegment(in.px[a], in.pn[a], s.leaf() ? tx[q] : pb.centroid,
            pb.normal, TheScene.selfHitOffset(), in.pid[a], in.ps[b]);
          if (!occludedByCandidates(TheScene, Hierarchy, list, seg))
          {
            ++through;
          }
        }
        visible += through;
        f *= double(through) / targets;
      }
      toSender += f;
      toHalf[b & 1] += f;
    }
    unoccluded += in.pw[a] * open0 * toAll;
    perPoint[a] = toSender * toAll;
    sum += in.pw[a] * perPoint[a];
    weight += in.pw[a];
    for (int h = 0; h < 2; ++h)
    {
      half[h] += halfArea[h] > 0 ? in.pw[a] * toHalf[h] * (s.area / halfArea[h]) : 0;
    }
  }
  bool bySolid = false;
  if (!open && cast > 0 && visible == 0 &&
    clusterShaftClosed(TheScene, Hierarchy, shaft, list, Solids,
      LinkMembers{ &MemberPosition, r.first, r.count, s.first, s.count }, r.box, s.box,
      members[s.first], scratch.proof, &bySolid))
  {
    // Every ray stopped, and one blocker (or one convex solid) is proven to stop every
    // other: no light at all.
    link.factor = 0;
    link.error = 0;
    link.evaluated = true;
    stats.shadowRays += cast;
    ++stats.shaftsBlocked;
    ++stats.shaftsProvenBlocked;
    stats.shaftsProvenBySolid += bySolid ? 1 : 0;
    return;
  }
  const double upper = std::min<double>(link.upper, 1.0);
  const double mean = sum / weight;
  link.factor = std::clamp(mean, 0.0, upper);
  double spreadR = 0;
  if (r.leaf())
  {
    // The one-point rule against the four-point one, unoccluded: the quadrature's error.
    spreadR = std::fabs(in.atCentre * toAll - unoccluded / weight);
  }
  else
  {
    for (int a = 0; a < in.kr; ++a)
    {
      spreadR = std::max(spreadR, std::fabs(perPoint[a] - mean));
    }
  }
  const double spreadS = in.enumerated ? 0.0 : in.ks > 1 ? 0.5 * std::fabs(half[0] - half[1]) / weight : mean;
  double rays = 0;
  if (cast > 0)
  {
    const double p = double(visible) / cast, f0 = unoccluded / weight;
    // Two standard deviations of the visible fraction; where every ray agrees, three in
    // `cast` of them might still have gone the other way (the rule of three).
    rays = visible == 0 || visible == cast ? std::min(1.0, 3.0 / cast) * f0
                                           : 2 * f0 * std::sqrt(p * (1 - p) / cast);
  }
  const double worst = std::max(upper - link.factor, link.factor);
  // Samples that see nothing say nothing of the members not sampled: then the worst.
  // Where every member is sampled, their own orientations are in the samples already.
  // Members not sampled may see anything from 0 to the bound, as their orientations let
  // them: the orientation spread scales the bound (small for far, flat clusters).
  const double orientation = in.complete ? 0.0 : upper * orientationSpread(r, s);
  // Points that see nothing unoccluded say nothing of the rest of the patch (a sender
  // over the horizon of some points only), nor samples that see nothing of the members
  // not sampled: then the worst. Rays that all stop keep the rule of three.
  const bool informed = in.complete ? unoccluded > 0 : mean > 0;
  link.error = informed ? std::min(worst, spreadR + spreadS + rays + orientation) : worst;
  if (geometryOnly)
  {
    return; // a probe: the factor and error of the open estimate, not evaluated
  }
  link.evaluated = true;
  stats.shadowRays += cast;
  if (open)
  {
    ++stats.shaftsEmpty;
  }
  else if (visible == 0)
  {
    ++stats.shaftsBlocked;
  }
  else
  {
    ++stats.shaftsPartial;
  }
}

void LinkEstimator::walkShaft(const Link& link, Shaft& shaft, LinkEstimateScratch& scratch) const
{
  const ClusterNode& r = Tree.nodes()[link.receiver];
  const ClusterNode& s = Tree.nodes()[link.sender];
  const std::vector<Patch>& patches = TheScene.patches();
  const std::vector<int>& members = Tree.members();
  shaft = formShaft(r.box, s.box, TheScene.selfHitOffset());
  // An input patch sees nothing on or behind its own plane: nothing there can block.
  for (const ClusterNode* end : { &r, &s })
  {
    if (end->leaf())
    {
      const Patch& p = patches[members[end->first]];
      addReferencePlane(shaft, p.normal, p.centroid);
    }
  }
  scratch.refs.clear();
  for (int k = r.first; k < r.first + r.count; ++k)
  {
    scratch.refs.insert(members[k]);
  }
  for (int k = s.first; k < s.first + s.count; ++k)
  {
    scratch.refs.insert(members[k]);
  }
  buildCandidateList(shaft, Hierarchy, TheScene, scratch.refs, scratch.list);
}

void LinkEstimator::estimate(Link& link, LinkEstimateScratch& scratch, HierarchyStats& stats,
  const std::function<bool(const Link&)>& splitsOpen, ProbeOutcome* probe) const
{
  Samples in;
  sample(link, in);
  // Samples that see nothing with every member sampled: where that is because each pair of
  // members faces away (one wholly on or behind the other's plane), exactly no light moves.
  // Without this the link's error is its whole bound, and it splits down to pairs that
  // carry nothing.
  if (in.complete && in.seesNothing &&
    everyPairFacesAway(Tree.nodes()[link.receiver], Tree.nodes()[link.sender]))
  {
    link.factor = link.error = link.upper = 0;
    if (probe)
    {
      *probe = ProbeOutcome::FacingAway; // counted where the refinement drops it
    }
    else
    {
      link.evaluated = true;
      ++stats.facingAway;
    }
    return;
  }
  scratch.list.clear();
  Shaft shaft;
  if (probe != nullptr)
  {
    // Geometry first: where the open estimate (no shaft, no rays) already errs too much,
    // the link splits without its shaft being formed.
    assess(in, shaft, scratch, link, stats, /*geometryOnly=*/true);
    if (splitsOpen(link))
    {
      *probe = ProbeOutcome::SplitOnGeometry;
      return;
    }
    *probe = ProbeOutcome::Whole;
  }
  walkShaft(link, shaft, scratch);
  assess(in, shaft, scratch, link, stats, /*geometryOnly=*/false);
}

} // namespace sr
