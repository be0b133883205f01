#include "scene/ContactLines.h"

#include "base/ConvexClip.h"
#include "scene/Bvh.h"
#include "scene/Scene.h"

#include <algorithm>
#include <cmath>

namespace sr
{
namespace
{

// The patches (other than `patch`) with a triangle whose box meets `box`, sorted.
void patchesNear(const Scene& scene, const Bvh& bvh, const Box& box, int patch, std::vector<int>& out)
{
  out.clear();
  const std::vector<BvhNode>& nodes = bvh.nodes();
  if (nodes.empty())
  {
    return;
  }
  int stack[128];
  int top = 0;
  stack[top++] = Bvh::root;
  while (top > 0)
  {
    const BvhNode& node = nodes[stack[--top]];
    if (!node.box.overlaps(box))
    {
      continue;
    }
    if (node.isLeaf())
    {
      for (int k = node.first; k < node.first + node.count; ++k)
      {
        const int t = bvh.triangleOrder()[k];
        const int p = scene.triangles()[t].patch;
        if (p != patch && bvh.triangleBoxes()[t].overlaps(box))
        {
          out.push_back(p);
        }
      }
    }
    else if (top + 2 <= 128)
    {
      stack[top++] = node.first;
      stack[top++] = node.first + 1;
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

// True when the segment uv (in p's plane) meets patch p over more than a point: clipped
// by the inward edge planes of one of p's triangles, widened by `tol`, something of it is
// left. The widening keeps a wall standing on p's border from depending on rounding.
bool segmentMeetsPatch(const Scene& scene, const Patch& p, const Vec3& u, const Vec3& v, double tol)
{
  for (int t = p.firstTriangle; t < p.firstTriangle + p.triangleCount; ++t)
  {
    double s0 = 0, s1 = 1;
    for (int k = 0; k < 3 && s0 < s1; ++k)
    {
      const Vec3& a = scene.vertex(t, k);
      const Vec3& b = scene.vertex(t, (k + 1) % 3);
      const Vec3& c = scene.vertex(t, (k + 2) % 3);
      Vec3 inward = normalize(cross(p.normal, b - a));
      if (dot(inward, c - a) < 0)
      {
        inward = -inward;
      }
      const double du = dot(inward, u - a) + tol, dv = dot(inward, v - a) + tol;
      if (du < 0 && dv < 0)
      {
        s1 = -1;
      }
      else if (du < 0)
      {
        s0 = std::max(s0, du / (du - dv));
      }
      else if (dv < 0)
      {
        s1 = std::min(s1, du / (du - dv));
      }
    }
    if (s1 - s0 > 1e-9)
    {
      return true;
    }
  }
  return false;
}

// True when the line crosses p's interior: p's corners lie on both sides of it, beyond
// rounding. A line along p's own edge (a wall meeting the floor at the floor's border)
// cuts nothing off.
bool lineCrossesPatch(const Scene& scene, const Patch& p, const ContactLine& line)
{
  const double margin = 1e-9 * length(p.box.hi - p.box.lo);
  bool before = false, behind = false;
  for (int t = p.firstTriangle; t < p.firstTriangle + p.triangleCount; ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double d = dot(line.normal, scene.vertex(t, c) - line.on);
      before = before || d > margin;
      behind = behind || d < -margin;
    }
  }
  return before && behind;
}

bool sameLine(const ContactLine& a, const ContactLine& b, double margin)
{
  return std::fabs(std::fabs(dot(a.normal, b.normal)) - 1) < 1e-12 &&
    std::fabs(dot(a.normal, b.on - a.on)) < margin;
}

// The contacts patch q makes with patch p: its edges lying in p's plane over part of p,
// where the rest of q stands in front of p. Adds the lines and marks q as standing.
void addContacts(const Scene& scene, int p, int q, double tol, PatchContacts& out)
{
  const Patch& P = scene.patches()[p];
  const Patch& Q = scene.patches()[q];
  double lo = 1e300, hi = -1e300;
  for (int t = Q.firstTriangle; t < Q.firstTriangle + Q.triangleCount; ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double h = dot(P.normal, scene.vertex(t, c) - P.centroid);
      lo = std::min(lo, h);
      hi = std::max(hi, h);
    }
  }
  if (!(hi > tol) || lo < -tol)
  {
    return; // coplanar, behind, or through the plane: not standing on p's front
  }
  const double margin = 1e-9 * length(P.box.hi - P.box.lo);
  bool standing = false;
  for (int t = Q.firstTriangle; t < Q.firstTriangle + Q.triangleCount; ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      const Vec3& u = scene.vertex(t, c);
      const Vec3& v = scene.vertex(t, (c + 1) % 3);
      if (std::fabs(dot(P.normal, u - P.centroid)) > tol || std::fabs(dot(P.normal, v - P.centroid)) > tol)
      {
        continue;
      }
      const Vec3 across = cross(P.normal, v - u);
      const double len = length(across);
      if (!(len > 0) || !segmentMeetsPatch(scene, P, u, v, tol))
      {
        continue;
      }
      standing = true;
      const ContactLine line{ u, across / len };
      if (!lineCrossesPatch(scene, P, line))
      {
        continue;
      }
      const bool known = std::any_of(out.lines.begin(), out.lines.end(),
        [&](const ContactLine& l) { return sameLine(l, line, margin); });
      if (!known)
      {
        out.lines.push_back(line);
      }
    }
  }
  if (standing)
  {
    out.standing.push_back(q);
  }
}

} // namespace

bool PatchContacts::standsOnIt(int patch) const
{
  return std::binary_search(standing.begin(), standing.end(), patch);
}

std::vector<PatchContacts> findContacts(const Scene& scene, const Bvh& bvh)
{
  const int n = static_cast<int>(scene.patches().size());
  std::vector<PatchContacts> contacts(n);
  // Within the offset the visibility itself ignores: what touches a surface does not hide
  // it, and what lies within it of the plane lies in it.
  const double tol = std::max(scene.selfHitOffset(), 0.0);
  std::vector<int> near;
  for (int p = 0; p < n; ++p)
  {
    patchesNear(scene, bvh, scene.patches()[p].box.padded(tol), p, near);
    for (const int q : near)
    {
      addContacts(scene, p, q, tol, contacts[p]);
    }
    if (contacts[p].lines.size() > static_cast<std::size_t>(MaxContactLines))
    {
      contacts[p] = PatchContacts(); // left whole, as before: see MaxContactLines
    }
  }
  return contacts;
}

bool cutAlongContacts(const Vec3& a, const Vec3& b, const Vec3& c,
  const std::vector<ContactLine>& lines, std::vector<Triangle3>& out)
{
  // Convex pieces, relative to a (for the digits). A split adds at most two corners to a
  // piece (one crossing per side, and a corner on the line kept by both): 3 + 2 lines.
  constexpr int Capacity = 3 + 2 * MaxContactLines + 8;
  static_assert(Capacity <= MaxSplitCorners, "splitConvexPolygon reads every corner");
  if (lines.size() > static_cast<std::size_t>(MaxContactLines))
  {
    return false;
  }
  struct Piece
  {
    Vec3 p[Capacity];
    int n = 0;
  };
  std::vector<Piece> pieces(1), next;
  pieces[0].p[0] = Vec3();
  pieces[0].p[1] = b - a;
  pieces[0].p[2] = c - a;
  pieces[0].n = 3;
  for (const ContactLine& line : lines)
  {
    next.clear();
    for (const Piece& piece : pieces)
    {
      // Relative to a point on the line, so that the plane passes through the origin.
      Vec3 shifted[Capacity];
      const Vec3 origin = line.on - a;
      for (int k = 0; k < piece.n; ++k)
      {
        shifted[k] = piece.p[k] - origin;
      }
      Piece front, back;
      splitConvexPolygon(shifted, piece.n, line.normal, front.p, front.n, back.p, back.n, Capacity);
      if (front.n == Capacity || back.n == Capacity)
      {
        return false; // may have been cut short: keep the triangle whole
      }
      for (Piece* side : { &front, &back })
      {
        if (side->n >= 3)
        {
          for (int k = 0; k < side->n; ++k)
          {
            side->p[k] += origin;
          }
          next.push_back(*side);
        }
      }
    }
    pieces.swap(next);
  }
  const double whole = length(cross(b - a, c - a));
  for (const Piece& piece : pieces)
  {
    for (int k = 1; k + 1 < piece.n; ++k)
    {
      const Vec3 &p0 = piece.p[0], &p1 = piece.p[k], &p2 = piece.p[k + 1];
      if (length(cross(p1 - p0, p2 - p0)) > 1e-12 * whole)
      {
        out.push_back({ a + p0, a + p1, a + p2 });
      }
    }
  }
  return true;
}

} // namespace sr
