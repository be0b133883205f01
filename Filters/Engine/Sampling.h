// Sampling: where on a patch visibility and form factors are evaluated.
// Receiver sample points are Gauss points of each of the patch's triangles (so the
// patch average is a proper quadrature); emitter samples are stratified points.
#pragma once

#include "Vec3.h"

#include <vector>

namespace sr
{

class Scene;

struct SamplePoint
{
  Vec3 position;
  double weight; ///< fraction of the patch area it stands for (weights sum to 1)
};

/// Receiver sample points of `patch`: `perTriangle` symmetric quadrature points of each
/// triangle (1, 3, 6 or 7; Dunavant 1985, exact to degree 1, 2, 4, 5).
std::vector<SamplePoint> receiverSamplePoints(const Scene& scene, int patch, int perTriangle);

/// Emitter samples of `patch`: `count` points, stratified over the patch by area, each
/// weighted 1/count.
std::vector<SamplePoint> emitterSamples(const Scene& scene, int patch, int count);

/// True when `perTriangle` is a supported quadrature size.
bool isSupportedReceiverSampleCount(int perTriangle);

} // namespace sr
