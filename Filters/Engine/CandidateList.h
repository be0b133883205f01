// CandidateList: the items of the hierarchy that may block visibility between the two
// reference items of one shaft (Haines & Wallace 1991, "Creating the Candidate List").
#pragma once

#include "Shaft.h"

#include <vector>

namespace sr
{

class Bvh;
class Scene;

/// One entry: a triangle (an object) or a whole hierarchy node left closed because it
/// lies fully inside the shaft (rays may still miss it, and it is cheap to test first).
struct Candidate
{
  enum Kind : int
  {
    Object,
    Node
  };
  Kind kind;
  int index; ///< triangle id for Object, Bvh node id for Node
};

using CandidateList = std::vector<Candidate>;

/// What the walk did with one item it looked at; the inspection filters draw these.
struct VisitedItem
{
  Candidate item;
  Overlap classification; ///< against the shaft
  bool reference = false; ///< a triangle of a reference item (never a candidate)
  int depth = 0; ///< depth below where the walk started (the root: 0; a triangle: leaf + 1)
};

/// Part 2 of the paper: walks the hierarchy from its root, drops items outside the shaft,
/// opens overlapping nodes, keeps nodes fully inside closed and keeps overlapping
/// objects. Triangles of patches `excludeA` and `excludeB` (the reference items: a planar
/// patch cannot shadow itself) never enter the list. An empty list means the two
/// reference items see each other fully and no ray need be cast.
/// Nodes whose box encloses a reference box are always opened: every ray would enter them.
/// When `visited` is given, every item the walk classified is appended to it.
void buildCandidateList(const Shaft& shaft, const Bvh& bvh, const Scene& scene, int excludeA,
  int excludeB, CandidateList& out, std::vector<VisitedItem>* visited = nullptr);

/// The same walk, started from the items of `parent` instead of the root: valid whenever
/// `shaft` lies inside the shaft that `parent` was built for (a sub-shaft from the same
/// emitter to part of the receivers, the paper's future work). Objects are re-tested,
/// closed nodes re-classified and opened where they now overlap. With `intermediate` set
/// the list is meant only for further refinement: an overlapping node both of whose
/// children overlap stays closed (the paper's "ratio open" at r = 1/2), keeping the list
/// short for the sub-shafts that will open it again.
void refineCandidateList(const Shaft& shaft, const Bvh& bvh, const Scene& scene, int excludeA,
  int excludeB, const CandidateList& parent, CandidateList& out,
  std::vector<VisitedItem>* visited = nullptr, bool intermediate = false);

} // namespace sr
