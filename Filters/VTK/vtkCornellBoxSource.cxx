#include "vtkCornellBoxSource.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include "Inputs.h"

#include <algorithm>
#include <vector>

vtkStandardNewMacro(vtkCornellBoxSource);

namespace
{

/// Half a turn about the vertical (y) axis through the bounding box's centre: a rotation,
/// so the winding, and with it every patch's facing, stays right.
void turnHalfAboutVertical(std::vector<sr::Vec3>& points)
{
  if (points.empty())
  {
    return;
  }
  double x0 = points[0].x, x1 = x0, z0 = points[0].z, z1 = z0;
  for (const sr::Vec3& p : points)
  {
    x0 = std::min(x0, p.x);
    x1 = std::max(x1, p.x);
    z0 = std::min(z0, p.z);
    z1 = std::max(z1, p.z);
  }
  for (sr::Vec3& p : points)
  {
    p.x = x0 + x1 - p.x;
    p.z = z0 + z1 - p.z;
  }
}

} // namespace

//------------------------------------------------------------------------------
vtkCornellBoxSource::vtkCornellBoxSource()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
int vtkCornellBoxSource::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** vtkNotUsed(inputVector), vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!output)
  {
    return 0;
  }
  sr::SceneInput scene = this->Scene == SCENE_CLUTTERED_ROOM
    ? sr::clutteredRoom(this->Boxes, this->Subdivisions, static_cast<unsigned>(this->Seed))
    : sr::cornellBox(this->Subdivisions);

  if (this->Scene == SCENE_CORNELL_BOX && this->OpenSide == OPEN_SIDE_PLUS_Z)
  {
    turnHalfAboutVertical(scene.points);
  }

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(scene.points.size()));
  for (std::size_t i = 0; i < scene.points.size(); ++i)
  {
    const sr::Vec3& p = scene.points[i];
    points->SetPoint(static_cast<vtkIdType>(i), p.x, p.y, p.z);
  }

  vtkNew<vtkCellArray> polys;
  for (const auto& polygon : scene.polygons)
  {
    polys->InsertNextCell(static_cast<vtkIdType>(polygon.size()));
    for (const std::int64_t id : polygon)
    {
      polys->InsertCellPoint(static_cast<vtkIdType>(id));
    }
  }

  // Always RGB; a grey scene is broadcast.
  const vtkIdType cells = static_cast<vtkIdType>(scene.polygons.size());
  const int nc = scene.channels;
  vtkNew<vtkDoubleArray> emission;
  emission->SetName("Emission");
  emission->SetNumberOfComponents(3);
  emission->SetNumberOfTuples(cells);
  vtkNew<vtkDoubleArray> reflectance;
  reflectance->SetName("Reflectance");
  reflectance->SetNumberOfComponents(3);
  reflectance->SetNumberOfTuples(cells);
  for (vtkIdType i = 0; i < cells; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      const std::size_t k = static_cast<std::size_t>(i) * nc + (nc == 1 ? 0 : c);
      emission->SetTypedComponent(i, c, scene.emission[k]);
      reflectance->SetTypedComponent(i, c, scene.reflectance[k]);
    }
  }

  output->SetPoints(points);
  output->SetPolys(polys);
  output->GetCellData()->AddArray(emission);
  output->GetCellData()->AddArray(reflectance);
  return 1;
}

//------------------------------------------------------------------------------
void vtkCornellBoxSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Scene: "
     << (this->Scene == SCENE_CLUTTERED_ROOM ? "ClutteredRoom" : "CornellBox") << "\n";
  os << indent << "Subdivisions: " << this->Subdivisions << "\n";
  os << indent << "Boxes: " << this->Boxes << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "OpenSide: " << (this->OpenSide == OPEN_SIDE_PLUS_Z ? "+Z" : "-Z") << "\n";
}
