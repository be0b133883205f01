#include "scene/CreaseGraph.h"

#include <algorithm>
#include <map>
#include <tuple>

namespace sr
{

namespace
{

// Counting sort of `pairs` (item, key) into compressed rows by key.
void compressedRows(const std::vector<std::array<int, 2>>& pairs, int keys,
  std::vector<int>& start, std::vector<int>& items)
{
  start.assign(std::size_t(keys) + 1, 0);
  for (const std::array<int, 2>& p : pairs)
  {
    ++start[std::size_t(p[1]) + 1];
  }
  for (int k = 0; k < keys; ++k)
  {
    start[std::size_t(k) + 1] += start[std::size_t(k)];
  }
  items.resize(pairs.size());
  std::vector<int> next(start.begin(), start.end() - 1);
  for (const std::array<int, 2>& p : pairs)
  {
    items[std::size_t(next[std::size_t(p[1])]++)] = p[0];
  }
}

// Each crease's turns (CreaseGraph::Crease::turn); false where a plane meets other than
// two of its creases at a vertex.
bool findTurns(CreaseGraph& g)
{
  std::vector<std::array<int, 2>> atVertex;
  for (std::size_t c = 0; c < g.creases.size(); ++c)
  {
    for (int e = 0; e < 2; ++e)
    {
      atVertex.push_back({ int(c), g.creases[c].vertex[e] });
    }
  }
  std::vector<int> start, items;
  compressedRows(atVertex, int(g.vertices.size()), start, items);
  for (CreaseGraph::Crease& c : g.creases)
  {
    const int self = int(&c - g.creases.data());
    for (int s = 0; s < 2; ++s)
    {
      for (int e = 0; e < 2; ++e)
      {
        const int v = c.vertex[e];
        int found = -1, count = 0;
        for (int i = start[std::size_t(v)]; i < start[std::size_t(v) + 1]; ++i)
        {
          const CreaseGraph::Crease& o = g.creases[std::size_t(items[std::size_t(i)])];
          if (items[std::size_t(i)] != self && (o.plane[0] == c.plane[s] || o.plane[1] == c.plane[s]))
          {
            found = items[std::size_t(i)];
            ++count;
          }
        }
        if (count != 1)
        {
          return false;
        }
        c.turn[s][e] = found;
      }
    }
  }
  return true;
}

} // namespace

CreaseGraph buildCreaseGraph(const std::vector<std::array<Vec3, 2>>& ends,
  const std::vector<std::array<int, 2>>& planes, const std::vector<Vec3>& normals,
  const std::vector<double>& offsets, const Vec3& centre)
{
  CreaseGraph g;
  const int n = static_cast<int>(normals.size());
  bool inside = true;
  g.polar.resize(std::size_t(n));
  for (int k = 0; k < n; ++k)
  {
    const double height = offsets[std::size_t(k)] - dot(normals[std::size_t(k)], centre);
    inside = inside && height > 0;
    g.polar[std::size_t(k)] = inside ? normals[std::size_t(k)] / height : Vec3();
  }
  auto key = [](const Vec3& p) { return std::make_tuple(p.x, p.y, p.z); };
  std::map<std::tuple<double, double, double>, int> vertexOf;
  std::vector<std::array<int, 2>> alongPlane;
  for (std::size_t c = 0; c < ends.size(); ++c)
  {
    CreaseGraph::Crease crease{ { planes[c][0], planes[c][1] }, { 0, 0 }, { { -1, -1 }, { -1, -1 } } };
    for (int e = 0; e < 2; ++e)
    {
      const auto found = vertexOf.emplace(key(ends[c][std::size_t(e)]), int(g.vertices.size()));
      if (found.second)
      {
        g.vertices.push_back(ends[c][std::size_t(e)]);
      }
      crease.vertex[e] = found.first->second;
      alongPlane.push_back({ int(c), crease.plane[e] });
    }
    g.creases.push_back(crease);
  }
  compressedRows(alongPlane, n, g.planeStart, g.planeCreases);
  g.walkable = inside && findTurns(g);
  for (int axis = 0; axis < 3 && n > 0 && g.walkable; ++axis)
  {
    for (double sign : { 1.0, -1.0 })
    {
      int best = 0;
      for (int k = 1; k < n; ++k)
      {
        if (sign * normals[std::size_t(k)][axis] > sign * normals[std::size_t(best)][axis])
        {
          best = k;
        }
      }
      if (std::find(g.probes.begin(), g.probes.end(), best) == g.probes.end())
      {
        g.probes.push_back(best);
      }
    }
  }
  return g;
}

} // namespace sr
