// SparseMatrix: a square matrix of floats kept by rows, only the entries that are not
// zero (compressed sparse rows), each with an error beside it. The form-factor matrix
// A_i F_ij of a large scene is mostly zero (pairs facing away, pairs blocked), so that a
// dense copy would cost memory for nothing.
//
// An entry is left out only where its value and its error are both +0.0f, bit for bit:
// the dense matrix rebuilt from the rows is then exactly the one a dense store would have
// held, and a sum over a row's entries in ascending column order is exactly the dense
// sum (adding +0 changes nothing).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace sr
{

/// Whether a (value, error) pair is stored: anything but two +0.0f.
bool isStoredEntry(float value, float error);

/// One row as it is produced: its entries in ascending column order.
struct SparseRow
{
  std::vector<std::uint32_t> column;
  std::vector<float> value;
  std::vector<float> error;

  /// Appends (j, value, error) unless it is a zero entry; j must exceed the last column.
  void add(std::size_t j, float v, float e);
  std::size_t size() const { return column.size(); }
  /// Empties the row, keeping its memory for the next.
  void clear();
  /// Gives back what the vectors hold beyond their entries (they grow by doubling).
  void shrink();
  /// Frees the row's memory (clear() alone keeps it).
  void release();
};

struct SparseMatrix
{
  std::size_t n = 0;                 ///< rows and columns
  std::vector<std::size_t> rowStart; ///< n + 1 offsets into the arrays below (empty when n = 0)
  std::vector<std::uint32_t> column; ///< ascending within a row
  std::vector<float> value;
  std::vector<float> error;          ///< beside each value, or empty: no errors kept

  /// An n x n matrix of no entries.
  static SparseMatrix zero(std::size_t n);

  bool hasErrors() const { return !error.empty(); }
  std::size_t entries() const { return column.size(); }
  std::size_t rowBegin(std::size_t i) const { return rowStart[i]; }
  std::size_t rowEnd(std::size_t i) const { return rowStart[i + 1]; }
  /// Entry (i, j), 0 where none is stored (a binary search in row i).
  float at(std::size_t i, std::size_t j) const;
  float errorAt(std::size_t i, std::size_t j) const;
  /// Row i written out whole into `dense` (n floats, zeros where nothing is stored).
  void denseRow(std::size_t i, std::vector<float>& dense) const;
  /// Appends the next row to a matrix grown from a default one (rows in order, 0
  /// first, n set beforehand), with its errors or without.
  void appendRow(const SparseRow& row, bool withErrors);
  /// Memory held by the arrays, in bytes.
  std::size_t bytes() const;

private:
  /// Where entry (i, j) is stored, or `entries()` where it is not.
  std::size_t find(std::size_t i, std::size_t j) const;
};

/// Bytes of a matrix with `entries` stored entries over `n` rows, errors included.
std::size_t sparseMatrixBytes(std::size_t entries, std::size_t n);

/// The symmetric matrix whose upper triangle (columns above the diagonal) is `upper`,
/// one row each, the lower triangle its mirror; each row of `upper` is freed once
/// used. Errors are mirrored with the values.
SparseMatrix symmetricFromUpper(std::vector<SparseRow>& upper);

/// The transpose (errors with it, where kept).
SparseMatrix transposed(const SparseMatrix& m);

} // namespace sr
