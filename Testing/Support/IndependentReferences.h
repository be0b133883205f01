// Independent references for accuracy checks: no engine code is used here.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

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

/// Gauss-Legendre nodes and weights on [-1, 1], by Newton's iteration on P_n.
inline void gaussLegendre(int n, double* x, double* w)
{
  for (int i = 0; i < n; ++i)
  {
    double z = std::cos(Pi * (i + 0.75) / (n + 0.5)), dp = 1;
    for (int it = 0; it < 100; ++it)
    {
      double p0 = 1, p1 = z;
      for (int k = 2; k <= n; ++k)
      {
        const double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (z * p1 - p0) / (z * z - 1);
      const double step = p1 / dp;
      z -= step;
      if (std::fabs(step) < 1e-16)
      {
        break;
      }
    }
    x[i] = z;
    w[i] = 2 / ((1 - z * z) * dp * dp);
  }
}

// The same factor to rounding: the point factor is analytic in px between the positions
// where the blocker's shadow edges cross the emitter's (px (1 - s) + x_b s = 0 or 1) and
// likewise in py, so Gauss-Legendre on the pieces between those kinks converges
// exponentially, where the midpoint rule's grid of 1000 is good to about 1e-6.
inline double occludedParallelGauss(const Rect& b, double h)
{
  const double s = 1 / h;
  auto kinks = [&](double lo, double hi) {
    std::vector<double> at{ 0, 1 };
    for (const double edge : { lo, hi })
    {
      for (const double c : { 0.0, 1.0 })
      {
        const double p = (c - edge * s) / (1 - s);
        if (p > 0 && p < 1)
        {
          at.push_back(p);
        }
      }
    }
    std::sort(at.begin(), at.end());
    return at;
  };
  const std::vector<double> xs = kinks(b.x0, b.x1), ys = kinks(b.y0, b.y1);
  constexpr int order = 24;
  double node[order], weight[order];
  gaussLegendre(order, node, weight);
  const Rect emitter{ 0, 1, 0, 1 };
  double sum = 0;
  for (std::size_t i = 0; i + 1 < xs.size(); ++i)
  {
    for (std::size_t j = 0; j + 1 < ys.size(); ++j)
    {
      const double hx = 0.5 * (xs[i + 1] - xs[i]), hy = 0.5 * (ys[j + 1] - ys[j]);
      for (int a = 0; a < order; ++a)
      {
        for (int c = 0; c < order; ++c)
        {
          const double px = xs[i] + hx * (1 + node[a]), py = ys[j] + hy * (1 + node[c]);
          const Rect shadow{ px + (b.x0 - px) * s, px + (b.x1 - px) * s, py + (b.y0 - py) * s,
            py + (b.y1 - py) * s };
          const Rect hidden{ std::max(shadow.x0, emitter.x0), std::min(shadow.x1, emitter.x1),
            std::max(shadow.y0, emitter.y0), std::min(shadow.y1, emitter.y1) };
          sum += hx * hy * weight[a] * weight[c] *
            (pointToParallelRect(px, py, emitter, 1) - pointToParallelRect(px, py, hidden, 1));
        }
      }
    }
  }
  return sum;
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
