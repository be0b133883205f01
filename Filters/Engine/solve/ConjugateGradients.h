// ConjugateGradients: the gathering solver's linear algebra: the stored symmetric matrix
// A_i F_ij and conjugate gradients on (D - G) x = b with D = A / rho. A file of its own so
// that the iteration, and its breakdown on a matrix that is not positive definite, are
// tested on systems made by hand.
#pragma once

#include "base/SparseMatrix.h"

#include <cstddef>
#include <functional>
#include <vector>

namespace sr
{

// The stored transport of the gathering solver: entry (i, j) = A_i F(i -> j), symmetric by
// reciprocity (one integral per unordered pair), with its error estimate beside it; the
// entries that are not zero, by rows.
using StoredMatrix = SparseMatrix;

// Solves (D - G_UU) x = b by conjugate gradients with the Jacobi preconditioner, where
// D = A / rho and U the patches of non-zero reflectance (the others are fixed at their
// emission and enter b). The matrix is symmetric, and positive definite while rows sum
// to at most 1 < 1 / rho, so CG converges in about sqrt(1 / (1 - rho)) steps where
// Jacobi or Gauss-Seidel need 1 / (1 - rho).
struct SymmetricSystem
{
  const StoredMatrix& m;
  std::vector<double> diagonal; ///< A_i / rho_i, 0 outside U
  std::vector<char> unknown;

  void apply(const std::vector<double>& x, std::vector<double>& y) const
  {
    const std::size_t n = m.n;
    for (std::size_t i = 0; i < n; ++i)
    {
      if (!unknown[i])
      {
        y[i] = 0;
        continue;
      }
      // Ascending columns, as a dense row would be summed: the zeros left out add nothing.
      double s = 0;
      for (std::size_t k = m.rowBegin(i); k < m.rowEnd(i); ++k)
      {
        s += double(m.value[k]) * x[m.column[k]];
      }
      y[i] = diagonal[i] * x[i] - s;
    }
  }
};

// Returns the iterations taken; x holds the start on entry (0 outside U). A breakdown
// (p.Ap not positive: the matrix is not positive definite, rows summing above 1 / rho)
// stops where it is and sets `brokeDown`, for the caller to say so.
int conjugateGradients(const SymmetricSystem& sys, const std::vector<double>& b,
  std::vector<double>& x, int limit, const std::function<bool(int, const std::vector<double>&)>& done,
  bool* brokeDown = nullptr);

} // namespace sr
