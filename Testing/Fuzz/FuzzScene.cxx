/**
 * @file  FuzzScene.cxx
 * @brief Arbitrary bytes -> a vtkPolyData scene -> all three filters.
 *
 * Every byte string is a valid input: the reader returns zeros once the bytes run out.
 * The layout (each field one byte unless said):
 *   flags                       bit 0..2: add verts / lines / strips; bit 3: emission
 *                               array under another name; bit 4: FillInterior;
 *                               bit 5: UseCellLists; bit 6: OutputVisitedItems;
 *                               bit 7: occupancy output as points
 *   point count (% 48), then 3 values per point (see value() below: small numbers,
 *   NaN, +-inf, +-1e300, denormals, raw doubles)
 *   polygon count (% 24), then per polygon a size byte: < 240 gives size % 8 (0, 1 and 2
 *   included) and one id byte per vertex; >= 240 gives (size - 239) * 400 vertices (up
 *   to 6400) from a start and a stride byte. Id bytes >= 250 are out of range (-1,
 *   count, 2^40, ...).
 *   verts / lines / strips (when flagged): a count (% 4) and cells as for polygons
 *   two arrays (Emission, Reflectance): kind (none, double, float, int, unsigned char,
 *   string, vtkIdType, bit), components, tuple count relative to the cell count
 *   (-4 .. +4), then values
 *   properties of the three filters, absurd values included (NaN, inf, negative,
 *   INT_MIN); the few that only cost time are capped (samples 32, iterations 200,
 *   MaxVoxels 50000) so that one execution stays well under a second.
 *
 * Built two ways: with clang's libFuzzer (ShaftRadiosityFuzzScene, `./run fuzz`) and,
 * with any compiler, as ShaftRadiosityFuzzReplay (FuzzReplay.cxx), which runs files
 * through the same function: ctest replays the seed corpus and every crash found.
 */
#include "vtkBitArray.h"
#include "vtkCell.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include "vtkOccupancyGridFilter.h"
#include "vtkShaftGeometryFilter.h"
#include "vtkShaftRadiosityFilter.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>

namespace
{

/// With SHAFTRADIOSITY_FUZZ_VERBOSE: what each filter gave (to check seeds reach deep).
void report(const char* what, vtkPolyData* out)
{
  if (std::getenv("SHAFTRADIOSITY_FUZZ_VERBOSE"))
  {
    std::printf("  %s: %lld points, %lld cells\n", what,
      static_cast<long long>(out->GetNumberOfPoints()),
      static_cast<long long>(out->GetNumberOfCells()));
  }
}

class Reader
{
public:
  Reader(const std::uint8_t* data, std::size_t size)
    : P(data)
    , N(size)
  {
  }

  std::uint8_t u8()
  {
    if (this->N == 0)
    {
      return 0;
    }
    --this->N;
    return *this->P++;
  }

  double raw()
  {
    std::uint64_t bits = 0;
    for (int k = 0; k < 8; ++k)
    {
      bits |= std::uint64_t(this->u8()) << (8 * k);
    }
    double d;
    std::memcpy(&d, &bits, sizeof d);
    return d;
  }

  /// Mostly small numbers 0 .. 9.95 in steps of 0.05, and every kind of extreme.
  double value()
  {
    const std::uint8_t s = this->u8();
    if (s < 200)
    {
      return s / 20.0;
    }
    switch (s)
    {
      case 200: return std::numeric_limits<double>::quiet_NaN();
      case 201: return std::numeric_limits<double>::infinity();
      case 202: return -std::numeric_limits<double>::infinity();
      case 203: return 1e300;
      case 204: return -1e300;
      case 205: return std::numeric_limits<double>::denorm_min();
      case 206: return this->raw();
      case 207: return -0.0;
      case 208: return 1e15;
      case 209: return 1e-15;
      default: return -(s - 209) * 0.25; // -0.25 .. -11.5
    }
  }

  /// A small signed int, or an extreme one.
  int integer(int cap)
  {
    const std::uint8_t s = this->u8();
    switch (s)
    {
      case 255: return INT_MIN;
      case 254: return INT_MAX < cap ? INT_MAX : cap;
      case 253: return -1;
      default: return std::min(static_cast<int>(s) - 8, cap); // -8 .. 244
    }
  }

