/**
 * @file    vtkShaftRadiosityFieldData.h
 * @brief   the small array helpers every filter writes its outputs with (private)
 *
 * Field data of the filters is one tuple per array (a count, a time, a box); cell
 * arrays are built one value per cell. Header-only, not wrapped.
 */
#ifndef vtkShaftRadiosityFieldData_h
#define vtkShaftRadiosityFieldData_h

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"

namespace shaftradiosity
{

/// A new empty array named `name` with `components` components.
template <typename ArrayT>
vtkSmartPointer<ArrayT> namedArray(const char* name, int components = 1)
{
  auto a = vtkSmartPointer<ArrayT>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  return a;
}

/// Adds the one-value array `name` = `value` (of type ArrayT) to `fd`.
template <typename ArrayT, typename T>
void addFieldValue(vtkFieldData* fd, const char* name, T value)
{
  vtkNew<ArrayT> a;
  a->SetName(name);
  a->SetNumberOfTuples(1);
  a->SetValue(0, static_cast<typename ArrayT::ValueType>(value));
  fd->AddArray(a);
}

/// Adds the one-tuple double array `name` with `n` components `values` to `fd`.
inline void addFieldTuple(vtkFieldData* fd, const char* name, const double* values, int n)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(n);
  a->InsertNextTuple(values);
  fd->AddArray(a);
}

} // namespace shaftradiosity

#endif
