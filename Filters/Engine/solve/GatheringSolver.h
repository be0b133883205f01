// GatheringSolver: the stored symmetric matrix solved by conjugate gradients, each
// patch's error through the same system; the default solver wherever the matrix fits.
#pragma once

#include "base/RadiosityTypes.h"
#include "scene/Scene.h"

#include <cstdint>

namespace sr
{

class Executor;
class Transport;

/// A hash of the scene's geometry and of the options its form factors depend on: two
/// solves with the same one integrate the same matrix. Emission and reflectance are left
/// out, though the reflectance sets the automatic depth and the pair tolerance: a kept
/// matrix reused under another reflectance carries the errors it was computed with.
std::uint64_t matrixFingerprint(const Scene& scene, const RadiosityOptions& options);

/// Whether every row of the scene's form factors sums to exactly 1 (a scene proven closed,
/// scene/Enclosure.h, with occlusion on): then the gathering and hierarchical error
/// estimates may use each row's known signed error.
bool rowsSumToOne(const Scene& scene, const RadiosityOptions& options);

/// Gathering: every unordered pair once into the stored symmetric matrix A_i F_ij, then
/// per channel preconditioned conjugate gradients on (A / rho - A F) B = A E / rho until
/// the residual power, relative to the emitted power, is below the tolerance. The same
/// system, with the form-factor errors on the right, gives each patch's error estimate.
/// The stored matrix keeps only the pairs whose factor or error is not zero (pairs
/// facing away and pairs blocked take no memory), and may take at most
/// options.formFactorCacheBytes: false, with nothing solved and the partial build's
/// statistics dropped, when its entries pass that (the caller solves another way);
/// true otherwise, aborted and refused solves included.
bool solveGathering(const Scene& scene, const Transport& transport,
  const RadiosityOptions& options, const Executor& executor, const ProgressCallback& progress,
  RadiosityResult& result);

} // namespace sr
