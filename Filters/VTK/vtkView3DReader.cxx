#include "vtkView3DReader.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include "Inputs.h"

#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <map>

vtkStandardNewMacro(vtkView3DReader);

namespace
{

vtkNew<vtkIntArray> intArray(const char* name, vtkIdType tuples)
{
  vtkNew<vtkIntArray> a;
  a->SetName(name);
  a->SetNumberOfTuples(tuples);
  return a;
}

vtkNew<vtkStringArray> stringArray(const char* name, vtkIdType tuples)
{
  vtkNew<vtkStringArray> a;
  a->SetName(name);
  a->SetNumberOfValues(tuples);
  return a;
}

/// The vertices as points, in vertex-number order; `index` maps a number to its point.
void writePoints(const sr::View3DInput& input, vtkPolyData* output, std::map<int, vtkIdType>& index)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  auto ids = intArray("VertexId", static_cast<vtkIdType>(input.vertices.size()));
  vtkIdType i = 0;
  for (const auto& [number, p] : input.vertices)
  {
    points->InsertNextPoint(p.x, p.y, p.z);
    ids->SetValue(i, number);
    index[number] = i++;
  }
  output->SetPoints(points);
  output->GetPointData()->AddArray(ids);
}

/// One polygon per surface, in the file's order, with its View3D numbers and data.
void writeSurfaces(
  const sr::View3DInput& input, const std::map<int, vtkIdType>& index, vtkPolyData* output)
{
  const vtkIdType n = static_cast<vtkIdType>(input.surfaces.size());
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkDoubleArray> emissivity;
  emissivity->SetName("Emissivity");
  emissivity->SetNumberOfTuples(n);
  auto surfaceId = intArray("SurfaceId", n);
  auto obstruction = intArray("Obstruction", n);
  auto base = intArray("Base", n);
  auto combine = intArray("Combine", n);
  auto name = stringArray("SurfaceName", n);
  for (vtkIdType c = 0; c < n; ++c)
  {
    const sr::View3DSurface& s = input.surfaces[static_cast<std::size_t>(c)];
    polys->InsertNextCell(static_cast<vtkIdType>(s.vertices.size()));
    for (const int v : s.vertices)
    {
      polys->InsertCellPoint(index.at(v));
    }
    emissivity->SetValue(c, s.emissivity);
    surfaceId->SetValue(c, s.number);
    obstruction->SetValue(c, s.obstruction ? 1 : 0);
    base->SetValue(c, s.base);
    combine->SetValue(c, s.combine);
    name->SetValue(c, s.name);
  }
  output->SetPolys(polys);
  vtkCellData* cd = output->GetCellData();
  for (vtkAbstractArray* a : std::initializer_list<vtkAbstractArray*>{ emissivity, surfaceId,
         name, obstruction, base, combine })
  {
    cd->AddArray(a);
  }
}

/// The title and the control values: eps and encl as numbers, every pair as written.
void writeFieldData(const sr::View3DInput& input, vtkPolyData* output)
{
  vtkFieldData* fd = output->GetFieldData();
  auto title = stringArray("Title", 1);
  title->SetValue(0, input.title);
  fd->AddArray(title);
  vtkNew<vtkDoubleArray> eps;
  eps->SetName("ConvergenceEps");
  eps->InsertNextValue(input.eps);
  fd->AddArray(eps);
  auto enclosure = intArray("Enclosure", 1);
  enclosure->SetValue(0, input.enclosure);
  fd->AddArray(enclosure);
  auto control = stringArray("ControlValues", static_cast<vtkIdType>(input.control.size()));
  for (std::size_t i = 0; i < input.control.size(); ++i)
  {
    const auto& [name, value] = input.control[i];
    control->SetValue(static_cast<vtkIdType>(i), name + "=" + value);
  }
  fd->AddArray(control);
}

} // namespace

//------------------------------------------------------------------------------
vtkView3DReader::vtkView3DReader()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
int vtkView3DReader::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** vtkNotUsed(inputVector), vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!output)
  {
    return 0;
  }
  output->Initialize(); // every error below leaves it empty
  if (this->FileName.empty())
  {
    vtkErrorMacro("No FileName: set the View3D input file (.vs3) to read.");
    return 0;
  }
  std::error_code ec;
  if (std::filesystem::is_directory(this->FileName, ec))
  {
    vtkErrorMacro("'" << this->FileName << "' is a folder, not a View3D file.");
    return 0;
  }
  std::ifstream file(this->FileName);
  if (!file)
  {
    vtkErrorMacro("Cannot open the View3D file '" << this->FileName << "'.");
    return 0;
  }
  sr::View3DInput input;
  std::string error;
  if (!sr::readView3DInput(file, input, error))
  {
    vtkErrorMacro("View3D file '" << this->FileName << "', " << error);
    return 0;
  }
  std::map<int, vtkIdType> index;
  writePoints(input, output, index);
  writeSurfaces(input, index, output);
  writeFieldData(input, output);
  return 1;
}

//------------------------------------------------------------------------------
void vtkView3DReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}
