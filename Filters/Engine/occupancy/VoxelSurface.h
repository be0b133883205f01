// VoxelSurface: the boundary of a union of voxel cubes as quads, for drawing an
// occupancy grid. Faces between two voxels of the grid are left out (they are never
// visible); corners are shared between the quads that meet there.
#pragma once

#include "base/Vec3.h"
#include "occupancy/OccupancyVoxelizer.h"

#include <array>
#include <cstdint>
#include <vector>

namespace sr
{

struct VoxelSurface
{
  std::vector<Vec3> points; ///< cube corners, each once, in order of first use
  std::vector<std::array<std::int64_t, 4>> quads; ///< corner ids, counter-clockwise from outside
  std::vector<int> faces; ///< per quad: its cube face 0..5 = -x, +x, -y, +y, -z, +z
};

/// The exposed faces of every voxel of `which`, in forEachVoxel order. Voxel (i, j, k)
/// is the cube of side h centred at (i h, j h, k h).
VoxelSurface voxelSurface(const OccupancyVoxelizer& grid, OccupancyVoxelizer::Grid which, double h);

} // namespace sr
