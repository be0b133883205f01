// The gathering solver's conjugate gradients (solve/ConjugateGradients.h) on systems made
// by hand: a small enclosure's (D - G) x = b against its direct solution, and the
// breakdown on a matrix that is not positive definite, which must be reported.
#include "solve/ConjugateGradients.h"
#include "UnitTestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace
{

// Three patches of areas 1, 2, 3; G_ij = A_i F_ij symmetric, rows of F summing below 1.
sr::StoredMatrix enclosure()
{
  return srtest::sparseFromDense(3, { 0.0f, 0.5f, 0.3f, 0.5f, 0.2f, 0.9f, 0.3f, 0.9f, 0.6f },
    std::vector<float>(9, 0.0f));
}

} // namespace

TEST(ConjugateGradients, SolvesAnEnclosureToItsDirectSolution)
{
  const sr::StoredMatrix m = enclosure();
  const double area[3] = { 1, 2, 3 }, rho[3] = { 0.5, 0.8, 0.3 }, emission[3] = { 1, 0, 0 };
  sr::SymmetricSystem sys{ m, { area[0] / rho[0], area[1] / rho[1], area[2] / rho[2] }, { 1, 1, 1 } };
  std::vector<double> b(3), x(3, 0.0);
  for (int i = 0; i < 3; ++i)
  {
    b[i] = sys.diagonal[i] * emission[i];
  }
  bool brokeDown = false;
  const int steps = sr::conjugateGradients(sys, b, x, 50,
    [](int, const std::vector<double>& r) {
      return std::fabs(r[0]) + std::fabs(r[1]) + std::fabs(r[2]) < 1e-14;
    },
    &brokeDown);
  EXPECT_FALSE(brokeDown);
  EXPECT_LE(steps, 4); // three unknowns: three steps in exact arithmetic
  // Direct: Cramer's rule on the 3 x 3 matrix D - G.
  double a[3][3];
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      a[i][j] = (i == j ? sys.diagonal[i] : 0.0) - double(m.at(i, j));
    }
  }
  auto det = [](const double (&q)[3][3]) {
    return q[0][0] * (q[1][1] * q[2][2] - q[1][2] * q[2][1]) -
      q[0][1] * (q[1][0] * q[2][2] - q[1][2] * q[2][0]) +
      q[0][2] * (q[1][0] * q[2][1] - q[1][1] * q[2][0]);
  };
  const double d = det(a);
  for (int k = 0; k < 3; ++k)
  {
    double ak[3][3];
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        ak[i][j] = j == k ? b[i] : a[i][j];
      }
    }
    EXPECT_NEAR(x[k], det(ak) / d, 1e-12) << k;
  }
}

TEST(ConjugateGradients, ReportsTheBreakdownOfAnIndefiniteMatrix)
{
  // D - G = [[1, -2], [-2, 1]]: eigenvalues -1 and 3. Rows of F summing to 2 / rho: no
  // physical enclosure, and CG's first step meets p.Ap < 0.
  const sr::StoredMatrix m =
    srtest::sparseFromDense(2, { 0.0f, 2.0f, 2.0f, 0.0f }, std::vector<float>(4, 0.0f));
  sr::SymmetricSystem sys{ m, { 1.0, 1.0 }, { 1, 1 } };
  std::vector<double> b = { 1, 1 }, x(2, 0.0);
  bool brokeDown = false;
  const int steps = sr::conjugateGradients(
    sys, b, x, 50, [](int, const std::vector<double>&) { return false; }, &brokeDown);
  EXPECT_TRUE(brokeDown);
  EXPECT_EQ(steps, 0);
  EXPECT_EQ(x[0], 0.0); // stopped where it was
  EXPECT_EQ(x[1], 0.0);
}
