#include "scene/Enclosure.h"

#include "base/Box.h"
#include "scene/ClosedSolids.h"
#include "scene/Scene.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

namespace sr
{
namespace
{

constexpr double Pi = 3.14159265358979323846;
// Work bounds: a scene past them is not proven closed (the bound stays the plain one).
constexpr std::int64_t MaxTrianglePairs = 20000000;
constexpr std::int64_t MaxWindingTerms = 50000000;

using Corners = std::array<Vec3, 3>;

// Whether some separating axis puts more than `margin` between the two triangles: the
// normals, the edge crosses, and the in-plane edge normals (coplanar triangles). A gap
// along an axis is at most the distance, so "not separated" may also mean "apart by a
// little more than the margin": the proof then fails, which is safe.
bool separated(const Corners& a, const Corners& b, double margin)
{
  const Vec3 ea[3] = { a[1] - a[0], a[2] - a[1], a[0] - a[2] };
  const Vec3 eb[3] = { b[1] - b[0], b[2] - b[1], b[0] - b[2] };
  const Vec3 na = cross(ea[0], ea[1]), nb = cross(eb[0], eb[1]);
  auto apart = [&](const Vec3& axis) {
    const double len = length(axis);
    if (!(len > 1e-300))
    {
      return false;
    }
    const Vec3 u = axis * (1.0 / len);
    double loA = dot(a[0], u), hiA = loA, loB = dot(b[0], u), hiB = loB;
    for (int k = 1; k < 3; ++k)
    {
      loA = std::min(loA, dot(a[k], u));
      hiA = std::max(hiA, dot(a[k], u));
      loB = std::min(loB, dot(b[k], u));
      hiB = std::max(hiB, dot(b[k], u));
    }
    return loB > hiA + margin || loA > hiB + margin;
  };
  if (apart(na) || apart(nb))
  {
    return true;
  }
  for (int i = 0; i < 3; ++i)
  {
    if (apart(cross(na, ea[i])) || apart(cross(nb, eb[i])))
    {
      return true;
    }
    for (int j = 0; j < 3; ++j)
    {
      if (apart(cross(ea[i], eb[j])))
      {
        return true;
      }
    }
  }
  return false;
}

// The solid angle a triangle subtends at p, signed by its winding (Van Oosterom and
// Strackee, 1983): summed over a closed surface, 4 pi times its winding number at p.
double solidAngle(const Vec3& p, const Corners& t)
{
  const Vec3 x = t[0] - p, y = t[1] - p, z = t[2] - p;
  const double lx = length(x), ly = length(y), lz = length(z);
  const double num = dot(x, cross(y, z));
  const double den = lx * ly * lz + dot(x, y) * lz + dot(x, z) * ly + dot(y, z) * lx;
  return 2 * std::atan2(num, den);
}

struct Surfaces
{
  std::vector<std::vector<int>> triangles; ///< per component
  std::vector<Box> boxes;                  ///< per component
};

bool planarAndBlocking(const Scene& scene, EnclosureProof& proof)
{
  for (const Patch& p : scene.patches())
  {
    if (p.obstruction)
    {
      proof.reason = "an obstruction blocks light without receiving any";
      return false;
    }
    for (int t = p.firstTriangle; t < p.firstTriangle + p.triangleCount; ++t)
    {
      const Vec3 n = cross(scene.vertex(t, 1) - scene.vertex(t, 0), scene.vertex(t, 2) - scene.vertex(t, 0));
      const double len = length(n);
      if (len > 0 && dot(n, p.normal) < (1 - 1e-9) * len)
      {
        proof.reason = "a patch is not planar";
        return false;
      }
    }
  }
  return true;
}

// Every pair of surfaces apart by more than `margin`: boxes swept along x, then the
// triangles of each overlapping pair that reach the other's box.
bool surfacesApart(const Scene& scene, const Surfaces& s, double margin, EnclosureProof& proof)
{
  const int n = static_cast<int>(s.boxes.size());
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return s.boxes[a].lo.x < s.boxes[b].lo.x || (s.boxes[a].lo.x == s.boxes[b].lo.x && a < b);
  });
  std::int64_t pairs = 0;
  std::vector<int> nearA, nearB;
  for (int i = 0; i < n; ++i)
  {
    const int a = order[i];
    const Box boxA = s.boxes[a].padded(margin);
    for (int j = i + 1; j < n && s.boxes[order[j]].lo.x <= boxA.hi.x; ++j)
    {
      if (++pairs > MaxTrianglePairs)
      {
        proof.reason = "too many surfaces near one another to check within the work bound";
        return false;
      }
      const int b = order[j];
      const Box boxB = s.boxes[b].padded(margin);
      if (!boxA.overlaps(boxB))
      {
        continue;
      }
      auto near = [&](const std::vector<int>& tris, const Box& other, std::vector<int>& out) {
        out.clear();
        for (const int t : tris)
        {
          Box bt;
          for (int c = 0; c < 3; ++c)
          {
            bt.expand(scene.vertex(t, c));
          }
          if (bt.padded(margin).overlaps(other))
          {
            out.push_back(t);
          }
        }
      };
      near(s.triangles[a], boxB, nearA);
      near(s.triangles[b], boxA, nearB);
      pairs += std::int64_t(s.triangles[a].size() + s.triangles[b].size()) +
        std::int64_t(nearA.size()) * std::int64_t(nearB.size());
      if (pairs > MaxTrianglePairs)
      {
        proof.reason = "too many surfaces near one another to check within the work bound";
        return false;
      }
      for (const int ta : nearA)
      {
        const Corners ca{ scene.vertex(ta, 0), scene.vertex(ta, 1), scene.vertex(ta, 2) };
        for (const int tb : nearB)
        {
          const Corners cb{ scene.vertex(tb, 0), scene.vertex(tb, 1), scene.vertex(tb, 2) };
          if (!separated(ca, cb, margin))
          {
            proof.reason = "two closed surfaces touch or cross";
            return false;
          }
        }
      }
    }
  }
  return true;
}

