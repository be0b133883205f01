#include "occupancy/VoxelSurface.h"

#include <unordered_map>

namespace sr
{
namespace
{

/// Corner offsets (0/1 per axis) of the face `face` (0..5 = -x, +x, -y, +y, -z, +z) of
/// a voxel cube, counter-clockwise seen from outside (outward normals).
constexpr int FaceCorners[6][4][3] = {
  { { 0, 0, 0 }, { 0, 0, 1 }, { 0, 1, 1 }, { 0, 1, 0 } },
  { { 1, 0, 0 }, { 1, 1, 0 }, { 1, 1, 1 }, { 1, 0, 1 } },
  { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 0, 1 }, { 0, 0, 1 } },
  { { 0, 1, 0 }, { 0, 1, 1 }, { 1, 1, 1 }, { 1, 1, 0 } },
  { { 0, 0, 0 }, { 0, 1, 0 }, { 1, 1, 0 }, { 1, 0, 0 } },
  { { 0, 0, 1 }, { 1, 0, 1 }, { 1, 1, 1 }, { 0, 1, 1 } },
};

struct CornerHash
{
  std::size_t operator()(const std::array<int, 3>& c) const
  {
    std::size_t h = static_cast<std::uint32_t>(c[0]);
    h = h * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint32_t>(c[1]);
    h = h * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint32_t>(c[2]);
    return h ^ (h >> 29);
  }
};

} // namespace

VoxelSurface voxelSurface(const OccupancyVoxelizer& grid, OccupancyVoxelizer::Grid which, double h)
{
  VoxelSurface out;
  std::unordered_map<std::array<int, 3>, std::int64_t, CornerHash> corners;
  grid.forEachVoxel(which, [&](const int ijk[3], int faces) {
    for (int f = 0; f < 6; ++f)
    {
      if (!(faces & (1 << f)))
      {
        continue;
      }
      std::array<std::int64_t, 4> quad;
      for (int v = 0; v < 4; ++v)
      {
        const std::array<int, 3> c = { ijk[0] + FaceCorners[f][v][0],
          ijk[1] + FaceCorners[f][v][1], ijk[2] + FaceCorners[f][v][2] };
        auto found = corners.find(c);
        if (found == corners.end())
        {
          // Corner (i, j, k) of the corner lattice: voxel centres are at integers.
          out.points.push_back({ (c[0] - 0.5) * h, (c[1] - 0.5) * h, (c[2] - 0.5) * h });
          found = corners.emplace(c, static_cast<std::int64_t>(out.points.size() - 1)).first;
        }
        quad[v] = found->second;
      }
      out.quads.push_back(quad);
      out.faces.push_back(f);
    }
    return true;
  });
  return out;
}

} // namespace sr
