#include "vtkOccupancyGridFilter.h"

#include "vtkShaftRadiosityFieldData.h"
#include "vtkShaftRadiosityDistributed.h"
#include "vtkShaftRadiositySceneInput.h"

#include "Occupancy.h" // the OpenVDB side and sr::formShaft (OpenVDB headers stay out)
#include "Radiosity.h" // sr::defaultMemoryBudgetBytes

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
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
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
class FilterMonitor : public sr::OccupancyVoxelizer::Monitor
{
public:
  FilterMonitor(vtkOccupancyGridFilter* filter, double lo, double hi)
    : Filter(filter)
    , Lo(lo)
    , Hi(hi)
  {
  }
  bool progress(double fraction) override
  {
    this->Filter->UpdateProgress(this->Lo + fraction * (this->Hi - this->Lo));
    return this->Filter->CheckAbort();
  }
  bool abortRequested() const override { return this->Filter->GetAbortExecute() != 0; }

private:
  vtkOccupancyGridFilter* Filter;
  double Lo, Hi;
};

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

namespace
{

// --- Check ------------------------------------------------------------------------------

/// The properties against the input, before any heavy work.
bool checkProperties(vtkOccupancyGridFilter* self, vtkPolyData* input)
{
  if (!input || input->GetNumberOfPoints() == 0)
  {
    vtkErrorWithObjectMacro(self, "Empty input: no points to voxelize.");
    return false;
  }
  const double voxelSize = self->GetVoxelSize();
  if (!(voxelSize >= 0) || !std::isfinite(voxelSize))
  {
    vtkErrorWithObjectMacro(
      self, "VoxelSize must be >= 0 (0 = automatic), got " << voxelSize << ".");
    return false;
  }
  const vtkIdType emitter = self->GetShaftEmitterId(), receiver = self->GetShaftReceiverId();
  const vtkIdType cellCount = input->GetNumberOfCells();
  if ((emitter >= 0 || receiver >= 0) &&
    (emitter < 0 || receiver < 0 || emitter >= cellCount || receiver >= cellCount))
  {
    vtkErrorWithObjectMacro(self, "Shaft cell ids must both lie in [0, "
        << cellCount << ") or both be -1 (off); got emitter " << emitter << ", receiver "
        << receiver << ".");
    return false;
  }
  const std::string fileName = self->GetFileName() ? self->GetFileName() : "";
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
      vtkErrorWithObjectMacro(self, "Cannot write FileName "
          << fileName << ": its folder does not exist or it is a folder.");
      return false;
    }
  }
  return true;
}

// --- Convert ----------------------------------------------------------------------------

/// VoxelSize, or AutomaticVoxelFraction of the diagonal; refused when zero or when the
/// grid would exceed MaxVoxels.
bool chooseVoxelSize(vtkOccupancyGridFilter* self, const sr::TriangleSoup& soup, double& h)
{
  double extent[3], magnitude = 0;
  for (int a = 0; a < 3; ++a)
  {
    extent[a] = soup.bounds[2 * a + 1] - soup.bounds[2 * a];
    magnitude = std::max({ magnitude, std::fabs(soup.bounds[2 * a]),
      std::fabs(soup.bounds[2 * a + 1]) });
  }
  const double diagonal = vtkMath::Norm(extent);
  h = self->GetVoxelSize() > 0 ? self->GetVoxelSize() : self->GetAutomaticVoxelFraction() * diagonal;
  if (!(h > 0))
  {
    vtkErrorWithObjectMacro(self, "The polygons have zero extent: set VoxelSize explicitly.");
    return false;
  }
  const double estimate = sr::estimatedVoxelCount(soup, h, self->GetFillInterior());
  if (!(estimate <= static_cast<double>(self->GetMaxVoxels())) || magnitude / h > 1e9)
  {
    vtkErrorWithObjectMacro(self, "VoxelSize " << h << " is too small for this scene: about "
        << estimate << " voxels, more than MaxVoxels = " << self->GetMaxVoxels()
        << " (or indices beyond 1e9).");
    return false;
  }
  const double budget = self->GetMemoryBudget() > 0 ? self->GetMemoryBudget() * 1048576.0
                                                    : double(sr::defaultMemoryBudgetBytes());
  if (!(estimate * BytesPerVoxel <= budget))
  {
    vtkErrorWithObjectMacro(self, "VoxelSize " << h << " needs about " << estimate
        << " voxels, about " << estimate * BytesPerVoxel / 1048576.0
        << " MiB, more than the memory budget of " << budget / 1048576.0 << " MiB (MemoryBudget).");
    return false;
  }
  return true;
}

/// The box-only shaft between two input cells: sr::formShaft of their bounding boxes,
/// with no tolerance and no reference planes. Not the solve's patch shaft
/// (sr::formPatchShaft, which adds both patches' own planes): any cell, polygon or not,
/// can name an end of it.
sr::Shaft cellBoxShaft(vtkPolyData* input, vtkIdType emitter, vtkIdType receiver)
{
  return sr::formShaft(cellBox(input, emitter), cellBox(input, receiver), 0.0);
}

// --- Write ------------------------------------------------------------------------------

/// One vertex per voxel, at its centre.
void writeVoxelCentres(const sr::OccupancyVoxelizer& grid, sr::OccupancyVoxelizer::Grid which,
  double h, vtkPolyData* output)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> cells;
  const vtkIdType n = grid.activeVoxelCount(which);
  points->Allocate(n);
  cells->AllocateExact(n, n);
  grid.forEachVoxel(which, [&](const int ijk[3], int) {
    const vtkIdType id = points->InsertNextPoint(ijk[0] * h, ijk[1] * h, ijk[2] * h);
    cells->InsertNextCell(1, &id);
    return true;
  });
  output->SetVerts(cells);
  output->SetPoints(points);
}

