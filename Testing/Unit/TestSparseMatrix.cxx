// The sparse form-factor matrix (base/SparseMatrix.h) against dense references the tests
// build themselves: its mirroring and transposing by hand, the gathering solver's stored
// matrix against every pair integrated here into an n x n array, the same rows whatever
// the thread count, and the exported files byte for byte what a plain dense writer
// prints.
#include "base/Executor.h"
#include "base/SparseMatrix.h"
#include "output/FormFactorExport.h"
#include "Radiosity.h"
#include "scene/SceneLibrary.h"
#include "solve/StoredMatrixBuild.h"
#include "transport/PairScratch.h"
#include "transport/Transport.h"
#include "transport/TransportOptions.h"
#include "UnitTestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <locale>
#include <random>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace
{

namespace fs = std::filesystem;

// Bit for bit, so that a -0.0f against a +0.0f shows.
bool sameBits(const std::vector<float>& a, const std::vector<float>& b)
{
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0);
}

bool sameRows(const sr::SparseMatrix& a, const sr::SparseMatrix& b)
{
  return a.n == b.n && a.rowStart == b.rowStart && a.column == b.column && sameBits(a.value, b.value) &&
    sameBits(a.error, b.error);
}

// The errors of `m` as n x n floats, zeros where nothing is stored.
std::vector<float> denseErrors(const sr::SparseMatrix& m)
{
  std::vector<float> dense(m.n * m.n, 0.0f);
  for (std::size_t i = 0; i < m.n; ++i)
  {
    for (std::size_t k = m.rowStart[i]; k < m.rowStart[i + 1]; ++k)
    {
      dense[i * m.n + m.column[k]] = m.error[k];
    }
  }
  return dense;
}

// Every row's columns strictly ascending and no entry that is +0.0f in value and error.
void expectWellFormed(const sr::SparseMatrix& m)
{
  ASSERT_EQ(m.rowStart.size(), m.n + 1);
  EXPECT_EQ(m.rowStart.back(), m.entries());
  for (std::size_t i = 0; i < m.n; ++i)
  {
    for (std::size_t k = m.rowStart[i]; k < m.rowStart[i + 1]; ++k)
    {
      EXPECT_LT(m.column[k], m.n);
      if (k > m.rowStart[i])
      {
        EXPECT_LT(m.column[k - 1], m.column[k]) << "row " << i;
      }
      EXPECT_TRUE(sr::isStoredEntry(m.value[k], m.hasErrors() ? m.error[k] : 0.0f))
        << "a zero entry is stored at (" << i << ", " << m.column[k] << ")";
    }
  }
}

// The gathering solver's matrix integrated here pair by pair into dense arrays, as the
// solver defines its entries: g = A_i F(j -> i) over the pair once, mirrored, with the
// error plus the float's rounding.
struct DenseReference
{
  std::size_t n = 0;
  std::vector<float> value, error;
};

DenseReference denseReference(const sr::Scene& scene, const sr::RadiosityOptions& options)
{
  const sr::Transport transport(scene, sr::transportOptions(options));
  DenseReference d;
  d.n = scene.patches().size();
  d.value.assign(d.n * d.n, 0.0f);
  d.error.assign(d.n * d.n, 0.0f);
  sr::PairScratch scratch;
  sr::VisibilityStats stats;
  for (std::size_t i = 0; i < d.n; ++i)
  {
    const double area = scene.patches()[i].area;
    for (std::size_t j = i + 1; j < d.n; ++j)
    {
      const sr::PairFactor f = transport.pairFormFactor(static_cast<int>(j), static_cast<int>(i),
        transport.pairTolerance(), scratch, stats);
      const float g = static_cast<float>(area * f.value);
      const float e = static_cast<float>(area * f.error + 6.0e-8 * std::fabs(area * f.value));
      d.value[i * d.n + j] = d.value[j * d.n + i] = g;
      d.error[i * d.n + j] = d.error[j * d.n + i] = e;
    }
  }
  return d;
}

