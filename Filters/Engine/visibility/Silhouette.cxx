#include "visibility/Silhouette.h"

#include "scene/ConvexSolids.h"

namespace sr
{

int silhouettePlanes(const ConvexSolid& solid, const Vec3& x, double margin,
  std::vector<char>& front, Vec3* planes, int capacity)
{
  if (solid.creases.empty())
  {
    return -1;
  }
  const std::size_t n = solid.normals.size();
  front.resize(n);
  bool outside = false;
  for (std::size_t k = 0; k < n; ++k)
  {
    const double s = dot(solid.normals[k], x) - solid.offsets[k];
    front[k] = s > 0;
    outside = outside || s > margin;
  }
  if (!outside)
  {
    return -1;
  }
  const Vec3 centre = solid.centre - x;
  int count = 0;
  for (const ConvexSolid::Crease& c : solid.creases)
  {
    if (front[c.plane[0]] == front[c.plane[1]])
    {
      continue;
    }
    // Through x and the edge; the tangent plane along a silhouette edge keeps the whole
    // solid, its centre with it (the inscribed ball's radius away), on one side. An edge
    // seen end-on (x on its line, as a ground point in line with a building's wall) bounds
    // nothing, and its neighbours close the cone; one seen within 1e-10 of end-on is left
    // out too, as rounding would turn its plane anywhere.
    const Vec3 u = c.a - x, w = c.b - x;
    const Vec3 v = cross(u, w);
    if (!(dot(v, v) > 1e-20 * dot(u, u) * dot(w, w)))
    {
      continue;
    }
    if (count == capacity)
    {
      return -1;
    }
    planes[count++] = dot(v, centre) > 0 ? -v : v;
  }
  return count >= 3 ? count : -1;
}

} // namespace sr
