#include "visibility/ExactVisibility.h"

#include "base/ConvexClip.h"
#include "kernels/FormFactor.h"
#include "scene/ConvexSolids.h"
#include "scene/Scene.h"
#include "visibility/Silhouette.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <iterator>
#include <limits>

namespace sr
{
namespace
{

constexpr int MaxCorners = ClipWorkspace::MaxCorners;
constexpr int MaxFragmentCorners = 60; // pointToConvexPolygon takes up to 64
constexpr int MaxConeCorners = 8;      // an outline of 6, clipped by the slab's 2 planes
// A silhouette's planes at most (a sphere of 10,000 triangles shows about 300); past it
// the solid is cut face by face.
constexpr int MaxSilhouettePlanes = 4096;

static_assert(MaxConeCorners <= ClipWorkspace::MaxPolygonCorners &&
    Scene::MaxOutlineCorners <= ClipWorkspace::MaxPolygonCorners,
  "the workspace holds a cone's planes, an outline and its edge planes");

// The cone of directions a blocker hides from the origin: normals of the planes through
// the origin and each edge, oriented so that the cone is where all are negative. The
// planes live in the workspace (ClipWorkspace::cone).
struct Cone
{
  Vec3* planes;
  int count = 0;
};

// `blocker` is the slab-clipped blocker relative to the point, which its caller has
// checked lies off the blocker's plane.
bool makeCone(const Vec3* blocker, int count, Cone& cone)
{
  if (count < 3 || count > MaxConeCorners)
  {
    return false;
  }
  Vec3 centre;
  for (int k = 0; k < count; ++k)
  {
    centre += blocker[k];
  }
  centre = centre / count;
  cone.count = 0;
  for (int k = 0; k < count; ++k)
  {
    // Not normalised: the cuts only read signs and ratios of these dot products.
    const Vec3 c = cross(blocker[k], blocker[k + 1 == count ? 0 : k + 1]);
    if (!(dot(c, c) > 0))
    {
      continue; // an edge seen end-on bounds nothing
    }
    cone.planes[cone.count++] = dot(c, centre) > 0 ? -c : c;
  }
  return cone.count >= 3;
}

// Whether the convex fragment lies wholly outside one cone plane's half-space: no corner
// strictly inside (a fragment collapsed onto the plane counts as outside, and is kept
// once: split, it would go on whole to the next planes as well). Most fragments have a
// corner inside every plane, and the first such corner decides.
bool whollyOutside(const Vec3* corners, int count, const Vec3& plane)
{
  for (int i = 0; i < count; ++i)
  {
    if (dot(plane, corners[i]) < 0)
    {
      return false;
    }
  }
  return true;
}

// Appends a visible convex fragment of more corners than the point-to-polygon kernel
// takes (MaxFragmentCorners; many cuts through one fragment, or a silhouette's) as the
// two convex halves a chord from its first corner makes, each halved again while it is
// still too large, whose factors sum to its own, rather than dropping it (which darkened
// the point). Rare: the common case stays inline in subtractCone.
void appendSplitFragment(const Vec3* corners, int count, std::vector<Vec3>& out, std::vector<int>& outStarts)
{
  if (count <= MaxFragmentCorners)
  {
    outStarts.push_back(static_cast<int>(out.size()));
    out.insert(out.end(), corners, corners + count);
    return;
  }
  const int middle = count / 2;
  appendSplitFragment(corners, middle + 1, out, outStarts);
  std::vector<Vec3> second(corners + middle, corners + count);
  second.push_back(corners[0]);
  appendSplitFragment(second.data(), count - middle + 1, out, outStarts);
}

// Where subtractCone keeps what is left of a fragment (two buffers, written in turn), the
// piece each plane cuts off, and the corners' dot products, each of `capacity`.
struct ConeBuffers
{
  Vec3* rest[2];
  Vec3* piece;
  double* dots;
  int capacity;
};

// Cuts the cone out of one fragment: the pieces outside the cone are appended to `out`
// (corners) and `outStarts` (fragment starts); the piece inside is dropped. What is left
// grows by at most a corner a plane: the buffers hold the fragment's corners and one more
// for each plane, or the rest is cut short.
[[gnu::always_inline]] inline void subtractConeWith(const Vec3* corners, int count, const Cone& cone, const ConeBuffers& b,
  std::vector<Vec3>& out, std::vector<int>& outStarts)
{
  for (int k = 0; k < cone.count; ++k)
  {
    if (whollyOutside(corners, count, cone.planes[k]))
    {
      // Wholly outside one plane: the cone misses this fragment.
      outStarts.push_back(static_cast<int>(out.size()));
      out.insert(out.end(), corners, corners + count);
      return;
    }
  }
  // The part not yet cut off: the fragment itself until the first split.
  const Vec3* rest = corners;
  int restCount = std::min(count, b.capacity);
  int next = 0; // the buffer the next split writes
  double* d = b.dots;
  for (int k = 0; k < cone.count && restCount > 0; ++k)
  {
    // The part outside this plane is visible; the rest goes on to the next plane. With
    // every corner strictly inside, the split would keep nothing and copy the rest whole:
    // it stays where it is.
    bool anyOn = false;
    for (int i = 0; i < restCount; ++i)
    {
      d[i] = dot(cone.planes[k], rest[i]);
      anyOn = anyOn || d[i] >= 0;
    }
    if (!anyOn)
    {
      continue;
    }
    // What lies inside the last plane is hidden: no need to keep it.
    const bool last = k + 1 == cone.count;
    int kept = 0;
    splitConvexPolygonByDots(
      rest, d, restCount, b.piece, kept, last ? nullptr : b.rest[next], restCount, b.capacity);
    if (kept > 0 && kept <= MaxFragmentCorners)
    {
      outStarts.push_back(static_cast<int>(out.size()));
      out.insert(out.end(), b.piece, b.piece + kept);
    }
    else if (kept > MaxFragmentCorners)
    {
      appendSplitFragment(b.piece, kept, out, outStarts);
    }
    rest = b.rest[next];
    next = 1 - next;
  }
  // What is left lies inside every plane: hidden.
}

// A blocker's cone (at most MaxConeCorners planes), in the workspace's fixed buffers.
void subtractCone(const Vec3* corners, int count, const Cone& cone, ClipWorkspace& w,
  std::vector<Vec3>& out, std::vector<int>& outStarts)
{
  double d[MaxCorners];
  subtractConeWith(corners, count, cone, { { w.rest[0], w.rest[1] }, w.piece, d, MaxCorners }, out, outStarts);
}

// A silhouette's cone, of any number of planes, in buffers sized to it.
void subtractSilhouette(const Vec3* corners, int count, const Cone& cone, ClipWorkspace& w,
  std::vector<Vec3>& out, std::vector<int>& outStarts)
{
  const std::size_t capacity = std::size_t(count + cone.count + 2);
  if (w.silhouetteRest[0].size() < capacity)
  {
    for (std::vector<Vec3>* buffer : { &w.silhouetteRest[0], &w.silhouetteRest[1], &w.silhouettePiece })
    {
      buffer->resize(capacity);
    }
    w.silhouetteDots.resize(capacity);
  }
  subtractConeWith(corners, count, cone,
    { { w.silhouetteRest[0].data(), w.silhouetteRest[1].data() }, w.silhouettePiece.data(),
      w.silhouetteDots.data(), int(capacity) },
    out, outStarts);
}

// Clips a blocker polygon (relative to the point) to the slab between the emitter's
// plane and the point's parallel plane, shrunk by `offset` on both sides: only there can
// it lie on a segment from the point to the emitter. Returns the corners kept in `out`.
int blockerInSlab(const Vec3* in, int count, const Vec3& emitterNormal, double height,
  double offset, Vec3* low, Vec3* out)
{
  // h(y) = height + dot(emitterNormal, y) is the distance of y in front of the emitter.
  const double lo = offset, hi = height - offset;
  bool allLow = true, allHigh = true, aboveLow = true, belowHigh = true;
  for (int k = 0; k < count; ++k)
  {
    const double along = dot(emitterNormal, in[k]);
    const double h = height + along;
    allLow = allLow && h <= lo;
    allHigh = allHigh && h >= hi;
    // what the two clips below test, so that skipping one changes nothing
    aboveLow = aboveLow && along + (height - lo) >= 0;
    belowHigh = belowHigh && -along + (hi - height) >= 0;
  }
  if (allLow || allHigh)
  {
    return 0;
  }
  if (aboveLow && belowHigh)
  {
    std::copy(in, in + count, out); // wholly between the planes: most blockers
    return count;
  }
  // Across one plane only, the usual case: a box standing on the receiver or on the
  // emitter. The other plane's clip would keep every corner: for the low plane, clipped
  // first, that is a copy, bit for bit; for the high one it would read the corners the
  // low clip made, which lie between corners below it and stay below it but for
  // rounding in a slab thinner than a few offsets.
  if (aboveLow)
  {
    return clipConvexPolygon(in, count, -emitterNormal, hi - height, out, MaxCorners);
  }
  if (belowHigh)
  {
    return clipConvexPolygon(in, count, emitterNormal, height - lo, out, MaxCorners);
  }
  const int kept = clipConvexPolygon(in, count, emitterNormal, height - lo, low, MaxCorners);
  return clipConvexPolygon(low, kept, -emitterNormal, hi - height, out, MaxCorners);
}

// The point's planes through the origin and each edge of the convex polygon `a`,
// oriented so that the polygon's cone is where all are >= 0.
void edgePlanes(const Vec3* a, int count, Vec3* planes)
{
  Vec3 inside;
  for (int i = 0; i < count; ++i)
  {
    inside += a[i];
  }
  for (int i = 0; i < count; ++i)
  {
    const Vec3 v = cross(a[i], a[i + 1 == count ? 0 : i + 1]);
    planes[i] = dot(v, inside) < 0 ? -v : v;
  }
}

// Blocker b's shadow from x: its part in the slab between x's plane and the emitter's
// (blockerInSlab, `height` x's above the emitter) and inside the `edgeCount` planes
// `edges` through x (the emitter's cone), projected from x onto the plane
// dot(plane, y) + depth = 0 (relative to x). Returns its corners (in `shadow`, the
// workspace's), or 0 where it has none there.
int blockerShadow(const BlockerPolygons& blockers, int b, const Vec3& x, const Vec3& emitterNormal,
  double height, double offset, const Vec3* edges, int edgeCount, const Vec3& plane, double depth,
  ClipWorkspace& w, const Vec3*& shadow)
{
  Vec3* p = w.blocker;
  const int first = blockers.starts[b];
  const int corners = blockers.starts[b + 1] - first;
  for (int j = 0; j < corners; ++j)
  {
    p[j] = blockers.corners[first + j] - x;
  }
  // A blocker whose plane passes (nearly) through the point hides nothing (as in the
  // fragments' cut).
  if (!(std::fabs(dot(blockers.normals[b], p[0])) > offset))
  {
    return 0;
  }
  int kept = blockerInSlab(p, corners, emitterNormal, height, offset, w.low, w.rest[0]);
  int buffer = 0;
  for (int i = 0; i < edgeCount && kept >= 3; ++i)
  {
    kept = clipConvexPolygon(w.rest[buffer], kept, edges[i], 0, w.rest[1 - buffer], MaxCorners);
    buffer = 1 - buffer;
  }
  if (kept < 3)
  {
    return 0;
  }
  Vec3* out = w.rest[buffer];
  for (int j = 0; j < kept; ++j)
  {
    // In the slab and the emitter's cone a corner lies between the point and the
    // polygon's plane: the scale is finite and at least about 1.
    const double along = -dot(plane, out[j]);
    if (!(along > 0))
    {
      return 0;
    }
    out[j] = out[j] * (depth / along);
  }
  shadow = out;
  return kept;
}

// The crowded point's cut: each blocker's part in the slab and in the emitter's cone
// from the point, projected from the point onto the emitter's plane, is a shadow; the
// emitter less their union is what the point sees (ShadowUnion). `a` holds the emitter's
// corners relative to x; `height` is x's above its plane. Kept out of line: the common
// cut's inlining is the hot path's.
[[gnu::noinline]] double unionCutFactor(const Vec3* a, int count, const Vec3& emitterNormal,
  double height, const Vec3& x, const Vec3& n, const BlockerPolygons& blockers, double offset,
  ClipWorkspace& w)
{
  const int m = clipConvexPolygon(a, count, n, 0, w.hemisphere, MaxCorners);
  if (m == 0)
  {
    return 0; // wholly behind the point's tangent plane
  }
  edgePlanes(w.hemisphere, m, w.edges);
  // The shadows fall on the polygon's own plane, which a patch that is not quite planar
  // tilts from the patch's normal: projected onto the patch's plane they would move.
  Vec3 plane = areaVector(w.hemisphere, m);
  plane = plane / (dot(plane, emitterNormal) < 0 ? -length(plane) : length(plane));
  const double depth = -dot(plane, w.hemisphere[0]);
  w.shadows.begin(w.hemisphere, m, plane);
  int shadows = 0;
  for (int b = 0; b < blockers.size(); ++b)
  {
    const Vec3* shadow = nullptr;
    if (const int kept = blockerShadow(blockers, b, x, emitterNormal, height, offset, w.edges, m, plane, depth, w, shadow))
    {
      w.shadows.addShadow(shadow, kept);
      ++shadows;
    }
  }
  return shadows == 0 ? pointToConvexPolygon(n, a, count, emitterNormal) : w.shadows.visibleFactor(n);
}

struct FoundSilhouettes
{
  int blockers = 0; ///< the blockers the silhouettes stand for
  int solids = 0;   ///< the solids cut by their silhouettes
};
// The cut of `solid` by the emitter's plane, from the workspace's recent ones. A function
// of its key alone, so which thread cut which plane before changes nothing.
const SolidClip& solidClip(const ConvexSolid& solid, const Vec3& normal, double planeOffset,
  double margin, ClipWorkspace& w)
{
  for (const SolidClip& c : w.solidClips)
  {
    if (c.solid == &solid && c.offset == planeOffset && c.normal == normal && c.margin == margin)
    {
      return c;
    }
  }
  SolidClip& c = w.solidClips[std::size_t(w.nextSolidClip)];
  w.nextSolidClip = (w.nextSolidClip + 1) % int(std::size(w.solidClips));
  c.solid = &solid;
  c.margin = margin;
  clipSolid(solid, normal, planeOffset, margin, c);
  return c;
}

// The closed convex solids among the blockers, each cut as its silhouette's cone, which
// hides what its faces hide together: the whole solid's where its box lies in front of the
// emitter's plane by more than the offset, else the silhouette of its part in front
// (SolidClip), unless a vertex lies within the offset of that plane. Records them in the
// workspace.
FoundSilhouettes findSilhouettes(const BlockerPolygons& blockers, const Vec3& emitterNormal,
  double emitterOffset, double height, const Vec3& x, double offset, ClipWorkspace& w)
{
  w.silhouetteSolid.clear();
  w.silhouetteStart.clear();
  w.silhouetteCount.clear();
  FoundSilhouettes found;
  if (blockers.silhouetted == 0)
  {
    return found;
  }
  w.silhouetteCovers.assign(std::size_t(blockers.size()), 0);
  // The planes' buffer only grows: resizing it down and up again would zero it each time.
  std::size_t used = 0;
  const std::vector<ConvexSolid>& solids = blockers.convexSolids->solids;
  for (int b = 0; b < blockers.size(); ++b)
  {
    const int id = blockers.convex[b];
    if (id < 0 || solids[id].creaseGraph.empty())
    {
      continue;
    }
    std::size_t k = 0;
    while (k < w.silhouetteSolid.size() && w.silhouetteSolid[k] != id)
    {
      ++k;
    }
    if (k == w.silhouetteSolid.size())
    {
      const ConvexSolid& solid = solids[id];
      // Heights above the emitter's plane: a ray from x to the emitter ends there, so a
      // solid that reaches beyond it is cut by it first. Above x's own level the solid
      // needs nothing: a ray going down to the emitter meets it below x or not at all.
      double lowest = std::numeric_limits<double>::infinity();
      for (int c = 0; c < 8; ++c)
      {
        lowest = std::min(lowest, height + dot(emitterNormal, solid.box.corner(c) - x));
      }
      const std::size_t start = used;
      int count = -1;
      // Wholly at or behind x's level it hides nothing, and its faces, left out of the
      // slab, cost nothing: its cone would only cut the emitter into pieces.
      const SolidClip* clip = lowest < height - offset && !(lowest > offset)
        ? &solidClip(solid, emitterNormal, emitterOffset, offset, w)
        : nullptr;
      if (lowest < height - offset && (!clip || clip->usable))
      {
        if (w.silhouette.size() < start + MaxSilhouettePlanes)
        {
          w.silhouette.resize(start + MaxSilhouettePlanes);
        }
        count = silhouettePlanes(
          solid, x, offset, w.silhouetteScratch, &w.silhouette[start], MaxSilhouettePlanes, clip);
        used += std::size_t(std::max(count, 0));
      }
      w.silhouetteSolid.push_back(id);
      w.silhouetteStart.push_back(int(start));
      w.silhouetteCount.push_back(count);
      found.solids += count >= 0 ? 1 : 0;
    }
    if (w.silhouetteCount[k] >= 0)
    {
      w.silhouetteCovers[std::size_t(b)] = 1;
      ++found.blockers;
    }
  }
  return found;
}

// Subtracts `cone` (a silhouette's, or a blocker's) from every fragment of the workspace;
// false when nothing is left.
bool subtractFromFragments(const Cone& cone, bool silhouette, ClipWorkspace& w)
{
  w.nextCorners.clear();
  w.nextFragments.clear();
  const int fragments = static_cast<int>(w.fragments.size()) - 1;
  for (int k = 0; k < fragments; ++k)
  {
    const Vec3* corners = &w.corners[w.fragments[k]];
    const int count = w.fragments[k + 1] - w.fragments[k];
    // A box's silhouette fits the fixed buffers as a blocker's cone does.
    if (silhouette && count + cone.count + 2 > MaxCorners)
    {
      subtractSilhouette(corners, count, cone, w, w.nextCorners, w.nextFragments);
    }
    else
    {
      subtractCone(corners, count, cone, w, w.nextCorners, w.nextFragments);
    }
  }
  w.nextFragments.push_back(static_cast<int>(w.nextCorners.size()));
  w.corners.swap(w.nextCorners);
  w.fragments.swap(w.nextFragments);
  return w.fragments.size() > 1;
}

// Cuts the solids found by findSilhouettes out of the fragments, each as one cone. False
// when nothing is left.
bool cutSilhouettes(ClipWorkspace& w)
{
  for (std::size_t k = 0; k < w.silhouetteSolid.size(); ++k)
  {
    if (w.silhouetteCount[k] < 0)
    {
      continue;
    }
    const Cone cone{ &w.silhouette[std::size_t(w.silhouetteStart[k])], w.silhouetteCount[k] };
    ++w.silhouetteCuts;
    if (!subtractFromFragments(cone, true, w))
    {
      return false;
    }
  }
  return true;
}

// The visible factor of one convex emitter polygon (scene coordinates) from x.
double visiblePolygonFactor(const Vec3* polygon, int count, const Vec3& emitterNormal,
  const Vec3& x, const Vec3& n, const BlockerPolygons& blockers, double offset, ClipWorkspace& w,
  CutMethod method)
{
  Vec3* a = w.emitter;
  Vec3 inside;
  for (int i = 0; i < count; ++i)
  {
    a[i] = polygon[i] - x;
    inside += a[i];
  }
  const double height = -dot(emitterNormal, a[0]); // of x in front of the emitter's plane
  if (!(height > 0))
  {
    return 0; // one-sided: nothing is sent backwards
  }
  assert(blockers.normals.size() == static_cast<std::size_t>(blockers.size()));
  const bool silhouettes = method == CutMethod::ByCount || method == CutMethod::Fragments;
  const FoundSilhouettes found =
    silhouettes ? findSilhouettes(blockers, emitterNormal, dot(emitterNormal, polygon[0]), height, x, offset, w)
                : FoundSilhouettes{};
  const int covered = found.blockers;
  // Each solid cut by its silhouette counts once; the others' faces are in the rest.
  const int cuts = blockers.size() - covered + found.solids;
  if (method == CutMethod::ShadowUnion || (method == CutMethod::ByCount && cuts > MaxFragmentCutBlockers))
  {
    return unionCutFactor(a, count, emitterNormal, height, x, n, blockers, offset, w);
  }
  w.corners.assign(a, a + count);
  w.fragments.assign({ 0, count });
  if (covered > 0 && !cutSilhouettes(w))
  {
    return 0; // the whole polygon is hidden
  }
  // The point's own little shaft: the planes through x and the emitter's edges. A blocker
  // wholly outside one of them cannot hide any of it; most are dropped here, for a few
  // dot products, before any clipping.
  Vec3* view = w.view;
  for (int i = 0; i < count; ++i)
  {
    const Vec3 v = cross(a[i], a[i + 1 == count ? 0 : i + 1]);
    view[i] = dot(v, inside) < 0 ? -v : v; // inside: dot >= 0
  }
  Vec3* p = w.blocker;
  Cone cone{ w.cone };
  for (int b = 0; b < blockers.size(); ++b)
  {
    if (covered > 0 && w.silhouetteCovers[std::size_t(b)])
    {
      continue; // cut with its solid's silhouette
    }
    const int first = blockers.starts[b];
    const int corners = blockers.starts[b + 1] - first;
    for (int j = 0; j < corners; ++j)
    {
      p[j] = blockers.corners[first + j] - x;
    }
    // A blocker whose plane passes (nearly) through the point hides only a set of measure
    // zero; its edge planes would not bound a proper cone. The plane is the whole
    // polygon's, computed once (BlockerPolygons::normals): from the first three corners
    // of the slab-clipped piece, which the clip can leave nearly collinear, it pointed
    // anywhere (a wall through a receiver's corner hid the whole emitter from it).
    if (!(std::fabs(dot(blockers.normals[b], p[0])) > offset))
    {
      continue;
    }
    bool away = false;
    for (int i = 0; i < count && !away; ++i)
    {
      away = true;
      for (int j = 0; j < corners && away; ++j)
      {
        away = dot(view[i], p[j]) < 0;
      }
    }
    Vec3* clipped = w.clipped;
    const int kept =
      away ? 0 : blockerInSlab(p, corners, emitterNormal, height, offset, w.low, clipped);
    if (kept < 3 || !makeCone(clipped, kept, cone))
    {
      continue;
    }
    if (!subtractFromFragments(cone, false, w))
    {
      return 0; // the whole polygon is hidden
    }
  }
  double f = 0;
  const int fragments = static_cast<int>(w.fragments.size()) - 1;
  for (int k = 0; k < fragments; ++k)
  {
    f += pointToConvexPolygon(
      n, &w.corners[w.fragments[k]], w.fragments[k + 1] - w.fragments[k], emitterNormal);
  }
  return f;
}

} // namespace

void BlockerPolygons::clear()
{
  corners.clear();
  starts.assign(1, 0);
  normals.clear();
  solids.clear();
  convex.clear();
  firstFace = 0;
  convexSolids = nullptr;
  silhouetted = 0;
}

void BlockerPolygons::add(const Vec3* polygon, int count, int solid, int convexSolid)
{
  corners.insert(corners.end(), polygon, polygon + count);
  starts.push_back(static_cast<int>(corners.size()));
  const Vec3 area = areaVector(polygon, count);
  const double len = length(area);
  normals.push_back(len > 0 ? area / len : Vec3());
  solids.push_back(solid);
  convex.push_back(convexSolid);
  silhouetted += hasSilhouette(convexSolid) ? 1 : 0;
}

void BlockerPolygons::add(const BlockerPolygons& from, int b)
{
  const Vec3* polygon = from.corners.data();
  corners.insert(corners.end(), polygon + from.starts[b], polygon + from.starts[b + 1]);
  starts.push_back(static_cast<int>(corners.size()));
  normals.push_back(from.normals[b]);
  solids.push_back(from.solids[b]);
  convex.push_back(from.convex[b]);
  convexSolids = from.convexSolids;
  silhouetted += hasSilhouette(from.convex[b]) ? 1 : 0;
}

bool BlockerPolygons::hasSilhouette(int convexSolid) const
{
  return convexSolid >= 0 && convexSolids && !convexSolids->solids[std::size_t(convexSolid)].creaseGraph.empty();
}

void gatherBlockerPolygons(const Scene& scene, const std::vector<int>& triangles, int emitter,
  std::vector<int>& sorted, BlockerPolygons& out, const ConvexSolids* convex)
{
  out.clear();
  out.convexSolids = convex;
  sorted.assign(triangles.begin(), triangles.end());
  std::sort(sorted.begin(), sorted.end());
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  // A patch's triangles are consecutive ids: a run of the patch's full count is all of it.
  const PlanarFaces& faces = scene.planarFaces();
  const ClosedSolids& solids = scene.closedSolids();
  const int emitterFace = faces.faceOfPatch[emitter];
  const std::size_t size = sorted.size();
  for (std::size_t i = 0; i < size;)
  {
    const int patch = scene.triangles()[sorted[i]].patch;
    std::size_t j = i;
    while (j < size && scene.triangles()[sorted[j]].patch == patch)
    {
      ++j;
    }
    int count = 0;
    const Vec3* outline = scene.outline(patch, count);
    const int face = faces.faceOfPatch[patch];
    if (patch == emitter || (face >= 0 && face == emitterFace))
    {
      // the emitter does not hide itself, nor does its own plane
    }
    else if (face >= 0)
    {
      sorted.push_back(face); // the whole face, once, below
    }
    else if (outline && static_cast<int>(j - i) == scene.patches()[patch].triangleCount)
    {
      out.add(outline, count, solids.solidOfPatch[patch], convex ? convex->solidOfPatch[patch] : -1);
    }
    else
    {
      for (std::size_t k = i; k < j; ++k)
      {
        const Vec3 corners[3] = { scene.vertex(sorted[k], 0), scene.vertex(sorted[k], 1),
          scene.vertex(sorted[k], 2) };
        out.add(corners, 3, solids.solidOfPatch[patch], convex ? convex->solidOfPatch[patch] : -1);
      }
    }
    i = j;
  }
  // Faces after the lone patches, each once however many of its patches the list holds.
  out.firstFace = out.size();
  std::sort(sorted.begin() + size, sorted.end());
  const auto last = std::unique(sorted.begin() + size, sorted.end());
  for (auto f = sorted.begin() + size; f != last; ++f)
  {
    int count = 0;
    const Vec3* outline = faces.outline(*f, count);
    out.add(outline, count, solids.solidOfFace[*f], convex ? convex->solidOfFace[*f] : -1);
  }
}

void orderLargestFirst(BlockerPolygons& polygons, const Vec3& viewpoint,
  std::vector<std::pair<double, int>>& order, BlockerPolygons& spare)
{
  order.clear();
  for (int b = 0; b < polygons.size(); ++b)
  {
    const Vec3* polygon = &polygons.corners[polygons.starts[b]];
    const int count = polygons.starts[b + 1] - polygons.starts[b];
    Vec3 centre;
    for (int k = 0; k < count; ++k)
    {
      centre += polygon[k];
    }
    const Vec3 away = centre / count - viewpoint;
    // Negated: sorted ascending, the largest come first; the index breaks ties. A key
    // that overflows to NaN (corners past 1e154) goes last: NaN would break the sort.
    const double key = -length(areaVector(polygon, count)) / std::max(dot(away, away), 1e-300);
    order.emplace_back(std::isnan(key) ? 0.0 : key, b);
  }
  std::sort(order.begin(), order.end());
  spare.clear();
  for (const auto& o : order)
  {
    spare.add(polygons, o.second);
  }
  std::swap(polygons, spare);
}

double pointToPatch(const Scene& scene, int emitter, const Vec3& x, const Vec3& n)
{
  const Patch& e = scene.patches()[emitter];
  double f = 0;
  for (int t = e.firstTriangle; t < e.firstTriangle + e.triangleCount; ++t)
  {
    f += pointToTriangle(x, n, scene.vertex(t, 0), scene.vertex(t, 1), scene.vertex(t, 2), e.normal);
  }
  return f;
}

namespace
{

// Triangles of a patch with a boundary past which a point's cut takes the boundary for
// what no shadow reaches: below it the triangles are cut one by one, as any patch's.
constexpr int MinTrianglesForBoundaryCut = 8;

// Corners of a boundary's clip to a group of shadows' extent past which the union over it
// costs more than cutting the triangles (the union is quadratic in the edges a line
// across it meets: a comb's teeth).
constexpr int MaxUnionCorners = 256;

// Shadows past which they are one group (grouping them by their extents is quadratic).
constexpr int MaxShadowGroups = 16;

// A patch of many triangles with a boundary (Scene::boundary), wholly in front of x:
// what x sees of it is the boundary E less the union U of the blockers' shadows. Each
// shadow is the blocker's part in the slab between x's plane and the emitter's
// (blockerInSlab) and in the cone of the boundary's convex hull (Scene::cornerHull) from
// x, projected from x. The shadows are grouped so that the groups' extent boxes R_g on
// the emitter's plane do not overlap (two boxes at either end of a comb are two groups),
// and each group's union U_g lies in its R_g, so
//   F(E - U) = F(E) - sum_g [ F(E in R_g) - F((E in R_g) - U_g) ]:
// the boundary's contour, less those of its clips to the R_g, plus the union cut
// (ShadowUnion) of each clip alone. A clip to R_g (Sutherland-Hodgman, which for a
// concave polygon leaves pairs of opposite edges along R_g's sides, whose terms cancel)
// keeps the union's input to the edges near the shadows. Cut triangle by triangle, a
// comb's long fan triangles all met a small box's shadow, and the union over a whole
// comb of hundreds of teeth is quadratic in them. Returns false, with nothing done, where
// the boundary reaches behind x's plane (the contours take no hemisphere clip), its hull
// has too many corners for the workspace, or a clip has more than MaxUnionCorners: the
// triangles are then cut one by one.
bool boundaryCutFactor(const Patch& e, const Vec3* boundary, int corners, const Vec3* hull,
  int hullCorners, const Vec3& x, const Vec3& n, const BlockerPolygons& blockers, double offset,
  ClipWorkspace& w, double& factor)
{
  if (hullCorners > MaxCorners - 2)
  {
    return false;
  }
  std::vector<Vec3>& ring = w.ring;
  ring.resize(std::size_t(corners));
  for (int i = 0; i < corners; ++i)
  {
    ring[std::size_t(i)] = boundary[i] - x;
    if (!(dot(n, ring[std::size_t(i)]) >= 0))
    {
      return false;
    }
  }
  const double height = -dot(e.normal, ring[0]); // of x in front of the emitter's plane
  if (!(height > 0))
  {
    factor = 0; // one-sided: nothing is sent backwards
    return true;
  }
  for (int i = 0; i < hullCorners; ++i)
  {
    w.hemisphere[i] = hull[i] - x;
  }
  edgePlanes(w.hemisphere, hullCorners, w.edges);
  // The emitter plane's frame: any unit vector in it, and the one across.
  const Vec3 seed = std::fabs(e.normal.x) < 0.6 ? Vec3{ 1, 0, 0 } : Vec3{ 0, 1, 0 };
  const Vec3 u = normalize(cross(e.normal, seed)), v = cross(e.normal, u);
  w.shadowCorners.clear();
  w.shadowStarts.assign(1, 0);
  w.shadowBoxes.clear();
  for (int b = 0; b < blockers.size(); ++b)
  {
    const Vec3* shadow = nullptr;
    const int kept = blockerShadow(blockers, b, x, e.normal, height, offset, w.edges, hullCorners, e.normal, height, w, shadow);
    if (kept == 0)
    {
      continue;
    }
    std::array<double, 4> box = { std::numeric_limits<double>::infinity(),
      std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
      -std::numeric_limits<double>::infinity() };
    for (int j = 0; j < kept; ++j)
    {
      w.shadowCorners.push_back(shadow[j]);
      const double at[2] = { dot(u, shadow[j]), dot(v, shadow[j]) };
      for (int k = 0; k < 2; ++k)
      {
        box[k] = std::min(box[k], at[k]);
        box[2 + k] = std::max(box[2 + k], at[k]);
      }
    }
    w.shadowStarts.push_back(static_cast<int>(w.shadowCorners.size()));
    w.shadowBoxes.push_back(box);
  }
  const int shadows = static_cast<int>(w.shadowBoxes.size());
  const double whole = contourSum(n, ring.data(), corners);
  if (shadows == 0)
  {
    factor = std::fabs(whole);
    return true;
  }
  // Groups: each shadow its own, merged while two groups' extents overlap (one group
  // past MaxShadowGroups shadows).
  std::vector<int>& group = w.shadowGroup;
  std::vector<std::array<double, 4>>& extent = w.groupBoxes;
  group.resize(std::size_t(shadows));
  extent.clear();
  for (int s = 0; s < shadows; ++s)
  {
    group[std::size_t(s)] = shadows > MaxShadowGroups ? 0 : s;
    if (s == 0 || shadows <= MaxShadowGroups)
    {
      extent.push_back(w.shadowBoxes[std::size_t(s)]);
    }
    else
    {
      std::array<double, 4>& all = extent[0];
      const std::array<double, 4>& box = w.shadowBoxes[std::size_t(s)];
      all = { std::min(all[0], box[0]), std::min(all[1], box[1]), std::max(all[2], box[2]), std::max(all[3], box[3]) };
    }
  }
  auto overlap = [](const std::array<double, 4>& a, const std::array<double, 4>& b) {
    return a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3];
  };
  for (bool merged = true; merged;)
  {
    merged = false;
    for (std::size_t i = 0; i < extent.size() && !merged; ++i)
    {
      for (std::size_t j = i + 1; j < extent.size() && !merged; ++j)
      {
        if (!overlap(extent[i], extent[j]))
        {
          continue;
        }
        extent[i] = { std::min(extent[i][0], extent[j][0]), std::min(extent[i][1], extent[j][1]),
          std::max(extent[i][2], extent[j][2]), std::max(extent[i][3], extent[j][3]) };
        extent.erase(extent.begin() + std::ptrdiff_t(j));
        for (int& g : group)
        {
          g = g == int(j) ? int(i) : g > int(j) ? g - 1 : g;
        }
        merged = true;
      }
    }
  }
  // Each group: E in R_g by four half-plane clips, each adding at most a corner a
  // crossing; its contour out, its union cut in.
  const double sign = whole < 0 ? -1.0 : 1.0; // the contours follow the boundary's winding
  double visible = sign * whole;
  for (std::size_t g = 0; g < extent.size(); ++g)
  {
    const std::array<double, 4>& r = extent[g];
    const Vec3 sides[4] = { u, v, -u, -v };
    const double limits[4] = { -r[0], -r[1], r[2], r[3] };
    int kept = corners;
    const std::vector<Vec3>* from = &ring;
    for (int k = 0; k < 4 && kept >= 3; ++k)
    {
      std::vector<Vec3>& to = w.inExtent[k & 1];
      to.resize(std::size_t(2 * kept + 2));
      kept = clipConvexPolygon(from->data(), kept, sides[k], limits[k], to.data(), static_cast<int>(to.size()));
      from = &to;
    }
    if (kept < 3)
    {
      continue; // the group's shadows fall beside the boundary
    }
    if (kept > MaxUnionCorners)
    {
      return false;
    }
    w.shadows.begin(from->data(), kept, e.normal);
    for (int s = 0; s < shadows; ++s)
    {
      if (group[std::size_t(s)] == int(g))
      {
        w.shadows.addShadow(&w.shadowCorners[std::size_t(w.shadowStarts[s])], w.shadowStarts[s + 1] - w.shadowStarts[s]);
      }
    }
    visible += w.shadows.visibleFactor(n) - sign * contourSum(n, from->data(), kept);
  }
  factor = std::max(0.0, visible);
  return true;
}

} // namespace

