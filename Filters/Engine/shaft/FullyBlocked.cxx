#include "shaft/FullyBlocked.h"

#include "base/Polygon2.h"

#include <algorithm>
#include <cmath>

namespace sr
{

namespace
{

// The smallest height of `points` in front of the plane through `origin` with `normal`.
double lowest(const std::vector<Vec3>& points, const Vec3& origin, const Vec3& normal)
{
  double low = 1e300;
  for (const Vec3& p : points)
  {
    low = std::min(low, dot(normal, p - origin));
  }
  return low;
}

// The checks on the two patches that the crossing argument needs, for the plane through
// `onPlane` with unit `normal`: a and b strictly on opposite sides, and every segment's
// crossing more than `margin` from the planes of a and b.
bool crossesClearOfEnds(const Vec3& normal, const Vec3& onPlane, const std::vector<Vec3>& a,
  const Vec3& aNormal, const std::vector<Vec3>& b, const Vec3& bNormal, double margin)
{
  if (a.empty() || b.empty())
  {
    return false;
  }
  auto height = [&](const Vec3& p) { return dot(normal, p - onPlane); };
  const double sideA = height(a[0]) > 0 ? 1.0 : -1.0;
  double lowA = 1e300, highA = 0, lowB = 1e300, highB = 0;
  for (const Vec3& p : a)
  {
    const double h = sideA * height(p);
    if (!(h > margin))
    {
      return false;
    }
    lowA = std::min(lowA, h);
    highA = std::max(highA, h);
  }
  for (const Vec3& q : b)
  {
    const double h = -sideA * height(q);
    if (!(h > margin))
    {
      return false;
    }
    lowB = std::min(lowB, h);
    highB = std::max(highB, h);
  }
  // A segment from x (in a) crosses at the fraction t = h(x) / (h(x) + h(y)) of its
  // length, at least lowA / (highA + highB) from either end; its distance to b's plane
  // there is (1 - t) times x's height in front of b, and to the plane through x
  // parallel to b's, t times it (and the same from b's side).
  const double fraction = std::min(lowA, lowB) / (highA + highB);
  const double apart = std::min(lowest(a, b[0], bNormal), lowest(b, a[0], aNormal));
  return fraction * apart > margin;
}

// Where segment p-q crosses the plane through `onPlane` with unit `normal` (the caller has
// checked that p and q lie on opposite sides).
Vec3 crossing(const Vec3& normal, const Vec3& onPlane, const Vec3& p, const Vec3& q)
{
  const double hp = dot(normal, p - onPlane), hq = dot(normal, q - onPlane);
  return p + (q - p) * (hp / (hp - hq));
}

// --- The union test, in the blockers' plane -------------------------------------------

// Splits convex `in` by the line from a to b: the part on its left (inside a
// counter-clockwise polygon with that edge) to `left`, the rest to `right`; a part of
// fewer than 3 corners is left empty. False when a part would not fit.
bool splitByLine(const Polygon2& in, const Point2& a, const Point2& b, Polygon2& left, Polygon2& right)
{
  left.n = right.n = 0;
  bool fits = true;
  for (int i = 0; i < in.n; ++i)
  {
    const Point2& p = in.p[i];
    const Point2& q = in.p[i + 1 == in.n ? 0 : i + 1];
    const double tp = turn(a, b, p), tq = turn(a, b, q);
    if (tp >= 0)
    {
      fits = fits && left.push(p);
    }
    if (tp <= 0)
    {
      fits = fits && right.push(p);
    }
    if ((tp > 0 && tq < 0) || (tp < 0 && tq > 0))
    {
      const double t = tp / (tp - tq);
      const Point2 x{ p.u + (q.u - p.u) * t, p.v + (q.v - p.v) * t };
      fits = fits && left.push(x) && right.push(x);
    }
  }
  left.n = left.n < 3 ? 0 : left.n;
  right.n = right.n < 3 ? 0 : right.n;
  return fits;
}

// The width of a convex polygon: the smallest, over its edges, of its farthest corner's
// distance from the edge's line.
double width(const Polygon2& poly)
{
  double w = 1e300;
  for (int i = 0; i < poly.n; ++i)
  {
    const Point2& a = poly.p[i];
    const Point2& b = poly.p[i + 1 == poly.n ? 0 : i + 1];
    const double len = distanceBetween(a, b);
    if (!(len > 0))
    {
      continue;
    }
    double far = 0;
    for (int c = 0; c < poly.n; ++c)
    {
      far = std::max(far, std::fabs(turn(a, b, poly.p[c])) / len);
    }
    w = std::min(w, far);
  }
  return poly.n < 3 ? 0.0 : w;
}

// Inside the counter-clockwise polygon, at least `margin` from each edge's line (a
// negative margin lets x lie that far outside).
bool insideBy(const Polygon2& poly, const Point2& x, double margin)
{
  for (int i = 0; i < poly.n; ++i)
  {
    const Point2& a = poly.p[i];
    const Point2& b = poly.p[i + 1 == poly.n ? 0 : i + 1];
    if (!(turn(a, b, x) > margin * distanceBetween(a, b)))
    {
      return false;
    }
  }
  return true;
}

} // namespace

bool blocksEverySegment(const Vec3* blocker, int count, const std::vector<Vec3>& a,
  const Vec3& aNormal, const std::vector<Vec3>& b, const Vec3& bNormal, double margin)
{
  constexpr int MaxCorners = 16; // the solver's blockers have at most 6
  if (count < 3 || count > MaxCorners || a.empty() || b.empty())
  {
    return false;
  }
  Vec3 normal = areaVector(blocker, count);
  const double len = length(normal);
  if (!(len > 0))
  {
    return false;
  }
  normal = normal / len;
  if (!crossesClearOfEnds(normal, blocker[0], a, aNormal, b, bNormal, margin))
  {
    return false;
  }
  // Each corner-to-corner crossing inside every edge. `normal` came from the corners'
  // own winding, so the polygon turns counter-clockwise about it and cross(normal, edge)
  // points inward.
  Vec3 inward[MaxCorners];
  double reach[MaxCorners]; // margin times the inward vector's length
  for (int k = 0; k < count; ++k)
  {
    inward[k] = cross(normal, blocker[k + 1 == count ? 0 : k + 1] - blocker[k]);
    reach[k] = margin * length(inward[k]);
  }
  for (const Vec3& p : a)
  {
    for (const Vec3& q : b)
    {
      const Vec3 x = crossing(normal, blocker[0], p, q);
      for (int k = 0; k < count; ++k)
      {
        if (!(dot(inward[k], x - blocker[k]) > reach[k]))
        {
          return false;
        }
      }
    }
  }
  return true;
}

namespace
{

// The union test's fixed storage: a group of blockers, their corner-to-corner crossings
// and the open pieces the cut leaves.
constexpr int MaxBlockers = 16, MaxCrossings = 64, MaxPieces = 32;

// How far a segment can meet a blocker up to `spread` off the plane from where it crosses
// the plane: its length over its rise across the plane, times the spread. Every segment
// rises by at least the patches' lowest heights on either side.
double crossingShift(const Vec3& normal, const Vec3& origin, double spread,
  const std::vector<Vec3>& a, const std::vector<Vec3>& b)
{
  double lowA = 1e300, lowB = 1e300, longest = 0;
  for (const Vec3& p : a)
  {
    lowA = std::min(lowA, std::fabs(dot(normal, p - origin)));
    for (const Vec3& q : b)
    {
      longest = std::max(longest, length(q - p));
    }
  }
  for (const Vec3& q : b)
  {
    lowB = std::min(lowB, std::fabs(dot(normal, q - origin)));
  }
  return spread * longest / (lowA + lowB);
}

// A frame in the blockers' plane, coordinates relative to one blocker corner. It keeps
// the largest coordinate it has given out: the scale the rounding tolerances are taken
// from.
struct PlaneFrame
{
  Vec3 origin, e1, e2;
  double scale = 0;

