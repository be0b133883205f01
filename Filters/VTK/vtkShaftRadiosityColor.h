/**
 * @file    vtkShaftRadiosityColor.h
 * @brief   the display-ready colour array RadiosityColor of the radiosity filter (private)
 *
 * ParaView (and any VTK mapper with direct scalars) shows an unsigned char RGB array as
 * the colours themselves: the radiosity, tone-mapped by the engine's ToneMap.h, then
 * needs no colour map and no extra filter to look like the lit scene. Only these
 * colours depend on the filter's Exposure, so the last solve is kept (ColoredSolve):
 * a change of Exposure alone re-colours it instead of solving again.
 */
#ifndef vtkShaftRadiosityColor_h
#define vtkShaftRadiosityColor_h

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <memory>
#include <vector>

class vtkPolyData;
class vtkTable;

namespace sr
{
class Scene;
}

namespace shaftradiosity
{

/// One finished solve as the filter wrote it, and what its colours are made from.
struct ColoredSolve
{
  vtkSmartPointer<vtkPolyData> output; ///< the lit mesh (shallow copy)
  vtkSmartPointer<vtkTable> history;   ///< the convergence history (shallow copy)
  std::vector<double> radiosity;       ///< per patch and channel
  std::vector<char> emits;             ///< per patch
  const vtkPolyData* input = nullptr;  ///< the input solved, and its modification time
  vtkMTimeType inputMTime = 0;
  vtkMTimeType filterMTime = 0; ///< the filter's, Exposure changes left out
};

/**
 * Adds "RadiosityColor" (unsigned char, 3 components) to the point and cell data of
 * `output`, tone-mapped from its "Radiosity" arrays (1 component: grey) with `exposure`,
 * or with sr::automaticExposure over the patches when `exposure` is 0, and the field
 * value "Exposure" (the one used). The point array becomes the active scalars, so that
 * a renderer colours by it by default.
 */
void addRadiosityColor(const std::vector<char>& emits, const std::vector<double>& radiosity,
  double exposure, vtkPolyData* output);

/// Keeps what addRadiosityColor needs to re-colour this solve later.
std::shared_ptr<ColoredSolve> keepSolve(const sr::Scene& built,
  const std::vector<double>& radiosity, const vtkPolyData* input, vtkMTimeType filterMTime,
  vtkPolyData* output, vtkTable* history);

/**
 * When `last` solved this same input (same object, unmodified) with the filter as it is
 * now but for Exposure: writes it to `output` and `history` with colours made with
 * `exposure`, and returns true. Else false, nothing written.
 */
bool recolorLastSolve(const ColoredSolve* last, const vtkPolyData* input,
  vtkMTimeType filterMTime, double exposure, vtkPolyData* output, vtkTable* history);

} // namespace shaftradiosity

#endif
