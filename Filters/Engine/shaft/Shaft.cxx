// Forming the shaft and testing boxes against it (Haines & Wallace 1991, "Forming the
// Testing Structure" and "Testing an item against the shaft").
#include "shaft/Shaft.h"

#include "base/CpuFeatures.h"

#include <algorithm>
#include <limits>


namespace sr
{
namespace
{

enum Side
{
  Lo = 0,
  Hi = 1
};

double coord(const Box& b, int side, int axis)
{
  return side == Lo ? b.lo[axis] : b.hi[axis];
}

// Which reference box alone defines the extent-box face (axis, side): 0 = A, 1 = B,
// -1 = neither (the boxes share that face exactly).
int faceOwner(const Box& a, const Box& b, int axis, int side)
{
  const double va = coord(a, side, axis), vb = coord(b, side, axis);
  if (va == vb)
  {
    return -1;
  }
  const bool aBeyond = side == Lo ? va < vb : va > vb;
  return aBeyond ? 0 : 1;
}

ShaftPlane makePlane(const Vec3& normal, double d, double slack)
{
  ShaftPlane plane;
  plane.normal = normal;
  plane.d = d;
  plane.slack = slack;
  // Nearest corner minimizes dot(normal, corner): low side where the normal is positive.
  // The corner indices depend only on the normal's signs, so they are stored per plane.
  for (int axis = 0; axis < 3; ++axis)
  {
    if (plane.normal[axis] < 0)
    {
      plane.nearCorner |= 1 << axis;
    }
  }
  plane.farCorner = ~plane.nearCorner & 7;
  return plane;
}

// The plane through the edges of A and B that lie at the 2-D corner (sideI on axis i,
// sideJ on axis j), oriented away from the boxes, towards the culled extent-box edge.
ShaftPlane planeBetween(const Box& a, const Box& b, const Box& extent, int i, int sideI, int j,
  int sideJ)
{
  const double pai = coord(a, sideI, i), paj = coord(a, sideJ, j);
  const double pbi = coord(b, sideI, i), pbj = coord(b, sideJ, j);
  Vec3 n;
  n[i] = pbj - paj;
  n[j] = pai - pbi;
  // The culled corner lies strictly outside the line (each box owns one of its faces),
  // so this orientation test never sees zero.
  const double ci = coord(extent, sideI, i), cj = coord(extent, sideJ, j);
  if (n[i] * (ci - pai) + n[j] * (cj - paj) < 0)
  {
    n = -n;
  }
  const double len = length(n);
  const Vec3 unit = n / len;
  return makePlane(unit, -(unit[i] * pai + unit[j] * paj), 0);
}

} // namespace

Shaft formShaft(const Box& a, const Box& b, double tolerance)
{
  Shaft shaft;
  shaft.referenceA = a;
  shaft.referenceB = b;
  shaft.extent = a;
  shaft.extent.expand(b);
  shaft.tolerance = tolerance;
  shaft.grownExtent = shaft.extent.padded(tolerance);
  // Every pair (face owned by A, face owned by B) on different axes meets at a culled
  // edge; one plane per such edge cuts away its wedge of empty space.
  for (int i = 0; i < 3; ++i)
  {
    for (int sideI = Lo; sideI <= Hi; ++sideI)
    {
      if (faceOwner(a, b, i, sideI) != 0)
      {
        continue;
      }
      for (int j = 0; j < 3; ++j)
      {
        for (int sideJ = Lo; sideJ <= Hi; ++sideJ)
        {
          if (j == i || faceOwner(a, b, j, sideJ) != 1)
          {
            continue;
          }
          ShaftPlane plane = planeBetween(a, b, shaft.extent, i, sideI, j, sideJ);
          plane.slack = tolerance;
          shaft.planes[shaft.planeCount++] = plane;
        }
      }
    }
  }
  shaft.joiningPlaneCount = shaft.planeCount;
  return shaft;
}

void addReferencePlane(Shaft& shaft, const Vec3& front, const Vec3& onPlane)
{
  // Outside = behind: dot(-front, p) + dot(front, onPlane) > -tolerance / 2, i.e. p is
  // less than half the tolerance in front of the plane. That drops a patch's coplanar
  // neighbours, which every ray would otherwise have to test and miss.
  const double slack = -std::max(0.5 * shaft.tolerance, std::numeric_limits<double>::denorm_min());
  shaft.planes[shaft.planeCount++] = makePlane(-front, dot(front, onPlane), slack);
}

Shaft formPatchShaft(const Patch& emitter, const Patch& receiver, double tolerance)
{
  Shaft shaft = formShaft(emitter.box, receiver.box, tolerance);
  addReferencePlane(shaft, emitter.normal, emitter.centroid);
  addReferencePlane(shaft, receiver.normal, receiver.centroid);
  return shaft;
}

Overlap classifyBox(const Shaft& shaft, const Box& box)
{
  if (!box.overlaps(shaft.grownExtent))
  {
    return Overlap::Outside;
  }
  bool inside = shaft.extent.contains(box);
  for (int k = 0; k < shaft.planeCount; ++k)
  {
    const ShaftPlane& plane = shaft.planes[k];
    if (dot(plane.normal, box.corner(plane.nearCorner)) + plane.d > plane.slack)
    {
      return Overlap::Outside;
    }
    inside = inside && dot(plane.normal, box.corner(plane.farCorner)) + plane.d < 0;
  }
  return inside ? Overlap::Inside : Overlap::Overlapping;
}

#if defined(__GNUC__)
namespace
{

typedef double Lanes __attribute__((vector_size(16))); // GCC and Clang: SSE2 on x86-64

// Per lane: dot(normal, corner) + d, where corner takes hi on the axes set in `corner`
// (Box::corner's bits), with dot's association ((x + y) + z).
Lanes planeValue(const ShaftPlane& plane, int corner, const Lanes lo[3], const Lanes hi[3])
{
  const Lanes x = (corner & 1) ? hi[0] : lo[0];
  const Lanes y = (corner & 2) ? hi[1] : lo[1];
  const Lanes z = (corner & 4) ? hi[2] : lo[2];
  return plane.normal.x * x + plane.normal.y * y + plane.normal.z * z + plane.d;
}

} // namespace

void classifyBoxPair(const Shaft& shaft, const Box& a, const Box& b, Overlap out[2])
{
  const bool meets[2] = { a.overlaps(shaft.grownExtent), b.overlaps(shaft.grownExtent) };
  if (!(meets[0] && meets[1]))
  {
    out[0] = meets[0] ? classifyBox(shaft, a) : Overlap::Outside;
    out[1] = meets[1] ? classifyBox(shaft, b) : Overlap::Outside;
    return;
  }
  const Lanes lo[3] = { { a.lo.x, b.lo.x }, { a.lo.y, b.lo.y }, { a.lo.z, b.lo.z } };
  const Lanes hi[3] = { { a.hi.x, b.hi.x }, { a.hi.y, b.hi.y }, { a.hi.z, b.hi.z } };
  bool outside[2] = { false, false };
  for (int k = 0; k < shaft.planeCount && !(outside[0] && outside[1]); ++k)
  {
    const ShaftPlane& plane = shaft.planes[k];
    const Lanes v = planeValue(plane, plane.nearCorner, lo, hi);
    outside[0] = outside[0] || v[0] > plane.slack;
    outside[1] = outside[1] || v[1] > plane.slack;
  }
  // Inside: in the extent box and wholly inside every plane (the farthest corner tested).
  bool inside[2] = { !outside[0] && shaft.extent.contains(a), !outside[1] && shaft.extent.contains(b) };
  for (int k = 0; k < shaft.planeCount && (inside[0] || inside[1]); ++k)
  {
    const ShaftPlane& plane = shaft.planes[k];
    const Lanes v = planeValue(plane, plane.farCorner, lo, hi);
    inside[0] = inside[0] && v[0] < 0;
    inside[1] = inside[1] && v[1] < 0;
  }
  for (int lane = 0; lane < 2; ++lane)
  {
    out[lane] = outside[lane] ? Overlap::Outside : inside[lane] ? Overlap::Inside : Overlap::Overlapping;
  }
}
#else
void classifyBoxPair(const Shaft& shaft, const Box& a, const Box& b, Overlap out[2])
{
  out[0] = classifyBox(shaft, a);
  out[1] = classifyBox(shaft, b);
}
#endif

namespace
{

void classifyBoxQuadByLane(const Shaft& shaft, const WideNode& node, Overlap out[WideNode::Width])
{
  for (int k = 0; k < WideNode::Width; ++k)
  {
    out[k] = node.node[k] < 0 ? Overlap::Outside : classifyBox(shaft, node.box(k));
  }
}

#if SR_X86_VECTORS
// Masks are all ones in a lane where the condition holds there. Compiled for AVX alone,
// and called only where the processor has it: the package runs on any x86-64.
__attribute__((target("avx"))) void classifyBoxQuadAvx(
  const Shaft& shaft, const WideNode& node, Overlap out[WideNode::Width])
{
  Quad lo[3], hi[3];
  for (int a = 0; a < 3; ++a)
  {
    __builtin_memcpy(&lo[a], node.lo[a], sizeof(Quad));
    __builtin_memcpy(&hi[a], node.hi[a], sizeof(Quad));
  }
  const Box& g = shaft.grownExtent;
  const Box& e = shaft.extent;
  // Box::overlaps and Box::contains, lane by lane (an empty lane meets nothing).
  QuadMask meets = (lo[0] <= g.hi.x) & (lo[1] <= g.hi.y) & (lo[2] <= g.hi.z) & (hi[0] >= g.lo.x) &
    (hi[1] >= g.lo.y) & (hi[2] >= g.lo.z);
  QuadMask inside = meets & (e.lo.x <= lo[0]) & (e.lo.y <= lo[1]) & (e.lo.z <= lo[2]) &
    (e.hi.x >= hi[0]) & (e.hi.y >= hi[1]) & (e.hi.z >= hi[2]);
  QuadMask outside = ~meets;
  for (int k = 0; k < shaft.planeCount && !allLanes(outside); ++k)
  {
    const ShaftPlane& plane = shaft.planes[k];
    const int c = plane.nearCorner;
    const Quad x = (c & 1) ? hi[0] : lo[0], y = (c & 2) ? hi[1] : lo[1], z = (c & 4) ? hi[2] : lo[2];
    const Quad v = plane.normal.x * x + plane.normal.y * y + plane.normal.z * z + plane.d;
    outside |= v > plane.slack;
  }
  inside &= ~outside;
  for (int k = 0; k < shaft.planeCount && anyLane(inside); ++k)
  {
    const ShaftPlane& plane = shaft.planes[k];
    const int c = plane.farCorner;
    const Quad x = (c & 1) ? hi[0] : lo[0], y = (c & 2) ? hi[1] : lo[1], z = (c & 4) ? hi[2] : lo[2];
    const Quad v = plane.normal.x * x + plane.normal.y * y + plane.normal.z * z + plane.d;
    inside &= v < 0;
  }
  const int outsideBits = laneBits(outside), insideBits = laneBits(inside);
  for (int lane = 0; lane < WideNode::Width; ++lane)
  {
    out[lane] = (outsideBits >> lane) & 1 ? Overlap::Outside
      : (insideBits >> lane) & 1       ? Overlap::Inside
                                       : Overlap::Overlapping;
  }
}
#endif

} // namespace

void classifyBoxQuad(const Shaft& shaft, const WideNode& node, Overlap out[WideNode::Width])
{
#if SR_X86_VECTORS
  if (haveAvx())
  {
    classifyBoxQuadAvx(shaft, node, out);
    return;
  }
#endif
  classifyBoxQuadByLane(shaft, node, out);
}

bool shaftContains(const Shaft& shaft, const Vec3& p)
{
  if (!shaft.grownExtent.contains(Box(p, p)))
  {
    return false;
  }
  for (int k = 0; k < shaft.planeCount; ++k)
  {
    if (dot(shaft.planes[k].normal, p) + shaft.planes[k].d > shaft.planes[k].slack)
    {
      return false;
    }
  }
  return true;
}

} // namespace sr