  PlaneFrame(const Vec3& normal, const Vec3& corner)
    : origin(corner)
    , e1(normalize(cross(normal, std::fabs(normal.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0))))
    , e2(cross(normal, e1))
  {
  }

  Point2 operator()(const Vec3& p)
  {
    const Vec3 r = p - origin;
    const Point2 q{ dot(e1, r), dot(e2, r) };
    scale = std::max({ scale, std::fabs(q.u), std::fabs(q.v) });
    return q;
  }
};

// Each blocker in the plane's frame, counter-clockwise; a degenerate one (or one too big
// to hold) left empty, so that it covers nothing.
void blockersInPlane(const std::vector<const Vec3*>& polygons, const std::vector<int>& counts,
  PlaneFrame& frame, Polygon2* blocker)
{
  const int blockers = static_cast<int>(polygons.size());
  for (int k = 0; k < blockers; ++k)
  {
    double area = 0;
    for (int c = 0; c < counts[k] && c < Polygon2::MaxCorners; ++c)
    {
      blocker[k].push(frame(polygons[k][c]));
    }
    for (int c = 1; c + 1 < blocker[k].n; ++c)
    {
      area += turn(blocker[k].p[0], blocker[k].p[c], blocker[k].p[c + 1]);
    }
    if (blocker[k].n != counts[k] || !(std::fabs(area) > 0))
    {
      blocker[k].n = 0; // degenerate (or too big): covers nothing
    }
    else if (area < 0)
    {
      std::reverse(blocker[k].p, blocker[k].p + blocker[k].n);
    }
  }
}

// Every corner-to-corner crossing must lie in some blocker: a cheap refusal of most
// shafts that the group does not close. The crossings go to `crossings`.
bool crossingsCovered(const Vec3& normal, const std::vector<Vec3>& a, const std::vector<Vec3>& b,
  PlaneFrame& frame, const Polygon2* blocker, int blockers, Point2* crossings, int& crossingCount)
{
  crossingCount = 0;
  for (const Vec3& p : a)
  {
    for (const Vec3& q : b)
    {
      const Point2 x = frame(crossing(normal, frame.origin, p, q));
      bool covered = false;
      for (int k = 0; k < blockers && !covered; ++k)
      {
        covered = blocker[k].n > 0 && insideBy(blocker[k], x, -1e-10 * frame.scale);
      }
      if (!covered)
      {
        return false;
      }
      crossings[crossingCount++] = x;
    }
  }
  return true;
}

// Every crossing lies in the hull of the corner-to-corner ones (the projective argument
// above). Each hull corner widened to a square of half-side `w`: their hull holds every
// point within that of a crossing. False when a hull does not fit.
bool widenedHull(Point2* crossings, int crossingCount, double w, Polygon2& out)
{
  Polygon2 hull;
  if (!convexHull(crossings, crossingCount, hull))
  {
    return false;
  }
  Point2 widened[4 * Polygon2::MaxCorners];
  int widenedCount = 0;
  for (int i = 0; i < hull.n; ++i)
  {
    for (const double du : { -w, w })
    {
      for (const double dv : { -w, w })
      {
        widened[widenedCount++] = { hull.p[i].u + du, hull.p[i].v + dv };
      }
    }
  }
  return convexHull(widened, widenedCount, out);
}

// What of the widened hull no blocker has covered yet: convex pieces, double-buffered
// (each cut reads one side and writes the other).
struct OpenPieces
{
  Polygon2 pieces[2][MaxPieces];
  int count = 1, current = 0;
  const Polygon2* begin() const { return pieces[current]; }
  const Polygon2* end() const { return pieces[current] + count; }
};

// Cuts one blocker out of every open piece: what lies right of one of its edges is still
// open, the part left of all of its edges is covered. False when the pieces do not fit.
bool cutOut(OpenPieces& open, const Polygon2& cut)
{
  Polygon2 rest, left;
  Polygon2* next = open.pieces[1 - open.current];
  int nextCount = 0;
  for (int i = 0; i < open.count; ++i)
  {
    rest = open.pieces[open.current][i];
    for (int c = 0; c < cut.n && rest.n > 0; ++c)
    {
      if (nextCount == MaxPieces)
      {
        return false;
      }
      if (!splitByLine(rest, cut.p[c], cut.p[c + 1 == cut.n ? 0 : c + 1], left, next[nextCount]))
      {
        return false;
      }
      nextCount += next[nextCount].n > 0 ? 1 : 0;
      rest = left;
    }
  }
  open.count = nextCount;
  open.current = 1 - open.current;
  return true;
}

// What is left must be rounding: slivers along the lines where two blockers meet. Two
// blockers off the plane by different amounts may leave a crack of up to twice `shift`
// between them where they meet: it must be as far below the slivers' limit.
bool onlySlivers(const OpenPieces& open, double shift, double sliver)
{
  if (!(2 * shift <= 0.5 * sliver))
  {
    return false;
  }
  for (const Polygon2& piece : open)
  {
    if (width(piece) > sliver)
    {
      return false;
    }
  }
  return true;
}

} // namespace

bool coplanarBlockersCloseEverySegment(const std::vector<const Vec3*>& polygons,
  const std::vector<int>& counts, const Vec3& normal, double spread, const std::vector<Vec3>& a,
  const Vec3& aNormal, const std::vector<Vec3>& b, const Vec3& bNormal, double margin)
{
  const int blockers = static_cast<int>(polygons.size());
  if (blockers == 0 || blockers > MaxBlockers || counts.size() != polygons.size() ||
    a.size() * b.size() > static_cast<std::size_t>(MaxCrossings))
  {
    return false;
  }
  const Vec3 origin = polygons[0][0];
  if (!(spread >= 0) || !crossesClearOfEnds(normal, origin, a, aNormal, b, bNormal, margin + spread))
  {
    return false;
  }
  const double shift = crossingShift(normal, origin, spread, a, b);
  PlaneFrame frame(normal, origin);
  Polygon2 blocker[MaxBlockers];
  blockersInPlane(polygons, counts, frame, blocker);
  Point2 crossings[MaxCrossings];
  int crossingCount = 0;
  if (!crossingsCovered(normal, a, b, frame, blocker, blockers, crossings, crossingCount))
  {
    return false;
  }
  OpenPieces open;
  if (!widenedHull(crossings, crossingCount, margin + shift, open.pieces[0][0]))
  {
    return false;
  }
  for (int k = 0; k < blockers && open.count > 0; ++k)
  {
    if (blocker[k].n != 0 && !cutOut(open, blocker[k]))
    {
      return false;
    }
  }
  return onlySlivers(open, shift, 1e-10 * frame.scale);
}

} // namespace sr
