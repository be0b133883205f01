// The form-factor export (FormFactorExport.h): the two file layouts read back by an
// independent parser here, the format chosen by extension, a write that fails part way
// (file size limit) leaving the earlier file and no temporary, and the matrix the solve
// keeps: the gathering solver's and progressive refinement's agree, are symmetric, sum
// to the solve's own row sums, and give the closed-form factor of two facing squares.
#include "base/Executor.h"
#include "output/FormFactorExport.h"
#include "output/FormFactorImport.h"
#include "Radiosity.h"
#include "scene/SceneLibrary.h"
#include "UnitTestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace
{

namespace fs = std::filesystem;

// Three patches of different areas (so a transposed write shows) and a symmetric G.
struct Table
{
  sr::FormFactorPatches patches;
  std::vector<float> G; ///< row-major, 3 x 3
  sr::SparseMatrix rows() const { return srtest::sparseFromDense(patches.area.size(), G); }
};

Table smallTable()
{
  Table t;
  t.patches.area = { 1.0, 2.0, 4.0 };
  t.patches.emissivity = { 0.5, 0.25, 1.0 };
  t.patches.cell = { 3, 4, 7 };
  // A_i F_ij, symmetric; F_00 = 0 (a flat patch), one pair (1, 2) that does not see.
  t.G = { 0.0f, 0.3f, 0.6f, 0.3f, 0.0f, 0.0f, 0.6f, 0.0f, 1.0f };
  return t;
}

fs::path scratchFolder(const std::string& name)
{
  const fs::path folder = fs::temp_directory_path() /
    ("sr_ffexport_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

std::string readAll(const fs::path& path)
{
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The files a folder holds, by name.
std::vector<std::string> listing(const fs::path& folder)
{
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(folder))
  {
    names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

} // namespace

TEST(FormFactorExport, View3DTextLayout)
{
  const fs::path folder = scratchFolder("v3d");
  const Table t = smallTable();
  std::string error;
  const fs::path path = folder / "factors.txt";
  ASSERT_TRUE(sr::writeFormFactors(path.string(), sr::FormFactorFormat::Automatic, t.patches,
    t.rows(), /*enclosure=*/true, error)) << error;
  const std::string text = readAll(path);
  // The header as View3D's SaveVF pads it: 30 characters and a newline.
  const std::string header = text.substr(0, text.find('\n'));
  EXPECT_EQ(header.size(), 30u) << "'" << header << "'";
  std::istringstream in(text);
  std::string program, version;
  int format = -1, encl = -1, didemit = -1, n = -1;
  in >> program >> version >> format >> encl >> didemit >> n;
  EXPECT_EQ(program, "ShaftRadiosity");
  EXPECT_EQ(format, 0);
  EXPECT_EQ(encl, 1);
  EXPECT_EQ(didemit, 0);
  ASSERT_EQ(n, 3);
  for (int i = 0; i < n; ++i)
  {
    double a = 0;
    in >> a;
    EXPECT_DOUBLE_EQ(a, t.patches.area[i]);
  }
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      double f = -1;
      in >> f;
      // Row i is from patch i: F_ij = G_ij / A_i (9 digits).
      EXPECT_NEAR(f, double(t.G[i * n + j]) / t.patches.area[i], 1e-8) << i << " " << j;
    }
  }
  for (int i = 0; i < n; ++i)
  {
    double e = -1;
    in >> e;
    EXPECT_DOUBLE_EQ(e, t.patches.emissivity[i]);
  }
  std::string rest;
  in >> rest;
  EXPECT_TRUE(in.eof() && rest.empty()) << "trailing '" << rest << "'";
  EXPECT_EQ(listing(folder), std::vector<std::string>{ "factors.txt" });
  fs::remove_all(folder);
}

TEST(FormFactorExport, MatrixMarketLayout)
{
  const fs::path folder = scratchFolder("mtx");
  const Table t = smallTable();
  std::string error;
  const fs::path path = folder / "factors.MTX"; // the extension in any case
  ASSERT_TRUE(sr::writeFormFactors(path.string(), sr::FormFactorFormat::Automatic, t.patches,
    t.rows(), /*enclosure=*/false, error)) << error;
  std::istringstream in(readAll(path));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "%%MatrixMarket matrix coordinate real general");
  int patchLines = 0;
  while (std::getline(in, line) && !line.empty() && line[0] == '%')
  {
    if (line.rfind("% patch ", 0) == 0)
    {
      std::istringstream p(line.substr(8));
      long k = 0, cell = 0;
      double area = 0, emissivity = 0;
      p >> k >> cell >> area >> emissivity;
      ASSERT_GE(k, 1);
      ASSERT_LE(k, 3);
      EXPECT_EQ(k, ++patchLines);
      EXPECT_EQ(cell, t.patches.cell[k - 1]);
      EXPECT_DOUBLE_EQ(area, t.patches.area[k - 1]);
      EXPECT_DOUBLE_EQ(emissivity, t.patches.emissivity[k - 1]);
    }
  }
  EXPECT_EQ(patchLines, 3);
  std::istringstream size(line);
  int rows = 0, cols = 0, entries = 0;
  size >> rows >> cols >> entries;
  EXPECT_EQ(rows, 3);
  EXPECT_EQ(cols, 3);
  EXPECT_EQ(entries, 5); // the non-zero G entries only
  std::vector<double> F(9, 0.0);
  for (int k = 0; k < entries; ++k)
  {
    int i = 0, j = 0;
    double f = 0;
    ASSERT_TRUE(in >> i >> j >> f);
    ASSERT_TRUE(i >= 1 && i <= 3 && j >= 1 && j <= 3);
    F[(i - 1) * 3 + (j - 1)] = f;
  }
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      EXPECT_NEAR(F[i * 3 + j], double(t.G[i * 3 + j]) / t.patches.area[i], 1e-8);
    }
  }
  fs::remove_all(folder);
}