  /// A point id: in range mostly, or any of the out-of-range ones.
  vtkIdType pointId(vtkIdType numPoints)
  {
    const std::uint8_t s = this->u8();
    switch (s)
    {
      case 250: return -1;
      case 251: return numPoints;
      case 252: return numPoints + 1000;
      case 253: return vtkIdType(1) << 40;
      case 254: return std::numeric_limits<vtkIdType>::min();
      case 255: return std::numeric_limits<vtkIdType>::max();
      default: return numPoints > 0 ? s % numPoints : s;
    }
  }

  /// A cell id for the id properties: -2 .. 250, or huge.
  vtkIdType cellId()
  {
    const std::uint8_t s = this->u8();
    return s == 255 ? std::numeric_limits<vtkIdType>::max() : vtkIdType(s) - 2;
  }

private:
  const std::uint8_t* P;
  std::size_t N;
};

vtkSmartPointer<vtkCellArray> readCells(Reader& in, int count, vtkIdType numPoints)
{
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  vtkNew<vtkIdList> ids;
  for (int c = 0; c < count; ++c)
  {
    const std::uint8_t size = in.u8();
    ids->Reset();
    if (size < 240)
    {
      for (int v = 0; v < size % 8; ++v)
      {
        ids->InsertNextId(in.pointId(numPoints));
      }
    }
    else
    {
      const vtkIdType n = (size - 239) * 400;
      const vtkIdType start = in.u8();
      const vtkIdType stride = 1 + in.u8();
      for (vtkIdType v = 0; v < n; ++v)
      {
        ids->InsertNextId(numPoints > 0 ? (start + v * stride) % numPoints : 0);
      }
    }
    cells->InsertNextCell(ids);
  }
  return cells;
}

vtkSmartPointer<vtkAbstractArray> readArray(Reader& in, vtkIdType numCells)
{
  const int kind = in.u8() % 8;
  if (kind == 0)
  {
    return nullptr;
  }
  static const int componentChoices[8] = { 1, 3, 1, 3, 2, 4, 0, 9 };
  int components = componentChoices[in.u8() % 8];
  components = std::max(components, 1);
  const vtkIdType tuples = std::max<vtkIdType>(0, numCells + (in.u8() % 9) - 4);
  vtkSmartPointer<vtkAbstractArray> a;
  switch (kind)
  {
    case 1: a = vtkSmartPointer<vtkDoubleArray>::New(); break;
    case 2: a = vtkSmartPointer<vtkFloatArray>::New(); break;
    case 3: a = vtkSmartPointer<vtkIntArray>::New(); break;
    case 4: a = vtkSmartPointer<vtkUnsignedCharArray>::New(); break;
    case 5: a = vtkSmartPointer<vtkStringArray>::New(); break;
    case 6: a = vtkSmartPointer<vtkIdTypeArray>::New(); break;
    default: a = vtkSmartPointer<vtkBitArray>::New(); break;
  }
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(tuples);
  vtkDataArray* numeric = vtkDataArray::SafeDownCast(a);
  for (vtkIdType t = 0; t < tuples; ++t)
  {
    for (int c = 0; c < components; ++c)
    {
      const double v = in.value();
      if (numeric)
      {
        // Casting NaN or 1e300 to int is UB in the test, not the filter: only finite
        // values in range go into integer arrays.
        const bool integral = kind >= 3;
        const double safe = !integral ? v : (std::isfinite(v) && std::fabs(v) < 1e6 ? v : 1.0);
        numeric->SetComponent(t, c, safe);
      }
      else
      {
        vtkStringArray::SafeDownCast(a)->SetValue(t * components + c, std::to_string(v));
      }
    }
  }
  return a;
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  // The filters' messages are expected: quiet, unless SHAFTRADIOSITY_FUZZ_VERBOSE is set.
  if (!std::getenv("SHAFTRADIOSITY_FUZZ_VERBOSE"))
  {
    vtkObject::GlobalWarningDisplayOff();
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  Reader in(data, size);
  const std::uint8_t flags = in.u8();

  // --- The scene ------------------------------------------------------------------
  vtkNew<vtkPolyData> scene;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  const vtkIdType numPoints = in.u8() % 48;
  for (vtkIdType i = 0; i < numPoints; ++i)
  {
    const double x = in.value(), y = in.value(), z = in.value();
    points->InsertNextPoint(x, y, z);
  }
  scene->SetPoints(points);
  scene->SetPolys(readCells(in, in.u8() % 24, numPoints));
  if (flags & 1)
  {
    scene->SetVerts(readCells(in, in.u8() % 4, numPoints));
  }
  if (flags & 2)
  {
    scene->SetLines(readCells(in, in.u8() % 4, numPoints));
  }
  if (flags & 4)
  {
    scene->SetStrips(readCells(in, in.u8() % 4, numPoints));
  }
  const vtkIdType numCells = scene->GetNumberOfCells();
  if (auto e = readArray(in, numCells))
  {
    e->SetName(flags & 8 ? "Light" : "Emission");
    scene->GetCellData()->AddArray(e);
  }
  if (auto r = readArray(in, numCells))
  {
    r->SetName("Reflectance");
    scene->GetCellData()->AddArray(r);
  }

  if (std::getenv("SHAFTRADIOSITY_FUZZ_VERBOSE"))
  {
    vtkIdType largest = 0;
    for (vtkIdType c = 0; c < scene->GetNumberOfCells(); ++c)
    {
      largest = std::max(largest, scene->GetCell(c)->GetNumberOfPoints());
    }
    std::printf("  scene: %lld points, %lld cells, largest %lld points\n",
      static_cast<long long>(numPoints), static_cast<long long>(numCells),
      static_cast<long long>(largest));
  }

  // --- Radiosity ------------------------------------------------------------------
  {
    vtkNew<vtkShaftRadiosityFilter> f;
    f->SetInputData(scene);
    f->SetVisibilityMode(in.integer(INT_MAX));
    f->SetSolver(in.integer(INT_MAX));
    f->SetFormFactorKernel(in.integer(INT_MAX));
    f->SetVisibilityEstimator(in.integer(INT_MAX));
    f->SetEmitterSamples(in.integer(32));
    f->SetReceiverSamples(in.integer(INT_MAX));
    f->SetTargetError(in.value());
    f->SetConvergenceTolerance(in.value());
    f->SetMaxIterations(in.integer(200));
    f->SetDefaultReflectance(in.value());
    f->SetClosureCorrection(in.u8() & 1);
    f->SetNumberOfThreads(1);
    f->Update();
    report("radiosity", f->GetOutput());
  }

  // --- Shaft geometry -------------------------------------------------------------
  {
    vtkNew<vtkShaftGeometryFilter> f;
    f->SetInputData(scene);
    f->SetEmitterId(in.cellId());
    f->SetReceiverId(in.cellId());
    f->SetUseCellLists((flags & 32) != 0);
    for (int i = in.u8() % 4; i > 0; --i)
    {
      f->AddEmitterCellId(in.cellId());
    }
    for (int i = in.u8() % 4; i > 0; --i)
    {
      f->AddReceiverCellId(in.cellId());
    }
    f->SetOutputVisitedItems((flags & 64) != 0);
    f->Update();
    report("shaft", f->GetOutput(0));
  }

  // --- Occupancy grid (no file: a write per execution would dominate) -------------
  {
    vtkNew<vtkOccupancyGridFilter> f;
    f->SetInputData(scene);
    f->SetVoxelSize(in.value());
    f->SetAutomaticVoxelFraction(in.value());
    f->SetFillInterior((flags & 16) != 0);
    f->SetMaxVoxels(std::min<vtkIdType>(in.integer(INT_MAX) * 1000LL, 50000));
    f->SetShaftEmitterId(in.cellId());
    f->SetShaftReceiverId(in.cellId());
    f->SetOutputType((flags & 128) ? vtkOccupancyGridFilter::POINTS : in.integer(INT_MAX));
    f->Update();
    report("occupancy", f->GetOutput());
  }
  return 0;
}
