#include "scene/PlanarFaces.h"

#include "base/DisjointSets.h"
#include "scene/Scene.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

namespace sr
{
namespace
{

// Every corner of `q`'s outline within `offset` of `p`'s plane, both facing one way.
bool coplanar(const Scene& scene, int p, int q, double offset)
{
  const Patch& a = scene.patches()[p];
  const Patch& b = scene.patches()[q];
  if (!(dot(a.normal, b.normal) > 0))
  {
    return false; // back to back (a two-sided wall) are two faces
  }
  int count = 0;
  const Vec3* corners = scene.outline(q, count);
  for (int k = 0; k < count; ++k)
  {
    if (!(std::fabs(dot(a.normal, corners[k] - a.centroid)) <= offset))
    {
      return false;
    }
  }
  return true;
}

struct CornerOf
{
  Vec3 position;
  int patch;
  bool operator<(const CornerOf& o) const
  {
    const Vec3 &a = position, &b = o.position;
    return a.x < b.x || (a.x == b.x && (a.y < b.y || (a.y == b.y && (a.z < b.z || (a.z == b.z && patch < o.patch)))));
  }
};

// Patches that share a corner and are coplanar end up with one root. Corners are
// matched by position, not point id: an STL file, or pieces redistributed without
// their global ids, repeat the points of a mesh, and must merge the same faces.
std::vector<int> groupNeighbours(const Scene& scene, double offset)
{
  const int patches = static_cast<int>(scene.patches().size());
  std::vector<CornerOf> pointPatch;
  for (int p = 0; p < patches; ++p)
  {
    int count = 0;
    if (!scene.outline(p, count))
    {
      continue; // concave or warped: it keeps its own triangles
    }
    const Patch& patch = scene.patches()[p];
    for (int t = patch.firstTriangle; t < patch.firstTriangle + patch.triangleCount; ++t)
    {
      for (int c = 0; c < 3; ++c)
      {
        pointPatch.push_back({ scene.vertex(t, c), p });
      }
    }
  }
  std::sort(pointPatch.begin(), pointPatch.end());
  std::vector<int> parent(patches);
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t i = 0; i < pointPatch.size();)
  {
    std::size_t j = i;
    while (j < pointPatch.size() && pointPatch[j].position == pointPatch[i].position)
    {
      ++j;
    }
    for (std::size_t a = i; a < j; ++a)
    {
      for (std::size_t b = i; b < a; ++b)
      {
        const int p = pointPatch[b].patch, q = pointPatch[a].patch;
        if (findRoot(parent, p) != findRoot(parent, q) && coplanar(scene, p, q, offset))
        {
          parent[findRoot(parent, q)] = findRoot(parent, p);
        }
      }
    }
    i = j;
  }
  for (int p = 0; p < patches; ++p)
  {
    parent[p] = findRoot(parent, p);
  }
  return parent;
}

struct PlanePoint
{
  double u, v;
  Vec3 x;
};

double turn(const PlanePoint& a, const PlanePoint& b, const PlanePoint& c)
{
  return (b.u - a.u) * (c.v - a.v) - (b.v - a.v) * (c.u - a.u);
}

// The group's outline corners in the root patch's plane coordinates (u, v), their box
// and the tiles' area; false where a corner leaves the plane by more than `offset`.
bool planePoints(const Scene& scene, const std::vector<int>& group, double offset,
  std::vector<PlanePoint>& points, Box& box, double& area)
{
  const Patch& root = scene.patches()[group.front()];
  const Vec3 n = root.normal;
  const Vec3 u = normalize(std::fabs(n.x) < 0.6 ? cross(n, Vec3(1, 0, 0)) : cross(n, Vec3(0, 1, 0)));
  const Vec3 v = cross(n, u);
  area = 0;
  for (const int p : group)
  {
    int count = 0;
    const Vec3* corners = scene.outline(p, count);
    for (int k = 0; k < count; ++k)
    {
      const Vec3 d = corners[k] - root.centroid;
      if (!(std::fabs(dot(n, d)) <= offset))
      {
        return false; // small tilts from neighbour to neighbour added up
      }
      points.push_back({ dot(d, u), dot(d, v), corners[k] });
      box.expand(corners[k]);
    }
    area += scene.patches()[p].area;
  }
  return true;
}

// Andrew's monotone chain with exact turns, counter-clockwise, the first corner not
// repeated. Sorts `points`.
std::vector<PlanePoint> convexHull(std::vector<PlanePoint>& points)
{
  std::sort(points.begin(), points.end(),
    [](const PlanePoint& a, const PlanePoint& b) { return a.u < b.u || (a.u == b.u && a.v < b.v); });
  std::vector<PlanePoint> hull(2 * points.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    while (k >= 2 && turn(hull[k - 2], hull[k - 1], points[i]) <= 0)
    {
      --k;
    }
    hull[k++] = points[i];
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;)
  {
    while (k >= lower && turn(hull[k - 2], hull[k - 1], points[i]) <= 0)
    {
      --k;
    }
    hull[k++] = points[i];
  }
  hull.resize(k > 0 ? k - 1 : 0); // the last repeated the first
  return hull;
}

// Drops the corners on a straight edge (within what appendOutline calls straight), so
// that a 5 x 5 grid's outline is its 4 corners. (Dropping them inside the chain lost
// true corners to near-ties in u.)
void dropStraightCorners(std::vector<PlanePoint>& hull, double straight)
{
  for (bool dropped = true; dropped && hull.size() >= 3;)
  {
    dropped = false;
    for (std::size_t i = 0; i < hull.size() && hull.size() >= 3; ++i)
    {
      const std::size_t n = hull.size();
      if (turn(hull[(i + n - 1) % n], hull[i], hull[(i + 1) % n]) <= straight)
      {
        hull.erase(hull.begin() + static_cast<std::ptrdiff_t>(i));
        dropped = true;
      }
    }
  }
}

// The tiles fill the outline: every tile corner inside it (dropping corners may not cut
// one off), and their areas add up to its own (no gap, no overlap).
bool tilesFill(const std::vector<PlanePoint>& hull, const std::vector<PlanePoint>& points,
  double straight, double area)
{
  const int corners = static_cast<int>(hull.size());
  for (const PlanePoint& q : points)
  {
    for (int i = 0; i < corners; ++i)
    {
      if (turn(hull[i], hull[(i + 1) % corners], q) < -straight)
      {
        return false;
      }
    }
  }
  double hullArea = 0;
  for (int i = 1; i + 1 < corners; ++i)
  {
    hullArea += turn(hull[0], hull[i], hull[i + 1]);
  }
  hullArea *= 0.5;
  return std::fabs(hullArea - area) <= 1e-9 * area;
}

// The convex outline the group's patches tile, in `out`; false where they do not tile
// one (a gap, an overlap, an L-shaped floor), where it is not planar, or too large.
bool tiledOutline(const Scene& scene, const std::vector<int>& group, double offset, int maxCorners,
  std::vector<Vec3>& out)
{
  std::vector<PlanePoint> points;
  Box box;
  double area = 0;
  if (!planePoints(scene, group, offset, points, box, area))
  {
    return false;
  }
  const double straight = offset * length(box.diagonal());
  std::vector<PlanePoint> hull = convexHull(points);
  dropStraightCorners(hull, straight);
  const int corners = static_cast<int>(hull.size());
  if (corners < 3 || corners > maxCorners || !tilesFill(hull, points, straight, area))
  {
    return false;
  }
  out.clear();
  for (int i = 0; i < corners; ++i)
  {
    out.push_back(hull[i].x);
  }
  return true;
}

} // namespace

