#include "scene/ConvexSolids.h"

#include "base/ConvexClip.h"
#include "base/DisjointSets.h"
#include "scene/Bvh.h"
#include "scene/ClosedSolids.h"
#include "scene/PlanarFaces.h"
#include "scene/Scene.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <unordered_map>

namespace sr
{
namespace
{

struct EdgeUse
{
  int triangle[2] = { -1, -1 };
  int corner[2] = { -1, -1 }; ///< the edge runs from this corner to the next
  int uses = 0;
};

// Unit, or zero for a triangle of no area (it bounds nothing).
Vec3 triangleNormal(const Scene& scene, int t)
{
  const Vec3 n = cross(scene.vertex(t, 1) - scene.vertex(t, 0), scene.vertex(t, 2) - scene.vertex(t, 0));
  const double l = length(n);
  return l > 0 ? n / l : Vec3{ 0, 0, 0 };
}

// The triangles of a convex solid join across edges where neither triangle's far corner
// lies in front of the other's plane (convex or flat), wound opposite ways along them.
// `pairs` gets each joined edge as (t1, corner of t1 it runs from, t2).
void joinConvexEdges(const Scene& scene, double tol, std::vector<int>& parent, std::vector<char>& joined,
  std::vector<std::array<int, 3>>& pairs)
{
  const std::vector<Triangle>& triangles = scene.triangles();
  const std::vector<int> welded = weldedPointIds(scene);
  const int nt = static_cast<int>(triangles.size());
  std::unordered_map<std::uint64_t, EdgeUse> edges;
  edges.reserve(3 * std::size_t(nt));
  for (int t = 0; t < nt; ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int a = welded[triangles[t].v[c]], b = welded[triangles[t].v[(c + 1) % 3]];
      const std::uint64_t key = (std::uint64_t(std::uint32_t(std::min(a, b))) << 32) | std::uint32_t(std::max(a, b));
      EdgeUse& e = edges[key];
      if (e.uses < 2)
      {
        e.triangle[e.uses] = t;
        e.corner[e.uses] = c;
      }
      ++e.uses;
    }
  }
  parent.resize(nt);
  std::iota(parent.begin(), parent.end(), 0);
  joined.assign(3 * std::size_t(nt), 0);
  for (const auto& entry : edges)
  {
    const EdgeUse& e = entry.second;
    if (e.uses != 2)
    {
      continue;
    }
    const int t1 = e.triangle[0], t2 = e.triangle[1], c1 = e.corner[0], c2 = e.corner[1];
    // Opposite windings: t1 runs a -> b where t2 runs b -> a.
    if (welded[triangles[t1].v[c1]] != welded[triangles[t2].v[(c2 + 1) % 3]])
    {
      continue;
    }
    const Vec3 n1 = triangleNormal(scene, t1), n2 = triangleNormal(scene, t2);
    const Vec3& onEdge = scene.vertex(t1, c1);
    const Vec3& far1 = scene.vertex(t1, (c1 + 2) % 3);
    const Vec3& far2 = scene.vertex(t2, (c2 + 2) % 3);
    if (dot(n1, far2 - onEdge) > tol || dot(n2, far1 - onEdge) > tol)
    {
      continue; // concave: a wall meeting the ground, an inner corner
    }
    joined[3 * std::size_t(t1) + c1] = joined[3 * std::size_t(t2) + c2] = 1;
    pairs.push_back({ t1, c1, t2 });
    const int r1 = findRoot(parent, t1), r2 = findRoot(parent, t2);
    parent[std::max(r1, r2)] = std::min(r1, r2);
  }
}

// The index of the plane (n, d) among the solid's, or -1.
int planeIndex(const ConvexSolid& solid, const Vec3& n, double d, double tol)
{
  for (std::size_t k = 0; k < solid.normals.size(); ++k)
  {
    const Vec3 dn = solid.normals[k] - n;
    if (std::fabs(dn.x) < 1e-12 && std::fabs(dn.y) < 1e-12 && std::fabs(dn.z) < 1e-12 &&
      std::fabs(solid.offsets[k] - d) <= tol)
    {
      return static_cast<int>(k);
    }
  }
  return -1;
}

// The index of the plane (n, d), added unless it is there already; -1 once there are too
// many.
int addPlane(ConvexSolid& solid, const Vec3& n, double d, double tol, int maxPlanes)
{
  const int found = planeIndex(solid, n, d, tol);
  if (found >= 0)
  {
    return found;
  }
  if (int(solid.normals.size()) >= maxPlanes)
  {
    return -1;
  }
  solid.normals.push_back(n);
  solid.offsets.push_back(d);
  return int(solid.normals.size()) - 1;
}

bool allBehind(const ConvexSolid& solid, const std::vector<Vec3>& points, double tol)
{
  for (const Vec3& p : points)
  {
    for (std::size_t k = 0; k < solid.normals.size(); ++k)
    {
      if (dot(solid.normals[k], p) > solid.offsets[k] + tol)
      {
        return false;
      }
    }
  }
  return true;
}

// The plane through the open edges' points, facing away from the solid's points; false
// where they are not in one plane (or lie on a line) or the solid is on both sides.
bool openFacePlane(const std::vector<Vec3>& open, const std::vector<Vec3>& points, double tol,
  Vec3& normal, double& offset)
{
  const Vec3 p0 = open[0];
  Vec3 p1 = p0;
  for (const Vec3& p : open)
  {
    p1 = length(p - p0) > length(p1 - p0) ? p : p1;
  }
  Vec3 best{ 0, 0, 0 };
  for (const Vec3& p : open)
  {
    const Vec3 c = cross(p1 - p0, p - p0);
    best = length(c) > length(best) ? c : best;
  }
  if (!(length(best) > 0))
  {
    return false;
  }
  normal = normalize(best);
  offset = dot(normal, p0);
  for (const Vec3& p : open)
  {
    if (std::fabs(dot(normal, p) - offset) > tol)
    {
      return false;
    }
  }
  bool front = false, back = false;
  for (const Vec3& p : points)
  {
    const double s = dot(normal, p) - offset;
    front = front || s > tol;
    back = back || s < -tol;
  }
  if (front && back)
  {
    return false;
  }
  if (front)
  {
    normal = -normal;
    offset = -offset;
  }
  return true;
}

double perimeter(const Vec3* polygon, int count)
{
  double sum = 0;
  for (int k = 0; k < count; ++k)
  {
    sum += length(polygon[(k + 1) % count] - polygon[k]);
  }
  return sum;
}

// Whether some triangle other than the solid's own meets it over more than a sliver (a
// neighbour's shared edge): one inside it or lying on one of its faces. A segment from
// there could leave through the missing face, or a point there see out unblocked. The
// solid's box through the hierarchy, then each triangle clipped by its planes widened by
// `tol`; a sliver is a part whose area is under `tol` times four perimeters.
bool touchesAnother(const Scene& scene, const Bvh& bvh, const ConvexSolid& solid,
  const std::vector<int>& solidOfTriangle, int id, double tol)
{
  const Box outer(solid.box.lo - Vec3{ tol, tol, tol }, solid.box.hi + Vec3{ tol, tol, tol });
  if (bvh.nodes().empty())
  {
    return false;
  }
  std::vector<int> stack{ Bvh::root };
  Vec3 a[16], b[16];
  while (!stack.empty())
  {
    const BvhNode& node = bvh.nodes()[stack.back()];
    stack.pop_back();
    if (!node.box.overlaps(outer))
    {
      continue;
    }
    if (!node.isLeaf())
    {
      stack.push_back(node.first);
      stack.push_back(node.first + 1);
      continue;
    }
    for (int k = node.first; k < node.first + node.count; ++k)
    {
      const int t = bvh.triangleOrder()[k];
      if (solidOfTriangle[t] == id || !bvh.triangleBoxes()[t].overlaps(outer))
      {
        continue;
      }
      int count = 3;
      for (int c = 0; c < 3; ++c)
      {
        a[c] = scene.vertex(t, c);
      }
      bool full = false;
      for (std::size_t q = 0; q < solid.normals.size() && count > 0 && !full; ++q)
      {
        // Keep dot(-n, y) + (d + tol) >= 0: inside the widened plane.
        count = clipConvexPolygon(a, count, -solid.normals[q], solid.offsets[q] + tol, b, 16);
        std::copy(b, b + count, a);
        full = count == 16; // corners may have been dropped: call it touching (the safe side)
      }
      if (full || (count >= 3 && length(areaVector(a, count)) > 4 * tol * perimeter(a, count)))
      {
        return true;
      }
    }
  }
  return false;
}

} // namespace

