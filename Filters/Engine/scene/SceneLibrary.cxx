#include "scene/SceneLibrary.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace sr
{
namespace
{

void addPolygon(SceneInput& s, const std::vector<std::int64_t>& ids, const double* e, const double* r)
{
  s.polygons.push_back(ids);
  for (int c = 0; c < s.channels; ++c)
  {
    s.emission.push_back(e[s.channels == 3 ? c : 0]);
    s.reflectance.push_back(r[s.channels == 3 ? c : 0]);
  }
}

// Orders quad a, b, c, d so that its normal points towards `toward` (walls face into the
// room, block faces away from their block).
void appendFacing(SceneInput& s, Vec3 a, Vec3 b, Vec3 c, Vec3 d, const Vec3& toward, int n, int m,
  const double* e, const double* r)
{
  const Vec3 normal = cross(b - a, d - a);
  if (dot(normal, toward - (a + b + c + d) * 0.25) < 0)
  {
    std::swap(b, d);
    std::swap(n, m);
  }
  appendGrid(s, a, b, c, d, n, m, e, r);
}

// Walls and roof of the box building over ground cells [x0, x1) x [y0, y1), `floors`
// cells high, each face meshed into cells of side h, facing out.
void appendBuilding(SceneInput& s, int x0, int y0, int x1, int y1, int floors, double h,
  const double* e, const double* r)
{
  const double ax = x0 * h, ay = y0 * h, bx = x1 * h, by = y1 * h, top = floors * h;
  const Vec3 center((ax + bx) / 2, (ay + by) / 2, top / 2);
  const int w = x1 - x0, d = y1 - y0;
  appendFacing(s, { ax, ay, 0 }, { bx, ay, 0 }, { bx, ay, top }, { ax, ay, top },
    { center[0], ay - 1, center[2] }, w, floors, e, r);
  appendFacing(s, { ax, by, 0 }, { bx, by, 0 }, { bx, by, top }, { ax, by, top },
    { center[0], by + 1, center[2] }, w, floors, e, r);
  appendFacing(s, { ax, ay, 0 }, { ax, by, 0 }, { ax, by, top }, { ax, ay, top },
    { ax - 1, center[1], center[2] }, d, floors, e, r);
  appendFacing(s, { bx, ay, 0 }, { bx, by, 0 }, { bx, by, top }, { bx, ay, top },
    { bx + 1, center[1], center[2] }, d, floors, e, r);
  appendFacing(s, { ax, ay, top }, { bx, ay, top }, { bx, by, top }, { ax, by, top },
    { center[0], center[1], top + 1 }, w, d, e, r);
}

// A sphere's triangles, counter-clockwise seen from outside (outward normals): `rings`
// latitude bands of 2 rings segments, the quads between two rings split in two, so that
// every patch is planar.
void appendSphere(SceneInput& s, const Vec3& c, double radius, int rings, const double* e, const double* r)
{
  const double pi = 3.14159265358979323846;
  const int seg = 2 * rings;
  const std::int64_t north = static_cast<std::int64_t>(s.points.size());
  s.points.push_back(c + Vec3(0, 0, radius));
  for (int i = 1; i < rings; ++i)
  {
    const double t = pi * i / rings;
    for (int j = 0; j < seg; ++j)
    {
      const double f = 2 * pi * j / seg;
      s.points.push_back(c + Vec3(std::sin(t) * std::cos(f), std::sin(t) * std::sin(f), std::cos(t)) * radius);
    }
  }
  const std::int64_t south = static_cast<std::int64_t>(s.points.size());
  s.points.push_back(c - Vec3(0, 0, radius));
  auto at = [&](int i, int j) { return north + 1 + std::int64_t(i - 1) * seg + (j % seg); };
  for (int j = 0; j < seg; ++j)
  {
    addPolygon(s, { north, at(1, j), at(1, j + 1) }, e, r);
    addPolygon(s, { south, at(rings - 1, j + 1), at(rings - 1, j) }, e, r);
    for (int i = 1; i + 1 < rings; ++i)
    {
      addPolygon(s, { at(i, j), at(i + 1, j), at(i + 1, j + 1) }, e, r);
      addPolygon(s, { at(i, j), at(i + 1, j + 1), at(i, j + 1) }, e, r);
    }
  }
}

} // namespace

// The six faces of the box lo..hi, each split n x n, facing into the box (inward) or out
// of it. Faces go -x, +x, -y, +y, -z, +z; quad corners (lo, lo), (hi, lo), (hi, hi),
// (lo, hi) in the face's two other axes, taken cyclically after the normal axis.
void appendBoxFaces(SceneInput& s, const Vec3& lo, const Vec3& hi, int n, bool inward,
  const double* e, const double* r)
{
  const Vec3 center = (lo + hi) * 0.5;
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int side = 0; side < 2; ++side)
    {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      Vec3 q[4];
      for (int k = 0; k < 4; ++k)
      {
        q[k][axis] = side ? hi[axis] : lo[axis];
        q[k][u] = (k == 1 || k == 2) ? hi[u] : lo[u];
        q[k][v] = (k >= 2) ? hi[v] : lo[v];
      }
      // Outward: a point beyond the face, outside the box.
      Vec3 away = q[0];
      away[axis] += (side ? 1 : -1) * (hi[axis] - lo[axis] + 1);
      appendFacing(s, q[0], q[1], q[2], q[3], inward ? center : away, n, n, e, r);
    }
  }
}

