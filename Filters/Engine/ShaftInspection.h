// ShaftInspection: the shaft between two reference items and the candidate-list walk
// that used it, kept whole so that they can be drawn (vtkShaftGeometryFilter). The same
// three parts of the paper as the solve: formShaft/formPatchShaft, buildCandidateList,
// and the list the shadow rays would test.
#pragma once

#include "scene/Bvh.h"
#include "scene/Scene.h"
#include "shaft/CandidateList.h"
#include "shaft/Shaft.h"
#include "shaft/ShaftPolyhedron.h" // the shaft drawn as a closed polyhedron

#include <vector>

namespace sr
{

struct ShaftInspection
{
  Bvh bvh;                          ///< the hierarchy, built as the solve builds it
  Shaft shaft;                      ///< the shaft between the two reference items
  CandidateList candidates;         ///< the final candidate list
  std::vector<VisitedItem> visited; ///< every item the walk classified, in walk order
};

/// The shaft and candidate list between reference item `emitter` and `receiver` (sets of
/// patches of `scene`, disjoint, not empty). One patch against one, facing each other:
/// the very shaft the radiosity solve forms (formPatchShaft, with both patches' own
/// planes). A back-facing or coplanar pair builds no shaft in the solve; it and items of
/// several patches get the box shaft alone (formShaft of the items' reference boxes,
/// each the bounds of its patches' boxes).
ShaftInspection inspectShaft(
  const Scene& scene, const ReferencePatches& emitter, const ReferencePatches& receiver);

} // namespace sr