TEST(FormFactorExport, FormatFromExtension)
{
  using sr::FormFactorFormat;
  EXPECT_EQ(sr::resolveFormFactorFormat(FormFactorFormat::Automatic, "a/b.mtx"), FormFactorFormat::MatrixMarket);
  EXPECT_EQ(sr::resolveFormFactorFormat(FormFactorFormat::Automatic, "b.Mtx"), FormFactorFormat::MatrixMarket);
  EXPECT_EQ(sr::resolveFormFactorFormat(FormFactorFormat::Automatic, "b.vf"), FormFactorFormat::View3DText);
  EXPECT_EQ(sr::resolveFormFactorFormat(FormFactorFormat::Automatic, "b"), FormFactorFormat::View3DText);
  EXPECT_EQ(sr::resolveFormFactorFormat(FormFactorFormat::View3DText, "b.mtx"), FormFactorFormat::View3DText);
  EXPECT_EQ(sr::resolveFormFactorFormat(FormFactorFormat::MatrixMarket, "b.txt"), FormFactorFormat::MatrixMarket);
}

TEST(FormFactorExport, RefusesBadPathsAndInconsistentInput)
{
  const fs::path folder = scratchFolder("bad");
  Table t = smallTable();
  std::string error;
  EXPECT_FALSE(sr::writeFormFactors((folder / "missing" / "f.mtx").string(),
    sr::FormFactorFormat::Automatic, t.patches, t.rows(), false, error));
  EXPECT_NE(error.find("does not exist"), std::string::npos) << error;
  EXPECT_FALSE(sr::writeFormFactors(folder.string(), sr::FormFactorFormat::Automatic,
    t.patches, t.rows(), false, error));
  EXPECT_NE(error.find("is a folder"), std::string::npos) << error;
  EXPECT_FALSE(sr::writeFormFactors((folder / "f.mtx").string(),
    sr::FormFactorFormat::Automatic, t.patches, srtest::sparseFromDense(2, { 0, 1, 1, 0 }), false, error));
  EXPECT_NE(error.find("size"), std::string::npos) << error;
  EXPECT_TRUE(listing(folder).empty());
  fs::remove_all(folder);
}

