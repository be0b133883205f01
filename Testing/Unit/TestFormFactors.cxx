// Form factors against closed forms (Howell's catalogue; /work/shared/reference/
// analytic.md), through the whole solver with default options and at the kernel level.
// The emitter emits 1 and reflects nothing; the receiver (reflectance 0.5) then has an
// area-average irradiance of F(receiver -> emitter), which for equal areas is F12.
#include "base/Executor.h"
#include "kernels/FormFactor.h"
#include "Radiosity.h"
#include "scene/Scene.h"
#include "scene/SceneLibrary.h"
#include "UnitTestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace
{

using sr::Vec3;

constexpr double Pi = 3.14159265358979323846;

// --- The closed forms, evaluated here (and checked against the catalogue's digits) ----
double parallelRectangles(double a, double b, double c)
{
  const double X = a / c, Y = b / c;
  const double X2 = X * X, Y2 = Y * Y;
  return 2 / (Pi * X * Y) *
    (std::log(std::sqrt((1 + X2) * (1 + Y2) / (1 + X2 + Y2))) +
      X * std::sqrt(1 + Y2) * std::atan(X / std::sqrt(1 + Y2)) +
      Y * std::sqrt(1 + X2) * std::atan(Y / std::sqrt(1 + X2)) - X * std::atan(X) - Y * std::atan(Y));
}

// Surface 1 is l x w, surface 2 is l x h, sharing the edge of length l.
double perpendicularRectangles(double l, double w, double h)
{
  const double H = h / l, W = w / l, S = H * H + W * W;
  const double W2 = W * W, H2 = H * H;
  const double logTerm = std::log((1 + W2) * (1 + H2) / (1 + S) *
    std::pow(W2 * (1 + S) / ((1 + W2) * S), W2) * std::pow(H2 * (1 + S) / ((1 + H2) * S), H2));
  return 1 / (Pi * W) *
    (W * std::atan(1 / W) + H * std::atan(1 / H) - std::sqrt(S) * std::atan(1 / std::sqrt(S)) + 0.25 * logTerm);
}

double coaxialDisks(double r1, double r2, double a)
{
  const double R1 = r1 / a, R2 = r2 / a;
  const double S = 1 + (1 + R2 * R2) / (R1 * R1);
  return 0.5 * (S - std::sqrt(S * S - 4 * (r2 / r1) * (r2 / r1)));
}

// --- Scenes -----------------------------------------------------------------------------
const double emitterE = 1, emitterR = 0, receiverE = 0, receiverR = 0.5;

struct TwoSurfaces
{
  sr::SceneInput input;
  int emitterCells = 0; // cells [0, emitterCells) are the emitter, the rest the receiver
};

sr::Scene build(const sr::SceneInput& in)
{
  sr::Scene scene = srtest::buildScene(in);
  EXPECT_TRUE(scene.skipped().empty());
  return scene;
}

// Solves with default options (only `visibility` may change) and returns the receiver's
// area-average irradiance, after checking the normals face each other.
double receiverIrradiance(const TwoSurfaces& s, const Vec3& emitterNormal,
  const Vec3& receiverNormal, sr::VisibilityMode visibility = sr::RadiosityOptions{}.visibility)
{
  const sr::Scene scene = build(s.input);
  const int n = static_cast<int>(scene.patches().size());
  for (int p = 0; p < n; ++p)
  {
    const Vec3 want = p < s.emitterCells ? emitterNormal : receiverNormal;
    EXPECT_NEAR(sr::length(scene.patches()[p].normal - want), 0, 1e-12) << "patch " << p;
  }
  sr::RadiosityOptions options; // the defaults
  options.visibility = visibility;
  sr::Executor executor;
  const sr::RadiosityResult r = sr::solveRadiosity(scene, options, executor);
  EXPECT_TRUE(r.ok) << r.error;
  if (!r.ok)
  {
    return 0;
  }
  double areaH = 0, areaB = 0, area = 0;
  for (int p = s.emitterCells; p < n; ++p)
  {
    const double A = scene.patches()[p].area;
    areaH += A * r.irradiance[p];
    areaB += A * r.radiosity[p];
    area += A;
  }
  // Radiosity of a non-emitting receiver is its reflectance times its irradiance.
  EXPECT_NEAR(areaB, receiverR * areaH, 1e-12 * area);
  return areaH / area;
}

TwoSurfaces parallelSquares(int n)
{
  TwoSurfaces s;
  // Emitter z = 0 facing +z; receiver z = 1 facing -z (winding a, b, c, d right-handed).
  sr::appendGrid(s.input, { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, n, n, &emitterE, &emitterR);
  s.emitterCells = static_cast<int>(s.input.polygons.size());
  sr::appendGrid(s.input, { 0, 0, 1 }, { 0, 1, 1 }, { 1, 1, 1 }, { 1, 0, 1 }, n, n, &receiverE, &receiverR);
  return s;
}

TwoSurfaces perpendicularSquares(int n)
{
  TwoSurfaces s;
  // Emitter z = 0 facing +z; receiver x = 0 facing +x; they share the edge x = z = 0.
  sr::appendGrid(s.input, { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, n, n, &emitterE, &emitterR);
  s.emitterCells = static_cast<int>(s.input.polygons.size());
  sr::appendGrid(s.input, { 0, 0, 0 }, { 0, 1, 0 }, { 0, 1, 1 }, { 0, 0, 1 }, n, n, &receiverE, &receiverR);
  return s;
}

// A disk of radius 1 in the plane z = height as `rings` rings of `sectors` patches: a
// triangle fan in the middle, quads between the inner circles, and an outer ring whose
// patches carry `arc` boundary points each, so the disk's outline is a regular polygon
// of sectors * arc sides (only the outline decides the union's shape). Counter-clockwise
// seen from +z unless `down`.
void appendDisk(sr::SceneInput& in, double height, int rings, int sectors, int arc, bool down,
  const double* e, const double* r)
{
  auto at = [&](double radius, double angle) {
    return Vec3{ radius * std::cos(angle), radius * std::sin(angle), height };
  };
  auto add = [&](std::vector<Vec3> poly) {
    if (down)
    {
      std::reverse(poly.begin(), poly.end());
    }
    std::vector<std::int64_t> ids;
    for (const Vec3& p : poly)
    {
      ids.push_back(static_cast<std::int64_t>(in.points.size()));
      in.points.push_back(p);
    }
    in.polygons.push_back(ids);
    in.emission.push_back(*e);
    in.reflectance.push_back(*r);
  };
  const double step = 2 * Pi / sectors;
  for (int k = 0; k < sectors; ++k)
  {
    const double a0 = k * step, a1 = (k + 1) * step;
    add({ Vec3{ 0, 0, height }, at(1.0 / rings, a0), at(1.0 / rings, a1) });
    for (int ring = 1; ring + 1 < rings; ++ring)
    {
      const double ri = double(ring) / rings, ro = double(ring + 1) / rings;
      add({ at(ri, a0), at(ro, a0), at(ro, a1), at(ri, a1) });
    }
    const double ri = double(rings - 1) / rings;
    std::vector<Vec3> outer{ at(ri, a0) };
    for (int j = 0; j <= arc; ++j)
    {
      outer.push_back(at(1.0, a0 + step * j / arc));
    }
    outer.push_back(at(ri, a1));
    add(outer);
  }
}

} // namespace

TEST(FormFactors, ClosedFormsMatchTheCatalogue)
{
  EXPECT_NEAR(parallelRectangles(1, 1, 1), 0.1998249, 1e-7);
  EXPECT_NEAR(parallelRectangles(1, 1, 0.5), 0.4152, 1e-4);
  EXPECT_NEAR(parallelRectangles(1, 1, 2), 0.06859, 1e-5);
  EXPECT_NEAR(parallelRectangles(1, 1.5, 0.5), 0.4756, 1e-4);
  EXPECT_NEAR(perpendicularRectangles(1, 1, 1), 0.2000438, 1e-7);
  EXPECT_NEAR(perpendicularRectangles(1, 2, 1), 0.116426, 1e-6);
  EXPECT_NEAR(perpendicularRectangles(1, 1, 2), 0.232853, 1e-6);
  EXPECT_NEAR(coaxialDisks(1, 1, 1), 0.381966, 1e-6);
  EXPECT_NEAR(coaxialDisks(1, 1, 3), 0.0916731, 1e-7);
  EXPECT_NEAR(coaxialDisks(0.5, 1, 2), 0.1922, 1e-4);
  // Reciprocity and the enclosure of a unit cube: 1 parallel + 4 perpendicular faces = 1.
  EXPECT_NEAR(parallelRectangles(1, 1, 1) + 4 * perpendicularRectangles(1, 1, 1), 1, 1e-6);
}

TEST(FormFactors, ParallelUnitSquaresThroughTheSolver)
{
  const double reference = parallelRectangles(1, 1, 1); // 0.1998249
  const double f = receiverIrradiance(parallelSquares(10), { 0, 0, 1 }, { 0, 0, -1 });
  std::cout << "  parallel squares 10x10: " << f << " vs " << reference << " (rel. error "
            << (f - reference) / reference << ")\n";
  EXPECT_NEAR(f, reference, 1e-3 * reference);
  // No visibility test at all gives the same (nothing is in the way).
  EXPECT_NEAR(receiverIrradiance(parallelSquares(10), { 0, 0, 1 }, { 0, 0, -1 }, sr::VisibilityMode::None),
    f, 1e-12);
}

TEST(FormFactors, PerpendicularUnitSquaresThroughTheSolver)
{
  const double reference = perpendicularRectangles(1, 1, 1); // 0.2000438
  const double f = receiverIrradiance(perpendicularSquares(10), { 0, 0, 1 }, { 1, 0, 0 });
  std::cout << "  perpendicular squares 10x10: " << f << " vs " << reference << " (rel. error "
            << (f - reference) / reference << ")\n";
  EXPECT_NEAR(f, reference, 1e-3 * reference);
}

TEST(FormFactors, CoaxialUnitDisksThroughTheSolver)
{
  // 10 rings x 32 sectors = 320 patches per disk; the outline is a regular 256-gon
  // (8 boundary points per outer patch), whose area is pi (1 - 1.0e-4): 0.010% below the
  // circle's, which moves F12 by about 0.009% (dF/F ~ 0.9 dr/r here), far inside 0.1%.
  const int sectors = 32, arc = 8;
  const double polygonArea = 0.5 * sectors * arc * std::sin(2 * Pi / (sectors * arc));
  ASSERT_LT((Pi - polygonArea) / Pi, 2e-4);
  TwoSurfaces s;
  appendDisk(s.input, 0, 10, sectors, arc, false, &emitterE, &emitterR);
  s.emitterCells = static_cast<int>(s.input.polygons.size());
  appendDisk(s.input, 1, 10, sectors, arc, true, &receiverE, &receiverR);
  {
    const sr::Scene scene = build(s.input);
    double area = 0;
    for (int p = 0; p < s.emitterCells; ++p)
    {
      area += scene.patches()[p].area;
    }
    EXPECT_NEAR(area, polygonArea, 1e-12);
  }
  const double reference = coaxialDisks(1, 1, 1); // 0.381966
  const double f = receiverIrradiance(s, { 0, 0, 1 }, { 0, 0, -1 });
  std::cout << "  coaxial disks (256-gon, 320 patches each): " << f << " vs " << reference
            << " (rel. error " << (f - reference) / reference << ")\n";
  EXPECT_NEAR(f, reference, 1e-3 * reference);
}

// --- Kernel level -------------------------------------------------------------------
namespace
{

// A regular polygon of `sides` sides inscribed in the circle of radius R at height h,
// centred on the z axis, facing -z, meshed into `rings` rings (fan in the middle, quads
// split into two triangles outside): returns F from the origin (normal +z) to it.
double pointToPolygonDisk(double R, double h, int sides, int rings)
{
  const Vec3 p{ 0, 0, 0 }, n{ 0, 0, 1 }, front{ 0, 0, -1 };
  auto at = [&](double radius, int k) {
    const double a = 2 * Pi * k / sides;
    return Vec3{ radius * std::cos(a), radius * std::sin(a), h };
  };
  double f = 0;
  for (int k = 0; k < sides; ++k)
  {
    f += sr::pointToTriangle(p, n, Vec3{ 0, 0, h }, at(R / rings, k + 1), at(R / rings, k), front);
    for (int ring = 1; ring < rings; ++ring)
    {
      const double ri = R * ring / rings, ro = R * (ring + 1) / rings;
      f += sr::pointToTriangle(p, n, at(ri, k), at(ri, k + 1), at(ro, k + 1), front);
      f += sr::pointToTriangle(p, n, at(ri, k), at(ro, k + 1), at(ro, k), front);
    }
  }
  return f;
}

// The exact factor from the axis point to the regular polygon, by Lambert's formula
// worked out by hand for this geometry: every side subtends at p the angle beta with
// sin(beta / 2) = R sin(pi / N) / sqrt(R^2 + h^2) (half its chord over the distance to its
// ends), and its plane through p has a normal at cosine rho / sqrt(rho^2 + h^2) to the z
// axis, rho = R cos(pi / N) being the side's distance from the axis. N -> infinity gives
// R^2 / (R^2 + h^2).
double regularPolygonExact(double R, double h, int sides)
{
  const double beta = 2 * std::asin(R * std::sin(Pi / sides) / std::sqrt(R * R + h * h));
  const double rho = R * std::cos(Pi / sides);
  return sides / (2 * Pi) * beta * rho / std::sqrt(rho * rho + h * h);
}

using srtest::Rotation;
using srtest::rotationFromAngles;

} // namespace

TEST(FormFactors, DifferentialElementUnderACoaxialDisk)
{
  for (const double R : { 0.5, 1.0, 3.0 })
  {
    for (const double h : { 0.25, 1.0, 4.0 })
    {
      // Exact for the polygon, through many triangles (interior edges cancel).
      for (const int sides : { 6, 64, 4096 })
      {
        const double exact = regularPolygonExact(R, h, sides);
        EXPECT_NEAR(pointToPolygonDisk(R, h, sides, 1), exact, 1e-12) << R << " " << h << " " << sides;
        EXPECT_NEAR(pointToPolygonDisk(R, h, sides, 7), exact, 1e-12) << R << " " << h << " " << sides;
      }
      // The circle: a 4096-gon misses the disk by (pi/N)^2 relative, about 6e-7.
      const double disk = R * R / (R * R + h * h);
      EXPECT_NEAR(pointToPolygonDisk(R, h, 4096, 3), disk, 2e-6 * disk) << R << " " << h;
    }
  }
}

TEST(FormFactors, KernelIsRotationInvariantAndOneSided)
{
  const double R = 1, h = 1;
  const double expect = regularPolygonExact(R, h, 64);
  const Rotation rot = rotationFromAngles(0.7, -0.4, 2.9);
  const Vec3 shift{ 3.5, -1.25, 10 };
  const Vec3 p = shift, n = rot({ 0, 0, 1 }), front = rot({ 0, 0, -1 });
  double f = 0, back = 0;
  for (int k = 0; k < 64; ++k)
  {
    const double a0 = 2 * Pi * k / 64, a1 = 2 * Pi * (k + 1) / 64;
    const Vec3 c = shift + rot({ 0, 0, h });
    const Vec3 u = shift + rot({ R * std::cos(a0), R * std::sin(a0), h });
    const Vec3 v = shift + rot({ R * std::cos(a1), R * std::sin(a1), h });
    f += sr::pointToTriangle(p, n, c, v, u, front);
    back += sr::pointToTriangle(p, n, c, v, u, -front); // p behind a one-sided emitter
  }
  EXPECT_NEAR(f, expect, 1e-12);
  EXPECT_EQ(back, 0.0);
}

TEST(FormFactors, HorizonClipping)
{
  // A vertical rectangle standing across the plane of the point: only the half above the
  // plane counts, so the whole and the upper half give the same factor; the lower half 0.
  const Vec3 p{ 0.2, 0.3, 0 }, n{ 0, 0, 1 }, front{ -1, 0, 0 };
  auto rect = [&](double z0, double z1) {
    const Vec3 a{ 1, -1, z0 }, b{ 1, 1, z0 }, c{ 1, 1, z1 }, d{ 1, -1, z1 };
    return sr::pointToTriangle(p, n, a, b, c, front) + sr::pointToTriangle(p, n, a, c, d, front);
  };
  EXPECT_GT(rect(0, 1), 0.05);
  EXPECT_NEAR(rect(-1, 1), rect(0, 1), 1e-14);
  EXPECT_NEAR(rect(-0.5, 1), rect(0, 1), 1e-14);
  EXPECT_EQ(rect(-1, 0), 0.0);
  // A differential element and a perpendicular rectangle with one edge on the element's
  // plane: the rectangle x = 1, 0 <= y <= b, 0 <= z <= c seen from the origin (normal
  // +z). Lambert's formula by hand: the edges at y = 0 and y = b lie in planes through
  // the z axis (no contribution), the bottom edge subtends atan(b) in the plane z = 0, the
  // top edge subtends atan(b / sqrt(1 + c^2)) in a plane tilted to cosine 1/sqrt(1 + c^2):
  // F = 1/(2 pi) [atan(b) - 1/sqrt(1 + c^2) atan(b / sqrt(1 + c^2))].
  const Vec3 o{ 0, 0, 0 };
  const double b = 2, c = 1.5;
  const Vec3 A{ 1, 0, 0 }, B{ 1, b, 0 }, C{ 1, b, c }, D{ 1, 0, c };
  const double f = sr::pointToTriangle(o, n, A, B, C, front) + sr::pointToTriangle(o, n, A, C, D, front);
  const double closed = (std::atan(b) - 1 / std::sqrt(1 + c * c) * std::atan(b / std::sqrt(1 + c * c))) / (2 * Pi);
  EXPECT_NEAR(f, closed, 1e-13);
}

// From any point inside one face of a cube, the exact factors of the five other faces sum
// to one (they close off the face's hemisphere). On the face's edge half the hemisphere
// looks out of the cube (the neighbour through that edge is seen edge-on): 1/2; at its
// corner three quarters do: 1/4.
TEST(FormFactors, CubeFacesSumToOne)
{
  struct Face
  {
    Vec3 q[4];
    Vec3 inward;
  };
  auto cubeFaces = [](const Rotation& rot, const Vec3& shift, double size) {
    std::vector<Face> faces;
    for (int axis = 0; axis < 3; ++axis)
    {
      for (int side = 0; side < 2; ++side)
      {
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        Face f;
        for (int k = 0; k < 4; ++k)
        {
          Vec3 local;
          local[axis] = side * size;
          local[u] = (k == 1 || k == 2) ? size : 0;
          local[v] = k >= 2 ? size : 0;
          f.q[k] = shift + rot(local);
        }
        Vec3 in;
        in[axis] = side ? -1 : 1;
        f.inward = rot(in);
        faces.push_back(f);
      }
    }
    return faces;
  };
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  const Rotation identity = rotationFromAngles(0, 0, 0);
  const Rotation tilted = rotationFromAngles(1.1, 0.35, -0.8);
  for (int pass = 0; pass < 2; ++pass)
  {
    const Rotation& rot = pass ? tilted : identity;
    const Vec3 shift = pass ? Vec3{ -2, 5, 1.5 } : Vec3{ 0, 0, 0 };
    const double size = pass ? 2.5 : 1.0;
    const std::vector<Face> faces = cubeFaces(rot, shift, size);
    for (int on = 0; on < 6; ++on)
    {
      for (int trial = 0; trial < 50; ++trial)
      {
        // Random points of the face; on the axis-aligned cube the first ones at its corner
        // and on its edge, where the neighbour through the edge lies exactly in a plane
        // through p. (Rotated, rounding may put p a hair in front of that neighbour, whose
        // edge through p then subtends pi in no well-defined plane: not tested there.)
        const bool boundary = pass == 0 && trial < 2;
        const double s = boundary ? 0.0 : u(rng);
        const double t = boundary ? 0.5 * trial : u(rng);
        const Face& f = faces[on];
        const Vec3 p = f.q[0] + (f.q[1] - f.q[0]) * s + (f.q[3] - f.q[0]) * t;
        double sum = 0;
        for (int other = 0; other < 6; ++other)
        {
          if (other == on)
          {
            continue;
          }
          const Face& g = faces[other];
          sum += sr::pointToTriangle(p, f.inward, g.q[0], g.q[1], g.q[2], g.inward);
          sum += sr::pointToTriangle(p, f.inward, g.q[0], g.q[2], g.q[3], g.inward);
        }
        const double expect = boundary ? (trial == 0 ? 0.25 : 0.5) : 1.0;
        ASSERT_NEAR(sum, expect, 1e-12) << "pass " << pass << " face " << on << " at (" << s << ", " << t << ")";
      }
    }
  }
}
