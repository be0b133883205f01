// Radiosity: the engine's front door. Takes a Scene, solves for the radiosity of every
// patch with shaft-culled visibility, and says what it cost and how wrong it may be.
#pragma once

#include "RadiosityTypes.h"
#include "Scene.h"

namespace sr
{

class Executor;

RadiosityResult solveRadiosity(const Scene& scene, const RadiosityOptions& options,
  const Executor& executor, const ProgressCallback& progress = {});

} // namespace sr
