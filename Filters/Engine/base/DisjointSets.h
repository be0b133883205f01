// DisjointSets: the root of an element in a union-find forest, with path halving, for
// the scene's groupings (coplanar patches into faces, triangles into closed surfaces).
#pragma once

#include <vector>

namespace sr
{

inline int findRoot(std::vector<int>& parent, int i)
{
  while (parent[i] != i)
  {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

} // namespace sr
