/**
 * @class   vtkAssignRadiometryFilter
 * @brief   gives a mesh the Emission and Reflectance cell arrays of the radiosity filter
 *
 * A mesh read from a file (vtkOBJReader, vtkSTLReader, vtkPLYReader, vtkPolyDataReader,
 * vtkXMLPolyDataReader) has no light and no materials, only ids. This filter reads a
 * small table (CSV text, see the engine's RadiometryTable.h for the format) with one
 * row per id: what the cells with that id emit and reflect. The id of a cell is
 * - the value of the cell array KeyArrayName (component 0, a whole number), e.g.
 *   "GroupIds" of vtkOBJReader: 0 for the first "g" statement of the file, 1 for the
 *   next, and so on in the order they appear; or
 * - its cell id, when KeyArrayName is empty (rows then name ranges such as "0-99").
 *
 * The table is the file TableFileName when that is set, else the text Table.
 *
 * Output: the input (shallow copy) with cell data "Emission" and "Reflectance" (double,
 * 3 components, RGB), replacing any arrays of those names: the input vtkShaftRadiosityFilter
 * expects by default.
 *
 * Bad input gives vtkErrorMacro and an empty output: a malformed table (the message
 * names the line), a missing table file, no key array of that name, a key that is no
 * whole number, a cell whose key no row names (and no "*" row), and a row whose key no
 * cell has (a group the mesh does not have).
 *
 * @sa
 * vtkShaftRadiosityFilter
 */
#ifndef vtkAssignRadiometryFilter_h
#define vtkAssignRadiometryFilter_h

#include "ShaftRadiosityFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // for the properties

class SHAFTRADIOSITYFILTERS_EXPORT vtkAssignRadiometryFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkAssignRadiometryFilter* New();
  vtkTypeMacro(vtkAssignRadiometryFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The cell array whose values are the table's keys. Empty (the default): the cell
   * ids are the keys.
   */
  vtkSetStdStringFromCharMacro(KeyArrayName);
  vtkGetCharFromStdStringMacro(KeyArrayName);
  ///@}

  ///@{
  /**
   * The table as text (used when TableFileName is empty). Default empty.
   */
  vtkSetStdStringFromCharMacro(Table);
  vtkGetCharFromStdStringMacro(Table);
  ///@}

  ///@{
  /**
   * A file holding the table (CSV). When set, it is read on every update and Table is
   * not used. Default empty.
   */
  vtkSetStdStringFromCharMacro(TableFileName);
  vtkGetCharFromStdStringMacro(TableFileName);
  ///@}

protected:
  vtkAssignRadiometryFilter() = default;
  ~vtkAssignRadiometryFilter() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string KeyArrayName;
  std::string Table;
  std::string TableFileName;

private:
  vtkAssignRadiometryFilter(const vtkAssignRadiometryFilter&) = delete;
  void operator=(const vtkAssignRadiometryFilter&) = delete;
};

#endif
