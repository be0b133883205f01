#include "vtkShaftRadiositySceneInput.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkObject.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <cmath>
#include <string>

namespace shaftradiosity
{
namespace
{

/// Reads the cell array `array` (1 or 3 components) for the polygon cells
/// [firstCell, firstCell + count) into `out` (count * channels values), broadcasting
/// 1 -> 3 components.
void readPatchValues(vtkDataArray* array, vtkIdType firstCell, vtkIdType count,
  int channels, std::vector<double>& out)
{
  const int nc = array->GetNumberOfComponents();
  out.resize(static_cast<std::size_t>(count) * channels);
  for (vtkIdType i = 0; i < count; ++i)
  {
    for (int c = 0; c < channels; ++c)
    {
      out[i * channels + c] = array->GetComponent(firstCell + i, nc == 1 ? 0 : c);
    }
  }
}

/// True when `array` has 1 (grey) or 3 (RGB) components; else says so through `filter`.
bool greyOrRgb(vtkObject* filter, const char* role, vtkDataArray* array)
{
  const int n = array->GetNumberOfComponents();
  if (n != 1 && n != 3)
  {
    vtkErrorWithObjectMacro(filter, << role << " array \""
                                    << (array->GetName() ? array->GetName() : "") << "\" has "
                                    << n << " components; 1 (grey) or 3 (RGB) expected.");
    return false;
  }
  return true;
}

} // namespace

//------------------------------------------------------------------------------
bool toSceneInput(vtkObject* filter, vtkPolyData* input, sr::SceneInput& out,
  vtkIdType& firstPolyCellId)
{
  out = sr::SceneInput();
  const vtkIdType numPoints = input->GetNumberOfPoints();
  if (numPoints == 0 || input->GetNumberOfCells() == 0)
  {
    vtkErrorWithObjectMacro(filter, "Empty input: no points or no cells.");
    return false;
  }
  vtkCellArray* polys = input->GetPolys();
  const vtkIdType numPolys = polys ? polys->GetNumberOfCells() : 0;
  if (numPolys == 0)
  {
    vtkErrorWithObjectMacro(
      filter, "Input has no polygons (only vertices, lines or strips): patches are surfaces.");
    return false;
  }
  if (input->GetNumberOfStrips() > 0)
  {
    vtkWarningWithObjectMacro(filter, "Ignoring " << input->GetNumberOfStrips()
                                                  << " triangle strips; run vtkTriangleFilter "
                                                     "first to include them.");
  }
  firstPolyCellId = input->GetNumberOfVerts() + input->GetNumberOfLines();

  out.points.resize(numPoints);
  for (vtkIdType i = 0; i < numPoints; ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    out.points[i] = sr::Vec3(p[0], p[1], p[2]);
  }
  out.polygons.resize(numPolys);
  auto it = vtk::TakeSmartPointer(polys->NewIterator());
  vtkIdType k = 0;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++k)
  {
    vtkIdType npts;
    const vtkIdType* pts;
    it->GetCurrentCell(npts, pts);
    out.polygons[k].assign(pts, pts + npts);
  }
  out.channels = 1;
  out.emission.assign(numPolys, 0.0);
  out.reflectance.assign(numPolys, 0.0);
  return true;
}

//------------------------------------------------------------------------------
bool setRadiometry(vtkObject* filter, vtkDataArray* emission, vtkDataArray* reflectance,
  double defaultReflectance, vtkIdType firstPolyCellId, sr::SceneInput& scene)
{
  if (!emission)
  {
    vtkErrorWithObjectMacro(filter, "No emission cell array (input array 0, default "
                                    "\"Emission\"): nothing emits light.");
    return false;
  }
  if (!greyOrRgb(filter, "Emission", emission) ||
    (reflectance && !greyOrRgb(filter, "Reflectance", reflectance)))
  {
    return false;
  }
  const int channels =
    (emission->GetNumberOfComponents() == 3 ||
      (reflectance && reflectance->GetNumberOfComponents() == 3))
    ? 3
    : 1;
  const auto numPolys = static_cast<vtkIdType>(scene.polygons.size());
  scene.channels = channels;
  readPatchValues(emission, firstPolyCellId, numPolys, channels, scene.emission);
  if (reflectance)
  {
    readPatchValues(reflectance, firstPolyCellId, numPolys, channels, scene.reflectance);
  }
  else
  {
    scene.reflectance.assign(static_cast<std::size_t>(numPolys) * channels, defaultReflectance);
  }

  // sr::Scene::build checks these ranges too, but names the polygon index; checked here
  // so that the message names the VTK cell.
  double totalEmission = 0;
  for (std::size_t k = 0; k < scene.emission.size(); ++k)
  {
    const double e = scene.emission[k];
    const double r = scene.reflectance[k];
    const bool badEmission = !std::isfinite(e) || e < 0;
    if (badEmission || !std::isfinite(r) || r < 0 || r >= 1)
    {
      const vtkIdType cell = firstPolyCellId + static_cast<vtkIdType>(k / channels);
      if (badEmission)
      {
        vtkErrorWithObjectMacro(filter, "Emission of cell " << cell << " is " << e
                                                            << "; it must be finite and >= 0.");
      }
      else
      {
        vtkErrorWithObjectMacro(filter, "Reflectance of cell " << cell << " is " << r
                                                               << "; it must lie in [0, 1).");
      }
      return false;
    }
    totalEmission += e;
  }
  if (!(totalEmission > 0))
  {
    vtkErrorWithObjectMacro(filter, "No emitter: the emission is zero on every polygon.");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool buildScene(vtkObject* filter, const sr::SceneInput& in, sr::Scene& out)
{
  std::string error;
  if (!out.build(in, error))
  {
    vtkErrorWithObjectMacro(filter, "Invalid scene: " << error);
    return false;
  }
  if (out.patches().empty())
  {
    vtkErrorWithObjectMacro(filter, "Every polygon is degenerate ("
                                      << out.skipped().size()
                                      << " skipped): the scene has no patches.");
    return false;
  }
  return true;
}

} // namespace shaftradiosity
