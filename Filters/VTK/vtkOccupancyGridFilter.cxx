#include "vtkOccupancyGridFilter.h"

#include "vtkOccupancyVoxelizer.h" // the OpenVDB side (OpenVDB headers stay there)
#include "vtkShaftRadiositySceneInput.h" // checkCellPointIds

#include "Radiosity.h" // sr::defaultMemoryBudgetBytes (engine)
#include "Shaft.h" // sr::formShaft, sr::shaftContains (engine)

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkCellData.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTriangleFilter.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <unordered_map>
#include <vector>

vtkStandardNewMacro(vtkOccupancyGridFilter);

namespace
{
// Share of the progress bar per stage.
constexpr double ProgressVoxelize0 = 0.05, ProgressVoxelize1 = 0.75;
constexpr double ProgressRestrict1 = 0.85, ProgressWrite1 = 0.9;
// Bytes per estimated voxel against MemoryBudget: the OpenVDB grid, its restricted copy
// and the output polydata (a point and a vertex cell, or a share of the boundary quads).
constexpr double BytesPerVoxel = 64;

/// Forwards the voxelizer's progress into [Lo, Hi] of the filter's, and its abort
/// checks to the filter.
class FilterMonitor : public vtkOccupancyVoxelizer::Monitor
{
public:
  FilterMonitor(vtkOccupancyGridFilter* filter, double lo, double hi)
    : Filter(filter)
    , Lo(lo)
    , Hi(hi)
  {
  }
  bool Progress(double fraction) override
  {
    this->Filter->UpdateProgress(this->Lo + fraction * (this->Hi - this->Lo));
    return this->Filter->CheckAbort();
  }
  bool AbortRequested() const override { return this->Filter->GetAbortExecute() != 0; }

private:
  vtkOccupancyGridFilter* Filter;
  double Lo, Hi;
};

/// The triangles of the input's polygons and strips, over the points they use only.
struct TriangleSoup
{
  std::vector<double> xyz;
  std::vector<std::uint32_t> triangles;
  double bounds[6] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX,
    VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  double area = 0;
  double longestEdge = 0; ///< over all triangles
  bool finite = true;
};

/// True when every point a polygon or strip of `input` uses is finite (checked before
/// triangulating: vtkTriangleFilter may silently drop polygons with NaN corners).
bool polygonPointsFinite(vtkPolyData* input)
{
  for (vtkCellArray* cells : { input->GetPolys(), input->GetStrips() })
  {
    if (!cells)
    {
      continue;
    }
    vtkIdType npts = 0;
    const vtkIdType* pts = nullptr;
    for (cells->InitTraversal(); cells->GetNextCell(npts, pts);)
    {
      for (vtkIdType v = 0; v < npts; ++v)
      {
        double p[3];
        input->GetPoint(pts[v], p);
        if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
        {
          return false;
        }
      }
    }
  }
  return true;
}

TriangleSoup triangulate(vtkPolyData* input)
{
  TriangleSoup soup;
  vtkNew<vtkPolyData> surface;
  surface->SetPoints(input->GetPoints());
  surface->SetPolys(input->GetPolys());
  // Strips of fewer than 3 points hold no triangle, and vtkTriangleStrip::DecomposeStrip
  // reads past such a strip (a crash found by Testing/Fuzz): pass only the others.
  vtkNew<vtkCellArray> strips;
  if (vtkCellArray* in = input->GetStrips())
  {
    vtkIdType npts = 0;
    const vtkIdType* pts = nullptr;
    for (in->InitTraversal(); in->GetNextCell(npts, pts);)
    {
      if (npts >= 3)
      {
        strips->InsertNextCell(npts, pts);
      }
    }
  }
  surface->SetStrips(strips);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputData(surface);
  triangles->PassVertsOff();
  triangles->PassLinesOff();
  triangles->Update();
  vtkPolyData* mesh = triangles->GetOutput();
  vtkPoints* points = mesh->GetPoints();
  if (!points)
  {
    return soup;
  }
  std::vector<vtkIdType> compact(points->GetNumberOfPoints(), -1);
  vtkCellArray* polys = mesh->GetPolys();
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  for (polys->InitTraversal(); polys->GetNextCell(npts, pts);)
  {
    if (npts != 3)
    {
      continue;
    }
    double p[3][3];
    for (int v = 0; v < 3; ++v)
    {
      points->GetPoint(pts[v], p[v]);
      if (compact[pts[v]] < 0)
      {
        compact[pts[v]] = static_cast<vtkIdType>(soup.xyz.size() / 3);
        for (int a = 0; a < 3; ++a)
        {
          soup.finite = soup.finite && std::isfinite(p[v][a]);
          soup.xyz.push_back(p[v][a]);
          soup.bounds[2 * a] = std::min(soup.bounds[2 * a], p[v][a]);
          soup.bounds[2 * a + 1] = std::max(soup.bounds[2 * a + 1], p[v][a]);
        }
      }
      soup.triangles.push_back(static_cast<std::uint32_t>(compact[pts[v]]));
    }
    double e1[3], e2[3], n[3];
    vtkMath::Subtract(p[1], p[0], e1);
    vtkMath::Subtract(p[2], p[0], e2);
    vtkMath::Cross(e1, e2, n);
    soup.area += 0.5 * vtkMath::Norm(n);
    double e3[3];
    vtkMath::Subtract(p[2], p[1], e3);
    soup.longestEdge =
      std::max({ soup.longestEdge, vtkMath::Norm(e1), vtkMath::Norm(e2), vtkMath::Norm(e3) });
  }
  return soup;
}

/// Axis-aligned box of one input cell's points, as the engine's sr::Box.
sr::Box cellBox(vtkPolyData* input, vtkIdType cellId)
{
  vtkNew<vtkIdList> ids;
  input->GetCellPoints(cellId, ids);
  sr::Box box;
  for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
  {
    double p[3];
    input->GetPoint(ids->GetId(i), p);
    box.expand(sr::Vec3{ p[0], p[1], p[2] });
  }
  return box;
}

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

void addCount(vtkFieldData* fd, const char* name, std::int64_t value)
{
  vtkNew<vtkIdTypeArray> a;
  a->SetName(name);
  a->InsertNextValue(static_cast<vtkIdType>(value));
  fd->AddArray(a);
}
} // namespace

