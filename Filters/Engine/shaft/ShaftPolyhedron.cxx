#include "shaft/ShaftPolyhedron.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace sr
{

namespace
{

/// The extent box as a polyhedron: Box::corner numbering (bit 0 = x, 1 = y, 2 = z), faces
/// -x, +x, -y, +y, -z, +z, each counter-clockwise seen from outside.
ShaftPolyhedron boxPolyhedron(const Box& box)
{
  static const int loops[6][4] = {
    { 0, 4, 6, 2 }, // -x
    { 1, 3, 7, 5 }, // +x
    { 0, 1, 5, 4 }, // -y
    { 2, 6, 7, 3 }, // +y
    { 0, 2, 3, 1 }, // -z
    { 4, 5, 7, 6 }, // +z
  };
  ShaftPolyhedron p;
  for (int c = 0; c < 8; ++c)
  {
    p.vertices.push_back(box.corner(c));
  }
  for (int f = 0; f < 6; ++f)
  {
    ShaftPolyhedronFace face;
    face.loop.assign(loops[f], loops[f] + 4);
    face.source = ShaftPolyhedronFace::ExtentFace;
    face.index = f;
    const int axis = f / 2;
    const bool high = (f % 2) == 1;
    face.normal[axis] = high ? 1 : -1;
    face.d = high ? -box.hi[axis] : box.lo[axis];
    p.faces.push_back(face);
  }
  return p;
}

/// Which side of the plane dot(n, x) + d = 0 each vertex lies on: 1 beyond it, -1 inside,
/// 0 within `eps` of it (on it).
std::vector<int> planeSides(const ShaftPolyhedron& p, const Vec3& n, double d, double eps)
{
  std::vector<int> side(p.vertices.size());
  for (std::size_t v = 0; v < p.vertices.size(); ++v)
  {
    const double s = dot(n, p.vertices[v]) + d;
    side[v] = s > eps ? 1 : (s < -eps ? -1 : 0);
  }
  return side;
}

/// Where the plane crosses the polyhedron's edges, made once per edge, so the two faces
/// of an edge share the point and the polyhedron stays closed. New points go on the
/// polyhedron's vertices, on the plane (side 0).
class EdgeCrossings
{
public:
  EdgeCrossings(ShaftPolyhedron& p, std::vector<int>& side, const Vec3& n, double d)
    : P(p)
    , Side(side)
    , N(n)
    , D(d)
  {
  }

  int vertex(int a, int b)
  {
    const std::pair<int, int> key(std::min(a, b), std::max(a, b));
    const auto it = this->Crossing.find(key);
    if (it != this->Crossing.end())
    {
      return it->second;
    }
    // Interpolate from the edge's lower id so both faces compute the same point.
    const Vec3& pa = this->P.vertices[key.first];
    const Vec3& pb = this->P.vertices[key.second];
    const double sa = dot(this->N, pa) + this->D, sb = dot(this->N, pb) + this->D;
    const double t = sa / (sa - sb);
    this->P.vertices.push_back(pa + (pb - pa) * t);
    this->Side.push_back(0);
    const int id = static_cast<int>(this->P.vertices.size()) - 1;
    this->Crossing.emplace(key, id);
    return id;
  }

private:
  ShaftPolyhedron& P;
  std::vector<int>& Side;
  const Vec3 N;
  const double D;
  std::map<std::pair<int, int>, int> Crossing; // undirected edge -> new vertex
};

/// Each face's part inside the plane (its vertices on the inside or on the plane, and
/// where its edges cross the plane); faces left with fewer than 3 corners are dropped.
std::vector<ShaftPolyhedronFace> clipFaces(
  const ShaftPolyhedron& p, const std::vector<int>& side, EdgeCrossings& crossings)
{
  std::vector<ShaftPolyhedronFace> kept;
  for (const ShaftPolyhedronFace& face : p.faces)
  {
    ShaftPolyhedronFace out = face;
    out.loop.clear();
    const std::size_t m = face.loop.size();
    for (std::size_t i = 0; i < m; ++i)
    {
      const int a = face.loop[i], b = face.loop[(i + 1) % m];
      if (side[a] <= 0)
      {
        out.loop.push_back(a);
      }
      if ((side[a] < 0 && side[b] > 0) || (side[a] > 0 && side[b] < 0))
      {
        out.loop.push_back(crossings.vertex(a, b));
      }
    }
    if (out.loop.size() >= 3)
    {
      kept.push_back(std::move(out));
    }
  }
  return kept;
}

/// Appends the cap to `kept`: every vertex still in use that lies on the plane, ordered
/// around their centroid. They all lie on the boundary of the (convex) cut, so angles
/// order them. No cap when fewer than 3 (the plane only touches).
void addCap(const ShaftPolyhedron& p, const std::vector<int>& side, const Vec3& n, double d,
  int planeIndex, std::vector<ShaftPolyhedronFace>& kept)
{
  std::vector<char> used(p.vertices.size(), 0);
  for (const ShaftPolyhedronFace& face : kept)
  {
    for (int v : face.loop)
    {
      used[v] = 1;
    }
  }
  std::vector<int> cap;
  Vec3 centre;
  for (std::size_t v = 0; v < p.vertices.size(); ++v)
  {
    if (used[v] && side[v] == 0)
    {
      cap.push_back(static_cast<int>(v));
      centre += p.vertices[v];
    }
  }
  if (cap.size() < 3)
  {
    return;
  }
  centre = centre / static_cast<double>(cap.size());
  // In-plane basis (u, w) with u x w = n, so increasing angle is counter-clockwise seen
  // from outside.
  const Vec3 helper = std::fabs(n.x) < 0.9 ? Vec3{ 1, 0, 0 } : Vec3{ 0, 1, 0 };
  const Vec3 u = normalize(cross(helper, n));
  const Vec3 w = cross(n, u);
  std::vector<std::pair<double, int>> byAngle;
  for (int v : cap)
  {
    const Vec3 r = p.vertices[v] - centre;
    byAngle.emplace_back(std::atan2(dot(r, w), dot(r, u)), v);
  }
  std::sort(byAngle.begin(), byAngle.end());
  ShaftPolyhedronFace face;
  for (const auto& av : byAngle)
  {
    face.loop.push_back(av.second);
  }
  face.source = ShaftPolyhedronFace::Plane;
  face.index = planeIndex;
  face.normal = n;
  face.d = d;
  kept.push_back(std::move(face));
}

/// Keeps the part of `p` where dot(n, x) + d <= 0 (n unit). Vertices within `eps` of the
/// plane count as on it, so a plane through existing vertices or edges adds no slivers.
/// Returns false when nothing is left.
bool clip(ShaftPolyhedron& p, const Vec3& n, double d, double eps, int planeIndex)
{
  std::vector<int> side = planeSides(p, n, d, eps);
  const bool anyOut = std::any_of(side.begin(), side.end(), [](int s) { return s > 0; });
  const bool anyIn = std::any_of(side.begin(), side.end(), [](int s) { return s < 0; });
  if (!anyOut)
  {
    return true; // the plane cuts nothing away
  }
  if (!anyIn)
  {
    p.faces.clear();
    p.vertices.clear();
    return false; // all of it on or beyond the plane: no volume left
  }
  EdgeCrossings crossings(p, side, n, d);
  std::vector<ShaftPolyhedronFace> kept = clipFaces(p, side, crossings);
  addCap(p, side, n, d, planeIndex, kept);
  p.faces = std::move(kept);
  return true;
}

/// Drops vertices no face uses and renumbers the loops.
void compact(ShaftPolyhedron& p)
{
  std::vector<int> newId(p.vertices.size(), -1);
  std::vector<Vec3> vertices;
  for (ShaftPolyhedronFace& face : p.faces)
  {
    for (int& v : face.loop)
    {
      if (newId[v] < 0)
      {
        newId[v] = static_cast<int>(vertices.size());
        vertices.push_back(p.vertices[v]);
      }
      v = newId[v];
    }
  }
  p.vertices = std::move(vertices);
}

} // namespace

ShaftPolyhedron shaftPolyhedron(const Shaft& shaft)
{
  if (shaft.extent.empty())
  {
    return {};
  }
  // The tolerance (a few ulps of the scene's scale) is left out: widening by it would
  // round every edge and corner into slivers a tolerance wide, and draw nothing visible.
  Box extent = shaft.extent;
  // "On the plane" within a few ulps of the scene's scale: only rounding, never geometry.
  const double scale = std::max(extent.magnitude(), length(extent.diagonal()));
  const double eps = 1e-12 * std::max(scale, 1e-300);
  // Two coplanar flat boxes give a flat extent box. Both share that axis's values, so no
  // plane of the set involves it: the shaft is drawn as a slab as thick as the tests'
  // tolerance accepts (or a few ulps), which stays a closed polyhedron.
  const double slab = std::max(shaft.tolerance, 1e-9 * std::max(scale, 1e-300));
  for (int axis = 0; axis < 3; ++axis)
  {
    if (extent.hi[axis] - extent.lo[axis] <= eps)
    {
      extent.lo[axis] -= slab;
      extent.hi[axis] += slab;
    }
  }

  ShaftPolyhedron p = boxPolyhedron(extent);
  for (int i = 0; i < shaft.planeCount && i < static_cast<int>(shaft.planes.size()); ++i)
  {
    const ShaftPlane& plane = shaft.planes[i];
    const double len = length(plane.normal);
    if (!(len > 0) || !std::isfinite(len))
    {
      continue;
    }
    const Vec3 n = plane.normal / len;
    const double d = plane.d / len;
    if (!clip(p, n, d, eps, i))
    {
      return {};
    }
  }
  compact(p);
  return p;
}

double polyhedronVolume(const ShaftPolyhedron& polyhedron)
{
  // Sum of signed tetrahedra (origin shifted to a vertex to limit cancellation).
  if (polyhedron.vertices.empty())
  {
    return 0;
  }
  const Vec3 o = polyhedron.vertices[0];
  double six = 0;
  for (const ShaftPolyhedronFace& face : polyhedron.faces)
  {
    const Vec3 a = polyhedron.vertices[face.loop[0]] - o;
    for (std::size_t i = 1; i + 1 < face.loop.size(); ++i)
    {
      const Vec3 b = polyhedron.vertices[face.loop[i]] - o;
      const Vec3 c = polyhedron.vertices[face.loop[i + 1]] - o;
      six += dot(a, cross(b, c));
    }
  }
  return six / 6.0;
}

} // namespace sr