ConvexSolids findConvexSolids(const Scene& scene, const Bvh& bvh)
{
  // Past this many planes a set is not looked at further: finding them costs their
  // number times the set's triangles (a sphere of 10,000 triangles has about 5,000).
  constexpr int maxPlanes = 8192;
  const double tol = scene.selfHitOffset();
  std::vector<int> parent;
  std::vector<char> joined;
  std::vector<std::array<int, 3>> joinedPairs;
  joinConvexEdges(scene, tol, parent, joined, joinedPairs);
  const int nt = static_cast<int>(scene.triangles().size());
  // Each component's triangles, by root.
  std::vector<int> order(nt);
  std::iota(order.begin(), order.end(), 0);
  std::vector<int> root(nt);
  for (int t = 0; t < nt; ++t)
  {
    root[t] = findRoot(parent, t);
  }
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return root[x] < root[y]; });
  // A patch split between components makes neither a solid of whole patches.
  std::vector<char> split(nt, 0);
  for (const Patch& p : scene.patches())
  {
    for (int t = p.firstTriangle + 1; t < p.firstTriangle + p.triangleCount; ++t)
    {
      if (root[t] != root[p.firstTriangle])
      {
        split[root[t]] = split[root[p.firstTriangle]] = 1;
      }
    }
  }
  ConvexSolids out;
  std::vector<int> solidOfTriangle(nt, -1);
  std::vector<int> planeOfTriangle(nt, -1); // -1 for a triangle of no area
  std::vector<Vec3> points, open;
  for (std::size_t begin = 0; begin < order.size();)
  {
    std::size_t end = begin;
    while (end < order.size() && root[order[end]] == root[order[begin]])
    {
      ++end;
    }
    const int r = root[order[begin]];
    ConvexSolid solid;
    points.clear();
    open.clear();
    bool ok = !split[r] && end - begin >= 2;
    for (std::size_t k = begin; k < end && ok; ++k)
    {
      const int t = order[k];
      const Vec3 n = triangleNormal(scene, t);
      if (dot(n, n) > 0)
      {
        planeOfTriangle[t] = addPlane(solid, n, dot(n, scene.vertex(t, 0)), tol, maxPlanes);
        ok = planeOfTriangle[t] >= 0;
      }
      for (int c = 0; c < 3; ++c)
      {
        points.push_back(scene.vertex(t, c));
        solid.box.expand(scene.vertex(t, c));
        if (!joined[3 * std::size_t(t) + c])
        {
          open.push_back(scene.vertex(t, c));
          open.push_back(scene.vertex(t, (c + 1) % 3));
        }
      }
    }
    ok = ok && allBehind(solid, points, tol);
    if (ok && !open.empty())
    {
      Vec3 n;
      double d = 0;
      ok = openFacePlane(open, points, tol, n, d) && addPlane(solid, n, d, tol, maxPlanes + 1) >= 0;
      solid.openPlane = ok ? planeIndex(solid, n, d, tol) : -1;
    }
    // A flat set (a floor, a wall) with its open face is two planes: no interior.
    if (ok && solid.normals.size() >= 4)
    {
      solid.centre = Vec3{ 0, 0, 0 };
      for (const Vec3& p : points)
      {
        solid.centre = solid.centre + p;
      }
      solid.centre = solid.centre / double(points.size());
      solid.radius = std::numeric_limits<double>::infinity();
      for (std::size_t q = 0; q < solid.normals.size(); ++q)
      {
        solid.radius = std::min(solid.radius, solid.offsets[q] - dot(solid.normals[q], solid.centre));
      }
      const int id = out.size();
      for (std::size_t k = begin; k < end; ++k)
      {
        solidOfTriangle[order[k]] = id;
      }
      out.solids.push_back(std::move(solid));
    }
    begin = end;
  }
  // Solids that another triangle touches are dropped, and the ids closed up.
  std::vector<int> kept(out.solids.size(), -1);
  std::vector<ConvexSolid> solids;
  for (int s = 0; s < out.size(); ++s)
  {
    if (!touchesAnother(scene, bvh, out.solids[s], solidOfTriangle, s, tol))
    {
      kept[s] = static_cast<int>(solids.size());
      solids.push_back(std::move(out.solids[s]));
    }
  }
  out.solids.swap(solids);
  out.solidOfPatch.assign(scene.patches().size(), -1);
  for (std::size_t p = 0; p < scene.patches().size(); ++p)
  {
    const Patch& patch = scene.patches()[p];
    if (patch.triangleCount > 0 && solidOfTriangle[patch.firstTriangle] >= 0)
    {
      out.solidOfPatch[p] = kept[solidOfTriangle[patch.firstTriangle]];
      if (out.solidOfPatch[p] >= 0)
      {
        out.solids[out.solidOfPatch[p]].patches.push_back(static_cast<int>(p));
      }
    }
  }
  out.solidOfFace = sharedByFace(scene.planarFaces(), out.solidOfPatch);
  // A closed solid's creases: joined edges between triangles of two of its planes. A
  // triangle of no area has no plane: the creases through it are unknown, and a silhouette
  // missing one would hide too much, so such a solid gets none.
  std::vector<char> degenerate(out.solids.size(), 0);
  for (int t = 0; t < nt; ++t)
  {
    const int s = solidOfTriangle[t] >= 0 ? kept[solidOfTriangle[t]] : -1;
    if (s >= 0 && planeOfTriangle[t] < 0)
    {
      degenerate[s] = 1;
    }
  }
  std::vector<std::vector<std::array<Vec3, 2>>> creaseEnds(out.solids.size());
  std::vector<std::vector<std::array<int, 2>>> creasePlanes(out.solids.size());
  for (const std::array<int, 3>& e : joinedPairs)
  {
    const int s = solidOfTriangle[e[0]] >= 0 ? kept[solidOfTriangle[e[0]]] : -1;
    if (s < 0 || solidOfTriangle[e[0]] != solidOfTriangle[e[2]] || out.solids[s].openPlane >= 0 || degenerate[s])
    {
      continue;
    }
    const int p1 = planeOfTriangle[e[0]], p2 = planeOfTriangle[e[2]];
    if (p1 >= 0 && p2 >= 0 && p1 != p2)
    {
      creaseEnds[std::size_t(s)].push_back({ scene.vertex(e[0], e[1]), scene.vertex(e[0], (e[1] + 1) % 3) });
      creasePlanes[std::size_t(s)].push_back({ p1, p2 });
    }
  }
  for (std::size_t s = 0; s < out.solids.size(); ++s)
  {
    ConvexSolid& solid = out.solids[s];
    if (!creaseEnds[s].empty())
    {
      solid.creaseGraph = buildCreaseGraph(creaseEnds[s], creasePlanes[s], solid.normals, solid.offsets, solid.centre);
    }
  }
  return out;
}

