// Helpers shared by the engine tests (header-only; every Test*.cxx is one translation
// unit of the same executable, so everything here is inline).
#pragma once

#include "base/Box.h"
#include "base/SparseMatrix.h"
#include "base/Vec3.h"
#include "scene/Bvh.h"
#include "scene/Scene.h"
#include "shaft/CandidateList.h"
#include "visibility/ExactVisibility.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace srtest
{

/// The n x n row-major matrix as sparse rows, every entry but the +0.0f ones (with
/// `errors` beside the values where given, else none kept).
inline sr::SparseMatrix sparseFromDense(
  std::size_t n, const std::vector<float>& values, const std::vector<float>& errors = {})
{
  sr::SparseMatrix m;
  m.n = n;
  for (std::size_t i = 0; i < n; ++i)
  {
    sr::SparseRow row;
    for (std::size_t j = 0; j < n; ++j)
    {
      row.add(j, values[i * n + j], errors.empty() ? 0.0f : errors[i * n + j]);
    }
    m.appendRow(row, !errors.empty());
  }
  return m;
}

/// The values of `m` written out as n x n floats, row-major, zeros where nothing is stored.
inline std::vector<float> denseValues(const sr::SparseMatrix& m)
{
  std::vector<float> dense(m.n * m.n, 0.0f);
  for (std::size_t i = 0; i < m.n; ++i)
  {
    for (std::size_t k = m.rowStart[i]; k < m.rowStart[i + 1]; ++k)
    {
      dense[i * m.n + m.column[k]] = m.value[k];
    }
  }
  return dense;
}

/// Builds `in`, failing the test (not aborting it) when the engine refuses it.
inline sr::Scene buildScene(const sr::SceneInput& in)
{
  sr::Scene scene;
  std::string error;
  EXPECT_TRUE(scene.build(in, error)) << error;
  return scene;
}

/// Two unit squares facing each other; the first emits.
inline sr::SceneInput goodInput()
{
  sr::SceneInput in;
  in.points = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 0, 1, 1 },
    { 1, 1, 1 }, { 1, 0, 1 } };
  in.polygons = { { 0, 1, 2, 3 }, { 4, 5, 6, 7 } };
  in.emission = { 1, 0 };
  in.reflectance = { 0.5, 0.5 };
  return in;
}

/// A uniformly random point of the box `b`.
inline sr::Vec3 randomPointIn(const sr::Box& b, std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(0, 1);
  return { b.lo.x + u(rng) * (b.hi.x - b.lo.x), b.lo.y + u(rng) * (b.hi.y - b.lo.y),
    b.lo.z + u(rng) * (b.hi.z - b.lo.z) };
}

/// A rotation matrix, applied as a function to points.
struct Rotation
{
  double m[3][3];
  sr::Vec3 operator()(const sr::Vec3& p) const
  {
    return { m[0][0] * p.x + m[0][1] * p.y + m[0][2] * p.z, m[1][0] * p.x + m[1][1] * p.y + m[1][2] * p.z,
      m[2][0] * p.x + m[2][1] * p.y + m[2][2] * p.z };
  }
};

/// Rz(c) * Ry(b) * Rx(a)
inline Rotation rotationFromAngles(double a, double b, double c)
{
  const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b),
               cc = std::cos(c), sc = std::sin(c);
  return { { { cc * cb, cc * sb * sa - sc * ca, cc * sb * ca + sc * sa },
    { sc * cb, sc * sb * sa + cc * ca, sc * sb * ca - cc * sa }, { -sb, cb * sa, cb * ca } } };
}

// --- Brute-force convex hulls (the oracles of the shaft tests) -------------------------
struct Plane
{
  sr::Vec3 n; // unit
  double d;
  double at(const sr::Vec3& p) const { return sr::dot(n, p) + d; }
};

/// Signed distance to a convex body given by outward planes: > 0 outside.
inline double outsideBy(const std::vector<Plane>& planes, const sr::Vec3& p)
{
  double m = -1e300;
  for (const Plane& pl : planes)
  {
    m = std::max(m, pl.at(p));
  }
  return m;
}

/// A plane through three of the points with no point above it by more than eps: a facet
/// plane of their convex hull, outward. `flat`: no point is off it by more than eps
/// either (the points are coplanar; the normal is then the triple's own).
struct SupportingPlane
{
  Plane plane;
  bool flat;
};

/// Every supporting plane, once per triple i < j < k whose cross product is at least
/// `minCross` long, in triple order (a facet spanned by several triples comes several
/// times). O(n^4): for small point sets.
inline std::vector<SupportingPlane> supportingPlanes(
  const std::vector<sr::Vec3>& pts, double eps, double minCross)
{
  std::vector<SupportingPlane> planes;
  const std::size_t m = pts.size();
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = i + 1; j < m; ++j)
      for (std::size_t k = j + 1; k < m; ++k)
      {
        sr::Vec3 n = sr::cross(pts[j] - pts[i], pts[k] - pts[i]);
        const double len = sr::length(n);
        if (len < minCross)
        {
          continue;
        }
        n = n / len;
        double d = -sr::dot(n, pts[i]);
        bool allBelow = true, allAbove = true;
        for (const sr::Vec3& p : pts)
        {
          const double s = sr::dot(n, p) + d;
          allBelow = allBelow && s <= eps;
          allAbove = allAbove && s >= -eps;
        }
        if (!allBelow && !allAbove)
        {
          continue; // points on both sides
        }
        if (!allBelow)
        {
          n = -n;
          d = -d;
        }
        planes.push_back({ { n, d }, allBelow && allAbove });
      }
  return planes;
}

