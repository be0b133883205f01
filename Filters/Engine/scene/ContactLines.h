// ContactLines: where one surface stands on another, and the receiver's first elements
// cut along those lines.
//
// A block standing on a floor hides the floor under it from everything above: across
// the edges of its footprint the floor's point factor jumps from dark to lit, a D0
// discontinuity in the sense of discontinuity meshing (Heckbert 1992). A receiver
// element that straddles such a line keeps an error of the order of the jump whatever
// its size, so refinement halves it per level at best. Shadows of blockers that do not
// touch the receiver are continuous there. Cutting the receiver along the contact lines
// before any quadrature leaves every element wholly on one side of them.
#pragma once

#include "base/Vec3.h"

#include <array>
#include <vector>

namespace sr
{

class Bvh;
class Scene;

/// A line in a patch's plane: the points y of the plane with dot(normal, y - on) = 0
/// (`normal` a unit vector in the plane).
struct ContactLine
{
  Vec3 on, normal;
};

struct PatchContacts
{
  /// Lines along which another patch stands on this one, each crossing its interior.
  std::vector<ContactLine> lines;
  /// The patches standing on this one (sorted ids): an edge of theirs lies in its plane
  /// (within the scene's self-hit offset) over part of it, the rest in front of it.
  std::vector<int> standing;
  bool standsOnIt(int patch) const;
};

/// At most this many lines cut one patch. The pieces grow as the square of the lines
/// (each line runs across the whole patch), and a round object standing on a patch, or
/// many objects on one ground patch, would make hundreds: such a patch is left whole, and
/// nothing counts as standing on it (as before the cut).
constexpr int MaxContactLines = 8;

/// Every patch's contacts, found through `bvh` (the scene's triangle hierarchy): only
/// patches whose boxes touch are compared.
std::vector<PatchContacts> findContacts(const Scene& scene, const Bvh& bvh);

using Triangle3 = std::array<Vec3, 3>;

/// Triangle abc cut along `lines` (those of its patch, at most MaxContactLines), appended
/// to `out` as triangles (fans of the convex pieces), in the winding of abc. Pieces of no
/// area are left out. False, with nothing appended, where a piece would not fit its
/// storage (more lines than MaxContactLines): the caller keeps the triangle whole.
bool cutAlongContacts(const Vec3& a, const Vec3& b, const Vec3& c,
  const std::vector<ContactLine>& lines, std::vector<Triangle3>& out);

} // namespace sr