sr::RadiosityOptions gatheringOptions()
{
  sr::RadiosityOptions options;
  options.solver = sr::SolverKind::Gathering;
  options.keepFormFactors = true;
  return options;
}

sr::RadiosityResult solveOn(const sr::Scene& scene, const sr::RadiosityOptions& options, int threads)
{
  sr::Executor executor;
  executor.threads = threads;
  return sr::solveRadiosity(scene, options, executor);
}

// One cluttered room for the tests below: blocked and back-facing pairs, most of them.
const sr::Scene& room()
{
  static const sr::Scene scene = srtest::buildScene(sr::clutteredRoom(16, 3));
  return scene;
}

const sr::RadiosityResult& roomSolve()
{
  static const sr::RadiosityResult r = solveOn(room(), gatheringOptions(), 2);
  return r;
}

// --- a plain dense writer: the file formats printed from an n x n array -----------------

std::string readAll(const fs::path& path)
{
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::ostringstream numbers()
{
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out << std::setprecision(9);
  return out;
}

std::string denseView3D(const std::string& version, const sr::FormFactorPatches& p,
  const std::vector<float>& G, bool enclosure)
{
  const std::size_t n = p.area.size();
  std::ostringstream out = numbers();
  std::string header = "ShaftRadiosity " + version + " 0 " + (enclosure ? "1" : "0") + " 0 " + std::to_string(n);
  header.resize(std::max<std::size_t>(header.size(), 30), ' ');
  out << header << "\n";
  for (std::size_t i = 0; i < n; ++i)
  {
    out << (i ? " " : "") << p.area[i];
  }
  out << "\n";
  for (std::size_t i = 0; i < n; ++i)
  {
    for (std::size_t j = 0; j < n; ++j)
    {
      out << (j ? " " : "") << double(G[i * n + j]) / p.area[i];
    }
    out << "\n";
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    out << (i ? " " : "") << p.emissivity[i];
  }
  out << "\n";
  return out.str();
}

std::string denseMatrixMarket(const std::string& version, const sr::FormFactorPatches& p,
  const std::vector<float>& G)
{
  const std::size_t n = p.area.size();
  std::ostringstream out = numbers();
  std::size_t nonZero = 0;
  for (const float g : G)
  {
    nonZero += g != 0.0f;
  }
  out << "%%MatrixMarket matrix coordinate real general\n"
      << "% ShaftRadiosity " << version << " view factors: entry (i, j) = F(i -> j), the fraction "
      << "of the energy leaving patch i that arrives at patch j\n"
      << "% reciprocity A_i F(i -> j) = A_j F(j -> i); rows sum to 1 in a closed scene\n"
      << "% patches 1.." << n << ": one per input polygon of non-zero area, in cell order\n"
      << "% emissivity = 1 - reflectance (mean over the colour channels)\n"
      << "% enclosure 0\n"
      << "% columns of the patch lines: patch cell area emissivity\n";
  for (std::size_t i = 0; i < n; ++i)
  {
    out << "% patch " << i + 1 << " " << p.cell[i] << " " << p.area[i] << " " << p.emissivity[i] << "\n";
  }
  out << n << " " << n << " " << nonZero << "\n";
  for (std::size_t i = 0; i < n; ++i)
  {
    for (std::size_t j = 0; j < n; ++j)
    {
      if (G[i * n + j] != 0.0f)
      {
        out << i + 1 << " " << j + 1 << " " << double(G[i * n + j]) / p.area[i] << "\n";
      }
    }
  }
  return out.str();
}

fs::path scratchFolder()
{
  const fs::path folder = fs::temp_directory_path() / ("sr_sparse_" + std::to_string(::getpid()));
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

} // namespace

TEST(SparseMatrix, MirroredAndTransposedAsByHand)
{
  // A random upper triangle: mostly zeros, some entries with an error alone, a -0.0f.
  const std::size_t n = 9;
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0, 1);
  std::vector<float> value(n * n, 0.0f), error(n * n, 0.0f);
  std::vector<sr::SparseRow> upper(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    for (std::size_t j = i + 1; j < n; ++j)
    {
      const float pick = u(rng);
      float v = pick < 0.5f ? 0.0f : u(rng), e = pick < 0.4f ? 0.0f : 1e-3f * u(rng);
      if (i == 2 && j == 5)
      {
        v = -0.0f;
        e = 0.0f;
      }
      value[i * n + j] = value[j * n + i] = v;
      error[i * n + j] = error[j * n + i] = e;
      upper[i].add(j, v, e);
    }
  }
  const sr::SparseMatrix m = sr::symmetricFromUpper(upper);
  expectWellFormed(m);
  EXPECT_TRUE(sameBits(srtest::denseValues(m), value));
  EXPECT_TRUE(sameBits(denseErrors(m), error));
  std::size_t stored = 0;
  for (std::size_t k = 0; k < n * n; ++k)
  {
    stored += sr::isStoredEntry(value[k], error[k]);
  }
  EXPECT_EQ(m.entries(), stored) << "zero entries stored, or entries lost";
  EXPECT_TRUE(std::signbit(m.at(5, 2)) && m.entries() > 0) << "the -0.0f was dropped";
  for (const sr::SparseRow& row : upper)
  {
    EXPECT_EQ(row.column.capacity(), 0u) << "an upper row was kept after mirroring";
  }
  // The transpose of a matrix that is not symmetric, by hand.
  std::vector<float> a(n * n, 0.0f);
  for (std::size_t k = 0; k < n * n; k += 3)
  {
    a[k] = static_cast<float>(k) + 1;
  }
  std::vector<float> aT(n * n);
  for (std::size_t i = 0; i < n; ++i)
  {
    for (std::size_t j = 0; j < n; ++j)
    {
      aT[j * n + i] = a[i * n + j];
    }
  }
  const sr::SparseMatrix t = sr::transposed(srtest::sparseFromDense(n, a));
  expectWellFormed(t);
  EXPECT_TRUE(sameBits(srtest::denseValues(t), aT));
  EXPECT_FALSE(t.hasErrors());
  std::vector<float> row;
  t.denseRow(3, row);
  EXPECT_TRUE(sameBits(row, std::vector<float>(aT.begin() + 3 * n, aT.begin() + 4 * n)));
}

