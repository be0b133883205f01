#include "transport/IntegratedSide.h"

#include <algorithm>
#include <cmath>

namespace sr
{
namespace
{

// A lower bound on the distance from triangle t to patch p: the larger of the gap
// between their boxes and the gap between the triangle and the patch's plane (zero when
// the triangle reaches through it).
double boxGapToPatch(const Scene& scene, int t, const Patch& p)
{
  Box box;
  double lo = 1e300, hi = -1e300;
  for (int c = 0; c < 3; ++c)
  {
    const Vec3& v = scene.vertex(t, c);
    box.expand(v);
    const double h = dot(p.normal, v - p.centroid);
    lo = std::min(lo, h);
    hi = std::max(hi, h);
  }
  const double plane = lo > 0 ? lo : (hi < 0 ? -hi : 0.0);
  const Vec3 apart = vmax(vmax(p.box.lo - box.hi, box.lo - p.box.hi), Vec3(0, 0, 0));
  return std::max(plane, length(apart));
}

// The gap between two convex point sets along `axis` (any length), if larger than
// `best`; else `best`.
double widerGap(const Vec3& axis, const Vec3* a, int na, const Vec3* b, int nb, double best)
{
  double aLo = 1e300, aHi = -1e300, bLo = 1e300, bHi = -1e300;
  for (int k = 0; k < na; ++k)
  {
    const double d = dot(axis, a[k]);
    aLo = std::min(aLo, d);
    aHi = std::max(aHi, d);
  }
  for (int k = 0; k < nb; ++k)
  {
    const double d = dot(axis, b[k]);
    bLo = std::min(bLo, d);
    bHi = std::max(bHi, d);
  }
  const double gap = std::max(aLo - bHi, bLo - aHi);
  if (!(gap > 0))
  {
    return best;
  }
  const double len2 = dot(axis, axis);
  return gap * gap > best * best * len2 ? gap / std::sqrt(len2) : best;
}

// The same bound, tightened by more separating directions where the patch is one convex
// polygon: the triangle's plane, and the crosses of either's edges with the other's
// edges and plane. Every direction's gap bounds the distance from below; these find it
// between two polygons but for corner to corner. A block standing 6 mm beside a floor
// patch's corner has a box gap of 0: by that alone its shadow would count as a contact
// on the floor.
double gapToPatch(const Scene& scene, int t, int patch)
{
  const Patch& p = scene.patches()[patch];
  double best = boxGapToPatch(scene, t, p);
  int count = 0;
  const Vec3* outline = scene.outline(patch, count);
  if (!outline || best > scene.selfHitOffset())
  {
    // Apart already (beyond the offset that gaps are floored at: rounding leaves about
    // 1e-16 where a turned scene's block stands beside the patch), or no single polygon
    // to take edges from.
    return best;
  }
  const Vec3 tri[3] = { scene.vertex(t, 0), scene.vertex(t, 1), scene.vertex(t, 2) };
  const Vec3 normal = cross(tri[1] - tri[0], tri[2] - tri[0]);
  best = widerGap(normal, tri, 3, outline, count, best);
  for (int i = 0; i < 3; ++i)
  {
    const Vec3 edge = tri[(i + 1) % 3] - tri[i];
    best = widerGap(cross(p.normal, edge), tri, 3, outline, count, best);
    for (int j = 0; j < count; ++j)
    {
      const Vec3 other = outline[(j + 1) % count] - outline[j];
      best = widerGap(cross(edge, other), tri, 3, outline, count, best);
      if (i == 0)
      {
        best = widerGap(cross(normal, other), tri, 3, outline, count, best);
      }
    }
  }
  return best;
}

} // namespace

int IntegratedSide::byArea(int a, int b) const
{
  const double areaA = TheScene.patches()[a].area, areaB = TheScene.patches()[b].area;
  if (areaA != areaB)
  {
    return areaA < areaB ? a : b;
  }
  return std::min(a, b);
}

PatchPair IntegratedSide::pair(int emitter, int receiver) const
{
  const int integrated = byArea(emitter, receiver);
  return patchPair(TheScene, integrated, integrated == emitter ? receiver : emitter);
}

bool IntegratedSide::softerShadowsOnTarget(const PatchPair& pair, const std::vector<int>& blockers) const
{
  // A blocker at distance d_s from side s and d_o from the other throws a penumbra on s
  // about size(o) d_s / d_o wide: it is this width, against s's own size, that the
  // receiver quadrature must resolve. A box resting 0.01 above a floor patch makes the
  // floor's shadows a hundred times sharper than the ceiling's, and the floor's points
  // miss the slit of light under it (a furnace row 2e-3 off, its estimate 1e-6). The
  // area rule stands unless the other side's sharpest shadow is four times softer.
  if (blockers.empty())
  {
    return false;
  }
  // Gaps below the self-hit offset (a blocker standing on a patch) count as that offset:
  // it follows the scene's size, so the ratios do not depend on the units.
  const double floor = TheScene.selfHitOffset();
  const bool cuts = !Contacts.empty();
  double onFrom = 1e300, onTo = 1e300;
  for (const int t : blockers)
  {
    const double dFrom = std::max(gapToPatch(TheScene, t, pair.integrated), floor);
    const double dTo = std::max(gapToPatch(TheScene, t, pair.target), floor);
    // A patch standing on a side meets it along contact lines, which the side's first
    // elements are cut along (ContactLines.h): its shadow there is resolved, not sharp.
    const int patch = TheScene.triangles()[t].patch;
    if (!cuts || !Contacts[pair.integrated].standsOnIt(patch))
    {
      onFrom = std::min(onFrom, dFrom / dTo);
    }
    if (!cuts || !Contacts[pair.target].standsOnIt(patch))
    {
      onTo = std::min(onTo, dTo / dFrom);
    }
  }
  const double sizes = std::sqrt(pair.to->area / pair.from->area);
  return onTo / sizes > 4.0 * onFrom * sizes;
}

} // namespace sr
