// ContourIntegral: the form factor between two mutually unoccluded patches as a double
// contour integral (Stokes' theorem applied twice; Sparrow 1963), which stays exact where
// area quadrature fails: patches that touch, or face each other across a gap far smaller
// than themselves. View3D uses the same for its near, unobstructed pairs.
//   A_1 F_12 = 1 / (2 pi) sum over edges i of 1, j of 2 of (e_i . e_j) int int ln r ds dt
// The inner integral along edge j is analytic; the outer one is adaptive Gauss-Legendre.
#pragma once

#include "base/Vec3.h"

#include <atomic>

namespace sr
{

class Scene;

struct ContourResult
{
  double areaFactor = 0; ///< A_a F(a -> b)
  double error = 0;      ///< estimated absolute error of areaFactor
};

/// A_a F(a -> b) between patches `a` and `b` with nothing in between. Where neither
/// reaches behind the other's plane and one is a concave or many-cornered polygon with a
/// boundary (Scene::boundary), over the two boundaries; else each convex outline or
/// triangle of one is first clipped to the front of each of the other (the formula
/// assumes every point of each sees the front of the other), a triangle repeated with the
/// same corners integrated once and counted as often as it comes.
/// `cancel`, when given and set, stops it between polygon pairs or boundary edges (an
/// abort: the result is then meaningless). `tolerance` is the absolute error of
/// A_a F(a -> b) aimed at; at 0 the outer integrals are refined to rounding level (about
/// 1e-11 of each edge pair's term), far past what a solve needs and several times slower.
ContourResult unoccludedAreaFactor(const Scene& scene, int a, int b,
  const std::atomic<bool>* cancel = nullptr, double tolerance = 0);

/// A_t F(t -> b) from triangle `triangle` (unit normal `normal`) to patch `b` with
/// nothing in between: one quadrature element of a pair that no blocker can reach
/// (against b's boundary as above where it has one and neither is behind the other).
ContourResult unoccludedTriangleFactor(const Scene& scene, const Vec3 (&triangle)[3],
  const Vec3& normal, int b, const std::atomic<bool>* cancel = nullptr, double tolerance = 0);

} // namespace sr