// No surface crosses or touches itself away from its own edges: its triangles that share
// no corner, swept along x, are apart by more than `margin` (a pillar through the
// ceiling of a room it stands in is one closed surface, and the ceiling inside it sees
// nothing). Triangles that share a corner are a manifold's neighbours, taken as such.
bool surfaceApartFromItself(const Scene& scene, const std::vector<int>& triangles,
  const std::vector<int>& welded, double margin, std::int64_t& work, EnclosureProof& proof)
{
  struct Item
  {
    Box box;
    int t;
  };
  std::vector<Item> items;
  items.reserve(triangles.size());
  for (const int t : triangles)
  {
    Box b;
    for (int c = 0; c < 3; ++c)
    {
      b.expand(scene.vertex(t, c));
    }
    items.push_back({ b.padded(margin), t });
  }
  std::sort(items.begin(), items.end(), [](const Item& a, const Item& b) {
    return a.box.lo.x < b.box.lo.x || (a.box.lo.x == b.box.lo.x && a.t < b.t);
  });
  const std::vector<Triangle>& tri = scene.triangles();
  for (std::size_t i = 0; i < items.size(); ++i)
  {
    for (std::size_t j = i + 1; j < items.size() && items[j].box.lo.x <= items[i].box.hi.x; ++j)
    {
      if (++work > MaxTrianglePairs)
      {
        proof.reason = "too many surfaces near one another to check within the work bound";
        return false;
      }
      if (!items[i].box.overlaps(items[j].box))
      {
        continue;
      }
      const int a = items[i].t, b = items[j].t;
      bool shared = false;
      for (int u = 0; u < 3 && !shared; ++u)
      {
        for (int v = 0; v < 3 && !shared; ++v)
        {
          shared = welded[tri[a].v[u]] == welded[tri[b].v[v]];
        }
      }
      if (shared)
      {
        continue;
      }
      if (!separated({ scene.vertex(a, 0), scene.vertex(a, 1), scene.vertex(a, 2) },
            { scene.vertex(b, 0), scene.vertex(b, 1), scene.vertex(b, 2) }, margin))
      {
        proof.reason = "a closed surface touches or crosses itself";
        return false;
      }
    }
  }
  return true;
}

