// Thermal solves against the enclosure method on closed-form view factors: a closed box
// of six gray walls at different temperatures and emissivities (the net heat flux of
// each wall within 1e-4 of sigma T_max^4, the fluxes summing to zero within the rows'
// closure), and two parallel plates open to a sky at its own temperature; concentric
// spheres and cylinders as meshes against the two-surface series formula.
#include "IndependentReferences.h"
#include "Output.h"
#include "Radiosity.h"
#include "scene/SceneLibrary.h"
#include "scene/Thermal.h"
#include "UnitTestSupport.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <utility>

namespace
{

const double Pi = std::acos(-1.0);

// Perpendicular rectangles sharing an edge of length l: from the l x w one to the l x h
// one (the handbook's formula, written here).
double perpendicularRectangles(double l, double w, double h)
{
  const double H = h / l, W = w / l, S = H * H + W * W;
  const double log = std::log((1 + W * W) * (1 + H * H) / (1 + S) *
    std::pow(W * W * (1 + S) / ((1 + W * W) * S), W * W) *
    std::pow(H * H * (1 + S) / ((1 + H * H) * S), H * H));
  return (W * std::atan(1 / W) + H * std::atan(1 / H) - std::sqrt(S) * std::atan(1 / std::sqrt(S)) +
           0.25 * log) / (Pi * W);
}

// The box [0, X] x [0, Y] x [0, Z]; wall k lies across axis k / 2, at its low side when k
// is even, facing in.
struct Box6
{
  double size[3];
  int axis(int k) const { return k / 2; }
  double area(int k) const { return size[(axis(k) + 1) % 3] * size[(axis(k) + 2) % 3]; }
  double factor(int i, int j) const
  {
    const int a = axis(i), b = axis(j);
    if (i == j)
    {
      return 0;
    }
    if (a == b)
    {
      return srref::parallelRectangles(size[(a + 1) % 3], size[(a + 2) % 3], size[a]);
    }
    const int c = 3 - a - b; // the shared edge's axis
    return perpendicularRectangles(size[c], size[b], size[a]);
  }
  // Wall k's corners, wound so that its normal points into the box.
  std::vector<sr::Vec3> corners(int k) const
  {
    const int a = axis(k), u = (a + 1) % 3, v = (a + 2) % 3;
    const double at = k % 2 ? size[a] : 0;
    std::vector<sr::Vec3> q;
    const double uv[4][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
    for (const auto& c : uv)
    {
      double p[3];
      p[a] = at;
      p[u] = c[0] * size[u];
      p[v] = c[1] * size[v];
      q.push_back({ p[0], p[1], p[2] });
    }
    if (k % 2)
    {
      std::swap(q[1], q[3]); // the high wall faces down its axis
    }
    return q;
  }
};

// B = E + rho F B for a few surfaces, by Gaussian elimination; `sky` is each surface's
// irradiation from outside, already known.
std::vector<double> enclosureRadiosity(const std::vector<std::vector<double>>& F,
  const std::vector<double>& E, const std::vector<double>& rho, const std::vector<double>& sky)
{
  const std::size_t n = E.size();
  std::vector<std::vector<double>> a(n, std::vector<double>(n + 1));
  for (std::size_t i = 0; i < n; ++i)
  {
    for (std::size_t j = 0; j < n; ++j)
    {
      a[i][j] = (i == j ? 1.0 : 0.0) - rho[i] * F[i][j];
    }
    a[i][n] = E[i] + rho[i] * sky[i];
  }
  for (std::size_t c = 0; c < n; ++c)
  {
    for (std::size_t r = c + 1; r < n; ++r)
    {
      const double f = a[r][c] / a[c][c];
      for (std::size_t k = c; k <= n; ++k)
      {
        a[r][k] -= f * a[c][k];
      }
    }
  }
  std::vector<double> B(n);
  for (std::size_t r = n; r-- > 0;)
  {
    double s = a[r][n];
    for (std::size_t k = r + 1; k < n; ++k)
    {
      s -= a[r][k] * B[k];
    }
    B[r] = s / a[r][r];
  }
  return B;
}

struct Thermal
{
  sr::SceneInput in;
  std::vector<double> kelvin, emissivity;
};

sr::RadiosityResult solveThermal(Thermal& t, const sr::RadiosityOptions& options, sr::Scene& scene)
{
  const std::string bad = sr::setThermalRadiometry(t.kelvin, t.emissivity, t.in);
  EXPECT_TRUE(bad.empty()) << bad;
  scene = srtest::buildScene(t.in);
  sr::Executor executor;
  return sr::solveRadiosity(scene, options, executor);
}

} // namespace

TEST(Thermal, AClosedBoxAgainstTheEnclosureMethod)
{
  const Box6 box{ { 1.0, 1.6, 2.3 } };
  Thermal t;
  t.kelvin = { 300, 420, 350, 800, 290, 500 };
  t.emissivity = { 0.9, 0.3, 0.75, 0.5, 0.95, 0.2 };
  for (int k = 0; k < 6; ++k)
  {
    for (const sr::Vec3& p : box.corners(k))
    {
      t.in.points.push_back(p);
    }
    const std::int64_t f = 4 * k;
    t.in.polygons.push_back({ f, f + 1, f + 2, f + 3 });
  }
  sr::RadiosityOptions options;
  options.solver = sr::SolverKind::Gathering;
  options.targetError = 1e-5;
  sr::Scene scene;
  const sr::RadiosityResult r = solveThermal(t, options, scene);
  ASSERT_TRUE(r.ok) << r.error;
  // The reference: closed-form view factors, the enclosure method.
  std::vector<std::vector<double>> F(6, std::vector<double>(6));
  std::vector<double> E(6), rho(6), none(6, 0.0);
  for (int i = 0; i < 6; ++i)
  {
    const sr::Vec3 inward = scene.patches()[i].normal;
    ASSERT_GT(dot(inward, sr::Vec3{ 0.5, 0.8, 1.15 } - scene.patches()[i].centroid), 0) << "wall " << i;
    for (int j = 0; j < 6; ++j)
    {
      F[i][j] = box.factor(i, j);
    }
    E[i] = t.emissivity[i] * sr::blackbodyExitance(t.kelvin[i]);
    rho[i] = 1 - t.emissivity[i];
  }
  const std::vector<double> B = enclosureRadiosity(F, E, rho, none);
  const sr::HeatBalance h = sr::heatBalance(scene, r, 1.0);
  const double scale = sr::blackbodyExitance(800);
  double emitted = 0;
  for (int i = 0; i < 6; ++i)
  {
    double H = 0;
    for (int j = 0; j < 6; ++j)
    {
      H += F[i][j] * B[j];
    }
    EXPECT_NEAR(h.netFlux[i], B[i] - H, 1e-4 * scale) << "wall " << i;
    EXPECT_NEAR(r.radiosity[i], B[i], 1e-4 * scale) << "wall " << i;
    emitted += box.area(i) * E[i];
  }
  EXPECT_NEAR(h.emittedPower, emitted, 1e-9 * emitted);
  // Closed: what leaves one wall arrives at the others, up to the rows' closure and the
  // solver's residual.
  EXPECT_LE(std::fabs(h.netPower), h.closurePower + h.residualPower + 1e-12 * emitted);
  EXPECT_LT(h.closurePower, 1e-4 * emitted);
  // With the rows scaled to 1 and a tight residual the fluxes sum to zero within 1e-6 of
  // the emitted power.
  options.closureCorrection = true;
  options.tolerance = 1e-9;
  const sr::RadiosityResult closed = solveThermal(t, options, scene);
  ASSERT_TRUE(closed.ok) << closed.error;
  const sr::HeatBalance tight = sr::heatBalance(scene, closed, 1.0);
  EXPECT_LT(std::fabs(tight.netPower), 1e-6 * emitted);
  EXPECT_LE(std::fabs(tight.netPower), tight.closurePower + tight.residualPower + 1e-12 * emitted);
}

TEST(Thermal, ParallelPlatesUnderASky)
{
  // Two 2 x 1 plates, 0.7 apart, facing each other; the rest of each hemisphere sees a
  // sky at 250 K. The plates' areas in mesh units of 10 cm: powers scale by 0.01.
  Thermal t;
  t.in.points = { { 0, 0, 0 }, { 2, 0, 0 }, { 2, 1, 0 }, { 0, 1, 0 }, { 0, 0, 0.7 }, { 0, 1, 0.7 },
    { 2, 1, 0.7 }, { 2, 0, 0.7 } };
  t.in.polygons = { { 0, 1, 2, 3 }, { 4, 5, 6, 7 } };
  t.kelvin = { 600, 310 };
  t.emissivity = { 0.8, 0.4 };
  sr::RadiosityOptions options;
  options.solver = sr::SolverKind::Gathering;
  options.targetError = 1e-5;
  options.skyRadiosity = sr::blackbodyExitance(250);
  sr::Scene scene;
  const sr::RadiosityResult r = solveThermal(t, options, scene);
  ASSERT_TRUE(r.ok) << r.error;
  const double f = srref::parallelRectangles(2, 1, 0.7), S = options.skyRadiosity;
  const std::vector<std::vector<double>> F{ { 0, f }, { f, 0 } };
  const std::vector<double> E{ 0.8 * sr::blackbodyExitance(600), 0.4 * sr::blackbodyExitance(310) };
  const std::vector<double> B = enclosureRadiosity(F, E, { 0.2, 0.6 }, { (1 - f) * S, (1 - f) * S });
  const sr::HeatBalance h = sr::heatBalance(scene, r, 0.1, S);
  const double scale = sr::blackbodyExitance(600);
  double net = 0;
  for (int i = 0; i < 2; ++i)
  {
    const double H = f * B[1 - i] + (1 - f) * S;
    EXPECT_NEAR(h.netFlux[i], B[i] - H, 1e-4 * scale) << i;
    EXPECT_NEAR(h.skyView[i], 1 - f, 1e-6) << i;
    net += 2 * 0.01 * (B[i] - H);
  }
  EXPECT_NEAR(h.netPower, net, 1e-4 * std::fabs(net));
}

TEST(Thermal, BadTemperaturesAndEmissivitiesAreNamed)
{
  sr::SceneInput in = srtest::goodInput();
  EXPECT_NE(sr::setThermalRadiometry({ 300, -1 }, { 0.5, 0.5 }, in).find("polygon 1"), std::string::npos);
  EXPECT_NE(sr::setThermalRadiometry({ 300, NAN }, { 0.5, 0.5 }, in).find("temperature"), std::string::npos);
  EXPECT_NE(sr::setThermalRadiometry({ 300, 300 }, { 0.0, 0.5 }, in).find("emissivity of polygon 0"), std::string::npos);
  EXPECT_NE(sr::setThermalRadiometry({ 300, 300 }, { 0.5, 1.5 }, in).find("polygon 1"), std::string::npos);
  EXPECT_FALSE(sr::setThermalRadiometry({ 300 }, { 0.5 }, in).empty());
  EXPECT_TRUE(sr::setThermalRadiometry({ 300, 0 }, { 1.0, 0.5 }, in).empty());
  EXPECT_EQ(in.reflectance[0], 0.0);
  EXPECT_EQ(in.emission[1], 0.0);
}

// New temperatures on the same geometry: the kept matrix is reused (no pair integrated)
// and the solve is the one a fresh solve gives, bit for bit; new geometry or a tighter
// target is not fooled by it.
TEST(Thermal, NewTemperaturesReuseTheKeptMatrix)
{
  sr::SceneInput in = sr::clutteredRoom(6, 2);
  const std::size_t n = in.polygons.size();
  std::vector<double> kelvin(n), eps(n, 0.7);
  for (std::size_t k = 0; k < n; ++k)
  {
    kelvin[k] = 290 + 7.0 * (k % 11);
  }
  auto scene = [&](const std::vector<double>& t) {
    EXPECT_TRUE(sr::setThermalRadiometry(t, eps, in).empty());
    return srtest::buildScene(in);
  };
  sr::Executor executor;
  executor.threads = 2;
  sr::RadiosityOptions options;
  options.solver = sr::SolverKind::Gathering;
  options.keepMatrix = true;
  const sr::RadiosityResult first = sr::solveRadiosity(scene(kelvin), options, executor);
  ASSERT_TRUE(first.ok) << first.error;
  ASSERT_TRUE(first.keptMatrix);
  EXPECT_FALSE(first.matrixReused);
  kelvin[3] = 900;
  const sr::Scene warmer = scene(kelvin);
  const sr::RadiosityResult fresh = sr::solveRadiosity(warmer, options, executor);
  sr::RadiosityOptions reusing = options;
  reusing.reuseMatrix = first.keptMatrix;
  const sr::RadiosityResult reused = sr::solveRadiosity(warmer, reusing, executor);
  ASSERT_TRUE(reused.ok) << reused.error;
  EXPECT_TRUE(reused.matrixReused);
  EXPECT_EQ(reused.visibility.pairs, 0);
  EXPECT_GT(fresh.visibility.pairs, 0);
  EXPECT_EQ(reused.radiosity, fresh.radiosity);
  EXPECT_EQ(reused.radiosityError, fresh.radiosityError);
  // Moved geometry, or a tighter target: computed again.
  reusing.targetError = 1e-4;
  EXPECT_FALSE(sr::solveRadiosity(warmer, reusing, executor).matrixReused);
  reusing.targetError = options.targetError;
  in.points[0].x += 1e-9;
  EXPECT_FALSE(sr::solveRadiosity(scene(kelvin), reusing, executor).matrixReused);
}


// Concentric spheres as meshes (a geodesic sphere of 80 facets at 800 K inside one of 80
// at 300 K): the inner's net flux against the two-surface series formula
// q1 = sigma (T1^4 - T2^4) / (1 / eps1 + A1 / A2 (1 / eps2 - 1)), with the meshes' areas;
// the inner is convex, so all it sends reaches the outer. Each facet and their mean
// within 1e-4 of sigma T1^4.
TEST(Thermal, ConcentricSpheresAgainstTheSeriesFormula)
{
  Thermal t;
  srtest::appendGeodesicSphere(t.in, 1, { 0, 0, 0 }, { 0.5, 0.5, 0.5 }, false);
  const std::size_t inner = t.in.polygons.size();
  srtest::appendGeodesicSphere(t.in, 1, { 0, 0, 0 }, { 1, 1, 1 }, true);
  for (std::size_t k = 0; k < t.in.polygons.size(); ++k)
  {
    t.kelvin.push_back(k < inner ? 800 : 300);
    t.emissivity.push_back(k < inner ? 0.6 : 0.3);
  }
  sr::RadiosityOptions options;
  options.solver = sr::SolverKind::Gathering;
  sr::Scene scene;
  const sr::RadiosityResult r = solveThermal(t, options, scene);
  ASSERT_TRUE(r.ok) << r.error;
  const sr::HeatBalance h = sr::heatBalance(scene, r, 1.0);
  double a1 = 0, a2 = 0, q1 = 0;
  for (std::size_t i = 0; i < scene.patches().size(); ++i)
  {
    const double area = scene.patches()[i].area;
    (i < inner ? a1 : a2) += area;
    q1 += i < inner ? area * h.netFlux[i] : 0.0;
  }
  const double q = (sr::blackbodyExitance(800) - sr::blackbodyExitance(300)) /
    (1 / 0.6 + a1 / a2 * (1 / 0.3 - 1));
  const double scale = sr::blackbodyExitance(800);
  EXPECT_NEAR(q1 / a1, q, 1e-4 * scale);
  for (std::size_t i = 0; i < inner; ++i)
  {
    EXPECT_NEAR(h.netFlux[i], q, 1e-4 * scale) << "facet " << i;
  }
  // What the inner sends, the outer takes.
  EXPECT_NEAR(q1, -(h.netPower - q1), h.closurePower + h.residualPower + 1e-9 * h.emittedPower);
}

namespace
{

// Two coaxial prisms of n sides (corners on circles of radius r1 and r2 at the same
// angles), length `length` in `rings` rings of facets, and the annulus between them
// closed at z = 0 and z = length by one quad per side: the inner's facets first (facing
// out), then the outer's (facing in), then the end caps (facing into the annulus).
void appendCoaxialPrisms(sr::SceneInput& in, int n, double r1, double r2, double length, int rings)
{
  auto circle = [&](double r, double z) {
    const auto first = static_cast<std::int64_t>(in.points.size());
    for (int k = 0; k < n; ++k)
    {
      const double a = 2 * Pi * k / n;
      in.points.push_back({ r * std::cos(a), r * std::sin(a), z });
    }
    return first;
  };
  std::vector<std::int64_t> inner, outer;
  for (int j = 0; j <= rings; ++j)
  {
    inner.push_back(circle(r1, length * j / rings));
    outer.push_back(circle(r2, length * j / rings));
  }
  for (const bool isInner : { true, false })
  {
    const std::vector<std::int64_t>& c = isInner ? inner : outer;
    for (int j = 0; j < rings; ++j)
    {
      for (int k = 0; k < n; ++k)
      {
        const int m = (k + 1) % n;
        if (isInner)
        {
          in.polygons.push_back({ c[j] + k, c[j] + m, c[j + 1] + m, c[j + 1] + k });
        }
        else
        {
          in.polygons.push_back({ c[j] + k, c[j + 1] + k, c[j + 1] + m, c[j] + m });
        }
      }
    }
  }
  for (int k = 0; k < n; ++k)
  {
    const int m = (k + 1) % n;
    in.polygons.push_back({ inner[0] + k, outer[0] + k, outer[0] + m, inner[0] + m });
    in.polygons.push_back({ inner[rings] + k, inner[rings] + m, outer[rings] + m, outer[rings] + k });
  }
}

} // namespace

// Concentric cylinders as meshes: a 16-sided prism of radius 1 at 800 K (eps 0.6) inside
// one of radius 1.25 at 300 K (eps 0.3), 40 long in 10 rings, the annulus closed at both
// ends by caps that belong to the outer surface (300 K, eps 0.3).
//
// Why the series formula is the reference for the middle of this mesh. It holds exactly
// for infinitely long prisms: their rotations and translations carry every facet of a
// surface onto every other, so each surface's radiosity is uniform; the inner is convex,
// so F12 = 1, and F21 = A1 / A2 = 1 / 1.25 (the perimeters' ratio); the two-surface
// algebra then gives q1 = sigma (T1^4 - T2^4) / (1 / eps1 + A1 / A2 (1 / eps2 - 1)).
// A finite mesh departs from it near its ends, and how far the ends reach is measured on
// this mesh: an inner facet's flux depends linearly and monotonically on the radiance
// entering the annulus through its end planes ((I - rho F)^-1 has no negative entry:
// every reflection adds), and whatever lies beyond an end plane (these caps, or the rest
// of an infinitely long annulus) sends in radiance between a black body's at 300 K and
// at 800 K (no radiosity in the system leaves that range). So the fluxes with black caps
// at 800 K and at 300 K bracket what any ends give, the infinite annulus included, and
// the bracket's width bounds the end effect. On the four middle rings (12 or more from
// either end: 48 gaps) it is at most 2.6e-5 of sigma T1^4, where it is 1.7e-3 one ring
// from an end and 3.9e-2 on the end rings; those middle facets lie within 1e-5 of the
// formula (7.5e-6; asserted: 1e-4). The three solves share one
// matrix (kept and reused), converged far below that (tolerance 1e-10), so the gray caps'
// fluxes lie inside the bracket to rounding.
TEST(Thermal, ConcentricCylindersAgainstTheSeriesFormula)
{
  const int sides = 16, rings = 10;
  const double r2 = 1.25, length = 40, t1 = 800, t2 = 300, eps1 = 0.6, eps2 = 0.3;
  Thermal t;
  appendCoaxialPrisms(t.in, sides, 1.0, r2, length, rings);
  const std::size_t inner = sides * rings, walls = 2 * inner, all = t.in.polygons.size();
  sr::RadiosityOptions options;
  options.solver = sr::SolverKind::Gathering;
  options.tolerance = 1e-10;
  options.keepMatrix = true;
  std::shared_ptr<const sr::KeptMatrix> kept;
  auto fluxes = [&](double capKelvin, double capEps) {
    t.kelvin.assign(all, capKelvin);
    t.emissivity.assign(all, capEps);
    for (std::size_t k = 0; k < walls; ++k)
    {
      t.kelvin[k] = k < inner ? t1 : t2;
      t.emissivity[k] = k < inner ? eps1 : eps2;
    }
    sr::RadiosityOptions o = options;
    o.reuseMatrix = kept;
    sr::Scene scene;
    const sr::RadiosityResult r = solveThermal(t, o, scene);
    EXPECT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.matrixReused, kept != nullptr);
    kept = kept ? kept : r.keptMatrix;
    const sr::HeatBalance h = sr::heatBalance(scene, r, 1.0);
    // What the inner sends, the outer and the caps take.
    double inward = 0;
    for (std::size_t i = 0; i < inner; ++i)
    {
      inward += scene.patches()[i].area * h.netFlux[i];
    }
    EXPECT_NEAR(inward, -(h.netPower - inward), h.closurePower + h.residualPower + 1e-9 * h.emittedPower);
    return std::make_pair(h.netFlux, scene);
  };
  const auto [gray, scene] = fluxes(t2, eps2);
  const std::vector<double> hot = fluxes(t1, 1).first, cold = fluxes(t2, 1).first;
  double a1 = 0, a2 = 0;
  for (std::size_t i = 0; i < walls; ++i)
  {
    (i < inner ? a1 : a2) += scene.patches()[i].area;
  }
  EXPECT_NEAR(a1 / a2, 1 / r2, 1e-12);
  const double q = (sr::blackbodyExitance(t1) - sr::blackbodyExitance(t2)) /
    (1 / eps1 + a1 / a2 * (1 / eps2 - 1));
  const double scale = sr::blackbodyExitance(t1);
  double widest = 0, worst = 0;
  for (int ring = 3; ring < rings - 3; ++ring)
  {
    for (int k = 0; k < sides; ++k)
    {
      const std::size_t i = static_cast<std::size_t>(ring * sides + k);
      SCOPED_TRACE("ring " + std::to_string(ring) + ", side " + std::to_string(k));
      widest = std::max(widest, std::fabs(hot[i] - cold[i]) / scale);
      worst = std::max(worst, std::fabs(gray[i] - q) / scale);
      EXPECT_LE(std::min(hot[i], cold[i]), gray[i] + 1e-9 * scale);
      EXPECT_GE(std::max(hot[i], cold[i]), gray[i] - 1e-9 * scale);
      EXPECT_NEAR(gray[i], q, 1e-4 * scale);
    }
  }
  EXPECT_LT(widest, 3e-5) << "the ends reach the middle rings";
  std::cout << "  middle rings: end effect at most " << widest << ", off the formula by at most "
            << worst << " (of sigma T1^4)\n";
  // The end rings are no infinite annulus: the bracket is wide there.
  EXPECT_GT(std::fabs(hot[0] - cold[0]) / scale, 1e-2);
}
