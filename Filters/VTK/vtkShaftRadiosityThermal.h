/**
 * @file    vtkShaftRadiosityThermal.h
 * @brief   the radiosity filter's thermal and view-factor modes (private, not wrapped)
 *
 * The engine solves radiometry: emission and reflectance. A thermal input (cell data
 * Temperature in K and Emissivity) becomes emission eps sigma T^4 and reflectance
 * 1 - eps, so the radiosity comes out in W/m^2; a view-factor input (no radiometry at
 * all) becomes unit emission without reflection, so each patch's irradiance is its row
 * sum. Both are added to a shallow copy of the input as cell arrays the solve reads, and
 * the outputs a thermal engineer wants are written after it.
 */
#ifndef vtkShaftRadiosityThermal_h
#define vtkShaftRadiosityThermal_h

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include "Inputs.h"    // sr::thermalRadiometry
#include "Output.h"    // sr::HeatBalance
#include "Radiosity.h" // sr::RadiosityResult, sr::RadiosityMode

class vtkAbstractArray;
class vtkObject;
class vtkPolyData;

namespace shaftradiosity
{

/// The mode a solve runs in: `requested`, or for Automatic Thermal where there is a
/// temperature and an emissivity array and no emission, ViewFactors where there is none
/// of them but a form-factor file is asked for, else Radiometric.
sr::RadiosityMode modeToUse(sr::RadiosityMode requested, vtkAbstractArray* emission,
  vtkAbstractArray* temperature, vtkAbstractArray* emissivity, bool exportsFactors);

/// `input` with the cell arrays "ThermalEmission" and "ThermalReflectance" (Thermal,
/// from the temperature and emissivity arrays, checked cell by cell) or
/// "ViewFactorEmission" and "ViewFactorReflectance" (ViewFactors), for the solve to read;
/// null (said through `filter`) when an array is missing or a value is out of range.
vtkSmartPointer<vtkPolyData> withDerivedRadiometry(vtkObject* filter, vtkPolyData* input,
  sr::RadiosityMode mode, vtkAbstractArray* temperature, vtkAbstractArray* emissivity);

/// The names withDerivedRadiometry gives its emission and reflectance arrays.
const char* derivedEmissionName(sr::RadiosityMode mode);
const char* derivedReflectanceName(sr::RadiosityMode mode);

/// Cell data SkyViewFactor (both modes) and NetHeatFlux (W/m^2, Thermal), field data
/// TotalEmittedPower, NetHeatFlow, ClosurePower and ResidualPower (W, Thermal), on
/// `output`, whose cells from `firstPoly` are the scene's polygons.
void writeHeatBalance(const sr::Scene& built, vtkIdType firstPoly, const sr::RadiosityResult& result,
  sr::RadiosityMode mode, double lengthScale, double skyRadiosity, vtkPolyData* output);

} // namespace shaftradiosity

#endif