bool outsideAndOnTheFloorSide(const ConvexSolid& solid, const Vec3* corners, int count, double margin)
{
  if (count == 0)
  {
    return false;
  }
  bool separated = false;
  for (std::size_t k = 0; k < solid.normals.size() && !separated; ++k)
  {
    separated = true;
    for (int c = 0; c < count && separated; ++c)
    {
      separated = dot(solid.normals[k], corners[c]) - solid.offsets[k] > margin;
    }
  }
  if (!separated || solid.openPlane < 0)
  {
    return separated;
  }
  const Vec3& n = solid.normals[solid.openPlane];
  const double d = solid.offsets[solid.openPlane];
  for (int c = 0; c < count; ++c)
  {
    if (dot(n, corners[c]) - d > margin)
    {
      return false;
    }
  }
  return true;
}

// Whether the segment p q passes within `radius` of `centre`.
bool passesWithin(const Vec3& p, const Vec3& q, const Vec3& centre, double radius)
{
  const Vec3 d = q - p;
  const double dd = dot(d, d);
  const double t = dd > 0 ? std::clamp(dot(centre - p, d) / dd, 0.0, 1.0) : 0.0;
  const Vec3 gap = p + d * t - centre;
  return dot(gap, gap) < radius * radius;
}

bool finiteBox(const Box& box)
{
  return !box.empty() && std::isfinite(box.lo.x) && std::isfinite(box.lo.y) &&
    std::isfinite(box.lo.z) && std::isfinite(box.hi.x) && std::isfinite(box.hi.y) &&
    std::isfinite(box.hi.z);
}

