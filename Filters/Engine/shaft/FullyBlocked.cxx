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

bool coplanarBlockersCloseEverySegment(const std::vector<const Vec3*>& polygons,
  const std::vector<int>& counts, const Vec3& normal, double spread, const std::vector<Vec3>& a,
  const Vec3& aNormal, const std::vector<Vec3>& b, const Vec3& bNormal, double margin)
{
  constexpr int MaxBlockers = 16, MaxCrossings = 64, MaxPieces = 32;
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
  // A blocker up to `spread` off the plane meets a segment up to `shift` away from where
  // the segment crosses the plane: its length over its rise across the plane, times the
  // spread. Every segment rises by at least the patches' lowest heights on either side.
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
  const double shift = spread * longest / (lowA + lowB);
  // A frame in the plane, coordinates relative to one blocker corner.
  const Vec3 e1 = normalize(cross(normal, std::fabs(normal.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0)));
  const Vec3 e2 = cross(normal, e1);
  double scale = 0;
  auto inPlane = [&](const Vec3& p) {
    const Vec3 r = p - origin;
    const Point2 q{ dot(e1, r), dot(e2, r) };
    scale = std::max({ scale, std::fabs(q.u), std::fabs(q.v) });
    return q;
  };
  Polygon2 blocker[MaxBlockers];
  for (int k = 0; k < blockers; ++k)
  {
    double area = 0;
    for (int c = 0; c < counts[k] && c < Polygon2::MaxCorners; ++c)
    {
      blocker[k].push(inPlane(polygons[k][c]));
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
  // Every corner-to-corner crossing must lie in some blocker: a cheap refusal of most
  // shafts that the group does not close.
  Point2 crossings[MaxCrossings];
  int crossingCount = 0;
  for (const Vec3& p : a)
  {
    for (const Vec3& q : b)
    {
      const Point2 x = inPlane(crossing(normal, origin, p, q));
      bool covered = false;
      for (int k = 0; k < blockers && !covered; ++k)
      {
        covered = blocker[k].n > 0 && insideBy(blocker[k], x, -1e-10 * scale);
      }
      if (!covered)
      {
        return false;
      }
      crossings[crossingCount++] = x;
    }
  }
  // Every crossing lies in the hull of the corner-to-corner ones (the projective argument
  // above). Each hull corner widened to a square of half-side `margin` + `shift`: their
  // hull holds every point within that of a crossing.
  Polygon2 hull;
  if (!convexHull(crossings, crossingCount, hull))
  {
    return false;
  }
  Point2 widened[4 * Polygon2::MaxCorners];
  int widenedCount = 0;
  for (int i = 0; i < hull.n; ++i)
  {
    const double w = margin + shift;
    for (const double du : { -w, w })
    {
      for (const double dv : { -w, w })
      {
        widened[widenedCount++] = { hull.p[i].u + du, hull.p[i].v + dv };
      }
    }
  }
  Polygon2 pieces[2][MaxPieces];
  int pieceCount = 1, current = 0;
  if (!convexHull(widened, widenedCount, pieces[0][0]))
  {
    return false;
  }
  // Cut the blockers out one by one: what lies right of an edge is still open, the part
  // left of all of a blocker's edges is covered.
  Polygon2 rest, left;
  for (int k = 0; k < blockers && pieceCount > 0; ++k)
  {
    const Polygon2& cut = blocker[k];
    if (cut.n == 0)
    {
      continue;
    }
    Polygon2* next = pieces[1 - current];
    int nextCount = 0;
    for (int i = 0; i < pieceCount; ++i)
    {
      rest = pieces[current][i];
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
    pieceCount = nextCount;
    current = 1 - current;
  }
  // What is left must be rounding: slivers along the lines where two blockers meet. Two
  // blockers off the plane by different amounts may leave a crack of up to twice `shift`
  // between them where they meet: it must be as far below the slivers' limit.
  const double sliver = 1e-10 * scale;
  if (!(2 * shift <= 0.5 * sliver))
  {
    return false;
  }
  for (int i = 0; i < pieceCount; ++i)
  {
    if (width(pieces[current][i]) > sliver)
    {
      return false;
    }
  }
  return true;
}

} // namespace sr