double windingNumber(const Scene& scene, const std::vector<int>& surface, const Vec3& p)
{
  double sum = 0;
  for (const int t : surface)
  {
    sum += solidAngle(p, { scene.vertex(t, 0), scene.vertex(t, 1), scene.vertex(t, 2) });
  }
  return sum / (4 * Pi);
}

// Surfaces that do not touch are each wholly inside or outside another: one vertex tells.
bool solidsInsideRoomOnly(const Scene& scene, const Surfaces& s, int room, EnclosureProof& proof)
{
  const int n = static_cast<int>(s.boxes.size());
  std::int64_t terms = 0;
  for (int k = 0; k < n; ++k)
  {
    if (k == room)
    {
      continue;
    }
    const Vec3 p = scene.vertex(s.triangles[k].front(), 0);
    terms += static_cast<std::int64_t>(s.triangles[room].size());
    if (terms > MaxWindingTerms)
    {
      proof.reason = "too many solids to check within the work bound";
      return false;
    }
    // The room faces inward: -1 inside it.
    if (!(windingNumber(scene, s.triangles[room], p) < -0.5))
    {
      proof.reason = "a solid lies outside the room";
      return false;
    }
    terms += n;
    for (int other = 0; other < n; ++other)
    {
      if (other == room || other == k || !s.boxes[other].contains(s.boxes[k]))
      {
        continue;
      }
      terms += static_cast<std::int64_t>(s.triangles[other].size());
      if (terms > MaxWindingTerms)
      {
        proof.reason = "too many solids to check within the work bound";
        return false;
      }
      if (windingNumber(scene, s.triangles[other], p) > 0.5)
      {
        proof.reason = "a solid lies inside another";
        return false;
      }
    }
  }
  return true;
}

} // namespace

EnclosureProof proveEnclosure(const Scene& scene)
{
  EnclosureProof proof;
  if (scene.patches().empty())
  {
    proof.reason = "no patches";
    return proof;
  }
  if (!planarAndBlocking(scene, proof))
  {
    return proof;
  }
  const SurfaceComponents components = surfaceComponents(scene);
  Surfaces s;
  s.triangles.resize(components.size());
  s.boxes.resize(components.size());
  for (int t = 0; t < static_cast<int>(components.ofTriangle.size()); ++t)
  {
    const int k = components.ofTriangle[t];
    s.triangles[k].push_back(t);
    for (int c = 0; c < 3; ++c)
    {
      s.boxes[k].expand(scene.vertex(t, c));
    }
  }
  int room = -1;
  for (int k = 0; k < components.size(); ++k)
  {
    if (!components.closed[k])
    {
      proof.reason = "a surface has an open edge (a gap, a T-junction or a flipped patch)";
      return proof;
    }
    // A closed surface of no volume (a sheet meshed on both sides) faces both ways, and
    // rounding gives its volume either sign: refused, as any volume within rounding.
    const double size = length(s.boxes[k].diagonal());
    if (!(std::fabs(components.volume[k]) > 1e-9 * size * size * size))
    {
      proof.reason = "a closed surface encloses no volume (a sheet meshed on both sides)";
      return proof;
    }
    if (components.volume[k] < 0)
    {
      if (room >= 0)
      {
        proof.reason = "more than one surface faces inward";
        return proof;
      }
      room = k;
    }
  }
  if (room < 0)
  {
    proof.reason = "no surface faces inward (nothing encloses the scene)";
    return proof;
  }
  // Touching within the self-hit offset is touching: there the transport itself takes
  // the two surfaces as one.
  const double margin = 4 * scene.selfHitOffset();
  std::int64_t work = 0;
  for (int k = 0; k < components.size(); ++k)
  {
    if (!surfaceApartFromItself(scene, s.triangles[k], components.welded, margin, work, proof))
    {
      return proof;
    }
  }
  if (!surfacesApart(scene, s, margin, proof) || !solidsInsideRoomOnly(scene, s, room, proof))
  {
    return proof;
  }
  proof.closed = true;
  return proof;
}

} // namespace sr