bool meetsEverySegmentBetween(const ConvexSolid& solid, const Box& a, const Box& b, double margin)
{
  if (!finiteBox(a) || !finiteBox(b))
  {
    return false;
  }
  if (int(solid.normals.size()) > PlaneTestLimit)
  {
    const double r = solid.radius - margin;
    for (int i = 0; i < 8; ++i)
    {
      for (int j = 0; j < 8; ++j)
      {
        if (!(r > 0) || !passesWithin(a.corner(i), b.corner(j), solid.centre, r))
        {
          return false;
        }
      }
    }
    return true;
  }
  for (int i = 0; i < 8; ++i)
  {
    const Vec3 p = a.corner(i);
    for (int j = 0; j < 8; ++j)
    {
      const Vec3 q = b.corner(j), d = q - p;
      double t0 = 0, t1 = 1;
      for (std::size_t k = 0; k < solid.normals.size() && t0 <= t1; ++k)
      {
        // In the solid widened by the margin where dot(n, p + t d) <= offset + margin.
        const double at = dot(solid.normals[k], p) - (solid.offsets[k] + margin);
        const double rate = dot(solid.normals[k], d);
        if (rate == 0)
        {
          t0 = at <= 0 ? t0 : 2;
        }
        else if (rate > 0)
        {
          t1 = std::min(t1, -at / rate);
        }
        else
        {
          t0 = std::max(t0, -at / rate);
        }
      }
      if (!(t0 <= t1))
      {
        return false;
      }
    }
  }
  return true;
}

} // namespace sr
