#include "output/FormFactorImport.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <locale>
#include <sstream>

namespace sr
{
namespace
{

// The header's patch lines, checked against the scene's exported patches.
bool readPatchLine(const std::string& line, std::size_t& seen, const FormFactorPatches& patches,
  std::string& error)
{
  std::istringstream in(line.substr(8)); // after "% patch "
  in.imbue(std::locale::classic());
  std::size_t k = 0;
  long long cell = 0;
  double area = 0;
  if (!(in >> k >> cell >> area) || k != seen + 1)
  {
    error = "a patch line out of order or unreadable";
    return false;
  }
  if (k > patches.area.size() || cell != patches.cell[k - 1] ||
    !(std::fabs(area - patches.area[k - 1]) <= 1e-6 * patches.area[k - 1]))
  {
    error = "patch " + std::to_string(k) + " is not this mesh's (cell " + std::to_string(cell) +
      ", area " + std::to_string(area) + "): the file was computed for another mesh";
    return false;
  }
  seen = k;
  return true;
}

// An entry of the file, in the scene's patch numbers.
struct Entry
{
  std::size_t row, column;
  double areaFactor; ///< A_i F(i -> j)
};

// One entry "i j F" of the exported patches' matrix.
bool readEntry(const std::string& line, std::size_t m, const FormFactorPatches& patches,
  std::vector<Entry>& entries, std::string& error)
{
  std::istringstream in(line);
  in.imbue(std::locale::classic());
  std::size_t i = 0, j = 0;
  double f = 0;
  if (!(in >> i >> j >> f) || i < 1 || j < 1 || i > m || j > m || !std::isfinite(f) || f < 0)
  {
    error = "an entry is not \"row column factor\" within the matrix";
    return false;
  }
  const std::size_t a = static_cast<std::size_t>(patches.patch[i - 1]);
  const std::size_t b = static_cast<std::size_t>(patches.patch[j - 1]);
  entries.push_back({ a, b, patches.area[i - 1] * f });
  return true;
}

// The entries as rows of the whole scene's matrix: sorted by row and column, the last
// of an entry given twice winning (as a later line overwrites an earlier one).
SparseMatrix toRows(std::vector<Entry>& entries, std::size_t n)
{
  std::stable_sort(entries.begin(), entries.end(), [](const Entry& x, const Entry& y) {
    return x.row != y.row ? x.row < y.row : x.column < y.column;
  });
  SparseMatrix m;
  m.n = n;
  SparseRow row;
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    row.column.clear();
    row.value.clear();
    row.error.clear();
    for (; k < entries.size() && entries[k].row == i; ++k)
    {
      const bool repeated = k + 1 < entries.size() && entries[k + 1].row == i &&
        entries[k + 1].column == entries[k].column;
      const double g = entries[k].areaFactor;
      if (!repeated)
      {
        row.add(entries[k].column, static_cast<float>(g), static_cast<float>(6.0e-8 * g));
      }
    }
    m.appendRow(row, /*withErrors=*/true);
  }
  return m;
}

} // namespace

std::shared_ptr<const KeptMatrix> readFormFactors(const std::string& fileName, const Scene& scene,
  const FormFactorPatches& patches, std::uint64_t fingerprint, std::string& error)
{
  std::ifstream file(fileName);
  if (!file)
  {
    error = "cannot open " + fileName;
    return nullptr;
  }
  const std::size_t n = scene.patches().size(), m = patches.area.size();
  auto kept = std::make_shared<KeptMatrix>();
  kept->fingerprint = fingerprint;
  std::vector<Entry> entries;
  std::string line;
  std::size_t number = 0, seen = 0;
  bool sized = false;
  while (std::getline(file, line))
  {
    ++number;
    bool ok = true;
    if (number == 1)
    {
      ok = line.rfind("%%MatrixMarket matrix coordinate real general", 0) == 0;
      error = ok ? "" : "not a Matrix Market coordinate file";
    }
    else if (line.rfind("% patch ", 0) == 0)
    {
      ok = readPatchLine(line, seen, patches, error);
    }
    else if (!line.empty() && line[0] == '%')
    {
      continue;
    }
    else if (!sized)
    {
      std::istringstream in(line);
      std::size_t rows = 0, columns = 0;
      ok = (in >> rows >> columns) && rows == m && columns == m && seen == m;
      error = ok ? "" : "the file has " + std::to_string(rows) + " rows and " +
          std::to_string(seen) + " patch lines where this mesh exports " + std::to_string(m);
      sized = true;
    }
    else
    {
      ok = readEntry(line, m, patches, entries, error);
    }
    if (!ok)
    {
      error = fileName + ", line " + std::to_string(number) + ": " + error;
      return nullptr;
    }
  }
  if (!sized)
  {
    error = fileName + ": no matrix in it";
    return nullptr;
  }
  kept->areaFactors = toRows(entries, n);
  return kept;
}

} // namespace sr