/// The boundary of the voxel cubes (sr::voxelSurface): one quad per exposed face.
void writeVoxelCubes(const sr::OccupancyVoxelizer& grid, sr::OccupancyVoxelizer::Grid which,
  double h, vtkPolyData* output)
{
  const sr::VoxelSurface surface = sr::voxelSurface(grid, which, h);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const sr::Vec3& p : surface.points)
  {
    points->InsertNextPoint(p.x, p.y, p.z);
  }
  vtkNew<vtkCellArray> cells;
  // Cell normals: the quads share corner points across creases, so renderers must
  // not average point normals; the face normal per quad shades the cubes flat.
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  for (std::size_t q = 0; q < surface.quads.size(); ++q)
  {
    const vtkIdType quad[4] = { surface.quads[q][0], surface.quads[q][1], surface.quads[q][2],
      surface.quads[q][3] };
    cells->InsertNextCell(4, quad);
    const int f = surface.faces[q];
    float n[3] = { 0, 0, 0 };
    n[f / 2] = (f % 2) ? 1.0f : -1.0f;
    normals->InsertNextTypedTuple(n);
  }
  output->SetPolys(cells);
  output->GetCellData()->SetNormals(normals);
  output->SetPoints(points);
}

void addFieldData(const sr::OccupancyVoxelizer& grid, double h, bool shaft, vtkFieldData* fd)
{
  using shaftradiosity::addFieldValue;
  addFieldValue<vtkDoubleArray>(fd, "VoxelSize", h);
  addFieldValue<vtkIdTypeArray>(
    fd, "ActiveVoxelCount", grid.activeVoxelCount(sr::OccupancyVoxelizer::OCCUPANCY));
  if (shaft)
  {
    addFieldValue<vtkIdTypeArray>(
      fd, "ShaftVoxelCount", grid.activeVoxelCount(sr::OccupancyVoxelizer::RESTRICTED));
  }
}

/// The engine's part: voxelize the triangles, restrict the grid to `shaft` (when given)
/// and write the .vdb file (when named), with progress and abort. False when it failed
/// (said with an error) or was aborted.
bool runEngine(vtkOccupancyGridFilter* self, const sr::TriangleSoup& soup, double h,
  const sr::Shaft* shaft, sr::OccupancyVoxelizer& grid)
{
  std::string error;
  {
    FilterMonitor monitor(self, ProgressVoxelize0, ProgressVoxelize1);
    if (!grid.voxelize(soup.xyz, soup.triangles, h, self->GetFillInterior(), monitor, error))
    {
      if (!error.empty())
      {
        vtkErrorWithObjectMacro(self, << error);
      }
      return false;
    }
  }
  if (shaft)
  {
    FilterMonitor monitor(self, ProgressVoxelize1, ProgressRestrict1);
    if (!grid.restrictTo(
          [shaft](const double c[3]) {
            return sr::shaftContains(*shaft, sr::Vec3{ c[0], c[1], c[2] });
          },
          monitor))
    {
      return false; // aborted
    }
  }
  const char* fileName = self->GetFileName();
  if (fileName && *fileName)
  {
    if (!grid.write(fileName, error))
    {
      vtkErrorWithObjectMacro(self, << error);
      return false;
    }
    self->UpdateProgress(ProgressWrite1);
  }
  return true;
}

} // namespace

int vtkOccupancyGridFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->Initialize();
  // Under MPI: the grid covers every rank's cells; rank 0 gathers them, voxelizes and
  // writes the file, the other ranks' outputs stay empty.
  vtkSmartPointer<vtkPolyData> gathered;
  vtkMultiProcessController* controller = shaftradiosity::distributedController();
  if (input && controller)
  {
    gathered = shaftradiosity::gatherOnRankZero(controller, input);
    if (!gathered)
    {
      return 1;
    }
    input = gathered;
  }

  // Check, convert.
  sr::TriangleSoup soup;
  double h = 0;
  if (!checkProperties(this, input) || !shaftradiosity::checkCellPointIds(this, input) ||
    !shaftradiosity::toTriangleSoup(this, input, soup) ||
    !chooseVoxelSize(this, soup, h))
  {
    return 1;
  }
  const bool shaftRequested = this->ShaftEmitterId >= 0 || this->ShaftReceiverId >= 0;
  const sr::Shaft shaft = shaftRequested
    ? cellBoxShaft(input, this->ShaftEmitterId, this->ShaftReceiverId)
    : sr::Shaft();
  this->UpdateProgress(ProgressVoxelize0);

  // Run the engine: voxelize, restrict to the shaft, write the file.
  sr::OccupancyVoxelizer grid;
  if (!runEngine(this, soup, h, shaftRequested ? &shaft : nullptr, grid))
  {
    return 1;
  }

  // Write the output: voxel cubes' boundary or voxel centres, and the counts.
  const sr::OccupancyVoxelizer::Grid which =
    shaftRequested ? sr::OccupancyVoxelizer::RESTRICTED : sr::OccupancyVoxelizer::OCCUPANCY;
  if (this->OutputType == POINTS)
  {
    writeVoxelCentres(grid, which, h, output);
  }
  else
  {
    writeVoxelCubes(grid, which, h, output);
  }
  addFieldData(grid, h, shaftRequested, output->GetFieldData());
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