void appendGrid(SceneInput& s, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, int n,
  int m, const double* e, const double* r)
{
  const std::int64_t base = static_cast<std::int64_t>(s.points.size());
  for (int j = 0; j <= m; ++j)
  {
    const double v = double(j) / m;
    for (int i = 0; i <= n; ++i)
    {
      const double u = double(i) / n;
      s.points.push_back(a * ((1 - u) * (1 - v)) + b * (u * (1 - v)) + c * (u * v) + d * ((1 - u) * v));
    }
  }
  for (int j = 0; j < m; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const std::int64_t p = base + j * (n + 1) + i;
      addPolygon(s, { p, p + 1, p + n + 2, p + n + 1 }, e, r);
    }
  }
}

void appendBox(SceneInput& s, const Vec3& lo, const Vec3& hi, const double* e, const double* r)
{
  appendBoxFaces(s, lo, hi, 1, false, e, r);
}

SceneInput cornellBox(int n)
{
  n = n < 1 ? 1 : n;
  SceneInput s;
  s.channels = 3;
  const double white[3] = { 0.725, 0.71, 0.68 }, red[3] = { 0.63, 0.065, 0.05 },
               green[3] = { 0.14, 0.45, 0.091 }, black[3] = { 0, 0, 0 },
               light[3] = { 17, 12, 4 }, lightR[3] = { 0.78, 0.78, 0.78 };
  const Vec3 room(278, 274.4, 279.6);
  // Walls (Cornell Program of Computer Graphics data, mm), meshed n x n, facing inward.
  appendFacing(s, { 552.8, 0, 0 }, { 0, 0, 0 }, { 0, 0, 559.2 }, { 549.6, 0, 559.2 }, room, n, n, black, white);
  appendFacing(s, { 556, 548.8, 0 }, { 556, 548.8, 559.2 }, { 0, 548.8, 559.2 }, { 0, 548.8, 0 }, room, n, n, black, white);
  appendFacing(s, { 549.6, 0, 559.2 }, { 0, 0, 559.2 }, { 0, 548.8, 559.2 }, { 556, 548.8, 559.2 }, room, n, n, black, white);
  appendFacing(s, { 0, 0, 559.2 }, { 0, 0, 0 }, { 0, 548.8, 0 }, { 0, 548.8, 559.2 }, room, n, n, black, green);
  appendFacing(s, { 552.8, 0, 0 }, { 549.6, 0, 559.2 }, { 556, 548.8, 559.2 }, { 556, 548.8, 0 }, room, n, n, black, red);
  // The light: 130 x 105 mm, 1 mm below the ceiling, facing down, meshed 3 x 3 so that
  // shadows see 36 emitter samples at the default 4 per patch.
  appendFacing(s, { 343, 547.8, 227 }, { 343, 547.8, 332 }, { 213, 547.8, 332 }, { 213, 547.8, 227 },
    { 278, 0, 279.5 }, 3, 3, light, lightR);
  // The blocks: top quad given, sides down to the floor; faces point away from the block.
  const double blocks[2][4][2] = { { { 130, 65 }, { 82, 225 }, { 240, 272 }, { 290, 114 } },
    { { 423, 247 }, { 265, 296 }, { 314, 456 }, { 472, 406 } } };
  const double heights[2] = { 165, 330 };
  for (int b = 0; b < 2; ++b)
  {
    const double h = heights[b];
    const int k = std::max(1, n * int(h) / 550 + 1);
    Vec3 center(0, h / 2, 0);
    for (const auto& c : blocks[b])
    {
      center.x += c[0] / 4;
      center.z += c[1] / 4;
    }
    auto at = [&](int i, double y) { return Vec3(blocks[b][i][0], y, blocks[b][i][1]); };
    const Vec3 above = center + Vec3(0, h, 0);
    appendFacing(s, at(0, h), at(1, h), at(2, h), at(3, h), above, k, k, black, white);
    for (int i = 0; i < 4; ++i)
    {
      const int j = (i + 1) % 4;
      const Vec3 mid = (at(i, h / 2) + at(j, h / 2)) * 0.5;
      appendFacing(s, at(i, 0), at(j, 0), at(j, h), at(i, h), mid * 2.0 - center, k, k, black, white);
    }
  }
  return s;
}

