// IntegratedSide: which patch of a pair the receiver quadrature integrates. One integral
// serves both directions (reciprocity, A_i F_ij = A_j F_ji): the smaller patch is
// integrated, unless the pair's blockers throw shadows four times softer on the other
// (a box resting just above a floor: integrate the ceiling).
#pragma once

#include "scene/ContactLines.h"
#include "scene/Scene.h"
#include "transport/PatchPair.h"

#include <vector>

namespace sr
{

class IntegratedSide
{
public:
  /// `contacts`: per patch, where others stand on it (empty where the solve does not cut
  /// along contact lines); read at each call, so it may be filled after construction.
  IntegratedSide(const Scene& scene, const std::vector<PatchContacts>& contacts)
    : TheScene(scene)
    , Contacts(contacts)
  {
  }

  /// The patch integrated when nothing blocks: the smaller; the lower id on ties.
  int byArea(int a, int b) const;

  /// The pair (emitter, receiver) before its blockers are known: integrated byArea.
  PatchPair pair(int emitter, int receiver) const;

  /// True when the pair's blockers (triangle ids) throw shadows four times softer on the
  /// target than on the integrated side, counted against the two sides' sizes: the
  /// target should then be integrated instead.
  bool softerShadowsOnTarget(const PatchPair& pair, const std::vector<int>& blockers) const;

private:
  const Scene& TheScene;
  const std::vector<PatchContacts>& Contacts;
};

} // namespace sr
