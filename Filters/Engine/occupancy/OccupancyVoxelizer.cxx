// The only translation unit of the project that includes OpenVDB.
#include "occupancy/OccupancyVoxelizer.h"

#include "base/ReplaceFile.h"

#include <openvdb/openvdb.h>
#include <openvdb/io/File.h>
#include <openvdb/tools/LevelSetUtil.h>
#include <openvdb/tools/MeshToVolume.h>
#include <openvdb/tools/Prune.h>
#include <openvdb/util/NullInterrupter.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <thread>


namespace sr
{

namespace
{
using openvdb::BoolGrid;
using openvdb::Coord;
using openvdb::FloatGrid;

// The narrow band OpenVDB computes exact distances in, in voxels, each side. It must
// exceed the occupancy radius (sqrt(3)/2 voxel) with room to spare; above 2 voxels
// meshToVolume expands the band with exact closest-triangle distances.
constexpr float DistanceBandVoxels = 3.0f;
// The level set used only for its sign (FillInterior).
constexpr float SignBandVoxels = 2.0f;
// How many voxels restrictTo() visits between progress/abort checks.
constexpr std::int64_t VoxelsPerCheck = 1 << 16;

/// OpenVDB's interrupter hook, forwarded to the filter: progress (mapped into
/// [lo, hi] of the whole voxelization) only from the calling thread, where VTK's
/// progress observers expect it; abort checks from every worker thread.
class ForwardingInterrupter : public openvdb::util::NullInterrupter
{
public:
  ForwardingInterrupter(OccupancyVoxelizer::Monitor& monitor, double lo, double hi)
    : Monitor(monitor)
    , Lo(lo)
    , Hi(hi)
    , Caller(std::this_thread::get_id())
  {
  }

  bool wasInterrupted(int percent = -1) override
  {
    if (this->Stopped.load())
    {
      return true;
    }
    bool stop = false;
    if (std::this_thread::get_id() == this->Caller)
    {
      const double f = percent >= 0 ? std::min(percent, 100) / 100.0 : 0.0;
      stop = percent >= 0 ? this->Monitor.progress(this->Lo + f * (this->Hi - this->Lo))
                          : this->Monitor.abortRequested();
    }
    else
    {
      stop = this->Monitor.abortRequested();
    }
    if (stop)
    {
      this->Stopped.store(true);
    }
    return stop;
  }

  bool stopped() const { return this->Stopped.load(); }

private:
  OccupancyVoxelizer::Monitor& Monitor;
  double Lo, Hi;
  std::thread::id Caller;
  std::atomic<bool> Stopped{ false };
};

/// Calls visit(ijk) for every active voxel of `grid`, tiles included (a tile is every
/// voxel of its box). Stops, returning false, when visit does.
template <typename Visit>
bool forEachActive(const BoolGrid& grid, Visit&& visit)
{
  for (auto it = grid.cbeginValueOn(); it; ++it)
  {
    if (it.isVoxelValue())
    {
      if (!visit(it.getCoord()))
      {
        return false;
      }
      continue;
    }
    openvdb::CoordBBox box;
    it.getBoundingBox(box);
    for (auto c = box.begin(); c; ++c)
    {
      if (!visit(*c))
      {
        return false;
      }
    }
  }
  return true;
}

BoolGrid::Ptr newMask(const openvdb::math::Transform::Ptr& transform, const char* name)
{
  BoolGrid::Ptr mask = BoolGrid::create(false);
  mask->setTransform(transform);
  mask->setName(name);
  mask->setGridClass(openvdb::GRID_UNKNOWN);
  mask->setCreator("ShaftRadiosity vtkOccupancyGridFilter");
  return mask;
}

/// The triangles in index space, as meshToVolume takes them: world / h for a linear
/// transform. The adapter refers to these vectors, so they live as long as it does.
struct IndexSpaceMesh
{
  std::vector<openvdb::Vec3s> points;
  std::vector<openvdb::Vec3I> tris;

