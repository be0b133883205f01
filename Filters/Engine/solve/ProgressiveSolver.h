// ProgressiveSolver: progressive refinement over Transport's form factors, the solver
// for scenes whose stored matrix passes the memory budget.
#pragma once

#include "base/RadiosityTypes.h"
#include "scene/Scene.h"

namespace sr
{

class Executor;
class Transport;

/// Progressive refinement (Cohen et al. 1988): shoot the patch with the most unshot power
/// until unshot / emitted power falls below the tolerance. Rows of form factors are kept
/// (within the cache budget) for patches that shoot again.
void solveProgressive(const Scene& scene, const Transport& transport,
  const RadiosityOptions& options, const Executor& executor, const ProgressCallback& progress,
  RadiosityResult& result);

} // namespace sr
