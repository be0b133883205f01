#include "vtkShaftRadiosityThermal.h"

#include "vtkShaftRadiosityFieldData.h"
#include "vtkShaftRadiositySceneInput.h"

#include "vtkAbstractArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkObject.h"
#include "vtkPolyData.h"

#include <vector>

namespace shaftradiosity
{
namespace
{

/// One component of `abstract` for the polygon cells [first, first + count), or false
/// (said) when it is not numeric, has several components or too few tuples.
bool readPolygonValues(vtkObject* filter, const char* role, vtkAbstractArray* abstract,
  vtkIdType first, vtkIdType count, std::vector<double>& out)
{
  vtkDataArray* array = vtkDataArray::SafeDownCast(abstract);
  if (!abstract)
  {
    vtkErrorWithObjectMacro(filter, "The thermal mode needs a " << role
        << " cell array (one value per cell); the input has none by that name.");
    return false;
  }
  if (!array || array->GetNumberOfComponents() != 1 || array->GetNumberOfTuples() < first + count)
  {
    vtkErrorWithObjectMacro(filter, << role << " array \"" << (abstract->GetName() ? abstract->GetName() : "")
        << "\" must be numeric, with 1 component and a value for each of the "
        << first + count << " cells up to the last polygon.");
    return false;
  }
  out.resize(static_cast<std::size_t>(count));
  for (vtkIdType i = 0; i < count; ++i)
  {
    out[i] = array->GetComponent(first + i, 0);
  }
  return true;
}

vtkSmartPointer<vtkDoubleArray> cellArray(const char* name, vtkIdType cells, double fill)
{
  auto a = namedArray<vtkDoubleArray>(name);
  a->SetNumberOfTuples(cells);
  a->Fill(fill);
  return a;
}

} // namespace

sr::RadiosityMode modeToUse(sr::RadiosityMode requested, vtkAbstractArray* emission,
  vtkAbstractArray* temperature, vtkAbstractArray* emissivity, bool exportsFactors)
{
  if (requested != sr::RadiosityMode::Automatic)
  {
    return requested;
  }
  if (!emission && temperature && emissivity)
  {
    return sr::RadiosityMode::Thermal;
  }
  if (!emission && !temperature && exportsFactors)
  {
    return sr::RadiosityMode::ViewFactors;
  }
  return sr::RadiosityMode::Radiometric;
}

const char* derivedEmissionName(sr::RadiosityMode mode)
{
  return mode == sr::RadiosityMode::Thermal ? "ThermalEmission" : "ViewFactorEmission";
}

const char* derivedReflectanceName(sr::RadiosityMode mode)
{
  return mode == sr::RadiosityMode::Thermal ? "ThermalReflectance" : "ViewFactorReflectance";
}

vtkSmartPointer<vtkPolyData> withDerivedRadiometry(vtkObject* filter, vtkPolyData* input,
  sr::RadiosityMode mode, vtkAbstractArray* temperature, vtkAbstractArray* emissivity)
{
  const vtkIdType cells = input->GetNumberOfCells();
  const vtkIdType first = input->GetNumberOfVerts() + input->GetNumberOfLines();
  const vtkIdType polys = input->GetNumberOfPolys();
  auto emission = cellArray(derivedEmissionName(mode), cells, 0.0);
  auto reflectance = cellArray(derivedReflectanceName(mode), cells, 0.0);
  if (mode == sr::RadiosityMode::Thermal)
  {
    std::vector<double> kelvin, eps, e, r;
    std::vector<char> obstruction;
    if (!readPolygonValues(filter, "Temperature", temperature, first, polys, kelvin) ||
      !readPolygonValues(filter, "Emissivity", emissivity, first, polys, eps) ||
      !readObstructions(filter, input, first, polys, obstruction))
    {
      return nullptr;
    }
    for (std::size_t k = 0; k < obstruction.size(); ++k)
    {
      if (obstruction[k])
      {
        kelvin[k] = 0; // not read: an obstruction takes no part in the exchange
        eps[k] = 1;
      }
    }
    const std::string bad = sr::thermalRadiometry(kelvin, eps, e, r, "cell", first);
    if (!bad.empty())
    {
      vtkErrorWithObjectMacro(filter, "Thermal input: " << bad << ".");
      return nullptr;
    }
    for (vtkIdType k = 0; k < polys; ++k)
    {
      emission->SetValue(first + k, e[k]);
      reflectance->SetValue(first + k, r[k]);
    }
  }
  else
  {
    for (vtkIdType k = 0; k < polys; ++k)
    {
      emission->SetValue(first + k, 1.0);
    }
  }
  auto derived = vtkSmartPointer<vtkPolyData>::New();
  derived->ShallowCopy(input);
  derived->GetCellData()->AddArray(emission);
  derived->GetCellData()->AddArray(reflectance);
  return derived;
}

void writeHeatBalance(const sr::Scene& built, vtkIdType firstPoly, const sr::RadiosityResult& result,
  sr::RadiosityMode mode, double lengthScale, double skyRadiosity, vtkPolyData* output)
{
  const sr::HeatBalance h = sr::heatBalance(built, result, lengthScale, skyRadiosity);
  const vtkIdType cells = output->GetNumberOfCells();
  auto sky = cellArray("SkyViewFactor", cells, -1.0);
  auto flux = cellArray("NetHeatFlux", cells, 0.0);
  const std::vector<int>& patchOfCell = built.patchOfCell();
  for (std::size_t k = 0; k < patchOfCell.size(); ++k)
  {
    const int patch = patchOfCell[k];
    if (patch >= 0)
    {
      sky->SetValue(firstPoly + static_cast<vtkIdType>(k), h.skyView[patch]);
      flux->SetValue(firstPoly + static_cast<vtkIdType>(k), h.netFlux[patch]);
    }
  }
  output->GetCellData()->AddArray(sky);
  if (mode != sr::RadiosityMode::Thermal)
  {
    return;
  }
  output->GetCellData()->AddArray(flux);
  vtkFieldData* fd = output->GetFieldData();
  addFieldValue<vtkDoubleArray>(fd, "TotalEmittedPower", h.emittedPower);
  addFieldValue<vtkDoubleArray>(fd, "NetHeatFlow", h.netPower);
  addFieldValue<vtkDoubleArray>(fd, "ClosurePower", h.closurePower);
  addFieldValue<vtkDoubleArray>(fd, "ResidualPower", h.residualPower);
}

} // namespace shaftradiosity