// A write that fails part way (the file size limit, as a full disk: SIGXFSZ ignored so
// that write() fails with EFBIG) returns false and leaves the earlier file byte for byte
// and no temporary. In a child process, so the limit does not outlive the test.
TEST(FormFactorExport, FailedWriteLeavesEarlierFile)
{
  const fs::path folder = scratchFolder("fsize");
  const fs::path path = folder / "factors.mtx";
  const Table t = smallTable();
  std::string error;
  ASSERT_TRUE(sr::writeFormFactors(path.string(), sr::FormFactorFormat::Automatic, t.patches,
    t.rows(), false, error)) << error;
  const std::string before = readAll(path);
  // A matrix of 300 patches: tens of KiB of text, past a 4 KiB limit.
  const std::size_t n = 300;
  sr::FormFactorPatches big;
  std::vector<float> G(n * n, 0.001f);
  for (std::size_t i = 0; i < n; ++i)
  {
    big.area.push_back(1.0);
    big.emissivity.push_back(0.5);
    big.cell.push_back(static_cast<std::int64_t>(i));
  }
  for (const bool limited : { true, false })
  {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0)
    {
      std::signal(SIGXFSZ, SIG_IGN);
      if (limited)
      {
        rlimit limit{ 4096, 4096 };
        ::setrlimit(RLIMIT_FSIZE, &limit);
      }
      std::string childError;
      const bool ok = sr::writeFormFactors(path.string(), sr::FormFactorFormat::Automatic, big,
        srtest::sparseFromDense(n, G), false, childError);
      ::_exit(ok ? 0 : 3);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(listing(folder), std::vector<std::string>{ "factors.mtx" }) << "a temporary was left";
    if (limited)
    {
      EXPECT_EQ(WEXITSTATUS(status), 3) << "the limited write did not fail";
      EXPECT_EQ(readAll(path), before) << "the earlier file was changed";
    }
    else
    {
      // The same child without the limit writes: the failure above is the limit's.
      EXPECT_EQ(WEXITSTATUS(status), 0);
      EXPECT_GT(readAll(path).size(), 4096u);
    }
  }
  fs::remove_all(folder);
}

// Two unit squares facing each other at distance 1: F = 0.1998249 (Howell; the shared
// reference analytic.md). The kept matrix holds A_i F_ij.
TEST(FormFactorExport, SolveKeepsAnalyticFactor)
{
  const sr::Scene scene = srtest::buildScene(srtest::goodInput());
  sr::Executor executor;
  sr::RadiosityOptions options;
  EXPECT_EQ(sr::solveRadiosity(scene, options, executor).areaFormFactors.n, 0u)
    << "kept without being asked";
  options.keepFormFactors = true;
  for (const sr::SolverKind solver : { sr::SolverKind::Gathering, sr::SolverKind::ProgressiveRefinement })
  {
    options.solver = solver;
    const sr::RadiosityResult r = sr::solveRadiosity(scene, options, executor);
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_EQ(r.areaFormFactors.n, 2u) << sr::toString(solver);
    const std::vector<float> G = srtest::denseValues(r.areaFormFactors);
    EXPECT_NEAR(G[1], 0.1998249, 2e-4) << sr::toString(solver);
    EXPECT_NEAR(G[2], 0.1998249, 2e-4) << sr::toString(solver);
    EXPECT_EQ(G[0], 0.0f);
    EXPECT_EQ(G[3], 0.0f);
    EXPECT_EQ(r.areaFormFactors.entries(), 2u) << "a zero entry is stored";
  }
}

