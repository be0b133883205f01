// ShadowCache: the blockers of the latest pairs, tried before a pair walks its own shaft.
//
// The paper's shadow cache keeps, per light, the object that blocked the latest ray:
// neighbouring rays are mostly blocked by the same object. Within one pair the candidate
// list already does that (its blocker moves to the front). Across pairs it pays too: the
// receivers of one emitter row come in mesh order, so the box that hides one patch from
// the light mostly hides its neighbours as well. In a crowded room (5000 boxes) nine
// rays in ten are blocked, and for about two pairs in five of its rows
// every ray is blocked by one of the latest blockers: such a pair needs no shaft, no walk
// and no list at all (ScalingBench). In the 1000-box room 43%, with 200 boxes 6%.
//
// Exact: a ray the cache calls blocked meets a real triangle of the scene (never one of
// the ray's own two patches: hitsTriangle skips them), which is what every mode would
// answer. A ray the cache does not block goes on to the pair's shaft as before.
#pragma once

#include "shaft/CandidateList.h"

namespace sr
{

class Bvh;
class Scene;
struct ShadowSegment;

class RowShadowCache
{
public:
  /// Holds up to `capacity` blockers; 0 turns the cache off.
  void setCapacity(int capacity);
  int capacity() const { return Capacity; }
  bool empty() const { return Recent.empty(); }
  /// The blockers held, the latest first.
  const CandidateList& blockers() const { return Recent; }

  /// True when one of the held blockers blocks `s` (it then moves to the front).
  bool occludes(const Scene& scene, const Bvh& bvh, const ShadowSegment& s);

  /// Puts `blocker` (a candidate of some pair's list: a triangle, a leaf or a node of
  /// `bvh`) at the front, dropping the oldest past the capacity.
  void remember(const Candidate& blocker);

  /// Whether the latest pair was answered by its shaft's proofs (closed, empty, only
  /// touched). Proved pairs come in runs (the receivers behind one wall, the empty shafts
  /// over open ground), where the cache would only put off proofs that cost less than
  /// the rays it answers: the pair after one walks first.
  bool lastPairProven() const { return LastPairProven; }
  void setLastPairProven(bool proven) { LastPairProven = proven; }
  /// Forgets the blockers held, as a cache new to the run.
  void clear()
  {
    Recent.clear();
    LastPairProven = false;
  }

private:
  CandidateList Recent; ///< most recent first
  int Capacity = 0;
  bool LastPairProven = false;
};

} // namespace sr
