// StoredMatrixBuild: the gathering solver's stored matrix A_i F_ij, one pair integral per
// unordered pair, rows shared among threads (each row one worker's, in a balanced order)
// and among processes (blocks dealt in turn, then summed), the blocks of hidden pairs left
// out, within the memory budget.
#pragma once

#include "base/RadiosityTypes.h"
#include "scene/Scene.h"
#include "solve/ConjugateGradients.h"

#include <cstddef>

namespace sr
{

class Executor;
class Transport;

/// Why the stored matrix was not built.
enum class BuildStop
{
  None,
  Aborted,
  OverBudget,
};

/// The stored matrix, one integral per unordered pair: rows' upper triangles (this
/// process's share of them when distributed), then mirrored into the symmetric matrix.
/// Stops with OverBudget as soon as what the entries need passes the cache's budget.
BuildStop buildStoredMatrix(const Scene& scene, const Transport& transport, const Executor& executor,
  const ProgressCallback& progress, const RadiosityOptions& options, RadiosityResult& result,
  StoredMatrix& m);

/// Bytes the gathering solver needs at most for a stored matrix of `pairs` unordered
/// pairs with a non-zero entry among `patches`: both orders of each pair, with their
/// errors, and the upper triangle they are mirrored from.
std::size_t storedMatrixBytes(std::size_t pairs, std::size_t patches);

} // namespace sr