// The stored matrix is the dense one, entry for entry and bit for bit, without its zeros;
// symmetric; its row sums those of the dense rows; its bytes those of its entries.
TEST(SparseMatrix, GatheringMatrixIsTheDenseOneWithoutItsZeros)
{
  const sr::Scene& scene = room();
  const sr::RadiosityResult& r = roomSolve();
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.solverUsed, sr::SolverKind::Gathering);
  const std::size_t n = scene.patches().size();
  const DenseReference d = denseReference(scene, gatheringOptions());
  const sr::SparseMatrix& m = r.areaFormFactors;
  ASSERT_EQ(m.n, n);
  expectWellFormed(m);
  EXPECT_TRUE(sameBits(srtest::denseValues(m), d.value));
  EXPECT_TRUE(sameBits(denseErrors(m), d.error));
  std::size_t nonZero = 0;
  for (std::size_t k = 0; k < n * n; ++k)
  {
    nonZero += sr::isStoredEntry(d.value[k], d.error[k]);
  }
  EXPECT_EQ(m.entries(), nonZero);
  for (std::size_t i = 0; i < n; ++i)
  {
    double sum = 0, error = 0;
    for (std::size_t j = 0; j < n; ++j)
    {
      sum += d.value[i * n + j];
      error += d.error[i * n + j];
      ASSERT_EQ(m.at(i, j), m.at(j, i)) << i << " " << j; // reciprocity, stored once a pair
      ASSERT_EQ(m.errorAt(i, j), m.errorAt(j, i)) << i << " " << j;
    }
    EXPECT_EQ(r.rowSum[i], sum / scene.patches()[i].area) << i;
    EXPECT_EQ(r.rowSumError[i], error / scene.patches()[i].area) << i;
  }
  const std::size_t dense = 2 * n * n * sizeof(float);
  std::cout << "  " << n << " patches: " << m.entries() << " of " << n * n << " entries stored ("
            << 100.0 * double(m.entries()) / double(n * n) << "%), " << r.matrixBytes
            << " bytes against " << dense << " dense\n";
  EXPECT_EQ(r.matrixBytes, sr::sparseMatrixBytes(m.entries(), n));
}

