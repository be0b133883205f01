#include "kernels/Sampling.h"

#include "base/Polygon2.h"
#include "scene/Scene.h"

#include <algorithm>
#include <cmath>

namespace sr
{
namespace
{

// Dunavant's symmetric rules (weights sum to 1). His 4-point rule is left out: its
// negative centre weight could make a patch average of positive values negative.
const double Rule1[][4] = { { 1.0 / 3, 1.0 / 3, 1.0 / 3, 1.0 } };
const double Rule3[][4] = {
  { 2.0 / 3, 1.0 / 6, 1.0 / 6, 1.0 / 3 },
  { 1.0 / 6, 2.0 / 3, 1.0 / 6, 1.0 / 3 },
  { 1.0 / 6, 1.0 / 6, 2.0 / 3, 1.0 / 3 },
};
const double Rule6[][4] = {
  { 0.108103018168070, 0.445948490915965, 0.445948490915965, 0.223381589678011 },
  { 0.445948490915965, 0.108103018168070, 0.445948490915965, 0.223381589678011 },
  { 0.445948490915965, 0.445948490915965, 0.108103018168070, 0.223381589678011 },
  { 0.816847572980459, 0.091576213509771, 0.091576213509771, 0.109951743655322 },
  { 0.091576213509771, 0.816847572980459, 0.091576213509771, 0.109951743655322 },
  { 0.091576213509771, 0.091576213509771, 0.816847572980459, 0.109951743655322 },
};
const double Rule7[][4] = {
  { 1.0 / 3, 1.0 / 3, 1.0 / 3, 0.225 },
  { 0.059715871789770, 0.470142064105115, 0.470142064105115, 0.132394152788506 },
  { 0.470142064105115, 0.059715871789770, 0.470142064105115, 0.132394152788506 },
  { 0.470142064105115, 0.470142064105115, 0.059715871789770, 0.132394152788506 },
  { 0.797426985353087, 0.101286507323456, 0.101286507323456, 0.125939180544827 },
  { 0.101286507323456, 0.797426985353087, 0.101286507323456, 0.125939180544827 },
  { 0.101286507323456, 0.101286507323456, 0.797426985353087, 0.125939180544827 },
};

double triangleArea(const Scene& scene, int t)
{
  return 0.5 * length(cross(scene.vertex(t, 1) - scene.vertex(t, 0), scene.vertex(t, 2) - scene.vertex(t, 0)));
}

// Van der Corput radical inverse in base 2: the second coordinate of a Hammersley set.
double radicalInverse2(unsigned k)
{
  double inv = 0.5, r = 0;
  for (; k; k >>= 1, inv *= 0.5)
  {
    if (k & 1)
    {
      r += inv;
    }
  }
  return r;
}

} // namespace

QuadratureRule quadratureRule(int n)
{
  switch (n)
  {
    case 1: return { 1, Rule1 };
    case 3: return { 3, Rule3 };
    case 6: return { 6, Rule6 };
    case 7: return { 7, Rule7 };
    default: return { 0, nullptr };
  }
}

std::vector<EmitterCell> emitterCells(const Scene& scene, int patch, int atLeast, int* latticePoints)
{
  const Patch& pa = scene.patches()[patch];
  const int perTriangle = (std::max(atLeast, 1) + pa.triangleCount - 1) / pa.triangleCount;
  const int m = static_cast<int>(std::ceil(std::sqrt(double(perTriangle)) - 1e-9));
  std::vector<EmitterCell> out;
  out.reserve(static_cast<std::size_t>(pa.triangleCount) * m * m);
  for (int t = pa.firstTriangle; t < pa.firstTriangle + pa.triangleCount; ++t)
  {
    const Vec3 a = scene.vertex(t, 0), u = (scene.vertex(t, 1) - a) / m, v = (scene.vertex(t, 2) - a) / m;
    const int base = (t - pa.firstTriangle) * (m + 1) * (m + 1);
    auto at = [&](int i, int j) { return a + u * i + v * j; };
    auto id = [&](int i, int j) { return base + i * (m + 1) + j; };
    auto add = [&](int i0, int j0, int i1, int j1, int i2, int j2) {
      const Vec3 p = at(i0, j0), q = at(i1, j1), r = at(i2, j2);
      out.push_back({ p, q, r, (p + q + r) / 3.0, { id(i0, j0), id(i1, j1), id(i2, j2) } });
    };
    for (int i = 0; i < m; ++i)
    {
      for (int j = 0; j + i < m; ++j)
      {
        add(i, j, i + 1, j, i, j + 1);
        if (i + j + 1 < m)
        {
          add(i + 1, j, i + 1, j + 1, i, j + 1);
        }
      }
    }
  }
  if (latticePoints)
  {
    *latticePoints = pa.triangleCount * (m + 1) * (m + 1);
  }
  return out;
}

bool isSupportedReceiverSampleCount(int n)
{
  return quadratureRule(n).count > 0;
}

std::vector<SamplePoint> receiverSamplePoints(const Scene& scene, int patch, int perTriangle)
{
  const Patch& pa = scene.patches()[patch];
  const QuadratureRule rule = quadratureRule(perTriangle);
  std::vector<SamplePoint> out;
  out.reserve(static_cast<std::size_t>(pa.triangleCount) * rule.count);
  for (int t = pa.firstTriangle; t < pa.firstTriangle + pa.triangleCount; ++t)
  {
    const double share = triangleArea(scene, t) / pa.area;
    const Vec3 a = scene.vertex(t, 0), b = scene.vertex(t, 1), c = scene.vertex(t, 2);
    for (int k = 0; k < rule.count; ++k)
    {
      const double* w = rule.points[k];
      out.push_back({ a * w[0] + b * w[1] + c * w[2], w[3] * share });
    }
  }
  return out;
}

std::vector<SamplePoint> emitterSamples(const Scene& scene, int patch, int count)
{
  const Patch& pa = scene.patches()[patch];
  std::vector<SamplePoint> out;
  out.reserve(count);
  // Sample k sits at the (k + 1/2)/count quantile of the patch's area; inside its
  // triangle a Hammersley point is mapped by the square-to-triangle warp.
  int t = pa.firstTriangle;
  double below = 0; // area of triangles before t
  for (int k = 0; k < count; ++k)
  {
    const double target = (k + 0.5) / count * pa.area;
    while (t < pa.firstTriangle + pa.triangleCount - 1 && below + triangleArea(scene, t) < target)
    {
      below += triangleArea(scene, t);
      ++t;
    }
    const double area = triangleArea(scene, t);
    double u = area > 0 ? (target - below) / area : 0.5;
    u = std::fmin(std::fmax(u, 0.0), 1.0);
    const double v = radicalInverse2(static_cast<unsigned>(k) + 1u) * 0.8 + 0.1;
    const double su = std::sqrt(u);
    const double ba = 1 - su, bb = su * (1 - v), bc = su * v;
    const Vec3 q = scene.vertex(t, 0) * ba + scene.vertex(t, 1) * bb + scene.vertex(t, 2) * bc;
    out.push_back({ q, 1.0 / count });
  }
  return out;
}

Vec3 insetCorner(const Vec3& corner, const Vec3& centroid, double inset)
{
  return inset > 0 ? corner + (centroid - corner) * inset : corner;
}

// In the triangle's own coordinates (u, v), where shares of area are kept.
double shareOutsideDarkHull(const QuadratureRule& rule, const bool (&darkCorner)[3], double inset)
{
  const Point2 a{ 0, 0 }, b{ 1, 0 }, c{ 0, 1 }, ab{ 0.5, 0 }, bc{ 0.5, 0.5 }, ca{ 0, 0.5 };
  const Point2 triangles[5][3] = { { a, b, c }, { a, ab, ca }, { ab, b, bc }, { ca, bc, c },
    { ab, bc, ca } };
  auto in = [inset](const Point2& q) {
    const double third = 1.0 / 3.0;
    return inset > 0 ? Point2{ q.u + (third - q.u) * inset, q.v + (third - q.v) * inset } : q;
  };
  const Point2 corners[3] = { in(a), in(b), in(c) };
  Point2 points[5 * 7 + 3]; // rules have at most 7 points
  int count = 0;
  for (const auto& t : triangles)
  {
    for (int k = 0; k < rule.count && k < 7; ++k)
    {
      const double* w = rule.points[k];
      points[count++] = { t[0].u * w[0] + t[1].u * w[1] + t[2].u * w[2],
        t[0].v * w[0] + t[1].v * w[1] + t[2].v * w[2] };
    }
  }
  for (int k = 0; k < 3; ++k)
  {
    if (darkCorner[k])
    {
      points[count++] = corners[k];
    }
  }
  Polygon2 hull;
  if (!convexHull(points, count, hull))
  {
    return 1.0; // no hull to trust: the whole element may be lit
  }
  return std::clamp(1.0 - 2.0 * polygonArea(hull), 0.0, 1.0); // the triangle's area is 1/2
}

} // namespace sr