SceneInput clutteredRoom(int boxes, int n, unsigned seed)
{
  n = n < 1 ? 1 : n;
  SceneInput s;
  s.channels = 1;
  const double wall = 0.6, black = 0, light = 20, boxR = 0.5;
  const Vec3 lo(0, 0, 0), hi(10, 4, 10);
  // Room: six walls facing inward, each n x n.
  appendBoxFaces(s, lo, hi, n, true, &black, &wall);
  appendFacing(s, { 4, 3.95, 4 }, { 6, 3.95, 4 }, { 6, 3.95, 6 }, { 4, 3.95, 6 }, { 5, 0, 5 }, 2, 2, &light, &wall);
  // Clutter: boxes of 0.1 to 0.5 on a side, anywhere below 3 m.
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(0.3, 9.2), height(0.0, 2.8), size(0.1, 0.5);
  for (int b = 0; b < boxes; ++b)
  {
    const Vec3 corner(pos(rng), height(rng), pos(rng));
    const Vec3 extent(size(rng), size(rng), size(rng));
    appendBox(s, corner, corner + extent, &black, &boxR);
  }
  return s;
}

SceneInput clutteredFurnace(
  double reflectance, double floorGap, int boxes, int subdivisions, unsigned seed)
{
  SceneInput s;
  const double e[1] = { 1.0 };
  const double r[1] = { reflectance };
  appendBoxFaces(s, { 0, 0, 0 }, { 1, 1, 1 }, subdivisions, true, e, r);
  // One box per cell of a 4 x 4 grid over the floor, so that no two overlap.
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int k = 0; k < std::min(boxes, 16); ++k)
  {
    const int cell = (k * 7) % 16;
    const double cx = 0.125 + 0.25 * (cell % 4), cy = 0.125 + 0.25 * (cell / 4);
    const double half = 0.04 + 0.05 * unit(rng);
    const double height = 0.08 + 0.15 * unit(rng);
    const double z0 = k % 2 == 0 ? floorGap : 0.2 + 0.4 * unit(rng);
    appendBoxFaces(s, { cx - half, cy - half, z0 }, { cx + half, cy + half, z0 + height }, 1,
      false, e, r);
  }
  return s;
}

SceneInput scalingRoom(int boxes, int n, unsigned seed)
{
  n = std::max(1, n);
  SceneInput s;
  const double black = 0, wall = 0.6, light = 20, boxR = 0.5;
  appendBoxFaces(s, { 0, 0, 0 }, { 1, 1, 1 }, n, true, &black, &wall);
  appendFacing(s, { 0.4, 0.4, 0.995 }, { 0.6, 0.4, 0.995 }, { 0.6, 0.6, 0.995 }, { 0.4, 0.6, 0.995 },
    { 0.5, 0.5, 0 }, 2, 2, &light, &wall);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(0.02, 0.9), size(0.02, 0.08);
  for (int b = 0; b < boxes; ++b)
  {
    const Vec3 corner(pos(rng), pos(rng), pos(rng));
    appendBox(s, corner, corner + Vec3(size(rng), size(rng), size(rng)), &black, &boxR);
  }
  return s;
}

SceneInput densityRoom(int boxes, int n, unsigned seed)
{
  boxes = std::max(1, boxes);
  n = std::max(1, n);
  const double side = std::cbrt(double(boxes)), black = 0, wall = 0.6, light = 20, boxR = 0.5;
  SceneInput s;
  appendBoxFaces(s, { 0, 0, 0 }, { side, side, side }, int(std::ceil(side * n)), true, &black, &wall);
  const double a = 0.4 * side, b = 0.6 * side, top = side - 0.01;
  appendFacing(s, { a, a, top }, { b, a, top }, { b, b, top }, { a, b, top }, { a, a, 0 }, 2, 2, &light, &wall);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(0.0, std::max(0.0, side - 0.5)), size(0.1, 0.5);
  for (int k = 0; k < boxes; ++k)
  {
    const Vec3 corner(pos(rng), pos(rng), pos(rng));
    appendBox(s, corner, corner + Vec3(size(rng), size(rng), size(rng)), &black, &boxR);
  }
  return s;
}

SceneInput sphereRoom(int rings, unsigned seed)
{
  rings = std::max(2, rings);
  const double black = 0, wall = 0.6, light = 20, ball = 0.5, side = 4;
  SceneInput s;
  appendBoxFaces(s, { 0, 0, 0 }, { side, side, side }, 6, true, &black, &wall);
  appendFacing(s, { 1.6, 1.6, 3.99 }, { 2.4, 1.6, 3.99 }, { 2.4, 2.4, 3.99 }, { 1.6, 2.4, 3.99 },
    { 2, 2, 0 }, 2, 2, &light, &wall);
  // One sphere in each quarter of the floor plan, at a height of its own: none touch.
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2), height(0.8, 2.8);
  for (int k = 0; k < 4; ++k)
  {
    const Vec3 c(1 + 2 * (k % 2) + jitter(rng), 1 + 2 * (k / 2) + jitter(rng), height(rng));
    appendSphere(s, c, 0.6, rings, &black, &ball);
  }
  return s;
}

