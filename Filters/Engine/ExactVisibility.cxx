#include "ExactVisibility.h"

#include "ConvexClip.h"
#include "FormFactor.h"
#include "Scene.h"

#include <cmath>

namespace sr
{
namespace
{

constexpr int MaxFragmentCorners = 60; // pointToConvexPolygon takes up to 64

// clipConvexPolygon on growable buffers: keeps dot(normal, y) + d >= 0 of `in` in `out`.
void clipKeep(const std::vector<Vec3>& in, const Vec3& normal, double d, std::vector<Vec3>& out)
{
  // Twice the corners: room for what rounding can add to a nearly flat fragment.
  out.resize(2 * in.size() + 2);
  out.resize(clipConvexPolygon(in.data(), static_cast<int>(in.size()), normal, d, out.data(),
    static_cast<int>(out.size())));
}

// The cone of directions a blocker hides from the origin: unit normals of the planes
// through the origin and each edge, oriented so that the cone is where all are negative.
struct Cone
{
  Vec3 planes[8];
  int count = 0;
};

bool makeCone(const std::vector<Vec3>& blocker, double offset, Cone& cone)
{
  const int count = static_cast<int>(blocker.size());
  if (count < 3 || count > 8)
  {
    return false;
  }
  // A blocker whose plane passes (nearly) through the point hides only a set of measure
  // zero; its edge planes would not bound a proper cone.
  const Vec3 normal = normalize(cross(blocker[1] - blocker[0], blocker[2] - blocker[0]));
  if (!(std::fabs(dot(normal, blocker[0])) > offset))
  {
    return false;
  }
  Vec3 centre;
  for (const Vec3& p : blocker)
  {
    centre += p;
  }
  centre = centre / count;
  cone.count = 0;
  for (int k = 0; k < count; ++k)
  {
    Vec3 c = cross(blocker[k], blocker[(k + 1) % count]);
    const double len = length(c);
    if (!(len > 0))
    {
      continue; // an edge seen end-on bounds nothing
    }
    c = c / len;
    cone.planes[cone.count++] = dot(c, centre) > 0 ? -c : c;
  }
  return cone.count >= 3;
}

// Where the convex fragment lies against one cone plane: +1 wholly outside the cone's
// half-space, -1 wholly inside it, 0 across.
int side(const Vec3* corners, int count, const Vec3& plane)
{
  bool out = false, in = false;
  for (int i = 0; i < count; ++i)
  {
    const double d = dot(plane, corners[i]);
    out = out || d > 0;
    in = in || d < 0;
  }
  return in ? (out ? 0 : -1) : 1;
}

// Cuts the cone out of one fragment: the pieces outside the cone are appended to `out`
// (corners) and `outStarts` (fragment starts); the piece inside is dropped.
void subtractCone(const Vec3* corners, int count, const Cone& cone, ClipWorkspace& w,
  std::vector<Vec3>& out, std::vector<int>& outStarts)
{
  for (int k = 0; k < cone.count; ++k)
  {
    if (side(corners, count, cone.planes[k]) > 0)
    {
      // Wholly outside one plane: the cone misses this fragment.
      outStarts.push_back(static_cast<int>(out.size()));
      out.insert(out.end(), corners, corners + count);
      return;
    }
  }
  std::vector<Vec3>& rest = w.scratchA;
  std::vector<Vec3>& piece = w.scratchB;
  rest.assign(corners, corners + count);
  for (int k = 0; k < cone.count && !rest.empty(); ++k)
  {
    const Vec3& plane = cone.planes[k];
    clipKeep(rest, plane, 0, piece); // the part outside this plane is visible
    if (!piece.empty() && static_cast<int>(piece.size()) <= MaxFragmentCorners)
    {
      outStarts.push_back(static_cast<int>(out.size()));
      out.insert(out.end(), piece.begin(), piece.end());
    }
    clipKeep(rest, -plane, 0, piece); // the rest goes on to the next plane
    rest.swap(piece);
  }
  // What is left lies inside every plane: hidden.
}

// Clips a blocker triangle (relative to the point) to the slab between the emitter's
// plane and the point's parallel plane, shrunk by `offset` on both sides: only there can
// it lie on a segment from the point to the emitter.
bool blockerInSlab(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& emitterNormal,
  double height, double offset, ClipWorkspace& w, std::vector<Vec3>& out)
{
  // h(y) = height + dot(emitterNormal, y) is the distance of y in front of the emitter.
  const double ha = height + dot(emitterNormal, a), hb = height + dot(emitterNormal, b),
               hc = height + dot(emitterNormal, c);
  const double lo = offset, hi = height - offset;
  if ((ha <= lo && hb <= lo && hc <= lo) || (ha >= hi && hb >= hi && hc >= hi))
  {
    return false;
  }
  w.scratchA.assign({ a, b, c });
  clipKeep(w.scratchA, emitterNormal, height - lo, w.scratchB); // h >= lo
  clipKeep(w.scratchB, -emitterNormal, hi - height, out);       // h <= hi
  return out.size() >= 3;
}

} // namespace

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

double visiblePointToPatch(const Scene& scene, int emitter, const Vec3& x, const Vec3& n,
  const std::vector<int>& blockers, double offset, ClipWorkspace& w)
{
  const Patch& e = scene.patches()[emitter];
  std::vector<Vec3>& blocker = w.blocker;
  double f = 0;
  for (int t = e.firstTriangle; t < e.firstTriangle + e.triangleCount; ++t)
  {
    const Vec3 a = scene.vertex(t, 0) - x, b = scene.vertex(t, 1) - x, c = scene.vertex(t, 2) - x;
    const double height = -dot(e.normal, a); // of x in front of the emitter's plane
    if (!(height > 0))
    {
      continue; // one-sided: nothing is sent backwards
    }
    w.corners.assign({ a, b, c });
    w.fragments.assign({ 0, 3 });
    // The point's own little shaft: the planes through x and the emitter triangle's edges.
    // A blocker wholly outside one of them cannot hide any of it; most are dropped here,
    // for nine dot products, before any clipping.
    Vec3 view[3] = { cross(a, b), cross(b, c), cross(c, a) };
    const Vec3 inside = a + b + c;
    for (Vec3& v : view)
    {
      v = dot(v, inside) < 0 ? -v : v; // inside: dot >= 0
    }
    for (const int id : blockers)
    {
      if (scene.triangles()[id].patch == emitter)
      {
        continue;
      }
      const Vec3 p = scene.vertex(id, 0) - x, q = scene.vertex(id, 1) - x, r = scene.vertex(id, 2) - x;
      bool away = false;
      for (const Vec3& v : view)
      {
        away = away || (dot(v, p) < 0 && dot(v, q) < 0 && dot(v, r) < 0);
      }
      if (away || !blockerInSlab(p, q, r, e.normal, height, offset, w, blocker))
      {
        continue;
      }
      Cone cone;
      if (!makeCone(blocker, offset, cone))
      {
        continue;
      }
      w.nextCorners.clear();
      w.nextFragments.clear();
      const int fragments = static_cast<int>(w.fragments.size()) - 1;
      for (int k = 0; k < fragments; ++k)
      {
        subtractCone(&w.corners[w.fragments[k]], w.fragments[k + 1] - w.fragments[k], cone, w,
          w.nextCorners, w.nextFragments);
      }
      w.nextFragments.push_back(static_cast<int>(w.nextCorners.size()));
      w.corners.swap(w.nextCorners);
      w.fragments.swap(w.nextFragments);
      if (w.fragments.size() == 1)
      {
        break; // the whole triangle is hidden
      }
    }
    const int fragments = static_cast<int>(w.fragments.size()) - 1;
    for (int k = 0; k < fragments; ++k)
    {
      f += pointToConvexPolygon(
        n, &w.corners[w.fragments[k]], w.fragments[k + 1] - w.fragments[k], e.normal);
    }
  }
  return f;
}

} // namespace sr
