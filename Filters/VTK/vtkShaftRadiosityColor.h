/**
 * @file    vtkShaftRadiosityColor.h
 * @brief   the display-ready colour array RadiosityColor of the radiosity filter (private)
 *
 * ParaView (and any VTK mapper with direct scalars) shows an unsigned char RGB array as
 * the colours themselves: the radiosity, tone-mapped by the engine's ToneMap.h, then
 * needs no colour map and no extra filter to look like the lit scene.
 */
#ifndef vtkShaftRadiosityColor_h
#define vtkShaftRadiosityColor_h

#include <vector>

class vtkPolyData;

namespace sr
{
class Scene;
}

namespace shaftradiosity
{

/**
 * Adds "RadiosityColor" (unsigned char, 3 components) to the point and cell data of
 * `output`, tone-mapped from its "Radiosity" arrays (1 component: grey) with `exposure`,
 * or with sr::automaticExposure over the patches when `exposure` is 0. The point array
 * becomes the active scalars, so that a renderer colours by it by default. Returns the
 * exposure used.
 */
double addRadiosityColor(
  const sr::Scene& built, const std::vector<double>& radiosity, double exposure, vtkPolyData* output);

} // namespace shaftradiosity

#endif
