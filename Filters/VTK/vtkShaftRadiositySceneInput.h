/**
 * @file    vtkShaftRadiositySceneInput.h
 * @brief   vtkPolyData -> sr::SceneInput, shared by the filters (private, not wrapped)
 *
 * The one place where a filter's input becomes the engine's scene: points, the polygon
 * cells (one patch each) and their radiometry. Cell ids of polydata run verts, lines,
 * polys, strips, so polygon k of the scene is input cell `firstPolyCellId + k`; every
 * message about a cell names that VTK cell id. Strips are not read (the caller warns).
 * Not wrapped (it includes engine headers).
 */
#ifndef vtkShaftRadiositySceneInput_h
#define vtkShaftRadiositySceneInput_h

#include "vtkType.h" // vtkIdType

#include "Scene.h" // sr::SceneInput

#include <string>

class vtkDataArray;
class vtkPolyData;

namespace shaftradiosity
{

/// Points and polygon cells of `input` into `out`, with one grey channel of zero
/// radiometry (what a geometry-only caller needs). Returns false with `error` set when
/// there are no points, cells or polygons. `warning` is set when strips are ignored.
/// The points' finiteness is left to sr::Scene::build, which names the point.
bool toSceneInput(vtkPolyData* input, sr::SceneInput& out, vtkIdType& firstPolyCellId,
  std::string& error, std::string& warning);

/// Emission and reflectance cell arrays (1 or 3 components; grey broadcast to RGB) into
/// `scene`, whose polygons are the input cells from `firstPolyCellId`. Without a
/// reflectance array every patch gets `defaultReflectance`. Returns false with `error`
/// set when there is no emission array, a count of components is wrong, a value is out
/// of range (naming the cell) or nothing emits.
bool setRadiometry(vtkDataArray* emission, vtkDataArray* reflectance,
  double defaultReflectance, vtkIdType firstPolyCellId, sr::SceneInput& scene,
  std::string& error);

} // namespace shaftradiosity

#endif