double visiblePointToPatch(const Scene& scene, int emitter, const Vec3& x, const Vec3& n,
  const BlockerPolygons& blockers, double offset, ClipWorkspace& w, CutMethod method)
{
  const Patch& e = scene.patches()[emitter];
  int count = 0;
  if (const Vec3* outline = scene.outline(emitter, count))
  {
    return visiblePolygonFactor(outline, count, e.normal, x, n, blockers, offset, w, method);
  }
  int hullCorners = 0;
  const Vec3* boundary = scene.boundary(emitter, count);
  const Vec3* hull = scene.cornerHull(emitter, hullCorners);
  double f = 0;
  if (boundary != nullptr && e.triangleCount > MinTrianglesForBoundaryCut &&
    method != CutMethod::FaceByFace && method != CutMethod::Fragments &&
    boundaryCutFactor(e, boundary, count, hull, hullCorners, x, n, blockers, offset, w, f))
  {
    return f;
  }
  for (int t = e.firstTriangle; t < e.firstTriangle + e.triangleCount; ++t)
  {
    const Vec3 corners[3] = { scene.vertex(t, 0), scene.vertex(t, 1), scene.vertex(t, 2) };
    f += visiblePolygonFactor(corners, 3, e.normal, x, n, blockers, offset, w, method);
  }
  return f;
}

} // namespace sr