// A closed furnace with blocked pairs: progressive refinement's matrix (cached shooter
// rows plus the rows it fills in) equals the gathering solver's stored matrix, both are
// symmetric, and each row over its area is the solve's own FormFactorRowSum.
TEST(FormFactorExport, GatheringAndProgressiveKeepTheSameMatrix)
{
  const sr::Scene scene = srtest::buildScene(sr::clutteredFurnace(0.5, 0.01, 2, 3));
  const std::size_t n = scene.patches().size();
  sr::Executor executor;
  sr::RadiosityOptions options;
  options.keepFormFactors = true;
  options.solver = sr::SolverKind::Gathering;
  const sr::RadiosityResult g = sr::solveRadiosity(scene, options, executor);
  options.solver = sr::SolverKind::ProgressiveRefinement;
  const sr::RadiosityResult p = sr::solveRadiosity(scene, options, executor);
  ASSERT_TRUE(g.ok && p.ok) << g.error << p.error;
  ASSERT_EQ(g.areaFormFactors.n, n);
  ASSERT_EQ(p.areaFormFactors.n, n);
  const std::vector<float> gDense = srtest::denseValues(g.areaFormFactors);
  const std::vector<float> pDense = srtest::denseValues(p.areaFormFactors);
  double largest = 0, worstRowSum = 0, worstSymmetry = 0, worstAgreement = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    double sum = 0;
    for (std::size_t j = 0; j < n; ++j)
    {
      const double gij = gDense[i * n + j], pij = pDense[i * n + j];
      largest = std::max(largest, gij);
      sum += gij;
      worstSymmetry = std::max(worstSymmetry, std::fabs(pij - pDense[j * n + i]));
      EXPECT_EQ(gDense[i * n + j], gDense[j * n + i]);
      worstAgreement = std::max(worstAgreement, std::fabs(gij - pij));
    }
    worstRowSum = std::max(worstRowSum, std::fabs(sum / scene.patches()[i].area - g.rowSum[i]));
  }
  std::cout << "  " << n << " patches: |G - G^T| (progressive) " << worstSymmetry
            << ", |G_gathering - G_progressive| " << worstAgreement << " of max " << largest
            << ", row sums off by " << worstRowSum << "\n";
  // float storage: a few units in the last place of the largest entry.
  EXPECT_LT(worstSymmetry, 1e-6 * largest);
  EXPECT_LT(worstAgreement, 1e-6 * largest);
  EXPECT_LT(worstRowSum, 1e-9);
}

// Grouped patches (View3D's surfaces): A F adds over the members, areas add,
// emissivities are area-weighted, and a group keeps its first member's cell.
TEST(FormFactorExport, GroupedPatchesAddUp)
{
  sr::FormFactorPatches p;
  p.area = { 1, 2, 3 };
  p.emissivity = { 0.5, 0.8, 0.2 };
  p.cell = { 10, 11, 12 };
  p.patch = { 0, 1, 2 };
  sr::SparseMatrix rows = srtest::sparseFromDense(3, { 0, 0.1f, 0.2f, 0.1f, 0, 0.4f, 0.2f, 0.4f, 0 });
  sr::groupPatches({ 5, 7, 5 }, p, rows);
  const std::vector<float> G = srtest::denseValues(rows);
  ASSERT_EQ(p.area, (std::vector<double>{ 4, 2 }));
  EXPECT_DOUBLE_EQ(p.emissivity[0], (1 * 0.5 + 3 * 0.2) / 4);
  EXPECT_DOUBLE_EQ(p.emissivity[1], 0.8);
  EXPECT_EQ(p.cell, (std::vector<std::int64_t>{ 10, 11 }));
  ASSERT_EQ(G.size(), 4u);
  EXPECT_FLOAT_EQ(G[0], 0.2f + 0.2f); // the two members' factors to each other
  EXPECT_FLOAT_EQ(G[1], 0.1f + 0.4f);
  EXPECT_FLOAT_EQ(G[2], 0.1f + 0.4f);
  EXPECT_FLOAT_EQ(G[3], 0.0f);
}

