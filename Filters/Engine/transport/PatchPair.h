// PatchPair: one unordered pair of patches as the transport integrates it, the error it
// may make, and what it answers. Shared by the transport's pieces: IntegratedSide picks
// the sides, PairVisibility finds what lies between them, ReceiverQuadrature integrates.
#pragma once

#include "scene/Scene.h"

namespace sr
{

/// A form factor and the estimate of its absolute error.
struct PairFactor
{
  double value = 0;
  double error = 0;
};

/// The error one pair's integral may make, in units of its factor: `relative` of the
/// factor, plus `floor` (0 for a pair with an emitter; Transport's pairFloor).
struct PairErrorBudget
{
  double relative = 0;
  double floor = 0;
};

/// Points of patch `integrated` against patch `target`, and what the pair's visibility
/// found between them.
struct PatchPair
{
  int integrated = -1;
  int target = -1;
  const Patch* from = nullptr; ///< the integrated side
  const Patch* to = nullptr;   ///< the target side
  bool unblocked = false;      ///< empty shaft (or no visibility): exact without blockers
  bool crowded = false;        ///< exact cut of many blockers: their shadows' union
  bool fullyBlocked = false;   ///< one blocker crosses every segment: the factor is 0
  bool culled = false;         ///< exact cut: each element cuts only its own blockers
  bool cut = false;            ///< its first elements cut along contact lines
  PairErrorBudget budget;      ///< set before it is integrated
};

/// The pair with its sides named, nothing known yet of what lies between.
inline PatchPair patchPair(const Scene& scene, int integrated, int target)
{
  PatchPair pair;
  pair.integrated = integrated;
  pair.target = target;
  pair.from = &scene.patches()[integrated];
  pair.to = &scene.patches()[target];
  return pair;
}

} // namespace sr
