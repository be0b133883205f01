/**
 * @class   vtkView3DReader
 * @brief   reads a View3D input file (.vs3) as polygons with their emissivities
 *
 * vtkView3DReader reads the 3-D input of View3D (G. Walton, NIST), the view-factor
 * program: vertices (V lines) and surfaces (S lines, and O lines for obstructions that
 * block but take no part in the exchange), or in BLAST's format (F 3a) surfaces given
 * as rectangles, quadrilaterals and triangles placed by origin, azimuth and tilt, with
 * a title (T) and control values (C). The
 * engine's sr::readView3DInput reads and checks the text (Filters/Engine/scene/
 * View3DInput.h says what is read and what is refused).
 *
 * Output: the vertices as points (in vertex-number order, point data "VertexId"), one
 * polygon per surface in the file's order, a triangle or a quad with View3D's vertex
 * order (counter-clockwise seen from the active side), and
 * - cell data "Emissivity" (double), "SurfaceId" (int, View3D's surface number),
 *   "SurfaceName" (vtkStringArray), "Obstruction" (int, 1 for an O line), "Base" and
 *   "Combine" (int, View3D's base and cmb surface numbers, 0 for none);
 * - field data "Title" (vtkStringArray), "ConvergenceEps" (double, eps=, 1e-4 when
 *   absent), "Enclosure" (int, encl=, 0 or 1) and "ControlValues" (vtkStringArray, every
 *   name=value of the control lines as written).
 *
 * A file that cannot be opened or that the engine refuses gives vtkErrorMacro (naming
 * the file and, for bad content, the line), an empty output, and RequestData returns 0.
 *
 * @sa
 * vtkAssignRadiometryFilter vtkShaftRadiosityFilter
 */
#ifndef vtkView3DReader_h
#define vtkView3DReader_h

#include "ShaftRadiosityFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // for FileName

class SHAFTRADIOSITYFILTERS_EXPORT vtkView3DReader : public vtkPolyDataAlgorithm
{
public:
  static vtkView3DReader* New();
  vtkTypeMacro(vtkView3DReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The View3D input file to read. Default empty.
   */
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

protected:
  vtkView3DReader();
  ~vtkView3DReader() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;

private:
  vtkView3DReader(const vtkView3DReader&) = delete;
  void operator=(const vtkView3DReader&) = delete;
};

#endif
