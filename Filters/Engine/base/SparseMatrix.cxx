#include "base/SparseMatrix.h"

#include <algorithm>
#include <cstring>

namespace sr
{

bool isStoredEntry(float value, float error)
{
  // Bit patterns, not ==: a -0.0f is kept, so that rebuilding the dense matrix gives
  // back every bit of it.
  std::uint32_t v, e;
  std::memcpy(&v, &value, sizeof v);
  std::memcpy(&e, &error, sizeof e);
  return (v | e) != 0;
}

void SparseRow::add(std::size_t j, float v, float e)
{
  if (isStoredEntry(v, e))
  {
    column.push_back(static_cast<std::uint32_t>(j));
    value.push_back(v);
    error.push_back(e);
  }
}

void SparseRow::clear()
{
  column.clear();
  value.clear();
  error.clear();
}

void SparseRow::shrink()
{
  column.shrink_to_fit();
  value.shrink_to_fit();
  error.shrink_to_fit();
}

void SparseRow::release()
{
  std::vector<std::uint32_t>().swap(column);
  std::vector<float>().swap(value);
  std::vector<float>().swap(error);
}

SparseMatrix SparseMatrix::zero(std::size_t n)
{
  SparseMatrix m;
  m.n = n;
  m.rowStart.assign(n > 0 ? n + 1 : 0, 0);
  return m;
}

std::size_t SparseMatrix::find(std::size_t i, std::size_t j) const
{
  const auto first = column.begin() + static_cast<std::ptrdiff_t>(rowStart[i]);
  const auto last = column.begin() + static_cast<std::ptrdiff_t>(rowStart[i + 1]);
  const auto found = std::lower_bound(first, last, static_cast<std::uint32_t>(j));
  return found != last && *found == j ? static_cast<std::size_t>(found - column.begin()) : entries();
}

float SparseMatrix::at(std::size_t i, std::size_t j) const
{
  const std::size_t k = find(i, j);
  return k < entries() ? value[k] : 0.0f;
}

float SparseMatrix::errorAt(std::size_t i, std::size_t j) const
{
  const std::size_t k = find(i, j);
  return k < entries() && hasErrors() ? error[k] : 0.0f;
}

void SparseMatrix::denseRow(std::size_t i, std::vector<float>& dense) const
{
  dense.assign(n, 0.0f);
  for (std::size_t k = rowStart[i]; k < rowStart[i + 1]; ++k)
  {
    dense[column[k]] = value[k];
  }
}

void SparseMatrix::appendRow(const SparseRow& row, bool withErrors)
{
  if (rowStart.empty())
  {
    rowStart.push_back(0);
  }
  column.insert(column.end(), row.column.begin(), row.column.end());
  value.insert(value.end(), row.value.begin(), row.value.end());
  if (withErrors)
  {
    error.insert(error.end(), row.error.begin(), row.error.end());
  }
  rowStart.push_back(column.size());
}

std::size_t SparseMatrix::bytes() const
{
  return rowStart.capacity() * sizeof(std::size_t) + column.capacity() * sizeof(std::uint32_t) +
    (value.capacity() + error.capacity()) * sizeof(float);
}

std::size_t sparseMatrixBytes(std::size_t entries, std::size_t n)
{
  return (n + 1) * sizeof(std::size_t) + entries * (sizeof(std::uint32_t) + 2 * sizeof(float));
}

SparseMatrix symmetricFromUpper(std::vector<SparseRow>& upper)
{
  const std::size_t n = upper.size();
  SparseMatrix m = SparseMatrix::zero(n);
  // Row i holds its mirrored entries (from rows k < i) first, then its own upper ones.
  std::vector<std::size_t> lower(n, 0);
  for (const SparseRow& row : upper)
  {
    for (const std::uint32_t j : row.column)
    {
      ++lower[j];
    }
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    m.rowStart[i + 1] = m.rowStart[i] + lower[i] + upper[i].size();
  }
  const std::size_t total = n > 0 ? m.rowStart[n] : 0;
  m.column.resize(total);
  m.value.resize(total);
  m.error.resize(total);
  // Next free slot of each row's mirrored part: filled by rows k in ascending order, so
  // that the columns come out ascending.
  std::vector<std::size_t> next(m.rowStart.begin(), m.rowStart.end() - (n > 0 ? 1 : 0));
  for (std::size_t k = 0; k < n; ++k)
  {
    SparseRow& row = upper[k];
    std::size_t own = m.rowStart[k] + lower[k];
    for (std::size_t e = 0; e < row.size(); ++e)
    {
      const std::size_t j = row.column[e];
      m.column[own] = row.column[e];
      m.value[own] = row.value[e];
      m.error[own] = row.error[e];
      ++own;
      const std::size_t mirror = next[j]++;
      m.column[mirror] = static_cast<std::uint32_t>(k);
      m.value[mirror] = row.value[e];
      m.error[mirror] = row.error[e];
    }
    row.release();
  }
  return m;
}

SparseMatrix transposed(const SparseMatrix& m)
{
  SparseMatrix t = SparseMatrix::zero(m.n);
  for (const std::uint32_t j : m.column)
  {
    ++t.rowStart[j + 1];
  }
  for (std::size_t i = 0; i < m.n; ++i)
  {
    t.rowStart[i + 1] += t.rowStart[i];
  }
  t.column.resize(m.entries());
  t.value.resize(m.entries());
  t.error.resize(m.hasErrors() ? m.entries() : 0);
  std::vector<std::size_t> next(t.rowStart.begin(), t.rowStart.end() - (m.n > 0 ? 1 : 0));
  for (std::size_t i = 0; i < m.n; ++i)
  {
    for (std::size_t k = m.rowBegin(i); k < m.rowEnd(i); ++k)
    {
      const std::size_t slot = next[m.column[k]]++;
      t.column[slot] = static_cast<std::uint32_t>(i);
      t.value[slot] = m.value[k];
      if (m.hasErrors())
      {
        t.error[slot] = m.error[k];
      }
    }
  }
  return t;
}

} // namespace sr
