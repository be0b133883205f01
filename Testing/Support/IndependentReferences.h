// Independent references for accuracy checks: no engine code is used here.
#pragma once

#include <algorithm>
#include <cmath>

namespace srref
{

constexpr double Pi = 3.14159265358979323846;

// --- An independent reference: parallel, axis-aligned rectangles ------------------------
// From a point, an axis-aligned blocker parallel to the emitter projects onto the
// emitter's plane as an axis-aligned rectangle, so the visible part is a difference of
// rectangles, and the factor to a parallel rectangle has a closed form per corner
// (Howell's differential element to a parallel rectangle). No code of the engine is used.
struct Rect
{
  double x0, x1, y0, y1;
};

inline double cornerTerm(double a, double b, double c)
{
  const double A = a / c, B = b / c;
  const double sa = std::sqrt(1 + A * A), sb = std::sqrt(1 + B * B);
  return (A / sa * std::atan(B / sa) + B / sb * std::atan(A / sb)) / (2 * Pi);
}

// Point (px, py) looking up at a parallel rectangle at height c.
inline double pointToParallelRect(double px, double py, const Rect& r, double c)
{
  if (r.x1 <= r.x0 || r.y1 <= r.y0)
  {
    return 0;
  }
  return cornerTerm(r.x1 - px, r.y1 - py, c) - cornerTerm(r.x0 - px, r.y1 - py, c) -
    cornerTerm(r.x1 - px, r.y0 - py, c) + cornerTerm(r.x0 - px, r.y0 - py, c);
}

// F(receiver [0,1]^2 at z = 0 -> emitter [0,1]^2 at z = 1) with the blocker `b` at height
// h in between, by the midpoint rule on an n x n grid of exact point factors.
inline double occludedParallelReference(const Rect& b, double h, int n)
{
  const Rect emitter{ 0, 1, 0, 1 };
  double sum = 0;
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      const double px = (i + 0.5) / n, py = (j + 0.5) / n;
      const double s = 1 / h; // the blocker seen from p, scaled onto the plane z = 1
      const Rect shadow{ px + (b.x0 - px) * s, px + (b.x1 - px) * s, py + (b.y0 - py) * s,
        py + (b.y1 - py) * s };
      const Rect hidden{ std::max(shadow.x0, emitter.x0), std::min(shadow.x1, emitter.x1),
        std::max(shadow.y0, emitter.y0), std::min(shadow.y1, emitter.y1) };
      sum += pointToParallelRect(px, py, emitter, 1) - pointToParallelRect(px, py, hidden, 1);
    }
  }
  return sum / (double(n) * n);
}

/// Howell's parallel, directly opposed rectangles a x b at distance c.
inline double parallelRectangles(double a, double b, double c)
{
  const double X = a / c, Y = b / c;
  return 2 / (Pi * X * Y) *
    (std::log(std::sqrt((1 + X * X) * (1 + Y * Y) / (1 + X * X + Y * Y))) +
      X * std::sqrt(1 + Y * Y) * std::atan(X / std::sqrt(1 + Y * Y)) +
      Y * std::sqrt(1 + X * X) * std::atan(Y / std::sqrt(1 + X * X)) - X * std::atan(X) -
      Y * std::atan(Y));
}

} // namespace srref
