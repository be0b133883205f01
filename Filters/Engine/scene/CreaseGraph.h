// CreaseGraph: a closed convex solid's edges between two of its planes, kept as a graph
// so that a silhouette is found by walking it. Seen from a point outside, the planes the
// point is in front of form one connected patch of the surface (around any vertex the
// faces in front of the point are consecutive), so the silhouette is one closed loop of
// creases. Found by climbing to the plane that faces the point most, stepping down to a
// crease between a front and a back plane, and following the loop from vertex to vertex,
// it costs a few dozen planes where a scan reads all of a sphere's thousands.
#pragma once

#include "base/Vec3.h"

#include <array>
#include <vector>

namespace sr
{

struct CreaseGraph
{
  struct Crease
  {
    int plane[2];  ///< indices into the solid's planes
    int vertex[2]; ///< indices into `vertices`
    /// turn[s][e]: the other crease of plane[s] at vertex[e], the next one met turning
    /// about that vertex across plane[s].
    int turn[2][2];
  };
  std::vector<Crease> creases;
  std::vector<Vec3> vertices;
  /// Creases along each plane: planeCreases[planeStart[k] .. planeStart[k + 1]).
  std::vector<int> planeStart, planeCreases;
  /// Per plane, its normal over its distance from the solid's centre (its polar vertex
  /// about the centre): dot(polar, x - centre) exceeds 1 exactly where x is in front of
  /// the plane, and, linear over the polar polytope's vertices, it has no local maximum
  /// over the planes' adjacency but the global one.
  std::vector<Vec3> polar;
  /// Planes to start the climb from: those facing furthest along each axis, each way.
  std::vector<int> probes;
  /// Whether the walk may follow it: every plane keeps the centre strictly inside (the
  /// polar measure exists) and meets exactly two of its creases at each of its creases'
  /// ends (the turns exist). Else the silhouette is read from every crease.
  bool walkable = false;

  std::size_t size() const { return creases.size(); }
  bool empty() const { return creases.empty(); }
};

/// The graph of creases between `ends[k]` on planes `planes[k]` of a solid with outward
/// unit `normals` and `offsets` (inside: dot(n, x) <= offset) about an inner `centre`.
/// Ends that are one vertex must be equal to the bit (they come from the mesh).
CreaseGraph buildCreaseGraph(const std::vector<std::array<Vec3, 2>>& ends,
  const std::vector<std::array<int, 2>>& planes, const std::vector<Vec3>& normals,
  const std::vector<double>& offsets, const Vec3& centre);

} // namespace sr