SceneInput openGround(int objects, int n, unsigned seed)
{
  n = std::max(1, n);
  SceneInput s;
  const double black = 0, ground = 0.5, light = 5, objectR = 0.7;
  appendFacing(s, { 0, 0, 0 }, { 10, 0, 0 }, { 10, 10, 0 }, { 0, 10, 0 }, { 5, 5, 1 }, n, n, &black, &ground);
  appendFacing(s, { 2, 2, 8 }, { 8, 2, 8 }, { 8, 8, 8 }, { 2, 8, 8 }, { 5, 5, 0 }, 4, 4, &light, &objectR);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(1, 8), size(0.3, 1.0), height(0.5, 2.5);
  for (int k = 0; k < objects; ++k)
  {
    const Vec3 corner(pos(rng), pos(rng), 0);
    const double w = size(rng), d = size(rng);
    appendBoxFaces(s, corner, corner + Vec3(w, d, height(rng)), 2, false, &black, &objectR);
  }
  return s;
}

SceneInput partitionedRoom(int partitions, int n)
{
  n = std::max(1, n);
  partitions = std::max(0, partitions);
  SceneInput s;
  const double black = 0, wall = 0.6, light = 20;
  appendBoxFaces(s, { 0, 0, 0 }, { 1, 1, 1 }, n, true, &black, &wall);
  const double bay = 1.0 / (partitions + 1);
  appendFacing(s, { 0.3 * bay, 0.4, 0.995 }, { 0.7 * bay, 0.4, 0.995 }, { 0.7 * bay, 0.6, 0.995 },
    { 0.3 * bay, 0.6, 0.995 }, { 0.5 * bay, 0.5, 0 }, 2, 2, &light, &wall);
  // Each partition: a slab 0.01 thick across the room, from the floor to the ceiling,
  // built as four boxes around a door 0.2 wide and 0.3 high; its faces meshed like walls.
  const int m = std::max(1, n / 2);
  for (int k = 1; k <= partitions; ++k)
  {
    const double x = k * bay;
    const double x0 = x - 0.005, x1 = x + 0.005;
    appendBoxFaces(s, { x0, 0.001, 0.3 }, { x1, 0.999, 0.999 }, m, false, &black, &wall);
    appendBoxFaces(s, { x0, 0.001, 0.001 }, { x1, 0.4, 0.3 }, std::max(1, m / 2), false, &black, &wall);
    appendBoxFaces(s, { x0, 0.6, 0.001 }, { x1, 0.999, 0.3 }, std::max(1, m / 2), false, &black, &wall);
  }
  return s;
}

SceneInput urbanCanopy(int facets, unsigned seed)
{
  // About 36 ground-or-roof quads and 44 wall quads a plot (mean footprint 3 x 3, mean
  // height 3.5 floors).
  const int plotCells = 6, plots = std::max(1, int(std::lround(std::sqrt(facets / 80.0))));
  const int cells = plots * plotCells;
  const double h = 3, one = 1, none = 0;
  SceneInput s;
  std::vector<char> covered(std::size_t(cells) * cells, 0);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> side(2, 4), floors(1, 6);
  for (int py = 0; py < plots; ++py)
  {
    for (int px = 0; px < plots; ++px)
    {
      // At least one ground cell between a building and its plot's edge: no two touch.
      const int w = side(rng), d = side(rng);
      const int x0 = px * plotCells + 1 + int(rng() % unsigned(plotCells - 1 - w));
      const int y0 = py * plotCells + 1 + int(rng() % unsigned(plotCells - 1 - d));
      appendBuilding(s, x0, y0, x0 + w, y0 + d, floors(rng), h, &one, &none);
      for (int y = y0; y < y0 + d; ++y)
        std::fill_n(covered.begin() + std::size_t(y) * cells + x0, w, char(1));
    }
  }
  for (int y = 0; y < cells; ++y)
  {
    for (int x = 0; x < cells; ++x)
    {
      if (!covered[std::size_t(y) * cells + x])
        appendFacing(s, { x * h, y * h, 0 }, { (x + 1) * h, y * h, 0 }, { (x + 1) * h, (y + 1) * h, 0 },
          { x * h, (y + 1) * h, 0 }, { (x + 0.5) * h, (y + 0.5) * h, 1 }, 1, 1, &one, &none);
    }
  }
  return s;
}

} // namespace sr