// Triangles reachable from the candidate list (closed nodes opened).
inline std::set<int> candidateTriangles(const sr::Bvh& bvh, const sr::CandidateList& list)
{
  std::set<int> out;
  std::vector<int> stack;
  for (const sr::Candidate& c : list)
  {
    if (c.kind == sr::Candidate::Object)
    {
      out.insert(c.index);
      continue;
    }
    stack.push_back(c.index);
    while (!stack.empty())
    {
      const sr::BvhNode& n = bvh.nodes()[stack.back()];
      stack.pop_back();
      if (n.isLeaf())
      {
        for (int k = n.first; k < n.first + n.count; ++k)
        {
          out.insert(bvh.triangleOrder()[k]);
        }
      }
      else
      {
        stack.push_back(n.first);
        stack.push_back(n.first + 1);
      }
    }
  }
  return out;
}

/// A random pair (e, r) of distinct patches, each centroid in front of the other's plane:
/// two uniform picks per try, until one faces.
inline std::pair<int, int> randomFacingPair(const sr::Scene& scene, std::mt19937& rng)
{
  std::uniform_int_distribution<int> pick(0, static_cast<int>(scene.patches().size()) - 1);
  for (;;)
  {
    const int e = pick(rng), r = pick(rng);
    const sr::Patch &pe = scene.patches()[e], &pr = scene.patches()[r];
    if (e != r && dot(pe.normal, pr.centroid - pe.centroid) > 0 &&
      dot(pr.normal, pe.centroid - pr.centroid) > 0)
    {
      return { e, r };
    }
  }
}

/// Every triangle of the scene but those of patches `a` and `b`, each a blocker polygon of
/// its own: the exact cut's reference, with nothing merged and no shaft.
inline sr::BlockerPolygons everyTriangleBut(const sr::Scene& scene, int a, int b)
{
  sr::BlockerPolygons out;
  for (int t = 0; t < static_cast<int>(scene.triangles().size()); ++t)
  {
    if (scene.triangles()[t].patch != a && scene.triangles()[t].patch != b)
    {
      const sr::Vec3 corners[3] = { scene.vertex(t, 0), scene.vertex(t, 1), scene.vertex(t, 2) };
      out.add(corners, 3);
    }
  }
  return out;
}

/// A geodesic sphere: the icosahedron split `level` times (20 4^level triangles), its
/// corners on the unit sphere, mapped to the ellipsoid of semi-axes `axes` around
/// `centre` (an affine image: still a convex polyhedron, its triangles in no common
/// plane) and appended to `in`, facing out (or in). Radiometry is the caller's.
inline void appendGeodesicSphere(sr::SceneInput& in, int level, const sr::Vec3& centre,
  const sr::Vec3& axes, bool inward)
{
  const double g = (1 + std::sqrt(5.0)) / 2;
  std::vector<sr::Vec3> p = { { -1, g, 0 }, { 1, g, 0 }, { -1, -g, 0 }, { 1, -g, 0 }, { 0, -1, g },
    { 0, 1, g }, { 0, -1, -g }, { 0, 1, -g }, { g, 0, -1 }, { g, 0, 1 }, { -g, 0, -1 }, { -g, 0, 1 } };
  std::vector<std::array<int, 3>> t = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 },
    { 0, 10, 11 }, { 1, 5, 9 }, { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 }, { 3, 9, 4 },
    { 3, 4, 2 }, { 3, 2, 6 }, { 3, 6, 8 }, { 3, 8, 9 }, { 4, 9, 5 }, { 2, 4, 11 }, { 6, 2, 10 },
    { 8, 6, 7 }, { 9, 8, 1 } };
  for (sr::Vec3& q : p)
  {
    q = q / length(q);
  }
  for (int l = 0; l < level; ++l)
  {
    std::map<std::pair<int, int>, int> middle;
    auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto found = middle.find(key);
      if (found != middle.end())
      {
        return found->second;
      }
      const sr::Vec3 v = (p[a] + p[b]) * 0.5;
      p.push_back(v / length(v));
      return middle[key] = static_cast<int>(p.size()) - 1;
    };
    std::vector<std::array<int, 3>> next;
    for (const auto& f : t)
    {
      const int a = mid(f[0], f[1]), b = mid(f[1], f[2]), c = mid(f[2], f[0]);
      next.insert(next.end(), { { f[0], a, c }, { f[1], b, a }, { f[2], c, b }, { a, b, c } });
    }
    t.swap(next);
  }
  const std::int64_t base = static_cast<std::int64_t>(in.points.size());
  for (const sr::Vec3& q : p)
  {
    in.points.push_back({ centre.x + axes.x * q.x, centre.y + axes.y * q.y, centre.z + axes.z * q.z });
  }
  for (const auto& f : t)
  {
    in.polygons.push_back({ base + f[0], base + (inward ? f[2] : f[1]), base + (inward ? f[1] : f[2]) });
  }
}

} // namespace srtest