// The row sums' errors group as the rows do (A e adds over the members), an unknown
// member makes its group's unknown, and the row table writes them beside the sums.
TEST(FormFactorExport, GroupedRowSumErrorsAndTheRowTable)
{
  sr::FormFactorPatches p;
  p.area = { 1, 2, 3, 1 };
  p.emissivity = { 1, 1, 1, 1 };
  p.cell = { 0, 1, 2, 3 };
  p.patch = { 0, 1, 2, 3 };
  p.rowSumError = { 1e-4, 2e-5, 3e-6, -1 };
  sr::SparseMatrix rows = srtest::sparseFromDense(4, { 0, 0.1f, 0.2f, 0, 0.1f, 0, 0.4f, 0,
    0.2f, 0.4f, 0, 0.3f, 0, 0, 0.3f, 0 });
  sr::groupPatches({ 5, 7, 5, 7 }, p, rows);
  ASSERT_EQ(p.rowSumError.size(), 2u);
  EXPECT_DOUBLE_EQ(p.rowSumError[0], (1 * 1e-4 + 3 * 3e-6) / 4);
  EXPECT_EQ(p.rowSumError[1], -1.0);
  const fs::path folder = scratchFolder("rows");
  const std::string path = (folder / "f.txt.rows.csv").string();
  std::string error;
  ASSERT_TRUE(sr::writeRowTable(path, p, rows, error)) << error;
  std::istringstream table(readAll(path));
  std::string header, first, second;
  std::getline(table, header);
  std::getline(table, first);
  std::getline(table, second);
  EXPECT_EQ(header, "row,cell,area,emissivity,row_sum,sky,row_sum_error");
  EXPECT_EQ(first.substr(first.rfind(',') + 1), "2.725e-05");
  EXPECT_EQ(second.substr(second.rfind(',') + 1), "-1");
  // Patches given no errors: every row's is unknown.
  p.rowSumError.clear();
  ASSERT_TRUE(sr::writeRowTable(path, p, rows, error)) << error;
  const std::string unknown = readAll(path);
  EXPECT_EQ(unknown.substr(unknown.size() - 4), ",-1\n");
  fs::remove_all(folder);
}

// A file this engine wrote reads back as the matrix it holds, for the mesh it was written
// for; anything else is refused with its line.
TEST(FormFactorExport, AFileReadsBackForItsMeshOnly)
{
  const fs::path folder = scratchFolder("import");
  const sr::Scene scene = srtest::buildScene(srtest::goodInput());
  sr::Executor executor;
  sr::RadiosityOptions options;
  options.solver = sr::SolverKind::Gathering;
  options.keepFormFactors = true;
  const sr::RadiosityResult r = sr::solveRadiosity(scene, options, executor);
  ASSERT_TRUE(r.ok) << r.error;
  const sr::FormFactorPatches patches = sr::formFactorPatches(scene, 0);
  const std::string path = (folder / "pair.mtx").string();
  std::string error;
  ASSERT_TRUE(sr::writeFormFactors(path, sr::FormFactorFormat::Automatic, patches, r.areaFormFactors, false, error));
  const auto kept = sr::readFormFactors(path, scene, patches, 42, error);
  ASSERT_TRUE(kept) << error;
  EXPECT_EQ(kept->fingerprint, 42u);
  const std::vector<float> read = srtest::denseValues(kept->areaFactors);
  const std::vector<float> written = srtest::denseValues(r.areaFormFactors);
  ASSERT_EQ(read.size(), 4u);
  for (int k = 0; k < 4; ++k)
  {
    EXPECT_NEAR(read[k], written[k], 1e-7 * written[1]) << k;
  }
  const std::string text = readAll(path);
  auto refused = [&](const std::string& content, const std::string& says) {
    const std::string bad = (folder / "bad.mtx").string();
    std::ofstream(bad) << content;
    std::string why;
    EXPECT_FALSE(sr::readFormFactors(bad, scene, patches, 0, why)) << says;
    EXPECT_NE(why.find(says), std::string::npos) << why;
  };
  refused("%%MatrixMarket matrix array real general\n", "line 1: not a Matrix Market");
  std::string otherArea = text;
  otherArea.replace(otherArea.find("% patch 2 1 1"), 13, "% patch 2 1 2");
  refused(otherArea, "another mesh");
  refused(text + "3 1 0.5\n", "within the matrix");
  EXPECT_FALSE(sr::readFormFactors((folder / "none.mtx").string(), scene, patches, 0, error));
  fs::remove_all(folder);
}