  IndexSpaceMesh(const std::vector<double>& xyz, const std::vector<std::uint32_t>& triangles,
    double voxelSize)
    : points(xyz.size() / 3)
    , tris(triangles.size() / 3)
  {
    for (std::size_t i = 0; i < points.size(); ++i)
    {
      points[i] = openvdb::Vec3s(static_cast<float>(xyz[3 * i] / voxelSize),
        static_cast<float>(xyz[3 * i + 1] / voxelSize),
        static_cast<float>(xyz[3 * i + 2] / voxelSize));
    }
    for (std::size_t t = 0; t < tris.size(); ++t)
    {
      tris[t] = openvdb::Vec3I(triangles[3 * t], triangles[3 * t + 1], triangles[3 * t + 2]);
    }
  }
};

using MeshAdapter = openvdb::tools::QuadAndTriangleDataAdapter<openvdb::Vec3s, openvdb::Vec3I>;

/// The interior: OpenVDB's inside/outside classification of a level set (its sign comes
/// from a flood fill of the exterior). Null when the monitor stopped it.
BoolGrid::Ptr interiorMask(const MeshAdapter& mesh, const openvdb::math::Transform::Ptr& transform,
  OccupancyVoxelizer::Monitor& monitor, double lo, double hi)
{
  ForwardingInterrupter signInterrupter(monitor, lo, hi);
  FloatGrid::Ptr levelSet = openvdb::tools::meshToVolume<FloatGrid>(
    signInterrupter, mesh, *transform, SignBandVoxels, SignBandVoxels, 0);
  if (signInterrupter.stopped())
  {
    return nullptr;
  }
  BoolGrid::Ptr occupancy = openvdb::tools::sdfInteriorMask(*levelSet, 0.0f);
  occupancy->setTransform(transform);
  occupancy->setName("occupancy");
  occupancy->setGridClass(openvdb::GRID_UNKNOWN);
  occupancy->setCreator("ShaftRadiosity vtkOccupancyGridFilter");
  return occupancy;
}

/// Shell voxels: centre within half a voxel diagonal of the surface, set on in
/// `occupancy`, which is then pruned.
void addShell(const FloatGrid& distance, double voxelSize, BoolGrid& occupancy)
{
  const float radius = static_cast<float>(voxelSize * std::sqrt(3.0) / 2.0);
  auto occupied = occupancy.getAccessor();
  for (auto it = distance.cbeginValueOn(); it; ++it)
  {
    if (it.isVoxelValue() && *it <= radius)
    {
      occupied.setValueOn(it.getCoord(), true);
    }
  }
}

/// What the file says about the grid: its voxel size and what "occupied" means in it.
void describeOccupancy(BoolGrid& occupancy, double voxelSize, bool fillInterior)
{
  occupancy.insertMeta("voxel_size", openvdb::DoubleMetadata(voxelSize));
  occupancy.insertMeta("fill_interior", openvdb::BoolMetadata(fillInterior));
  occupancy.insertMeta("occupied_when",
    openvdb::StringMetadata(fillInterior
        ? "voxel centre within voxel_size*sqrt(3)/2 of the surface, or inside it"
        : "voxel centre within voxel_size*sqrt(3)/2 of the surface"));
}

/// openvdb::io::File::write leaves its std::ofstream's failures unchecked: a write that
/// fails part way (a full disk, RLIMIT_FSIZE) leaves a truncated file whose header still
/// reads back. This writes the same seekable format (io::File::write is this very
/// Archive::write on an ofstream) through a stream that throws on any failure,
/// closing included.
class CheckedArchive : public openvdb::io::Archive
{
public:
  void WriteFile(const std::string& path, const openvdb::GridPtrVec& grids) const
  {
    std::ofstream out;
    out.exceptions(std::ios::failbit | std::ios::badbit);
    out.open(path, std::ios::out | std::ios::binary | std::ios::trunc);
    this->Archive::write(out, grids, /*seekable=*/true);
    out.flush();
    out.close();
  }
};

} // namespace

struct OccupancyVoxelizer::Internals
{
  openvdb::math::Transform::Ptr Transform;
  BoolGrid::Ptr Occupancy;
  BoolGrid::Ptr Restricted; // null until restrictTo() ran

