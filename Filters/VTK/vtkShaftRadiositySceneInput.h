/**
 * @file    vtkShaftRadiositySceneInput.h
 * @brief   vtkPolyData -> sr::SceneInput, shared by the filters (private, not wrapped)
 *
 * The one place where a filter's input becomes the engine's scene: points, the polygon
 * cells (one patch each) and their radiometry. Cell ids of polydata run verts, lines,
 * polys, strips, so polygon k of the scene is input cell `firstPolyCellId + k`; every
 * message about a cell names that VTK cell id. Strips are not read, except by
 * toTriangleSoup (the occupancy grid's input).
 *
 * Each function reports through `filter` as its own vtkErrorMacro / vtkWarningMacro
 * would (the message, and an ErrorEvent on it) and returns false on an error, so a
 * RequestData chains them and returns at the first false with its outputs empty.
 * Not wrapped (it includes engine headers).
 */
#ifndef vtkShaftRadiositySceneInput_h
#define vtkShaftRadiositySceneInput_h

#include "vtkType.h" // vtkIdType

#include <vector>

#include "Inputs.h"    // sr::SceneInput
#include "Occupancy.h" // sr::TriangleSoup

class vtkAbstractArray;
class vtkObject;
class vtkPolyData;

namespace shaftradiosity
{

/// Points and polygon cells of `input` into `out`, with one grey channel of zero
/// radiometry (what a geometry-only caller needs). Fails when there are no points, cells
/// or polygons; warns when strips are ignored. The points' finiteness is left to
/// sr::Scene::build (buildScene below), which names the point.
bool toSceneInput(vtkObject* filter, vtkPolyData* input, sr::SceneInput& out,
  vtkIdType& firstPolyCellId);

/// True when every point id of every cell of `input` (verts, lines, polygons, strips)
/// names one of its points; else says which cell does not, and is false. For a filter
/// that reads cells itself (sr::Scene::build checks the polygons it gets).
bool checkCellPointIds(vtkObject* filter, vtkPolyData* input);

/// Emission and reflectance cell arrays (1 or 3 components; grey broadcast to RGB) into
/// `scene`, whose polygons are the input cells from `firstPolyCellId`. Without a
/// reflectance array every patch gets `defaultReflectance`. Fails when there is no
/// emission array, an array is not numeric (a vtkStringArray, say: pass
/// GetInputAbstractArrayToProcess so that this is said, not taken for a missing array),
/// has fewer tuples than cells or a wrong count of components, a value is out of range
/// (naming the cell) or nothing emits.
bool setRadiometry(vtkObject* filter, vtkAbstractArray* emission,
  vtkAbstractArray* reflectance, double defaultReflectance, vtkIdType firstPolyCellId,
  sr::SceneInput& scene);

/// The checks setRadiometry makes of one array's form (numeric, 1 or 3 components, a
/// tuple for each of the `cellsRead` cells), said the same way; for a rank that checks
/// its own piece before the pieces are gathered (vtkShaftRadiosityDistributed).
bool checkRadiometryArray(vtkObject* filter, const char* role, vtkAbstractArray* array,
  vtkIdType cellsRead);

/// The cell array "Obstruction" (numeric, 1 component; a View3D input's) for the
/// polygon cells [firstPolyCellId, firstPolyCellId + count): 1 where it is non-zero.
/// Empty when the input has no such array; fails (said) when it has the wrong form.
bool readObstructions(vtkObject* filter, vtkPolyData* input, vtkIdType firstPolyCellId,
  vtkIdType count, std::vector<char>& out);

/// sr::Scene::build, failing also when every polygon is degenerate (no patch).
bool buildScene(vtkObject* filter, const sr::SceneInput& in, sr::Scene& out);

/// The occupancy grid's input, which is triangles, not patches: the polygons and
/// triangle strips of `input` triangulated by vtkTriangleFilter, over the points they use
/// only. Fails when a point of a polygon or strip is not finite (checked before
/// triangulating, which may silently drop such polygons) or there is no triangle.
bool toTriangleSoup(vtkObject* filter, vtkPolyData* input, sr::TriangleSoup& out);

} // namespace shaftradiosity

#endif
