#include "ContourIntegral.h"

#include "ConvexClip.h"
#include "Scene.h"

#include <cmath>

namespace sr
{
namespace
{

constexpr double Pi = 3.14159265358979323846;

// int_0^L ln sqrt((t - t0)^2 + h2) dt, in closed form.
double lnAlongEdge(double t0, double h2, double L)
{
  const double h = std::sqrt(h2);
  auto G = [&](double x) {
    const double r2 = x * x + h2;
    double g = (r2 > 0 ? 0.5 * x * std::log(r2) : 0.0) - x;
    if (h > 0)
    {
      g += h * std::atan(x / h);
    }
    return g;
  };
  return G(L - t0) - G(-t0);
}

// 8-point Gauss-Legendre on [0, 1].
constexpr double GaussX[8] = { 0.0198550717512319, 0.1016667612931866, 0.2372337950418355,
  0.4082826787521751, 0.5917173212478249, 0.7627662049581645, 0.8983332387068134,
  0.9801449282487681 };
constexpr double GaussW[8] = { 0.0506142681451881, 0.1111905172266872, 0.1568533229389436,
  0.1813418916891810, 0.1813418916891810, 0.1568533229389436, 0.1111905172266872,
  0.0506142681451881 };

struct EdgePair
{
  Vec3 a, u; ///< edge 1: a + s u, s in [0, 1]
  Vec3 c, v; ///< edge 2, v unit
  double lengthV;
  double roundoff; ///< rounding level of inner() (absolute), set by the caller
  mutable int budget = 4000; ///< halvings left: the recursion never runs away

  double inner(double s) const
  {
    const Vec3 w = a + u * s - c;
    const double t0 = dot(w, v);
    // The distance off the edge's line from its own components, not |w|^2 - t0^2: for
    // collinear edges that difference is rounding noise, and h atan(x / h) amplifies it.
    const Vec3 off = w - v * t0;
    return lnAlongEdge(t0, dot(off, off), lengthV);
  }
  double gauss(double s0, double s1) const
  {
    double sum = 0;
    for (int k = 0; k < 8; ++k)
    {
      sum += GaussW[k] * inner(s0 + (s1 - s0) * GaussX[k]);
    }
    return sum * (s1 - s0);
  }
  // Adaptive bisection: a halving that changes the estimate by more than `tol` is split
  // again. A log singularity (edges that touch) needs a few dozen levels at most.
  double adaptive(double s0, double s1, double whole, double tol, int depth, double& error) const
  {
    const double mid = 0.5 * (s0 + s1);
    const double left = gauss(s0, mid), right = gauss(mid, s1);
    const double diff = std::fabs(left + right - whole);
    // Also stop at rounding level (no halving can do better) and when the budget is spent;
    // what is left over stays in the error estimate.
    if (diff <= tol || diff <= roundoff * (s1 - s0) || depth >= 40 || --budget <= 0)
    {
      error += diff;
      return left + right;
    }
    return adaptive(s0, mid, left, 0.5 * tol, depth + 1, error) +
      adaptive(mid, s1, right, 0.5 * tol, depth + 1, error);
  }
};

Vec3 triangleNormal(const Vec3* t)
{
  return normalize(cross(t[1] - t[0], t[2] - t[0]));
}

} // namespace

ContourResult unoccludedAreaFactor(const Scene& scene, int a, int b)
{
  const Patch& pa = scene.patches()[a];
  const Patch& pb = scene.patches()[b];
  ContourResult result;
  double sum = 0, error = 0;
  // Coordinates relative to one corner of a: far from the origin, differences of
  // absolute coordinates would cost the digits the logarithms need.
  const Vec3 origin = scene.vertex(pa.firstTriangle, 0);
  auto corners = [&](int t, Vec3* out) {
    for (int c = 0; c < 3; ++c)
    {
      out[c] = scene.vertex(t, c) - origin;
    }
  };
  for (int ta = pa.firstTriangle; ta < pa.firstTriangle + pa.triangleCount; ++ta)
  {
    Vec3 triA[3];
    corners(ta, triA);
    const Vec3 na = triangleNormal(triA);
    for (int tb = pb.firstTriangle; tb < pb.firstTriangle + pb.triangleCount; ++tb)
    {
      Vec3 triB[3];
      corners(tb, triB);
      const Vec3 nb = triangleNormal(triB);
      Vec3 polyA[4], polyB[4];
      const int countA = clipConvexPolygon(triA, 3, nb, -dot(nb, triB[0]), polyA, 4);
      const int countB = clipConvexPolygon(triB, 3, na, -dot(na, triA[0]), polyB, 4);
      if (countA == 0 || countB == 0)
      {
        continue;
      }
      for (int i = 0; i < countA; ++i)
      {
        const Vec3 p0 = polyA[i], u = polyA[(i + 1) % countA] - p0;
        const double lu = length(u);
        for (int j = 0; j < countB && lu > 0; ++j)
        {
          const Vec3 q0 = polyB[j], v = polyB[(j + 1) % countB] - q0;
          const double lv = length(v);
          const double cosine = lv > 0 ? dot(u, v) / (lu * lv) : 0;
          if (std::fabs(cosine) < 1e-15)
          {
            continue; // perpendicular edges contribute nothing
          }
          // inner() differences two closed-form terms of size about lv (2 + |ln R|).
          const double reach = length(q0 - p0) + lu + lv;
          const double roundoff = 1e-13 * lv * (2 + std::fabs(std::log(reach * reach)));
          const EdgePair e{ p0, u, q0, v / lv, lv, roundoff };
          const double tol = 1e-11 * lv * (2 + std::fabs(std::log(reach * reach)));
          double edgeError = 0;
          const double integral = e.adaptive(0, 1, e.gauss(0, 1), tol, 0, edgeError) * lu;
          sum += cosine * integral;
          error += std::fabs(cosine) * edgeError * lu;
        }
      }
    }
  }
  result.areaFactor = sum / (2 * Pi);
  result.error = error / (2 * Pi);
  return result;
}

} // namespace sr