PlanarFaces mergePlanarFaces(const Scene& scene, double offset, int maxCorners)
{
  PlanarFaces faces;
  const int patches = static_cast<int>(scene.patches().size());
  faces.faceOfPatch.assign(patches, -1);
  const std::vector<int> root = groupNeighbours(scene, offset);
  std::vector<std::vector<int>> groups(patches);
  for (int p = 0; p < patches; ++p)
  {
    groups[root[p]].push_back(p);
  }
  std::vector<Vec3> outline;
  for (const std::vector<int>& group : groups)
  {
    if (group.size() < 2 || !tiledOutline(scene, group, offset, maxCorners, outline))
    {
      continue;
    }
    const int face = faces.size();
    for (const int p : group)
    {
      faces.faceOfPatch[p] = face;
    }
    faces.corners.insert(faces.corners.end(), outline.begin(), outline.end());
    faces.starts.push_back(static_cast<int>(faces.corners.size()));
  }
  return faces;
}

std::vector<int> sharedByFace(const PlanarFaces& faces, const std::vector<int>& ofPatch)
{
  std::vector<int> out(faces.size(), -2); // -2: no patch seen yet
  for (std::size_t p = 0; p < faces.faceOfPatch.size(); ++p)
  {
    const int f = faces.faceOfPatch[p];
    if (f >= 0)
    {
      out[f] = out[f] == -2 || out[f] == ofPatch[p] ? ofPatch[p] : -1;
    }
  }
  std::replace(out.begin(), out.end(), -2, -1);
  return out;
}

} // namespace sr