  const BoolGrid* get(Grid which) const
  {
    return which == RESTRICTED ? this->Restricted.get() : this->Occupancy.get();
  }
};

OccupancyVoxelizer::OccupancyVoxelizer()
  : Impl(new Internals)
{
}

OccupancyVoxelizer::~OccupancyVoxelizer() = default;

bool OccupancyVoxelizer::voxelize(const std::vector<double>& xyz,
  const std::vector<std::uint32_t>& triangles, double voxelSize, bool fillInterior,
  Monitor& monitor, std::string& error)
{
  error.clear();
  this->Impl->Occupancy.reset();
  this->Impl->Restricted.reset();
  this->Size = voxelSize;
  try
  {
    openvdb::initialize(); // idempotent
    auto transform = openvdb::math::Transform::createLinearTransform(voxelSize);
    const IndexSpaceMesh indexMesh(xyz, triangles, voxelSize);
    const MeshAdapter mesh(indexMesh.points, indexMesh.tris);

    // 1. The shell: exact unsigned distances in a narrow band.
    const double shellEnd = fillInterior ? 0.5 : 0.95;
    ForwardingInterrupter shellInterrupter(monitor, 0.0, shellEnd);
    FloatGrid::Ptr distance = openvdb::tools::meshToVolume<FloatGrid>(shellInterrupter, mesh,
      *transform, DistanceBandVoxels, DistanceBandVoxels,
      openvdb::tools::UNSIGNED_DISTANCE_FIELD);
    if (shellInterrupter.stopped())
    {
      return false;
    }

    // 2. The interior (optional), 3. the shell voxels added to it.
    BoolGrid::Ptr occupancy = fillInterior
      ? interiorMask(mesh, transform, monitor, shellEnd, 0.95)
      : newMask(transform, "occupancy");
    if (!occupancy)
    {
      return false;
    }
    addShell(*distance, voxelSize, *occupancy);
    distance.reset();
    openvdb::tools::prune(occupancy->tree());

    describeOccupancy(*occupancy, voxelSize, fillInterior);
    this->Impl->Transform = transform;
    this->Impl->Occupancy = occupancy;
    if (monitor.progress(1.0))
    {
      this->Impl->Occupancy.reset();
      return false;
    }
    return true;
  }
  catch (const std::exception& e)
  {
    error = std::string("OpenVDB voxelization failed: ") + e.what();
  }
  catch (...)
  {
    error = "OpenVDB voxelization failed";
  }
  this->Impl->Occupancy.reset();
  return false;
}

bool OccupancyVoxelizer::restrictTo(
  const std::function<bool(const double centre[3])>& keep, Monitor& monitor)
{
  if (!this->Impl->Occupancy)
  {
    return false;
  }
  BoolGrid::Ptr restricted = newMask(this->Impl->Transform, "shaft");
  auto out = restricted->getAccessor();
  const double h = this->Size;
  const double total = static_cast<double>(this->Impl->Occupancy->activeVoxelCount());
  std::int64_t visited = 0;
  const bool complete = forEachActive(*this->Impl->Occupancy, [&](const Coord& c) {
    if (++visited % VoxelsPerCheck == 0 && monitor.progress(visited / total))
    {
      return false;
    }
    const double centre[3] = { c.x() * h, c.y() * h, c.z() * h };
    if (keep(centre))
    {
      out.setValueOn(c, true);
    }
    return true;
  });
  if (!complete)
  {
    return false;
  }
  openvdb::tools::prune(restricted->tree());
  restricted->insertMeta("voxel_size", openvdb::DoubleMetadata(h));
  restricted->insertMeta("occupied_when",
    openvdb::StringMetadata("voxel of 'occupancy' whose centre lies in the shaft"));
  this->Impl->Restricted = restricted;
  return true;
}

std::int64_t OccupancyVoxelizer::activeVoxelCount(Grid which) const
{
  const BoolGrid* grid = this->Impl->get(which);
  return grid ? static_cast<std::int64_t>(grid->activeVoxelCount()) : 0;
}

bool OccupancyVoxelizer::forEachVoxel(
  Grid which, const std::function<bool(const int ijk[3], int exposedFaces)>& visit) const
{
  const BoolGrid* grid = this->Impl->get(which);
  if (!grid)
  {
    return true;
  }
  auto occupied = grid->getConstAccessor();
  return forEachActive(*grid, [&](const Coord& c) {
    int faces = 0;
    for (int axis = 0; axis < 3; ++axis)
    {
      Coord lo = c, hi = c;
      lo[axis] -= 1;
      hi[axis] += 1;
      faces |= occupied.isValueOn(lo) ? 0 : (1 << (2 * axis));
      faces |= occupied.isValueOn(hi) ? 0 : (2 << (2 * axis));
    }
    const int ijk[3] = { c.x(), c.y(), c.z() };
    return visit(ijk, faces);
  });
}

bool OccupancyVoxelizer::write(const std::string& fileName, std::string& error) const
{
  error.clear();
  if (!this->Impl->Occupancy)
  {
    error = "no occupancy grid to write";
    return false;
  }
  return replaceFile(fileName, "cannot write ",
    [&](const std::string& temporary)
    {
      openvdb::GridPtrVec grids;
      grids.push_back(this->Impl->Occupancy);
      if (this->Impl->Restricted)
      {
        grids.push_back(this->Impl->Restricted);
      }
      CheckedArchive().WriteFile(temporary, grids);

      // Read the grid descriptors back: a file OpenVDB cannot open is never renamed in.
      openvdb::io::File check(temporary);
      check.open(/*delayLoad=*/false);
      const bool ok = check.hasGrid("occupancy");
      check.close();
      if (!ok)
      {
        throw std::runtime_error("the written file has no grid 'occupancy'");
      }
    },
    error);
}

} // namespace sr