// Rows are a thread's own and assembled in row order: the same matrix, and the same
// answer, on 1, 2 and 3 threads.
TEST(SparseMatrix, TheMatrixDoesNotDependOnTheThreadCount)
{
  const sr::RadiosityResult& two = roomSolve();
  ASSERT_TRUE(two.ok) << two.error;
  for (const int threads : { 1, 3 })
  {
    sr::RadiosityOptions options = gatheringOptions();
    options.keepMatrix = true;
    const sr::RadiosityResult r = solveOn(room(), options, threads);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_TRUE(sameRows(r.areaFormFactors, two.areaFormFactors)) << threads << " threads";
    ASSERT_TRUE(r.keptMatrix);
    EXPECT_TRUE(sameRows(r.keptMatrix->areaFactors, two.areaFormFactors)) << threads << " threads";
    EXPECT_TRUE(r.radiosity == two.radiosity) << threads << " threads";
    EXPECT_TRUE(r.radiosityError == two.radiosityError) << threads << " threads";
  }
}

// Both formats written from the sparse rows are byte for byte what a plain writer prints
// from the dense array; so are a scene's obstructions left out and patches grouped.
TEST(SparseMatrix, ExportsAreWhatTheDenseWriterPrints)
{
  const sr::Scene& scene = room();
  const sr::RadiosityResult& r = roomSolve();
  ASSERT_TRUE(r.ok) << r.error;
  const std::size_t n = scene.patches().size();
  const std::vector<float> G = srtest::denseValues(r.areaFormFactors);
  const fs::path folder = scratchFolder();
  sr::FormFactorPatches patches = sr::formFactorPatches(scene, 0);
  std::string error;
  const fs::path view3d = folder / "room.txt", market = folder / "room.mtx";
  ASSERT_TRUE(sr::writeFormFactors(view3d.string(), sr::FormFactorFormat::Automatic, patches,
    r.areaFormFactors, /*enclosure=*/true, error)) << error;
  ASSERT_TRUE(sr::writeFormFactors(market.string(), sr::FormFactorFormat::Automatic, patches,
    r.areaFormFactors, /*enclosure=*/false, error)) << error;
  const std::string text = readAll(view3d);
  std::istringstream header(text);
  std::string program, version;
  header >> program >> version;
  EXPECT_EQ(text, denseView3D(version, patches, G, true));
  EXPECT_EQ(readAll(market), denseMatrixMarket(version, patches, G));

  // Every third patch an obstruction's place: its rows and columns left out, by hand.
  sr::FormFactorPatches kept;
  for (std::size_t k = 0; k < n; ++k)
  {
    if (k % 3 != 0)
    {
      kept.area.push_back(patches.area[k]);
      kept.emissivity.push_back(patches.emissivity[k]);
      kept.cell.push_back(patches.cell[k]);
      kept.patch.push_back(static_cast<int>(k));
    }
  }
  const std::size_t m = kept.patch.size();
  std::vector<float> sub(m * m);
  for (std::size_t i = 0; i < m; ++i)
  {
    for (std::size_t j = 0; j < m; ++j)
    {
      sub[i * m + j] = G[static_cast<std::size_t>(kept.patch[i]) * n + kept.patch[j]];
    }
  }
  sr::SparseMatrix reduced = sr::exportedSubmatrix(kept, r.areaFormFactors);
  expectWellFormed(reduced);
  EXPECT_TRUE(sameBits(srtest::denseValues(reduced), sub));

  // Groups of four patches in turn, merged: rows and columns summed in the dense order.
  std::vector<std::int64_t> group(m);
  for (std::size_t k = 0; k < m; ++k)
  {
    group[k] = static_cast<std::int64_t>((k * 7) % (m / 4 + 1));
  }
  std::vector<std::size_t> rowOf(m);
  std::vector<std::int64_t> seen;
  for (std::size_t k = 0; k < m; ++k)
  {
    const auto found = std::find(seen.begin(), seen.end(), group[k]);
    rowOf[k] = static_cast<std::size_t>(found - seen.begin());
    if (found == seen.end())
    {
      seen.push_back(group[k]);
    }
  }
  const std::size_t g = seen.size();
  std::vector<float> sums(g * g, 0.0f);
  for (std::size_t i = 0; i < m; ++i)
  {
    for (std::size_t j = 0; j < m; ++j)
    {
      sums[rowOf[i] * g + rowOf[j]] += sub[i * m + j];
    }
  }
  sr::FormFactorPatches grouped = kept;
  sr::groupPatches(group, grouped, reduced);
  expectWellFormed(reduced);
  EXPECT_TRUE(sameBits(srtest::denseValues(reduced), sums));
  ASSERT_TRUE(sr::writeFormFactors(view3d.string(), sr::FormFactorFormat::View3DText, grouped,
    reduced, false, error)) << error;
  EXPECT_EQ(readAll(view3d), denseView3D(version, grouped, sums, false));
  fs::remove_all(folder);
}

