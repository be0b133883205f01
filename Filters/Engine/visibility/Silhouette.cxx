#include "visibility/Silhouette.h"

#include "scene/ConvexSolids.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sr
{

namespace
{

// Adds the plane through x and silhouette crease `c` to planes[count] (count grows), as
// silhouettePlanes returns it; false past `capacity`.
inline bool addPlane(const CreaseGraph& g, const CreaseGraph::Crease& c, const Vec3& x,
  const Vec3& centre, Vec3* planes, int capacity, int& count)
{
  // Through x and the edge; the tangent plane along a silhouette edge keeps the whole
  // solid, its centre with it (the inscribed ball's radius away), on one side. An edge
  // seen end-on (x on its line, as a ground point in line with a building's wall) bounds
  // nothing, and its neighbours close the cone; one seen within 1e-10 of end-on is left
  // out too, as rounding would turn its plane anywhere.
  const Vec3 u = g.vertices[std::size_t(c.vertex[0])] - x, w = g.vertices[std::size_t(c.vertex[1])] - x;
  const Vec3 v = cross(u, w);
  if (!(dot(v, v) > 1e-20 * dot(u, u) * dot(w, w)))
  {
    return true;
  }
  if (count == capacity)
  {
    return false;
  }
  planes[count++] = dot(v, centre) > 0 ? -v : v;
  return true;
}

// With a clip, the planes through x and the edges of the cut face that border a plane x
// is in front of, after the `count` already in `planes`: the plane through x that holds
// the line where plane k meets the cut, g(p) = f_k(x) h(p) - h(x) f_k(p) (f_k the plane's
// signed distance, h the cut's), which is zero at x and on that line and positive on the
// cut solid. False past `capacity`, or where x lies within `margin` of a crossing plane.
bool addCutFacePlanes(const ConvexSolid& solid, const SolidClip& clip, const Vec3& x, double margin,
  Vec3* planes, int capacity, int& count)
{
  const double h = dot(clip.normal, x) - clip.offset;
  for (int k : clip.crossing)
  {
    const Vec3& n = solid.normals[std::size_t(k)];
    const double f = dot(n, x) - solid.offsets[std::size_t(k)];
    if (!(std::fabs(f) > margin))
    {
      return false;
    }
    if (f < 0)
    {
      continue; // a plane x is behind: the edge lies between two faces facing away
    }
    const Vec3 v = n * h - clip.normal * f; // -grad g: the cut solid on its negative side
    if (!(dot(v, v) > 1e-20 * (h * h + f * f)))
    {
      continue;
    }
    if (count == capacity)
    {
      return false;
    }
    planes[count++] = v;
  }
  return true;
}

// What the scan and the walk return once the silhouette creases' `count` planes are in
// `planes`: with a clip, the cut face's planes after them; -1 where fewer than three.
int finishPlanes(const ConvexSolid& solid, const Vec3& x, double margin, const SolidClip* clip,
  SilhouetteScratch& scratch, Vec3* planes, int capacity, int count)
{
  if (clip)
  {
    ++scratch.clipped;
    if (!addCutFacePlanes(solid, *clip, x, margin, planes, capacity, count))
    {
      return -1;
    }
  }
  return count >= 3 ? count : -1;
}

// The planes through x and the silhouette creases `loop` (those that reach the clip's
// side), then finishPlanes.
int planesThroughCreases(const ConvexSolid& solid, const Vec3& x, double margin,
  const SolidClip* clip, SilhouetteScratch& scratch, Vec3* planes, int capacity)
{
  const Vec3 centre = solid.centre - x;
  int count = 0;
  for (int k : scratch.loop)
  {
    if ((!clip || clip->creaseAbove[std::size_t(k)]) &&
      !addPlane(solid.creaseGraph, solid.creaseGraph.creases[std::size_t(k)], x, centre, planes, capacity, count))
    {
      return -1;
    }
  }
  return finishPlanes(solid, x, margin, clip, scratch, planes, capacity, count);
}

int otherPlane(const CreaseGraph::Crease& c, int plane)
{
  return c.plane[0] == plane ? c.plane[1] : c.plane[0];
}

// Which planes x is in front of, tested once each per point.
struct Sides
{
  const ConvexSolid& solid;
  const Vec3& x;
  SilhouetteScratch& scratch;
  unsigned stamp;
  double nearest = std::numeric_limits<double>::infinity(); ///< of the planes tested

  bool front(int k)
  {
    unsigned& m = scratch.side[std::size_t(k)];
    if ((m >> 1) != stamp)
    {
      const double d = dot(solid.normals[std::size_t(k)], x) - solid.offsets[std::size_t(k)];
      nearest = std::min(nearest, std::fabs(d));
      m = (stamp << 1) | (d > 0 ? 1u : 0u);
    }
    return (m & 1u) != 0;
  }
};

// The plane facing x most, by the polar measure (CreaseGraph::polar): steepest ascent
// from the best probe, which ends at the global maximum.
int mostFacing(const CreaseGraph& g, const Vec3& y)
{
  int top = g.probes[0];
  double best = dot(g.polar[std::size_t(top)], y);
  for (int p : g.probes)
  {
    const double f = dot(g.polar[std::size_t(p)], y);
    if (f > best)
    {
      top = p;
      best = f;
    }
  }
  for (std::size_t step = 0; step < g.polar.size(); ++step)
  {
    int next = -1;
    for (int i = g.planeStart[std::size_t(top)]; i < g.planeStart[std::size_t(top) + 1]; ++i)
    {
      const int j = otherPlane(g.creases[std::size_t(g.planeCreases[std::size_t(i)])], top);
      const double f = dot(g.polar[std::size_t(j)], y);
      if (f > best)
      {
        next = j;
        best = f;
      }
    }
    if (next < 0)
    {
      break;
    }
    top = next;
  }
  return top;
}

// From `top` (x in front of it), steepest descent to a crease between a plane x is in
// front of and one it is not; -1 where the descent stalls (rounding).
int firstSilhouetteCrease(const CreaseGraph& g, const Vec3& y, int top, Sides& sides)
{
  int at = top;
  double here = dot(g.polar[std::size_t(at)], y);
  for (std::size_t step = 0; step < g.polar.size(); ++step)
  {
    int lowest = -1;
    double low = here;
    for (int i = g.planeStart[std::size_t(at)]; i < g.planeStart[std::size_t(at) + 1]; ++i)
    {
      const int c = g.planeCreases[std::size_t(i)];
      const int j = otherPlane(g.creases[std::size_t(c)], at);
      if (!sides.front(j))
      {
        return c;
      }
      const double f = dot(g.polar[std::size_t(j)], y);
      if (f < low)
      {
        lowest = j;
        low = f;
      }
    }
    if (lowest < 0)
    {
      return -1;
    }
    at = lowest;
    here = low;
  }
  return -1;
}

// Follows the boundary of the planes in front of x from silhouette crease `first`: at
// each vertex, turns across the planes in front until one behind, whose crease is the
// next. A turn is a permutation of the boundary's creases, so the loop closes; false
// only past as many steps as there are creases (a broken graph).
bool followLoop(const CreaseGraph& g, int first, Sides& sides, std::vector<int>& loop)
{
  loop.assign(1, first);
  int crease = first;
  int side = sides.front(g.creases[std::size_t(first)].plane[0]) ? 0 : 1; // the front plane's
  int v = g.creases[std::size_t(first)].vertex[1];
  for (std::size_t steps = 0; steps < 4 * g.size(); ++steps)
  {
    const CreaseGraph::Crease& c = g.creases[std::size_t(crease)];
    const int next = c.turn[side][c.vertex[0] == v ? 0 : 1];
    const CreaseGraph::Crease& n = g.creases[std::size_t(next)];
    const int plane = c.plane[side];
    const int beyond = n.plane[0] == plane ? 1 : 0; // the plane across `next`
    if (sides.front(n.plane[beyond]))
    {
      crease = next; // turn on across it, about the same vertex
      side = beyond;
      continue;
    }
    if (next == first)
    {
      return true;
    }
    loop.push_back(next);
    crease = next;
    side = 1 - beyond;
    v = n.vertex[0] == v ? n.vertex[1] : n.vertex[0];
  }
  return false;
}

} // namespace

void clipSolid(const ConvexSolid& solid, const Vec3& normal, double offset, double margin, SolidClip& clip)
{
  const CreaseGraph& g = solid.creaseGraph;
  clip.normal = normal;
  clip.offset = offset;
  clip.usable = false;
  clip.creaseAbove.assign(g.size(), 0);
  clip.crossing.clear();
  clip.heights.resize(g.vertices.size());
  bool above = false;
  for (std::size_t v = 0; v < g.vertices.size(); ++v)
  {
    const double h = dot(normal, g.vertices[v]) - offset;
    if (!(std::fabs(h) > margin))
    {
      return;
    }
    clip.heights[v] = h;
    above = above || h > 0;
  }
  if (!above || g.empty())
  {
    return;
  }
  for (std::size_t c = 0; c < g.size(); ++c)
  {
    const CreaseGraph::Crease& k = g.creases[c];
    clip.creaseAbove[c] = clip.heights[std::size_t(k.vertex[0])] > 0 || clip.heights[std::size_t(k.vertex[1])] > 0;
  }
  for (std::size_t k = 0; k + 1 < g.planeStart.size(); ++k)
  {
    bool up = false, down = false;
    for (int i = g.planeStart[k]; i < g.planeStart[k + 1]; ++i)
    {
      const CreaseGraph::Crease& c = g.creases[std::size_t(g.planeCreases[std::size_t(i)])];
      for (int e = 0; e < 2; ++e)
      {
        (clip.heights[std::size_t(c.vertex[e])] > 0 ? up : down) = true;
      }
    }
    if (up && down)
    {
      clip.crossing.push_back(int(k));
    }
  }
  clip.usable = true;
}

void enterRegion(SilhouetteScratch& scratch, const Vec3& a, const Vec3& b, const Vec3& c)
{
  scratch.region[0] = a;
  scratch.region[1] = b;
  scratch.region[2] = c;
  scratch.inRegion = true;
  if (++scratch.regionStamp == 0)
  {
    for (RegionSides& r : scratch.regionSides)
    {
      r.solid = nullptr; // a stamp come round again must not match an old entry
    }
    scratch.regionStamp = 1;
  }
}

void leaveRegion(SilhouetteScratch& scratch)
{
  scratch.inRegion = false;
}

namespace
{

// Planes from which a solid's scans read them against the region first: a box's six cost
// less read at each point than against three corners once (a room of 200 boxes was 5%
// slower).
constexpr std::size_t RegionPlanes = 48;

// A plane's side in RegionSides before any point has read it.
constexpr char Unsure = 2;

// The solid's planes against the scratch's region (RegionSides), found or made.
RegionSides& regionSides(const ConvexSolid& solid, double margin, SilhouetteScratch& scratch)
{
  for (RegionSides& r : scratch.regionSides)
  {
    if (r.solid == &solid && r.region == scratch.regionStamp && r.margin == margin)
    {
      return r;
    }
  }
  RegionSides& r = scratch.regionSides[scratch.nextRegionSides];
  scratch.nextRegionSides = (scratch.nextRegionSides + 1) % SilhouetteScratch::RegionSolids;
  r.solid = &solid;
  r.region = scratch.regionStamp;
  r.margin = margin;
  r.inFront = false;
  const std::size_t n = solid.normals.size();
  r.side.assign(n, 0);
  r.unsure.clear();
  r.creases.clear();
  // A point of the triangle is within rounding of the corners' affine combination, and
  // its distance from a plane too: a plane is sure where every corner clears it by far
  // more than that rounding.
  double scale = 0;
  for (const Vec3& p : scratch.region)
  {
    scale = std::max({ scale, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z) });
  }
  for (std::size_t k = 0; k < n; ++k)
  {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const Vec3& p : scratch.region)
    {
      const double d = dot(solid.normals[k], p) - solid.offsets[k];
      lo = std::min(lo, d);
      hi = std::max(hi, d);
    }
    const double tolerance = 1e-12 * (scale + std::fabs(solid.offsets[k]));
    r.inFront = r.inFront || lo > margin + tolerance;
    if (lo > tolerance || hi < -tolerance)
    {
      r.side[k] = lo > tolerance ? 1 : 0;
    }
    else
    {
      r.side[k] = Unsure; // each point reads it
      r.unsure.push_back(int(k));
    }
  }
  const CreaseGraph& g = solid.creaseGraph;
  for (std::size_t k = 0; k < g.size(); ++k)
  {
    const CreaseGraph::Crease& c = g.creases[k];
    const std::size_t a = std::size_t(c.plane[0]), b = std::size_t(c.plane[1]);
    if (r.side[a] == Unsure || r.side[b] == Unsure || r.side[a] != r.side[b])
    {
      r.creases.push_back(int(k));
    }
  }
  return r;
}

} // namespace

