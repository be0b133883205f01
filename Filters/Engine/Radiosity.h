// Radiosity: the engine's front door. Takes a Scene, solves for the radiosity of every
// patch with shaft-culled visibility, and says what it cost and how wrong it may be.
#pragma once

#include "base/Executor.h" // the parallel loops a caller may hand in
#include "base/RadiosityTypes.h"
#include "scene/Scene.h"

namespace sr
{

/// A quarter of physical memory (sysconf), or of the address-space / data-segment
/// limit (getrlimit) when that is lower; 256 MiB when neither can be read.
std::size_t defaultMemoryBudgetBytes();

/// Bytes a solve of `scene` needs besides the stored matrix and the row cache: the
/// per-patch state of the solver and transport, per thread scratch rows included (an
/// estimate, on the high side). Linear in patches.
std::size_t solveBaseBytes(const Scene& scene, int threads);

RadiosityResult solveRadiosity(const Scene& scene, const RadiosityOptions& options,
  const Executor& executor, const ProgressCallback& progress = {});

/// The fingerprint a kept matrix of `scene` solved with `options` carries: a matrix
/// read from a file for this scene gets it (RadiosityOptions::reuseMatrix).
std::uint64_t keptMatrixFingerprint(const Scene& scene, const RadiosityOptions& options);

} // namespace sr
