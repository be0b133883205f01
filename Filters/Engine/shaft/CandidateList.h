// CandidateList: the items of the hierarchy that may block visibility between the two
// reference items of one shaft (Haines & Wallace 1991, "Creating the Candidate List").
#pragma once

#include "shaft/Shaft.h"

#include <set>
#include <vector>

namespace sr
{

class Bvh;
class Scene;

/// One entry: a triangle (an object), a whole hierarchy node left closed because it lies
/// fully inside the shaft (rays may still miss it, and it is cheap to test first), or, in
/// a list for shadow rays alone, a leaf left closed although it only overlaps the shaft.
struct Candidate
{
  enum Kind : int
  {
    Object,
    Node,
    Leaf
  };
  Kind kind;
  int index; ///< triangle id for Object, Bvh node id for Node and Leaf
  /// The item's box, copied in so that a shadow ray's first test reads the list in
  /// order instead of chasing the index into the hierarchy.
  Box box;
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
/// Returns the number of hierarchy nodes the walk classified (its cost, for statistics).
int buildCandidateList(const Shaft& shaft, const Bvh& bvh, const Scene& scene, int excludeA,
  int excludeB, CandidateList& out, std::vector<VisitedItem>* visited = nullptr);

/// The list for shadow rays alone (the Sampled estimator): the same walk, but an
/// overlapping leaf free of reference triangles stays closed (the paper's "keep closed"
/// at the bottom of the hierarchy) instead of having each triangle classified. A ray
/// then tests the leaf's box and its triangles, with the same tests as any mode, so the
/// answers stay bit for bit those of the open list. Classifying the triangles one by one
/// was half the walk's time in the room of 5000 boxes, and the list is half as long.
int buildRayCandidateList(
  const Shaft& shaft, const Bvh& bvh, int excludeA, int excludeB, CandidateList& out);

/// The triangles a list stands for, in list order: objects as they are, closed nodes
/// opened, and a closed leaf's triangles classified as the open walk would have (so a
/// ray list yields exactly the open list's triangles).
void appendListTriangles(const Shaft& shaft, const Bvh& bvh, const CandidateList& list,
  std::vector<int>& out);

/// False when the list stands for no triangle at all: only closed leaves whose triangles
/// all lie outside (the open list would be empty). Stops at the first triangle found.
bool standsForAnyTriangle(const Shaft& shaft, const Bvh& bvh, const CandidateList& list);

/// The patches that make up the two reference items when an item is more than one patch
/// (a ceiling light of many quads, a whole block, a cluster of a hierarchical solve):
/// none of their triangles can shadow the exchange between the items, so none may be a
/// candidate.
using ReferencePatches = std::set<int>;

/// buildCandidateList for reference items of any number of patches, such as two clusters
/// with the shaft between their boxes (formShaft): no triangle of `references` is on the
/// list, nor under a node it keeps closed. With two patches it is the walk above. With
/// more, the walk excludes two of them and the others' triangles are taken off the list
/// afterwards: a node left closed that holds one (its whole subtree is inside the shaft)
/// is opened down to the subtrees free of reference triangles. Without `visited` the walk
/// is the solver's four-wide one; with it, the binary walk, recorded, the opened items
/// added (as Inside) and every reference triangle marked. Returns the number of hierarchy
/// nodes the walk classified. (CandidateListReferences.cxx)
int buildCandidateList(const Shaft& shaft, const Bvh& bvh, const Scene& scene,
  const ReferencePatches& references, CandidateList& out,
  std::vector<VisitedItem>* visited = nullptr);

} // namespace sr
