#include "scene/ClosedSolids.h"

#include "base/DisjointSets.h"
#include "scene/PlanarFaces.h"
#include "scene/Scene.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <numeric>
#include <tuple>
#include <unordered_map>

namespace sr
{
// Points at the same position get the same id: the smallest point id found there.
std::vector<int> weldedPointIds(const Scene& scene)
{
  const std::vector<Vec3>& points = scene.points();
  std::map<std::tuple<double, double, double>, int> at;
  std::vector<int> id(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    const Vec3& p = points[i];
    id[i] = at.emplace(std::make_tuple(p.x, p.y, p.z), static_cast<int>(i)).first->second;
  }
  return id;
}

SurfaceComponents surfaceComponents(const Scene& scene)
{
  const std::vector<Triangle>& triangles = scene.triangles();
  SurfaceComponents out;
  out.welded = weldedPointIds(scene);
  const std::vector<int>& welded = out.welded;
  // Each directed edge and the triangles that use it; the components of triangles that
  // share an edge (a patch's own triangles are one component by construction).
  const int nt = static_cast<int>(triangles.size());
  std::vector<int> parent(nt);
  std::iota(parent.begin(), parent.end(), 0);
  auto key = [](int a, int b) { return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b); };
  std::unordered_map<std::uint64_t, int> directed; // edge -> uses; -1 once used twice
  directed.reserve(3 * std::size_t(nt));
  for (int t = 0; t < nt; ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int a = welded[triangles[t].v[c]], b = welded[triangles[t].v[(c + 1) % 3]];
      int& uses = directed[key(a, b)];
      uses = uses == 0 ? t + 1 : -1; // the first user (+1), or more than one
    }
  }
  // Closed and consistently wound: every directed edge used once, its reverse once too.
  std::vector<char> open(nt, 0);
  for (int t = 0; t < nt; ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int a = welded[triangles[t].v[c]], b = welded[triangles[t].v[(c + 1) % 3]];
      const auto forward = directed.find(key(a, b));
      const auto reverse = directed.find(key(b, a));
      if (a == b || forward->second < 0 || reverse == directed.end() || reverse->second < 0)
      {
        open[t] = 1;
        continue;
      }
      const int other = reverse->second - 1;
      const int ra = findRoot(parent, t), rb = findRoot(parent, other);
      parent[std::max(ra, rb)] = std::min(ra, rb);
    }
  }
  // The signed volume by the divergence theorem over each component's triangles, taken
  // about a corner of the component, not the origin: far from the origin the products'
  // rounding would swamp a small solid's volume.
  out.ofTriangle.assign(nt, -1);
  std::vector<int> number(nt, -1);
  std::vector<Vec3> about;
  for (int t = 0; t < nt; ++t)
  {
    const int r = findRoot(parent, t);
    if (number[r] < 0)
    {
      number[r] = static_cast<int>(out.closed.size());
      out.closed.push_back(1);
      out.volume.push_back(0.0);
      about.push_back(scene.vertex(t, 0));
    }
    const int k = number[r];
    out.ofTriangle[t] = k;
    out.closed[k] = out.closed[k] && !open[t];
    const Vec3 a = scene.vertex(t, 0) - about[k], b = scene.vertex(t, 1) - about[k],
               c = scene.vertex(t, 2) - about[k];
    out.volume[k] += dot(a, cross(b, c)) / 6;
  }
  return out;
}

ClosedSolids findClosedSolids(const Scene& scene, const PlanarFaces& faces)
{
  // A component is a solid when it is closed and encloses a positive volume (outward
  // normals).
  const SurfaceComponents components = surfaceComponents(scene);
  ClosedSolids out;
  std::vector<int> solidOfRoot(components.size(), -1);
  out.solidOfPatch.assign(scene.patches().size(), -1);
  for (std::size_t p = 0; p < scene.patches().size(); ++p)
  {
    const Patch& patch = scene.patches()[p];
    if (patch.triangleCount == 0)
    {
      continue;
    }
    const int r = components.ofTriangle[patch.firstTriangle];
    if (!components.closed[r] || !(components.volume[r] > 0))
    {
      continue;
    }
    if (solidOfRoot[r] < 0)
    {
      solidOfRoot[r] = out.size();
      out.boxes.emplace_back();
    }
    out.solidOfPatch[p] = solidOfRoot[r];
    out.boxes[solidOfRoot[r]].expand(patch.box);
  }
  out.solidOfFace = sharedByFace(faces, out.solidOfPatch);
  return out;
}

} // namespace sr