int scanSilhouettePlanes(const ConvexSolid& solid, const Vec3& x, double margin,
  SilhouetteScratch& scratch, Vec3* planes, int capacity, const SolidClip* clip)
{
  const CreaseGraph& g = solid.creaseGraph;
  if (g.empty())
  {
    return -1;
  }
  ++scratch.scans;
  if (scratch.inRegion && solid.normals.size() >= RegionPlanes)
  {
    // The same creases in the same order as the full scan below, read from the sure
    // planes' sides and the unsure ones' at x.
    RegionSides& r = regionSides(solid, margin, scratch);
    if (r.inFront)
    {
      for (const int k : r.unsure)
      {
        r.side[std::size_t(k)] = dot(solid.normals[std::size_t(k)], x) - solid.offsets[std::size_t(k)] > 0 ? 1 : 0;
      }
      const Vec3 centre = solid.centre - x;
      int count = 0;
      for (const int k : r.creases)
      {
        const CreaseGraph::Crease& c = g.creases[std::size_t(k)];
        if (r.side[std::size_t(c.plane[0])] != r.side[std::size_t(c.plane[1])] &&
          (!clip || clip->creaseAbove[std::size_t(k)]) && !addPlane(g, c, x, centre, planes, capacity, count))
        {
          return -1;
        }
      }
      return finishPlanes(solid, x, margin, clip, scratch, planes, capacity, count);
    }
  }
  const std::size_t n = solid.normals.size();
  scratch.side.resize(std::max(scratch.side.size(), n));
  double furthest = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < n; ++k)
  {
    const double d = dot(solid.normals[k], x) - solid.offsets[k];
    scratch.side[k] = d > 0 ? 1u : 0u; // no stamp: the next walk's stamp differs
    furthest = std::max(furthest, d);
  }
  if (!(furthest > margin))
  {
    return -1;
  }
  const Vec3 centre = solid.centre - x;
  int count = 0;
  for (std::size_t k = 0; k < g.size(); ++k)
  {
    const CreaseGraph::Crease& c = g.creases[k];
    if (scratch.side[std::size_t(c.plane[0])] != scratch.side[std::size_t(c.plane[1])] &&
      (!clip || clip->creaseAbove[k]) && !addPlane(g, c, x, centre, planes, capacity, count))
    {
      return -1;
    }
  }
  return finishPlanes(solid, x, margin, clip, scratch, planes, capacity, count);
}

