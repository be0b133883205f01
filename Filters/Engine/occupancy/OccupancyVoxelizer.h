// OccupancyVoxelizer: the OpenVDB occupancy grid behind vtkOccupancyGridFilter.
//
// Voxelizes a triangle soup into an OpenVDB BoolGrid named "occupancy", restricts it
// to a region (the shaft), visits its voxels and writes it to a .vdb file. Every
// OpenVDB header stays in OccupancyVoxelizer.cxx: this header names no OpenVDB type,
// so the wrapped vtkOccupancyGridFilter.h never sees one, and OpenVDB is compiled in one
// translation unit only.
//
// Grid layout: linear transform with voxel size h, so the voxel with index (i, j, k)
// has its centre at world (i h, j h, k h).
//
// "Occupied" (the definition every count and test relies on):
// - surface: a voxel is occupied when the unsigned distance from its centre to the
//   nearest triangle is at most half the voxel diagonal, h * sqrt(3) / 2. Every voxel
//   whose cube touches the surface is occupied (the converse does not hold near edges).
//   The distances are OpenVDB's exact closest-triangle distances
//   (tools::meshToVolume with UNSIGNED_DISTANCE_FIELD, 3-voxel band).
// - with fillInterior, also every voxel whose centre OpenVDB's level set classifies as
//   inside (tools::meshToVolume signed, then tools::sdfInteriorMask): the sign comes from
//   a flood fill of the exterior, so regions the surface geometrically encloses are
//   filled, whatever the triangles' orientation or connectivity; a region open to the
//   outside through a gap of 2 voxels or more is not filled (only its shell); a gap
//   below about 1.7 voxels is bridged by the shell and the region filled.

#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace sr
{

/// Triangles over points, the voxelizer's input: `triangles` holds 3 point indices per
/// triangle into `xyz` (3 coordinates per point).
struct TriangleSoup
{
  std::vector<double> xyz;
  std::vector<std::uint32_t> triangles;
  double bounds[6] = { std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(),
    std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(),
    std::numeric_limits<double>::max(), -std::numeric_limits<double>::max() };
  double area = 0;        ///< sum of the triangles' areas
  double longestEdge = 0; ///< over all triangles
};

/// About how many voxels voxelize() touches at voxel size h: the distance band (3 voxels
/// each side of the surface) and, with fillInterior, up to the padded bounding box.
/// A voxel budget is checked against it before any work.
inline double estimatedVoxelCount(const TriangleSoup& soup, double h, bool fillInterior)
{
  double volume = 1;
  for (int a = 0; a < 3; ++a)
  {
    volume *= soup.bounds[2 * a + 1] - soup.bounds[2 * a] + 2 * h;
  }
  // The band around a long thin triangle is voxelized whatever its area (a sliver of zero
  // area and 1e6 voxels' length kept OpenVDB busy for minutes, found by Testing/Fuzz):
  // the longest edge's band (radius 3 voxels, about 28 voxels per voxel of length) too.
  return 6.0 * soup.area / (h * h) + 28.0 * soup.longestEdge / h +
    (fillInterior ? volume / (h * h * h) : 0.0);
}

class OccupancyVoxelizer
{
public:
  /// Progress and abort, as the filter wants them. Progress() is called on the thread
  /// that called voxelize() only; abortRequested() from any thread.
  class Monitor
  {
  public:
    virtual ~Monitor() = default;
    /// fraction in [0, 1] of the voxelization; returns true to abort.
    virtual bool progress(double fraction) = 0;
    virtual bool abortRequested() const = 0;
  };

  /// Which grid a query is about.
  enum Grid
  {
    OCCUPANCY = 0, ///< every occupied voxel (file grid "occupancy")
    RESTRICTED = 1 ///< the occupied voxels restrictTo() kept (file grid "shaft")
  };

  /// Bits of the exposed-face mask ForEachVoxel passes: neighbour not in the grid.
  enum Faces
  {
    FACE_MIN_X = 1,
    FACE_MAX_X = 2,
    FACE_MIN_Y = 4,
    FACE_MAX_Y = 8,
    FACE_MIN_Z = 16,
    FACE_MAX_Z = 32
  };

  OccupancyVoxelizer();
  ~OccupancyVoxelizer();
  OccupancyVoxelizer(const OccupancyVoxelizer&) = delete;
  OccupancyVoxelizer& operator=(const OccupancyVoxelizer&) = delete;

  /// Builds the occupancy grid of triangles `triangles` (3 point indices each) over
  /// world points `xyz` (3 coordinates each). Returns false on abort or failure (then
  /// `error` says why; empty on abort).
  bool voxelize(const std::vector<double>& xyz, const std::vector<std::uint32_t>& triangles,
    double voxelSize, bool fillInterior, Monitor& monitor, std::string& error);

  /// Keeps, in the RESTRICTED grid, the occupied voxels whose centre passes `keep`
  /// (world coordinates). Returns false on abort.
  bool restrictTo(const std::function<bool(const double centre[3])>& keep, Monitor& monitor);

  std::int64_t activeVoxelCount(Grid which) const;
  double voxelSize() const { return this->Size; }

  /// Visits every voxel of `which` with its index and exposed-face mask (Faces bits).
  /// Returns false when `visit` returned false (stop).
  bool forEachVoxel(
    Grid which, const std::function<bool(const int ijk[3], int exposedFaces)>& visit) const;

  /// Writes "occupancy" (and "shaft" when restrictTo() ran) to `fileName` through a
  /// temporary file in the same folder, renamed on success: a failure leaves no file
  /// behind and an existing file untouched. Returns false with `error` set on failure.
  bool write(const std::string& fileName, std::string& error) const;

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
  double Size = 0;
};

} // namespace sr
