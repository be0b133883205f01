// Scene building: validation, triangulation of each input polygon into the patch's
// triangles, and the per-patch geometry (area, normal, reference box).
#include "scene/Scene.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace sr
{
namespace
{

// Newell's normal: robust for any planar polygon, convex or not; its length is twice
// the polygon's area.
Vec3 newellNormal(const std::vector<Vec3>& poly)
{
  Vec3 n;
  const std::size_t count = poly.size();
  for (std::size_t i = 0; i < count; ++i)
  {
    const Vec3& a = poly[i];
    const Vec3& b = poly[(i + 1) % count];
    n.x += (a.y - b.y) * (a.z + b.z);
    n.y += (a.z - b.z) * (a.x + b.x);
    n.z += (a.x - b.x) * (a.y + b.y);
  }
  return n;
}

double cross2(double ax, double ay, double bx, double by)
{
  return ax * by - ay * bx;
}

bool pointInTriangle2(const double* p, const double* a, const double* b, const double* c)
{
  const double d1 = cross2(b[0] - a[0], b[1] - a[1], p[0] - a[0], p[1] - a[1]);
  const double d2 = cross2(c[0] - b[0], c[1] - b[1], p[0] - b[0], p[1] - b[1]);
  const double d3 = cross2(a[0] - c[0], a[1] - c[1], p[0] - c[0], p[1] - c[1]);
  return d1 >= 0 && d2 >= 0 && d3 >= 0;
}

std::string cellMessage(const char* what, std::size_t cell)
{
  std::ostringstream os;
  os << what << " (cell " << cell << ")";
  return os.str();
}

} // namespace

std::vector<std::array<int, 3>> triangulatePolygon(const std::vector<Vec3>& poly)
{
  std::vector<std::array<int, 3>> out;
  const int n = static_cast<int>(poly.size());
  if (n < 3)
  {
    return out;
  }
  if (n == 3)
  {
    out.push_back({ 0, 1, 2 });
    return out;
  }
  // Ear clipping in the polygon's own plane: drop the normal's dominant axis.
  const Vec3 normal = newellNormal(poly);
  const int drop = std::fabs(normal.x) >= std::fabs(normal.y) && std::fabs(normal.x) >= std::fabs(normal.z)
    ? 0
    : (std::fabs(normal.y) >= std::fabs(normal.z) ? 1 : 2);
  const int u = (drop + 1) % 3, v = (drop + 2) % 3;
  const bool flip = normal[drop] < 0; // keep counter-clockwise in the projection
  std::vector<std::array<double, 2>> p(n);
  for (int i = 0; i < n; ++i)
  {
    p[i] = { poly[i][u], flip ? -poly[i][v] : poly[i][v] };
  }
  std::vector<int> ring(n);
  for (int i = 0; i < n; ++i)
  {
    ring[i] = i;
  }
  int guard = 0;
  while (ring.size() > 3 && guard < 4 * n * n)
  {
    ++guard;
    const int m = static_cast<int>(ring.size());
    bool clipped = false;
    for (int i = 0; i < m && !clipped; ++i)
    {
      const int ia = ring[(i + m - 1) % m], ib = ring[i], ic = ring[(i + 1) % m];
      const double turn = cross2(p[ib][0] - p[ia][0], p[ib][1] - p[ia][1], p[ic][0] - p[ib][0],
        p[ic][1] - p[ib][1]);
      if (turn <= 0)
      {
        continue; // reflex (or flat) corner: not an ear
      }
      bool empty = true;
      for (int k = 0; k < m && empty; ++k)
      {
        const int ik = ring[k];
        if (ik != ia && ik != ib && ik != ic)
        {
          empty = !pointInTriangle2(p[ik].data(), p[ia].data(), p[ib].data(), p[ic].data());
        }
      }
      if (empty)
      {
        out.push_back({ ia, ib, ic });
        ring.erase(ring.begin() + i);
        clipped = true;
      }
    }
    if (!clipped)
    {
      // Self-intersecting or degenerate outline: fall back to a fan of what is left.
      for (std::size_t k = 1; k + 1 < ring.size(); ++k)
      {
        out.push_back({ ring[0], ring[k], ring[k + 1] });
      }
      return out;
    }
  }
  if (ring.size() == 3)
  {
    out.push_back({ ring[0], ring[1], ring[2] });
  }
  return out;
}

namespace
{

constexpr std::size_t MaxBoundaryCorners = 16384;

// The polygon with repeated corners (and a closing repeat of the first) dropped.
std::vector<Vec3> ringOf(const std::vector<Vec3>& polygon)
{
  std::vector<Vec3> ring;
  for (const Vec3& q : polygon)
  {
    if (ring.empty() || !(q == ring.back()))
    {
      ring.push_back(q);
    }
  }
  while (ring.size() > 1 && ring.front() == ring.back())
  {
    ring.pop_back();
  }
  return ring;
}

using Point2d = std::array<double, 2>;

// The ring in the patch's plane: the normal's largest component dropped.
std::vector<Point2d> inPlane(const std::vector<Vec3>& ring, const Vec3& normal)
{
  const int drop = std::fabs(normal.x) >= std::fabs(normal.y) && std::fabs(normal.x) >= std::fabs(normal.z)
    ? 0 : std::fabs(normal.y) >= std::fabs(normal.z) ? 1 : 2;
  std::vector<Point2d> p(ring.size());
  for (std::size_t i = 0; i < ring.size(); ++i)
  {
    p[i][0] = drop == 0 ? ring[i].y : ring[i].x;
    p[i][1] = drop == 2 ? ring[i].y : ring[i].z;
  }
  return p;
}

double turn(const Point2d& a, const Point2d& b, const Point2d& c)
{
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

// Whether two non-adjacent edges of a ring, in the patch's plane, meet: then it is not
// the boundary of the region its triangles tile.
bool crossesItself(const std::vector<Vec3>& ring, const Vec3& normal)
{
  const std::size_t n = ring.size();
  const std::vector<Point2d> p = inPlane(ring, normal);
  auto orient = [](const Point2d& a, const Point2d& b, const Point2d& c) {
    const double v = turn(a, b, c);
    return (v > 0) - (v < 0);
  };
  for (std::size_t i = 0; i < n; ++i)
  {
    const auto& a = p[i];
    const auto& b = p[(i + 1) % n];
    const double loU = std::min(a[0], b[0]), hiU = std::max(a[0], b[0]);
    const double loW = std::min(a[1], b[1]), hiW = std::max(a[1], b[1]);
    for (std::size_t j = i + 2; j < n; ++j)
    {
      if (i == 0 && j == n - 1)
      {
        continue; // the closing edge is adjacent to the first
      }
      const auto& c = p[j];
      const auto& d = p[(j + 1) % n];
      if (std::max(c[0], d[0]) < loU || std::min(c[0], d[0]) > hiU ||
        std::max(c[1], d[1]) < loW || std::min(c[1], d[1]) > hiW)
      {
        continue;
      }
      // Touching or crossing (collinear overlaps included): not a simple boundary.
      const int o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
      if (o1 * o2 <= 0 && o3 * o4 <= 0)
      {
        return true;
      }
    }
  }
  return false;
}

// Appends the convex hull of a boundary's corners (Andrew's monotone chain in the patch's
// plane, corners on a hull edge left out), in the boundary's winding.
void appendCornerHull(const Vec3* boundary, int count, const Vec3& normal, std::vector<Vec3>& out)
{
  const std::vector<Vec3> ring(boundary, boundary + count);
  const std::vector<Point2d> p = inPlane(ring, normal);
  std::vector<int> order(count);
  for (int i = 0; i < count; ++i)
  {
    order[i] = i;
  }
  std::sort(order.begin(), order.end(), [&](int a, int b) { return p[a] < p[b]; });
  // A corner whose turn is within rounding of straight lies on the hull's edge.
  auto convexTurn = [&](int a, int b, int c) {
    const double da = std::hypot(p[b][0] - p[a][0], p[b][1] - p[a][1]);
    const double dc = std::hypot(p[c][0] - p[b][0], p[c][1] - p[b][1]);
    return turn(p[a], p[b], p[c]) > 1e-12 * da * dc;
  };
  std::vector<int> hull(2 * count);
  int k = 0;
  for (int j = 0; j < count; ++j) // the lower chain
  {
    while (k >= 2 && !convexTurn(hull[k - 2], hull[k - 1], order[j]))
    {
      --k;
    }
    hull[k++] = order[j];
  }
  for (int j = count - 2, lower = k + 1; j >= 0; --j) // the upper chain
  {
    while (k >= lower && !convexTurn(hull[k - 2], hull[k - 1], order[j]))
    {
      --k;
    }
    hull[k++] = order[j];
  }
  hull.resize(k - 1); // the last is the first again
  // The chain runs counter-clockwise in the dropped axis' frame: reversed where the
  // boundary's winding runs the other way there.
  double twiceArea = 0;
  for (int i = 0; i < count; ++i)
  {
    twiceArea += turn(p[0], p[i], p[(i + 1) % count]);
  }
  if (twiceArea < 0)
  {
    std::reverse(hull.begin(), hull.end());
  }
  for (const int i : hull)
  {
    out.push_back(ring[i]);
  }
}

// Appends the polygon as the patch's boundary when it is planar (within `offset` of the
// patch's plane), does not cross itself, and encloses the area its triangles tile, in
// the patch's winding; appends nothing else.
void appendBoundary(
  const std::vector<Vec3>& polygon, const Patch& patch, double offset, std::vector<Vec3>& out)
{
  const std::vector<Vec3> ring = ringOf(polygon);
  // Larger rings keep their triangles: the crossing test is quadratic in the corners.
  if (ring.size() < 3 || ring.size() > MaxBoundaryCorners)
  {
    return;
  }
  Vec3 twiceArea;
  for (std::size_t i = 0; i < ring.size(); ++i)
  {
    if (!(std::fabs(dot(patch.normal, ring[i] - patch.centroid)) <= offset))
    {
      return; // warped: its triangles are not one plane
    }
    twiceArea = twiceArea + cross(ring[i] - ring[0], ring[(i + 1) % ring.size()] - ring[0]);
  }
  const double area = 0.5 * dot(twiceArea, patch.normal);
  if (!(std::fabs(area - patch.area) <= 1e-9 * patch.area) || crossesItself(ring, patch.normal))
  {
    return;
  }
  out.insert(out.end(), ring.begin(), ring.end());
}

// Appends the polygon as the patch's outline when it is planar and strictly convex (its
// triangles then tile exactly it), with repeated corners dropped; appends nothing else.
// Planar means within `offset` (what counts as touching) of the patch's plane.
void appendOutline(
  const std::vector<Vec3>& polygon, const Patch& patch, double offset, std::vector<Vec3>& out)
{
  const std::vector<Vec3> ring = ringOf(polygon);
  const int count = static_cast<int>(ring.size());
  if (count < 3 || count > Scene::MaxOutlineCorners)
  {
    return;
  }
  const double size = length(patch.box.diagonal());
  for (const Vec3& q : ring)
  {
    if (!(std::fabs(dot(patch.normal, q - patch.centroid)) <= offset))
    {
      return; // warped: its triangles are not one plane
    }
  }
  for (int i = 0; i < count; ++i)
  {
    const Vec3& a = ring[i];
    const Vec3& b = ring[(i + 1) % count];
    const Vec3& c = ring[(i + 2) % count];
    if (!(dot(cross(b - a, c - b), patch.normal) > offset * size))
    {
      return; // concave, or a corner on a straight edge
    }
  }
  out.insert(out.end(), ring.begin(), ring.end());
}


// The checks on the input as a whole, before anything is built: the shapes of the
// arrays, then every point and every radiometry value.
bool checkInput(const SceneInput& in, std::string& error)
{
  const std::size_t cells = in.polygons.size();
  if (in.channels != 1 && in.channels != 3)
  {
    error = "channels must be 1 or 3";
    return false;
  }
  if (in.emission.size() != cells * in.channels || in.reflectance.size() != cells * in.channels)
  {
    error = "emission and reflectance need one value per polygon and channel";
    return false;
  }
  if (!in.obstruction.empty() && in.obstruction.size() != cells)
  {
    error = "obstruction flags need one value per polygon, or none";
    return false;
  }
  for (std::size_t i = 0; i < in.points.size(); ++i)
  {
    if (!isFinite(in.points[i]))
    {
      error = "point " + std::to_string(i) + " is not finite (NaN or infinity)";
      return false;
    }
  }
  for (std::size_t i = 0; i < cells * in.channels; ++i)
  {
    const std::size_t cell = i / in.channels;
    if (!in.obstruction.empty() && in.obstruction[cell] != 0)
    {
      continue; // not read
    }
    if (!(in.emission[i] >= 0) || !std::isfinite(in.emission[i]))
    {
      error = cellMessage("emission must be finite and not negative", cell);
      return false;
    }
    if (!(in.reflectance[i] >= 0 && in.reflectance[i] < 1))
    {
      error = cellMessage("reflectance must lie in [0, 1)", cell);
      return false;
    }
  }
  return true;
}

// The corners of input cell `cell`; false, with the cell's message, on a point id out of
// range (an error, not a skipped cell: the input itself is broken).
bool cellCorners(const SceneInput& in, std::size_t cell, std::vector<Vec3>& poly, std::string& error)
{
  const std::vector<std::int64_t>& ids = in.polygons[cell];
  poly.reserve(ids.size());
  for (std::int64_t id : ids)
  {
    if (id < 0 || id >= static_cast<std::int64_t>(in.points.size()))
    {
      error = cellMessage("point id out of range", cell);
      return false;
    }
    poly.push_back(in.points[id]);
  }
  return true;
}

// The patch of input cell `cell` (corners `poly`): its triangles appended to `triangles`,
// its area, normal, centroid, box and radiometry. False, its triangles taken back, when
// the cell is degenerate: its area negligible against its size (a relative test).
bool makePatch(const SceneInput& in, std::size_t cell, const std::vector<Vec3>& poly, int patchId,
  std::vector<Triangle>& triangles, Patch& patch)
{
  const std::vector<std::int64_t>& ids = in.polygons[cell];
  patch.inputCell = static_cast<int>(cell);
  patch.firstTriangle = static_cast<int>(triangles.size());
  Vec3 weighted;
  for (const std::array<int, 3>& t : triangulatePolygon(poly))
  {
    const double area = 0.5 * length(cross(poly[t[1]] - poly[t[0]], poly[t[2]] - poly[t[0]]));
    if (!(area > 0))
    {
      continue; // a sliver ear adds nothing and could only confuse the ray tests
    }
    triangles.push_back({ { int(ids[t[0]]), int(ids[t[1]]), int(ids[t[2]]) }, patchId });
    patch.area += area;
    weighted += (poly[t[0]] + poly[t[1]] + poly[t[2]]) * (area / 3.0);
  }
  patch.triangleCount = static_cast<int>(triangles.size()) - patch.firstTriangle;
  Box box;
  for (const Vec3& q : poly)
  {
    box.expand(q);
  }
  const double size = length(box.diagonal());
  if (patch.triangleCount == 0 || !(patch.area > 1e-24 * size * size) || size == 0)
  {
    triangles.resize(patch.firstTriangle);
    return false;
  }
  patch.normal = normalize(newellNormal(poly));
  patch.centroid = weighted / patch.area;
  patch.box = box;
  patch.obstruction = !in.obstruction.empty() && in.obstruction[cell] != 0;
  for (int c = 0; c < 3; ++c)
  {
    const int src = in.channels == 3 ? c : 0;
    patch.emission[c] = patch.obstruction ? 0.0 : in.emission[cell * in.channels + src];
    patch.reflectance[c] = patch.obstruction ? 0.0 : in.reflectance[cell * in.channels + src];
  }
  return true;
}

// Each triangle's corners by value: one cache line per triangle for the ray tests, no
// indirection through the point ids.
std::vector<std::array<Vec3, 3>> triangleCorners(
  const std::vector<Vec3>& points, const std::vector<Triangle>& triangles)
{
  std::vector<std::array<Vec3, 3>> corners(triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      corners[t][c] = points[triangles[t].v[c]];
    }
  }
  return corners;
}

// Two parts: a billionth of the scene's own size (what the shadow segments and shafts
// need to step off a surface), and 256 units of rounding of its largest coordinate
// (what a difference of two coordinates can be off by). Not a billionth of the largest
// coordinate: a building 5e6 m from the origin kept no gap below 5 mm that way.
double selfHitOffsetOf(const Box& bounds, bool noPatches)
{
  if (noPatches)
  {
    return 0;
  }
  return std::max(1e-9 * length(bounds.diagonal()),
    256 * std::numeric_limits<double>::epsilon() * bounds.magnitude());
}

} // namespace

bool Scene::build(const SceneInput& in, std::string& error)
{
  *this = Scene();
  if (!checkInput(in, error))
  {
    return false;
  }
  const std::size_t cells = in.polygons.size();
  Channels = in.channels;
  Points = in.points;
  PatchOfCell.assign(cells, -1);
  for (std::size_t cell = 0; cell < cells; ++cell)
  {
    std::vector<Vec3> poly;
    if (!cellCorners(in, cell, poly, error))
    {
      *this = Scene();
      return false;
    }
    if (poly.size() < 3)
    {
      Skipped.push_back({ static_cast<int>(cell), SkipReason::TooFewPoints });
      continue;
    }
    Patch patch;
    const int patchId = static_cast<int>(Patches.size());
    if (!makePatch(in, cell, poly, patchId, Triangles, patch))
    {
      Skipped.push_back({ static_cast<int>(cell), SkipReason::ZeroArea });
      continue;
    }
    Bounds.expand(patch.box);
    for (int c = 0; c < 3; ++c)
    {
      MaxReflectance = std::max(MaxReflectance, patch.reflectance[c]);
    }
    PatchOfCell[cell] = patchId;
    Patches.push_back(patch);
  }
  Corners = triangleCorners(Points, Triangles);
  SelfHitOffset = selfHitOffsetOf(Bounds, Patches.empty());
  // The outlines need the offset (what counts as planar), so they come last.
  for (const Patch& patch : Patches)
  {
    std::vector<Vec3> poly;
    cellCorners(in, static_cast<std::size_t>(patch.inputCell), poly, error); // checked above
    appendOutline(poly, patch, SelfHitOffset, OutlineCorners);
    OutlineStart.push_back(static_cast<int>(OutlineCorners.size()));
    if (OutlineStart.back() == OutlineStart[OutlineStart.size() - 2])
    {
      appendBoundary(poly, patch, SelfHitOffset, BoundaryCorners); // not convex: any boundary
    }
    const int bounded = static_cast<int>(BoundaryCorners.size()) - BoundaryStart.back();
    if (bounded > 0)
    {
      appendCornerHull(&BoundaryCorners[BoundaryStart.back()], bounded, patch.normal, HullCorners);
    }
    BoundaryStart.push_back(static_cast<int>(BoundaryCorners.size()));
    HullStart.push_back(static_cast<int>(HullCorners.size()));
  }
  Faces = mergePlanarFaces(*this, SelfHitOffset, MaxOutlineCorners);
  Solids = findClosedSolids(*this, Faces);
  return true;
}

} // namespace sr