int silhouettePlanes(const ConvexSolid& solid, const Vec3& x, double margin,
  SilhouetteScratch& scratch, Vec3* planes, int capacity, const SolidClip* clip)
{
  return solid.normals.size() > SilhouetteWalkPlanes
    ? walkSilhouettePlanes(solid, x, margin, scratch, planes, capacity, clip)
    : scanSilhouettePlanes(solid, x, margin, scratch, planes, capacity, clip);
}

int walkSilhouettePlanes(const ConvexSolid& solid, const Vec3& x, double margin,
  SilhouetteScratch& scratch, Vec3* planes, int capacity, const SolidClip* clip)
{
  const CreaseGraph& g = solid.creaseGraph;
  if (!g.walkable)
  {
    return scanSilhouettePlanes(solid, x, margin, scratch, planes, capacity, clip);
  }
  const std::size_t n = solid.normals.size();
  scratch.side.resize(std::max(scratch.side.size(), n));
  // Stamps from 1: the scan leaves 0 or 1, and a fresh entry 0.
  if (++scratch.stamp >= (1u << 30))
  {
    std::fill(scratch.side.begin(), scratch.side.end(), 0u);
    scratch.stamp = 1;
  }
  Sides sides{ solid, x, scratch, scratch.stamp };
  const Vec3 y = x - solid.centre;
  const int top = mostFacing(g, y);
  if (!(dot(solid.normals[std::size_t(top)], x) - solid.offsets[std::size_t(top)] > margin))
  {
    // Maybe inside, maybe a plane the climb ranks lower stands further off: the scan says.
    return scanSilhouettePlanes(solid, x, margin, scratch, planes, capacity, clip);
  }
  sides.front(top);
  const int first = firstSilhouetteCrease(g, y, top, sides);
  // Near a plane the loop read, rounding may split the planes in front into two patches
  // (two loops): read them all.
  if (first < 0 || !followLoop(g, first, sides, scratch.loop) || !(sides.nearest > margin))
  {
    return scanSilhouettePlanes(solid, x, margin, scratch, planes, capacity, clip);
  }
  ++scratch.walks;
  return planesThroughCreases(solid, x, margin, clip, scratch, planes, capacity);
}

} // namespace sr