// The memory budget counts the sparse matrix: in an urban canopy (most pairs facing
// away or blocked), a budget the dense matrix passes but the sparse one fits solves by
// gathering; one byte less falls back to progressive refinement, saying so where
// Gathering was asked for.
TEST(SparseMatrix, TheBudgetCountsTheSparseBytes)
{
  const sr::Scene canopy = srtest::buildScene(sr::urbanCanopy(400));
  sr::RadiosityOptions options = gatheringOptions();
  const sr::RadiosityResult r = solveOn(canopy, options, 2);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.solverUsed, sr::SolverKind::Gathering);
  const std::size_t n = canopy.patches().size();
  const std::size_t pairs = r.areaFormFactors.entries() / 2;
  const std::size_t needed = sr::storedMatrixBytes(pairs, n), dense = 2 * n * n * sizeof(float);
  std::cout << "  " << n << " patches: " << 100.0 * double(2 * pairs) / double(n * n)
            << "% of the entries stored; the build needs " << needed << " bytes, the matrix "
            << r.matrixBytes << ", dense " << dense << "\n";
  ASSERT_LT(needed, dense / 2) << "the scene does not show the difference";
  options.keepFormFactors = false;
  options.formFactorCacheBytes = needed;
  const sr::RadiosityResult fits = solveOn(canopy, options, 2);
  ASSERT_TRUE(fits.ok) << fits.error;
  EXPECT_EQ(fits.solverUsed, sr::SolverKind::Gathering);
  EXPECT_TRUE(fits.radiosity == r.radiosity);
  EXPECT_EQ(fits.matrixBytes, r.matrixBytes);
  for (const sr::SolverKind asked : { sr::SolverKind::Gathering, sr::SolverKind::Automatic })
  {
    options.solver = asked;
    options.formFactorCacheBytes = needed - 1;
    const sr::RadiosityResult over = solveOn(canopy, options, 2);
    ASSERT_TRUE(over.ok) << over.error;
    EXPECT_EQ(over.solverUsed, sr::SolverKind::ProgressiveRefinement) << sr::toString(asked);
    EXPECT_EQ(over.matrixBytes, 0u);
    int said = 0;
    for (const std::string& w : over.warnings)
    {
      said += w.find("progressive refinement instead") != std::string::npos;
    }
    EXPECT_EQ(said, asked == sr::SolverKind::Gathering ? 1 : 0) << sr::toString(asked);
  }
}
