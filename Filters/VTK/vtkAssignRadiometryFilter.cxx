#include "vtkAssignRadiometryFilter.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include "Inputs.h"

#include <cmath>
#include <fstream>
#include <sstream>

vtkStandardNewMacro(vtkAssignRadiometryFilter);

namespace
{

/// One key per cell: the cell id, or component 0 of `keyArray` (a whole number).
bool cellKeys(vtkDataArray* keyArray, vtkIdType cells, std::vector<std::int64_t>& keys,
  std::string& error)
{
  keys.resize(static_cast<std::size_t>(cells));
  for (vtkIdType i = 0; i < cells; ++i)
  {
    if (!keyArray)
    {
      keys[i] = i;
      continue;
    }
    const double v = keyArray->GetComponent(i, 0);
    if (!std::isfinite(v) || v != std::floor(v) || std::fabs(v) > 9e15)
    {
      std::ostringstream m;
      m << "cell " << i << ": key " << v << " of array " << keyArray->GetName()
        << " is no whole number";
      error = m.str();
      return false;
    }
    keys[i] = static_cast<std::int64_t>(v);
  }
  return true;
}

vtkNew<vtkDoubleArray> rgbArray(const char* name, const std::vector<double>& values)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(3);
  a->SetNumberOfTuples(static_cast<vtkIdType>(values.size() / 3));
  std::copy(values.begin(), values.end(), a->GetPointer(0));
  return a;
}

} // namespace

//------------------------------------------------------------------------------
int vtkAssignRadiometryFilter::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("Missing input or output data object.");
    return 0;
  }
  output->Initialize(); // every error below leaves it empty

  std::string text = this->Table;
  if (!this->TableFileName.empty())
  {
    std::ifstream file(this->TableFileName);
    if (!file)
    {
      vtkErrorMacro("Cannot read the radiometry table file '" << this->TableFileName << "'.");
      return 1;
    }
    std::ostringstream content;
    content << file.rdbuf();
    text = content.str();
  }
  std::string error;
  sr::RadiometryTable table;
  if (!sr::parseRadiometryTable(text, table, error))
  {
    vtkErrorMacro(<< error);
    return 1;
  }

  vtkDataArray* keyArray = nullptr;
  if (!this->KeyArrayName.empty())
  {
    keyArray = input->GetCellData()->GetArray(this->KeyArrayName.c_str());
    if (!keyArray)
    {
      vtkErrorMacro("The input has no numeric cell array '" << this->KeyArrayName
                                                            << "' to take the keys from.");
      return 1;
    }
  }
  std::vector<std::int64_t> keys;
  std::vector<double> emission, reflectance;
  if (!cellKeys(keyArray, input->GetNumberOfCells(), keys, error) ||
    !sr::assignRadiometry(table, keys, emission, reflectance, error))
  {
    vtkErrorMacro(<< error);
    return 1;
  }

  output->ShallowCopy(input);
  output->GetCellData()->AddArray(rgbArray("Emission", emission));
  output->GetCellData()->AddArray(rgbArray("Reflectance", reflectance));
  return 1;
}

//------------------------------------------------------------------------------
void vtkAssignRadiometryFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "KeyArrayName: "
     << (this->KeyArrayName.empty() ? "(cell ids)" : this->KeyArrayName) << "\n";
  os << indent << "TableFileName: " << this->TableFileName << "\n";
  os << indent << "Table: " << this->Table.size() << " characters\n";
}
