#include "vtkShaftRadiositySceneInput.h"

#include "vtkAbstractArray.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTriangleFilter.h"

#include <algorithm>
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

/// The array's name for messages ("" when it has none).
const char* nameOf(vtkAbstractArray* array)
{
  return array->GetName() ? array->GetName() : "";
}

/// `array` as a numeric array with 1 (grey) or 3 (RGB) components and a tuple for every
/// cell it is read for (`cellsRead`: the verts, lines and polygons); else nullptr, said
/// through `filter`. More tuples are let through (strips follow the polygons and are not
/// read; nothing is read out of bounds).
vtkDataArray* greyOrRgb(vtkObject* filter, const char* role, vtkAbstractArray* abstract,
  vtkIdType cellsRead)
{
  vtkDataArray* array = vtkDataArray::SafeDownCast(abstract);
  if (!array)
  {
    vtkErrorWithObjectMacro(filter, << role << " array \"" << nameOf(abstract) << "\" is a "
                                    << abstract->GetClassName()
                                    << ", not a numeric array: it cannot give radiometry.");
    return nullptr;
  }
  const int n = array->GetNumberOfComponents();
  if (n != 1 && n != 3)
  {
    vtkErrorWithObjectMacro(filter, << role << " array \"" << nameOf(array) << "\" has " << n
                                    << " components; 1 (grey) or 3 (RGB) expected.");
    return nullptr;
  }
  const vtkIdType tuples = array->GetNumberOfTuples();
  if (tuples < cellsRead)
  {
    vtkErrorWithObjectMacro(filter, << role << " array \"" << nameOf(array) << "\" has "
                                    << tuples << " tuples but the input has at least "
                                    << cellsRead << " cells: one tuple per cell expected.");
    return nullptr;
  }
  return array;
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
bool checkCellPointIds(vtkObject* filter, vtkPolyData* input)
{
  const vtkIdType numPoints = input->GetNumberOfPoints();
  vtkIdType cellId = 0; // VTK's cell numbering: verts, lines, polys, strips
  for (vtkCellArray* cells :
    { input->GetVerts(), input->GetLines(), input->GetPolys(), input->GetStrips() })
  {
    if (!cells)
    {
      continue;
    }
    auto it = vtk::TakeSmartPointer(cells->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++cellId)
    {
      vtkIdType npts;
      const vtkIdType* pts;
      it->GetCurrentCell(npts, pts);
      for (vtkIdType v = 0; v < npts; ++v)
      {
        if (pts[v] < 0 || pts[v] >= numPoints)
        {
          vtkErrorWithObjectMacro(filter, "Cell " << cellId << " uses point id " << pts[v]
                                                  << ", but the input has " << numPoints
                                                  << " points.");
          return false;
        }
      }
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool checkRadiometryArray(vtkObject* filter, const char* role, vtkAbstractArray* array,
  vtkIdType cellsRead)
{
  return greyOrRgb(filter, role, array, cellsRead) != nullptr;
}

//------------------------------------------------------------------------------
bool setRadiometry(vtkObject* filter, vtkAbstractArray* emissionArray,
  vtkAbstractArray* reflectanceArray, double defaultReflectance, vtkIdType firstPolyCellId,
  sr::SceneInput& scene)
{
  if (!emissionArray)
  {
    vtkErrorWithObjectMacro(filter, "No emission cell array (input array 0, default "
                                    "\"Emission\"): nothing emits light.");
    return false;
  }
  const auto numPolys = static_cast<vtkIdType>(scene.polygons.size());
  const vtkIdType cellsRead = firstPolyCellId + numPolys;
  vtkDataArray* emission = greyOrRgb(filter, "Emission", emissionArray, cellsRead);
  vtkDataArray* reflectance =
    reflectanceArray ? greyOrRgb(filter, "Reflectance", reflectanceArray, cellsRead) : nullptr;
  if (!emission || (reflectanceArray && !reflectance))
  {
    return false;
  }
  const int channels =
    (emission->GetNumberOfComponents() == 3 ||
      (reflectance && reflectance->GetNumberOfComponents() == 3))
    ? 3
    : 1;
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
bool readObstructions(vtkObject* filter, vtkPolyData* input, vtkIdType firstPolyCellId,
  vtkIdType count, std::vector<char>& out)
{
  out.clear();
  vtkAbstractArray* abstract = input->GetCellData()->GetAbstractArray("Obstruction");
  if (!abstract)
  {
    return true;
  }
  vtkDataArray* array = vtkDataArray::SafeDownCast(abstract);
  if (!array || array->GetNumberOfComponents() != 1 ||
    array->GetNumberOfTuples() < firstPolyCellId + count)
  {
    vtkErrorWithObjectMacro(filter, "The cell array \"Obstruction\" must be numeric, with 1 "
                                    "component and a value for every cell up to the last polygon.");
    return false;
  }
  out.resize(static_cast<std::size_t>(count));
  for (vtkIdType k = 0; k < count; ++k)
  {
    out[k] = array->GetComponent(firstPolyCellId + k, 0) != 0 ? 1 : 0;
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

//------------------------------------------------------------------------------
// The occupancy grid's input: triangles, not patches.
namespace
{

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

sr::TriangleSoup triangulate(vtkPolyData* input)
{
  sr::TriangleSoup soup;
  vtkNew<vtkPolyData> surface;
  surface->SetPoints(input->GetPoints());
  surface->SetPolys(input->GetPolys());
  // Strips of fewer than 3 points hold no triangle, and vtkTriangleStrip::DecomposeStrip
  // reads past such a strip (a crash): pass only the others.
  vtkNew<vtkCellArray> strips;
  if (vtkCellArray* in = input->GetStrips())
  {
    vtkIdType count = 0;
    const vtkIdType* ids = nullptr;
    for (in->InitTraversal(); in->GetNextCell(count, ids);)
    {
      if (count >= 3)
      {
        strips->InsertNextCell(count, ids);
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

} // namespace

bool toTriangleSoup(vtkObject* filter, vtkPolyData* input, sr::TriangleSoup& out)
{
  if (!polygonPointsFinite(input))
  {
    vtkErrorWithObjectMacro(filter, "Input polygons have non-finite point coordinates.");
    return false;
  }
  out = triangulate(input);
  if (out.triangles.empty())
  {
    vtkErrorWithObjectMacro(
      filter, "Input has no polygons (only polygons and triangle strips are voxelized).");
    return false;
  }
  return true;
}

} // namespace shaftradiosity