vtkOccupancyGridFilter::vtkOccupancyGridFilter() = default;

vtkOccupancyGridFilter::~vtkOccupancyGridFilter()
{
  this->SetFileName(nullptr);
}

int vtkOccupancyGridFilter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkOccupancyGridFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->Initialize();

  // --- Check the input and the properties before any heavy work -------------------
  if (!input || input->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("Empty input: no points to voxelize.");
    return 1;
  }
  if (!(this->VoxelSize >= 0) || !std::isfinite(this->VoxelSize))
  {
    vtkErrorMacro("VoxelSize must be >= 0 (0 = automatic), got " << this->VoxelSize << ".");
    return 1;
  }
  const bool shaftRequested = this->ShaftEmitterId >= 0 || this->ShaftReceiverId >= 0;
  const vtkIdType cellCount = input->GetNumberOfCells();
  if (shaftRequested &&
    (this->ShaftEmitterId < 0 || this->ShaftReceiverId < 0 ||
      this->ShaftEmitterId >= cellCount || this->ShaftReceiverId >= cellCount))
  {
    vtkErrorMacro("Shaft cell ids must both lie in [0, " << cellCount
                                                          << ") or both be -1 (off); got emitter "
                                                          << this->ShaftEmitterId << ", receiver "
                                                          << this->ShaftReceiverId << ".");
    return 1;
  }
  const std::string fileName = this->FileName ? this->FileName : "";
  if (!fileName.empty())
  {
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::path folder = fs::path(fileName).parent_path();
    if (folder.empty())
    {
      folder = ".";
    }
    if (!fs::is_directory(folder, ec) || fs::is_directory(fs::path(fileName), ec))
    {
      vtkErrorMacro("Cannot write FileName " << fileName
                                             << ": its folder does not exist or it is a folder.");
      return 1;
    }
  }

  if (!shaftradiosity::checkCellPointIds(this, input))
  {
    return 1;
  }
  if (!polygonPointsFinite(input))
  {
    vtkErrorMacro("Input polygons have non-finite point coordinates.");
    return 1;
  }
  const TriangleSoup soup = triangulate(input);
  if (soup.triangles.empty())
  {
    vtkErrorMacro("Input has no polygons (only polygons and triangle strips are voxelized).");
    return 1;
  }
  if (!soup.finite)
  {
    vtkErrorMacro("Input polygons have non-finite point coordinates.");
    return 1;
  }
  double extent[3], volume = 1, magnitude = 0;
  for (int a = 0; a < 3; ++a)
  {
    extent[a] = soup.bounds[2 * a + 1] - soup.bounds[2 * a];
    magnitude = std::max({ magnitude, std::fabs(soup.bounds[2 * a]),
      std::fabs(soup.bounds[2 * a + 1]) });
  }
  const double diagonal = vtkMath::Norm(extent);
  const double h = this->VoxelSize > 0 ? this->VoxelSize : this->AutomaticVoxelFraction * diagonal;
  if (!(h > 0))
  {
    vtkErrorMacro("The polygons have zero extent: set VoxelSize explicitly.");
    return 1;
  }
  // Voxels OpenVDB touches: the distance band (3 voxels each side of the surface) and,
  // with FillInterior, up to the padded bounding box.
  for (int a = 0; a < 3; ++a)
  {
    volume *= extent[a] + 2 * h;
  }
  // The band around a long thin triangle is voxelized whatever its area (a sliver of
  // zero area and 1e6 voxels' length kept OpenVDB busy for minutes, found by
  // Testing/Fuzz): the longest edge's band (radius 3 voxels, about 28 voxels per voxel
  // of length) is counted too.
  const double estimate = 6.0 * soup.area / (h * h) + 28.0 * soup.longestEdge / h +
    (this->FillInterior ? volume / (h * h * h) : 0.0);
  if (!(estimate <= static_cast<double>(this->MaxVoxels)) || magnitude / h > 1e9)
  {
    vtkErrorMacro("VoxelSize " << h << " is too small for this scene: about " << estimate
                               << " voxels, more than MaxVoxels = " << this->MaxVoxels
                               << " (or indices beyond 1e9).");
    return 1;
  }
  const double budget = this->MemoryBudget > 0 ? this->MemoryBudget * 1048576.0
                                                : double(sr::defaultMemoryBudgetBytes());
  if (!(estimate * BytesPerVoxel <= budget))
  {
    vtkErrorMacro("VoxelSize " << h << " needs about " << estimate << " voxels, about "
                               << estimate * BytesPerVoxel / 1048576.0
                               << " MiB, more than the memory budget of "
                               << budget / 1048576.0 << " MiB (MemoryBudget).");
    return 1;
  }

  sr::Shaft shaft;
  if (shaftRequested)
  {
    shaft = sr::formShaft(
      cellBox(input, this->ShaftEmitterId), cellBox(input, this->ShaftReceiverId), 0.0);
  }
  this->UpdateProgress(ProgressVoxelize0);

  // --- Voxelize, restrict, write ------------------------------------------------------
  vtkOccupancyVoxelizer grid;
  std::string error;
  {
    FilterMonitor monitor(this, ProgressVoxelize0, ProgressVoxelize1);
    if (!grid.Voxelize(soup.xyz, soup.triangles, h, this->FillInterior, monitor, error))
    {
      if (!error.empty())
      {
        vtkErrorMacro(<< error);
      }
      return 1;
    }
  }
  if (shaftRequested)
  {
    FilterMonitor monitor(this, ProgressVoxelize1, ProgressRestrict1);
    if (!grid.Restrict(
          [&shaft](const double c[3]) {
            return sr::shaftContains(shaft, sr::Vec3{ c[0], c[1], c[2] });
          },
          monitor))
    {
      return 1; // aborted
    }
  }
  if (!fileName.empty())
  {
    if (!grid.Write(fileName, error))
    {
      vtkErrorMacro(<< error);
      return 1;
    }
    this->UpdateProgress(ProgressWrite1);
  }

  // --- Output: voxel cubes' boundary or voxel centres --------------------------------
  const vtkOccupancyVoxelizer::Grid which =
    shaftRequested ? vtkOccupancyVoxelizer::RESTRICTED : vtkOccupancyVoxelizer::OCCUPANCY;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> cells;
  if (this->OutputType == POINTS)
  {
    const vtkIdType n = grid.ActiveVoxelCount(which);
    points->Allocate(n);
    cells->AllocateExact(n, n);
    grid.ForEachVoxel(which, [&](const int ijk[3], int) {
      const vtkIdType id = points->InsertNextPoint(ijk[0] * h, ijk[1] * h, ijk[2] * h);
      cells->InsertNextCell(1, &id);
      return true;
    });
    output->SetVerts(cells);
  }
  else
  {
    std::unordered_map<std::array<int, 3>, vtkIdType, CornerHash> corners;
    // Cell normals: the quads share corner points across creases, so renderers must
    // not average point normals; the face normal per quad shades the cubes flat.
    vtkNew<vtkFloatArray> normals;
    normals->SetName("Normals");
    normals->SetNumberOfComponents(3);
    grid.ForEachVoxel(which, [&](const int ijk[3], int faces) {
      for (int f = 0; f < 6; ++f)
      {
        if (!(faces & (1 << f)))
        {
          continue;
        }
        vtkIdType quad[4];
        for (int v = 0; v < 4; ++v)
        {
          const std::array<int, 3> c = { ijk[0] + FaceCorners[f][v][0],
            ijk[1] + FaceCorners[f][v][1], ijk[2] + FaceCorners[f][v][2] };
          auto found = corners.find(c);
          if (found == corners.end())
          {
            // Corner (i, j, k) of the corner lattice: voxel centres are at integers.
            const vtkIdType id =
              points->InsertNextPoint((c[0] - 0.5) * h, (c[1] - 0.5) * h, (c[2] - 0.5) * h);
            found = corners.emplace(c, id).first;
          }
          quad[v] = found->second;
        }
        cells->InsertNextCell(4, quad);
        float n[3] = { 0, 0, 0 };
        n[f / 2] = (f % 2) ? 1.0f : -1.0f;
        normals->InsertNextTypedTuple(n);
      }
      return true;
    });
    output->SetPolys(cells);
    output->GetCellData()->SetNormals(normals);
  }
  output->SetPoints(points);

  vtkFieldData* fd = output->GetFieldData();
  vtkNew<vtkDoubleArray> size;
  size->SetName("VoxelSize");
  size->InsertNextValue(h);
  fd->AddArray(size);
  addCount(fd, "ActiveVoxelCount", grid.ActiveVoxelCount(vtkOccupancyVoxelizer::OCCUPANCY));
  if (shaftRequested)
  {
    addCount(fd, "ShaftVoxelCount", grid.ActiveVoxelCount(vtkOccupancyVoxelizer::RESTRICTED));
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkOccupancyGridFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "VoxelSize: " << this->VoxelSize << "\n";
  os << indent << "AutomaticVoxelFraction: " << this->AutomaticVoxelFraction << "\n";
  os << indent << "FillInterior: " << (this->FillInterior ? "On" : "Off") << "\n";
  os << indent << "MaxVoxels: " << this->MaxVoxels << "\n";
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "ShaftEmitterId: " << this->ShaftEmitterId << "\n";
  os << indent << "ShaftReceiverId: " << this->ShaftReceiverId << "\n";
  os << indent << "OutputType: " << (this->OutputType == POINTS ? "Points" : "Cubes") << "\n";
}
