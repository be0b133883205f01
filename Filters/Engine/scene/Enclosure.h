// Enclosure: a proof that a scene is closed, so that every patch's form factors sum to
// exactly 1, whatever blocks what.
//
// Why: a row's errors summed by magnitude, sum_j |dF_ij| B_j, cannot see that they
// cancel; in a closed scene the row's signed error sum_j dF_ij is known exactly (its
// computed sum less 1), and
//     |sum_j dF_ij B_j| <= |sum_j dF_ij| |c| + sum_j |dF_ij| |B_j - c|   for any c,
// which is far tighter where the radiosity varies little (a white furnace: from 20 to
// 1.1 times the true error). The solvers take the smaller of the two bounds.
//
// What is proven (each condition sufficient, none guessed):
// - every patch is planar and none is an obstruction (which would block without being
//   counted);
// - every triangle lies on a closed, consistently wound surface (SurfaceComponents) that
//   encloses a volume beyond rounding;
// - exactly one of them faces inward (the room: negative signed volume), the others
//   outward (solids);
// - no two surfaces touch or cross, nor any surface itself away from its edges
//   (separating axes between their triangles, with the self-hit offset as margin;
//   triangles sharing a corner are taken as a manifold's neighbours);
// - every solid lies inside the room, and none inside another (winding numbers).
// Then the fronts of all patches face one bounded cavity, whose whole boundary they
// are: a ray leaving any front meets a front first.
#pragma once

#include <string>

namespace sr
{

class Scene;

struct EnclosureProof
{
  bool closed = false;
  std::string reason; ///< why not, where not closed (for messages and tests)
};

/// Whether `scene` is provably closed (see above). Bounded work: a scene too large to
/// check within it is reported not proven.
EnclosureProof proveEnclosure(const Scene& scene);

} // namespace sr
