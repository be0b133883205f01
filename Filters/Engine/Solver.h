// Solver: the two radiosity solutions over Transport's form factors.
#pragma once

#include "Radiosity.h"

namespace sr
{

class Transport;

/// Progressive refinement (Cohen et al. 1988): shoot the patch with the most unshot power
/// until unshot / emitted power falls below the tolerance. Rows of form factors are kept
/// (within the cache budget) for patches that shoot again.
void solveProgressive(const Scene& scene, const Transport& transport,
  const RadiosityOptions& options, const Executor& executor, const ProgressCallback& progress,
  RadiosityResult& result);

/// Gathering: Gauss-Seidel sweeps B_j = E_j + rho_j sum_i F_ji B_i on the stored matrix,
/// until the power changed by one sweep, relative to the emitted power, is below tolerance.
void solveGathering(const Scene& scene, const Transport& transport,
  const RadiosityOptions& options, const Executor& executor, const ProgressCallback& progress,
  RadiosityResult& result);

} // namespace sr
