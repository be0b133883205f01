#include "output/FormFactorExport.h"

#include "base/ReplaceFile.h"
#include "scene/Scene.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <locale>
#include <stdexcept>
#include <unordered_map>


#ifndef SHAFTRADIOSITY_VERSION
#define SHAFTRADIOSITY_VERSION "0"
#endif

namespace sr
{
namespace
{

// 9 significant digits: a float (the stored matrix's type) survives the round trip.
constexpr int Digits = 9;

// Writes a text file through a checked stream (any failure throws, so replaceFile never
// leaves a truncated file), with "C" numbers whatever the process's locale (a decimal
// comma would break readers) at full precision.
template <typename Body>
bool writeText(const std::string& fileName, const std::string& failurePrefix, Body body,
  std::string& error)
{
  return replaceFile(fileName, failurePrefix, [&](const std::string& temporary) {
    std::ofstream out;
    out.exceptions(std::ios::failbit | std::ios::badbit);
    out.open(temporary, std::ios::out | std::ios::trunc);
    out.imbue(std::locale::classic());
    out << std::setprecision(Digits);
    body(static_cast<std::ostream&>(out));
    out.flush();
    out.close();
  }, error);
}

double viewFactor(const FormFactorPatches& p, float areaFactor, std::size_t i)
{
  return double(areaFactor) / p.area[i];
}

// View3D's header line: the fields sscanf("%s %s %d %d %d %d") reads, blank-padded to 30
// characters as SaveVF pads it. Its readers fgets at most 34 characters of it.
std::string view3DHeader(std::size_t n, bool enclosure)
{
  std::string header = std::string("ShaftRadiosity ") + SHAFTRADIOSITY_VERSION + " 0 " +
    (enclosure ? "1" : "0") + " 0 " + std::to_string(n);
  if (header.size() < 30)
  {
    header.append(30 - header.size(), ' ');
  }
  if (header.size() > 33)
  {
    throw std::runtime_error("too many patches for View3D's 34-character header line");
  }
  return header + "\n";
}

void writeView3D(std::ostream& out, const FormFactorPatches& p, const SparseMatrix& G,
  bool enclosure)
{
  const std::size_t n = p.area.size();
  out << view3DHeader(n, enclosure);
  for (std::size_t i = 0; i < n; ++i)
  {
    out << (i ? " " : "") << p.area[i];
  }
  out << "\n";
  for (std::size_t i = 0; i < n; ++i)
  {
    // Every column printed, the ones the row leaves out as zeros.
    std::size_t k = G.rowBegin(i);
    for (std::size_t j = 0; j < n; ++j)
    {
      const bool stored = k < G.rowEnd(i) && G.column[k] == j;
      out << (j ? " " : "") << viewFactor(p, stored ? G.value[k] : 0.0f, i);
      k += stored ? 1 : 0;
    }
    out << "\n";
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    out << (i ? " " : "") << p.emissivity[i];
  }
  out << "\n";
}

void writeMatrixMarket(std::ostream& out, const FormFactorPatches& p, const SparseMatrix& G,
  bool enclosure)
{
  const std::size_t n = p.area.size();
  // An entry kept for its error alone has a zero value: not written.
  std::size_t nonZero = 0;
  for (const float g : G.value)
  {
    nonZero += g != 0.0f ? 1 : 0;
  }
  out << "%%MatrixMarket matrix coordinate real general\n"
      << "% ShaftRadiosity " << SHAFTRADIOSITY_VERSION << " view factors: entry (i, j) = "
      << "F(i -> j), the fraction of the energy leaving patch i that arrives at patch j\n"
      << "% reciprocity A_i F(i -> j) = A_j F(j -> i); rows sum to 1 in a closed scene\n"
      << "% patches 1.." << n << ": one per input polygon of non-zero area, in cell order\n"
      << "% emissivity = 1 - reflectance (mean over the colour channels)\n"
      << "% enclosure " << (enclosure ? 1 : 0) << "\n"
      << "% columns of the patch lines: patch cell area emissivity\n";
  for (std::size_t i = 0; i < n; ++i)
  {
    out << "% patch " << i + 1 << " " << p.cell[i] << " " << p.area[i] << " "
        << p.emissivity[i] << "\n";
  }
  out << n << " " << n << " " << nonZero << "\n";
  for (std::size_t i = 0; i < n; ++i)
  {
    for (std::size_t k = G.rowBegin(i); k < G.rowEnd(i); ++k)
    {
      if (G.value[k] != 0.0f)
      {
        out << i + 1 << " " << G.column[k] + 1 << " " << viewFactor(p, G.value[k], i) << "\n";
      }
    }
  }
}

std::string checkInput(const FormFactorPatches& p, const SparseMatrix& G)
{
  const std::size_t n = p.area.size();
  if (n == 0)
  {
    return "no patches";
  }
  if (p.emissivity.size() != n || p.cell.size() != n || G.n != n || G.rowStart.size() != n + 1)
  {
    return "the matrix and the patch lists differ in size";
  }
  for (const double a : p.area)
  {
    if (!(a > 0) || !std::isfinite(a))
    {
      return "a patch area is not positive and finite";
    }
  }
  return {};
}

} // namespace

FormFactorPatches formFactorPatches(const Scene& scene, std::int64_t firstCell)
{
  FormFactorPatches p;
  const int channels = scene.channels();
  for (std::size_t k = 0; k < scene.patches().size(); ++k)
  {
    const Patch& patch = scene.patches()[k];
    if (patch.obstruction)
    {
      continue;
    }
    double reflectance = 0;
    for (int c = 0; c < channels; ++c)
    {
      reflectance += patch.reflectance[c];
    }
    p.area.push_back(patch.area);
    p.emissivity.push_back(1.0 - reflectance / channels);
    p.cell.push_back(firstCell + patch.inputCell);
    p.patch.push_back(static_cast<int>(k));
  }
  return p;
}

SparseMatrix exportedSubmatrix(const FormFactorPatches& patches, const SparseMatrix& areaFormFactors)
{
  // Exported patches come in the scene's order, so the columns kept stay ascending.
  std::vector<std::int64_t> exported(areaFormFactors.n, -1);
  for (std::size_t k = 0; k < patches.patch.size(); ++k)
  {
    exported[static_cast<std::size_t>(patches.patch[k])] = static_cast<std::int64_t>(k);
  }
  SparseMatrix out;
  out.n = patches.patch.size();
  SparseRow row;
  for (const int i : patches.patch)
  {
    row.column.clear();
    row.value.clear();
    row.error.clear();
    for (std::size_t k = areaFormFactors.rowBegin(i); k < areaFormFactors.rowEnd(i); ++k)
    {
      const std::int64_t j = exported[areaFormFactors.column[k]];
      if (j >= 0)
      {
        row.add(static_cast<std::size_t>(j), areaFormFactors.value[k], 0.0f);
      }
    }
    out.appendRow(row, /*withErrors=*/false);
  }
  return out;
}

namespace
{

// Group g's row: the sum of its members' rows (members in ascending order, each over
// its entries in ascending column order: for every sum the order a dense n x n loop
// adds in, so the floats come out the same), columns merged by group. `sum` is a scratch
// row of m zeros on entry and on return.
void groupRow(const SparseMatrix& G, const std::vector<std::size_t>& members,
  const std::vector<std::size_t>& groupOf, std::vector<float>& sum, SparseRow& row)
{
  std::vector<std::size_t> touched;
  for (const std::size_t i : members)
  {
    for (std::size_t k = G.rowBegin(i); k < G.rowEnd(i); ++k)
    {
      const std::size_t g = groupOf[G.column[k]];
      if (!isStoredEntry(sum[g], 0.0f))
      {
        touched.push_back(g);
      }
      sum[g] += G.value[k];
    }
  }
  std::sort(touched.begin(), touched.end());
  touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
  row.column.clear();
  row.value.clear();
  row.error.clear();
  for (const std::size_t g : touched)
  {
    row.add(g, sum[g], 0.0f);
    sum[g] = 0.0f;
  }
}

} // namespace

void groupPatches(const std::vector<std::int64_t>& group, FormFactorPatches& patches,
  SparseMatrix& areaFormFactors)
{
  const std::size_t n = patches.area.size();
  std::vector<std::size_t> row(n);
  std::unordered_map<std::int64_t, std::size_t> rowOfGroup;
  FormFactorPatches out;
  for (std::size_t k = 0; k < n; ++k)
  {
    const auto [found, added] = rowOfGroup.emplace(group[k], rowOfGroup.size());
    row[k] = found->second;
    if (added)
    {
      out.area.push_back(0);
      out.emissivity.push_back(0);
      out.cell.push_back(patches.cell[k]);
      out.patch.push_back(patches.patch[k]);
    }
    out.area[row[k]] += patches.area[k];
    out.emissivity[row[k]] += patches.area[k] * patches.emissivity[k];
  }
  const std::size_t m = rowOfGroup.size();
  const bool errors = patches.rowSumError.size() == n;
  if (errors)
  {
    // A_g e_g = sum of A_k e_k: the group's row is the sum of its members' rows.
    out.rowSumError.assign(m, 0.0);
    for (std::size_t k = 0; k < n; ++k)
    {
      double& e = out.rowSumError[row[k]];
      e = e < 0 || patches.rowSumError[k] < 0 ? -1.0 : e + patches.area[k] * patches.rowSumError[k];
    }
  }
  for (std::size_t g = 0; g < m; ++g)
  {
    out.emissivity[g] /= out.area[g];
    if (errors && out.rowSumError[g] >= 0)
    {
      out.rowSumError[g] /= out.area[g];
    }
  }
  std::vector<std::vector<std::size_t>> members(m);
  for (std::size_t k = 0; k < n; ++k)
  {
    members[row[k]].push_back(k);
  }
  SparseMatrix sums;
  sums.n = m;
  std::vector<float> scratch(m, 0.0f);
  SparseRow merged;
  for (std::size_t g = 0; g < m; ++g)
  {
    groupRow(areaFormFactors, members[g], row, scratch, merged);
    sums.appendRow(merged, /*withErrors=*/false);
  }
  areaFormFactors = std::move(sums);
  patches = std::move(out);
}

FormFactorFormat resolveFormFactorFormat(FormFactorFormat format, const std::string& fileName)
{
  if (format != FormFactorFormat::Automatic)
  {
    return format;
  }
  std::string extension = std::filesystem::path(fileName).extension().string();
  for (char& c : extension)
  {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return extension == ".mtx" ? FormFactorFormat::MatrixMarket : FormFactorFormat::View3DText;
}

std::string checkFormFactorFileName(const std::string& fileName)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path folder = fs::path(fileName).parent_path();
  if (folder.empty())
  {
    folder = ".";
  }
  if (!fs::is_directory(folder, ec))
  {
    return "the folder of " + fileName + " does not exist";
  }
  if (fs::is_directory(fs::path(fileName), ec))
  {
    return fileName + " is a folder";
  }
  return {};
}

bool writeFormFactors(const std::string& fileName, FormFactorFormat format,
  const FormFactorPatches& patches, const SparseMatrix& areaFormFactors, bool enclosure,
  std::string& error)
{
  error = checkInput(patches, areaFormFactors);
  if (error.empty())
  {
    error = checkFormFactorFileName(fileName);
  }
  if (!error.empty())
  {
    error = "cannot write form factors to " + fileName + ": " + error;
    return false;
  }
  format = resolveFormFactorFormat(format, fileName);
  return writeText(fileName, "cannot write form factors to ", [&](std::ostream& out) {
    if (format == FormFactorFormat::MatrixMarket)
    {
      writeMatrixMarket(out, patches, areaFormFactors, enclosure);
    }
    else
    {
      writeView3D(out, patches, areaFormFactors, enclosure);
    }
  }, error);
}

bool writeRowTable(const std::string& fileName, const FormFactorPatches& patches,
  const SparseMatrix& areaFormFactors, std::string& error)
{
  error = checkInput(patches, areaFormFactors);
  if (!error.empty())
  {
    error = "cannot write the row table " + fileName + ": " + error;
    return false;
  }
  const std::size_t n = patches.area.size();
  return writeText(fileName, "cannot write the row table ", [&](std::ostream& out) {
    out << "row,cell,area,emissivity,row_sum,sky,row_sum_error\n";
    for (std::size_t i = 0; i < n; ++i)
    {
      double sum = 0;
      for (std::size_t k = areaFormFactors.rowBegin(i); k < areaFormFactors.rowEnd(i); ++k)
      {
        sum += areaFormFactors.value[k];
      }
      sum /= patches.area[i];
      const double sumError = i < patches.rowSumError.size() ? patches.rowSumError[i] : -1.0;
      out << i + 1 << ',' << patches.cell[i] << ',' << patches.area[i] << ','
          << patches.emissivity[i] << ',' << sum << ',' << std::max(0.0, 1 - sum) << ','
          << sumError << '\n';
    }
  }, error);
}

} // namespace sr
