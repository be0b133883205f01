#include "vtkShaftRadiosityDistributed.h"

#include "vtkShaftRadiositySceneInput.h"

#include "Output.h"
#include "Radiosity.h"

#include "vtkAbstractArray.h"
#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommunicator.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkMPICommunicator.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTable.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <string>
#include <thread>
#include <utility>

namespace shaftradiosity
{
namespace
{

// Names of what travels between the ranks; never seen in an output.
constexpr const char* InfoName = "__sr_piece";          // field data: the piece's counts
constexpr const char* GlobalCellIdName = "__sr_gcid";   // cell data, per polygon
constexpr const char* GlobalPointIdName = "__sr_gpid";  // point data
constexpr const char* OriginalCellIdName = "__sr_ocid"; // cell data, per polygon
constexpr const char* FailedName = "__sr_failed";       // field data: no result
constexpr int ResultTag = 940017;

// The entries of the piece's InfoName array.
enum Info
{
  NumCells,
  NumPoints,
  FirstPoly,
  NumPolys,
  Refused,
  HasEmission,
  HasReflectance,
  HasCellIds,
  HasPointIds,
  HasOriginalIds,
  InfoSize
};

/// `array`'s tuples for the polygons [firstPoly, firstPoly + numPolys) as doubles under
/// its own name (checked beforehand: numeric, 1 or 3 components, enough tuples).
vtkSmartPointer<vtkDoubleArray> polygonValues(
  vtkAbstractArray* abstract, vtkIdType firstPoly, vtkIdType numPolys)
{
  auto* array = vtkDataArray::SafeDownCast(abstract);
  auto out = vtkSmartPointer<vtkDoubleArray>::New();
  out->SetName(array->GetName());
  out->SetNumberOfComponents(array->GetNumberOfComponents());
  out->SetNumberOfTuples(numPolys);
  for (vtkIdType k = 0; k < numPolys; ++k)
  {
    for (int c = 0; c < array->GetNumberOfComponents(); ++c)
    {
      out->SetTypedComponent(k, c, array->GetComponent(firstPoly + k, c));
    }
  }
  return out;
}

/// Global ids (cell or point) as a vtkIdTypeArray of `count` entries from `first`, or
/// nullptr when there are none or too few.
vtkSmartPointer<vtkIdTypeArray> globalIds(
  vtkDataArray* ids, vtkIdType first, vtkIdType count, const char* name)
{
  if (!ids || ids->GetNumberOfComponents() != 1 || ids->GetNumberOfTuples() < first + count)
  {
    return nullptr;
  }
  auto out = vtkSmartPointer<vtkIdTypeArray>::New();
  out->SetName(name);
  out->SetNumberOfTuples(count);
  for (vtkIdType k = 0; k < count; ++k)
  {
    out->SetValue(k, static_cast<vtkIdType>(ids->GetComponent(first + k, 0)));
  }
  return out;
}

vtkIdType infoOf(vtkPolyData* piece, Info what)
{
  auto* info = vtkIdTypeArray::SafeDownCast(piece->GetFieldData()->GetAbstractArray(InfoName));
  return info ? info->GetValue(what) : 0;
}

/// The radiometry array of every non-empty piece, concatenated in `order`; nullptr
/// when no piece has it. `ok` false (said) when some pieces have it and others not, or
/// their component counts differ.
vtkSmartPointer<vtkDoubleArray> concatenate(vtkObject* filter, const char* role,
  const std::vector<vtkPolyData*>& pieces, int index, Info has,
  const std::vector<std::pair<int, vtkIdType>>& order, bool& ok)
{
  int with = 0;
  int without = 0;
  vtkDataArray* first = nullptr;
  for (vtkPolyData* piece : pieces)
  {
    if (!piece || infoOf(piece, NumPolys) == 0)
    {
      continue;
    }
    vtkDataArray* a = piece->GetCellData()->GetArray(index);
    if (infoOf(piece, has) && a)
    {
      ++with;
      if (first && a->GetNumberOfComponents() != first->GetNumberOfComponents())
      {
        vtkErrorWithObjectMacro(filter, << role << " array \"" << (first->GetName() ? first->GetName() : "")
                                        << "\" has " << first->GetNumberOfComponents()
                                        << " components on one rank and "
                                        << a->GetNumberOfComponents()
                                        << " on another: the pieces must agree.");
        ok = false;
        return nullptr;
      }
      first = first ? first : a;
    }
    else
    {
      ++without;
    }
  }
  if (with == 0)
  {
    return nullptr;
  }
  if (without > 0)
  {
    vtkErrorWithObjectMacro(filter, << role << " array \"" << (first->GetName() ? first->GetName() : "")
                                    << "\" is missing on " << without
                                    << " of the ranks whose pieces have polygons: the pieces must agree.");
    ok = false;
    return nullptr;
  }
  auto out = vtkSmartPointer<vtkDoubleArray>::New();
  out->SetName(first->GetName());
  out->SetNumberOfComponents(first->GetNumberOfComponents());
  out->SetNumberOfTuples(static_cast<vtkIdType>(order.size()));
  for (std::size_t i = 0; i < order.size(); ++i)
  {
    out->SetTuple(static_cast<vtkIdType>(i), order[i].second,
      pieces[order[i].first]->GetCellData()->GetArray(index));
  }
  return out;
}

/// Waits, sleeping, until a message from `source` with `tag` has arrived. Rank 0 finishes
/// the solve (colours, statistics) while the others wait for their results, and MPI's
/// blocking receive spins
/// (OpenMPI polls): with as many ranks as cores that takes a core from rank 0's solver
/// threads (measured: 2 ranks took 30 s where 1 took 12 to 21 s). Polled every 5 ms.
void waitSleeping(vtkMultiProcessController* controller, int source, int tag)
{
  auto* mpi = vtkMPICommunicator::SafeDownCast(controller->GetCommunicator());
  int arrived = 0;
  int from = -1;
  while (mpi && mpi->Iprobe(source, tag, &arrived, &from) && !arrived)
  {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

/// The polygons of `input` on `piece`, with its emission and reflectance as polygon
/// values (array 0: emission, array 1: reflectance, when present: gather() reads them by
/// index). False when an array cannot give radiometry: refused where it is, with the
/// serial run's message; the other checks need the whole scene and are made on rank 0.
bool addPolygons(vtkObject* filter, vtkPolyData* input, vtkAbstractArray* emission,
  vtkAbstractArray* reflectance, vtkIdType firstPoly, vtkIdType numPolys, vtkPolyData* piece)
{
  piece->SetPolys(input->GetPolys());
  if (input->GetNumberOfStrips() > 0)
  {
    vtkWarningWithObjectMacro(filter, "Ignoring " << input->GetNumberOfStrips()
                                                  << " triangle strips; run vtkTriangleFilter "
                                                     "first to include them.");
  }
  const vtkIdType cellsRead = firstPoly + numPolys;
  const bool refused =
    (emission && !checkRadiometryArray(filter, "Emission", emission, cellsRead)) ||
    (reflectance && !checkRadiometryArray(filter, "Reflectance", reflectance, cellsRead));
  if (refused)
  {
    return false;
  }
  if (emission)
  {
    piece->GetCellData()->AddArray(polygonValues(emission, firstPoly, numPolys));
  }
  if (reflectance)
  {
    piece->GetCellData()->AddArray(polygonValues(reflectance, firstPoly, numPolys));
  }
  return true;
}

/// Which ids a piece carries (each one for all its polygons or points, or not at all).
struct PieceIds
{
  bool cells = false, points = false, original = false;
};

/// The input's global cell and point ids on `piece`, under the names only the gather
/// uses. Without global cell ids: RedistributeDataSet's vtkOriginalCellIds (the cell's
/// index in the data it redistributed) order the cells as serial did when that data was
/// on one rank (a reader's, a source's), the usual case; rank 0 checks they are unique.
PieceIds addGlobalIds(vtkPolyData* input, vtkIdType firstPoly, vtkIdType numPolys, vtkPolyData* piece)
{
  auto cellIds = globalIds(input->GetCellData()->GetGlobalIds(), firstPoly, numPolys, GlobalCellIdName);
  if (numPolys > 0 && cellIds)
  {
    piece->GetCellData()->AddArray(cellIds);
  }
  auto originalIds = cellIds ? nullptr
                             : globalIds(input->GetCellData()->GetArray("vtkOriginalCellIds"),
                                 firstPoly, numPolys, OriginalCellIdName);
  if (numPolys > 0 && originalIds)
  {
    piece->GetCellData()->AddArray(originalIds);
  }
  auto pointIds = globalIds(
    input->GetPointData()->GetGlobalIds(), 0, input->GetNumberOfPoints(), GlobalPointIdName);
  if (pointIds)
  {
    piece->GetPointData()->AddArray(pointIds);
  }
  return { cellIds != nullptr, pointIds != nullptr, originalIds != nullptr };
}

/// This rank's piece: its polygons and what the solve reads of them, and its counts (the
/// InfoName array) for rank 0. Never fails: every rank must reach the Gather, so a
/// refused piece travels as such.
vtkSmartPointer<vtkPolyData> makePiece(vtkObject* filter, vtkPolyData* input,
  vtkAbstractArray* emission, vtkAbstractArray* reflectance)
{
  const vtkIdType numPolys = input->GetPolys() ? input->GetPolys()->GetNumberOfCells() : 0;
  const vtkIdType firstPoly = input->GetNumberOfVerts() + input->GetNumberOfLines();
  auto piece = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> noPoints;
  piece->SetPoints(input->GetPoints() ? input->GetPoints() : noPoints.GetPointer());
  const bool refused = numPolys > 0 &&
    !addPolygons(filter, input, emission, reflectance, firstPoly, numPolys, piece);
  const PieceIds ids = addGlobalIds(input, firstPoly, numPolys, piece);
  vtkNew<vtkIdTypeArray> info;
  info->SetName(InfoName);
  info->SetNumberOfTuples(InfoSize);
  info->SetValue(NumCells, input->GetNumberOfCells());
  info->SetValue(NumPoints, input->GetNumberOfPoints());
  info->SetValue(FirstPoly, firstPoly);
  info->SetValue(NumPolys, numPolys);
  info->SetValue(Refused, refused ? 1 : 0);
  info->SetValue(HasEmission, emission && !refused ? 1 : 0);
  info->SetValue(HasReflectance, reflectance && !refused ? 1 : 0);
  info->SetValue(HasCellIds, ids.cells ? 1 : 0);
  info->SetValue(HasPointIds, ids.points ? 1 : 0);
  info->SetValue(HasOriginalIds, ids.original ? 1 : 0);
  piece->GetFieldData()->AddArray(info);
  return piece;
}

/// Rank 0's view of the pieces it gathered.
struct Received
{
  std::vector<vtkPolyData*> pieces;             ///< per rank, null where none came
  std::vector<std::pair<int, vtkIdType>> order; ///< (rank, polygon of its piece) per whole cell
  vtkIdType totalCells = 0;
  bool allCellIds = true;
  bool allOriginalIds = true;
  bool allPointIds = true;
  bool anyPoints = false;
};

/// Reads every rank's piece: its counts into `rankCells` and `rankPoints`, its polygons
/// onto the order (rank by rank), which ids all pieces have. False (said) when a rank
/// refused its piece.
bool readPieces(vtkObject* filter, const std::vector<vtkSmartPointer<vtkDataObject>>& received,
  int ranks, Received& got, std::vector<vtkIdType>& rankCells, std::vector<vtkIdType>& rankPoints)
{
  got.pieces.assign(ranks, nullptr);
  for (int r = 0; r < ranks && r < static_cast<int>(received.size()); ++r)
  {
    vtkPolyData* piece = got.pieces[r] = vtkPolyData::SafeDownCast(received[r]);
    if (!piece)
    {
      continue;
    }
    if (infoOf(piece, Refused))
    {
      if (r != 0) // rank 0 has said why already
      {
        vtkErrorWithObjectMacro(filter, "Rank " << r << " refused its piece (see its message); "
                                                "no rank outputs a result.");
      }
      return false;
    }
    rankCells[r] = infoOf(piece, NumCells);
    rankPoints[r] = infoOf(piece, NumPoints);
    got.totalCells += rankCells[r];
    const vtkIdType polys = infoOf(piece, NumPolys);
    for (vtkIdType k = 0; k < polys; ++k)
    {
      got.order.emplace_back(r, k);
    }
    got.allCellIds = got.allCellIds && (polys == 0 || infoOf(piece, HasCellIds));
    got.allOriginalIds = got.allOriginalIds && (polys == 0 || infoOf(piece, HasOriginalIds));
    if (rankPoints[r] > 0)
    {
      got.anyPoints = true;
      got.allPointIds = got.allPointIds && infoOf(piece, HasPointIds);
    }
  }
  return true;
}

/// The serial order: by global cell id (RedistributeDataSet adds them, numbered in the
/// order of the data it distributed), else rank by rank. The solve is not invariant to
/// the patch order to 1e-9 (equal-area pairs are integrated from the lower index, the
/// hierarchy splits ties by index), so this is what makes pieces equal serial.
void putInSerialOrder(Received& got)
{
  const char* orderName =
    got.allCellIds ? GlobalCellIdName : got.allOriginalIds ? OriginalCellIdName : nullptr;
  if (!orderName || got.order.empty())
  {
    return;
  }
  auto id = [&](const std::pair<int, vtkIdType>& e)
  {
    return vtkIdTypeArray::SafeDownCast(
      got.pieces[e.first]->GetCellData()->GetAbstractArray(orderName))->GetValue(e.second);
  };
  auto sorted = got.order;
  std::stable_sort(sorted.begin(), sorted.end(),
    [&](const auto& a, const auto& b) { return id(a) < id(b); });
  // Original ids repeat when the redistributed data came from several ranks: then
  // they say nothing about the serial order, and the rank order is kept.
  bool unique = true;
  for (std::size_t i = 1; i < sorted.size() && orderName == OriginalCellIdName; ++i)
  {
    unique = unique && id(sorted[i - 1]) != id(sorted[i]);
  }
  if (unique)
  {
    got.order.swap(sorted);
  }
}

/// Points shared by global point id: a point on a piece boundary is one point again, so
/// its area-weighted average covers the cells of every rank, as in serial. `pointOfRank`
/// gets each rank's points' whole ids.
vtkSmartPointer<vtkPoints> pointsById(const Received& got, const std::vector<vtkIdType>& rankPoints,
  std::vector<std::vector<vtkIdType>>& pointOfRank)
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  std::vector<std::pair<vtkIdType, std::pair<int, vtkIdType>>> byId; // gpid, (rank, point)
  for (int r = 0; r < static_cast<int>(got.pieces.size()); ++r)
  {
    if (!got.pieces[r] || rankPoints[r] == 0)
    {
      continue;
    }
    auto* ids = vtkIdTypeArray::SafeDownCast(
      got.pieces[r]->GetPointData()->GetAbstractArray(GlobalPointIdName));
    for (vtkIdType p = 0; p < rankPoints[r]; ++p)
    {
      byId.push_back({ ids->GetValue(p), { r, p } });
    }
    pointOfRank[r].assign(rankPoints[r], -1);
  }
  std::stable_sort(byId.begin(), byId.end(),
    [](const auto& a, const auto& b) { return a.first < b.first; });
  for (std::size_t i = 0; i < byId.size(); ++i)
  {
    const auto& [r, p] = byId[i].second;
    if (i == 0 || byId[i].first != byId[i - 1].first)
    {
      points->InsertNextPoint(got.pieces[r]->GetPoint(p));
    }
    pointOfRank[r][p] = points->GetNumberOfPoints() - 1;
  }
  return points;
}

/// How many positions the points of several ranks share: `positions` (point, rank)
/// sorted, each run of equal positions (its ranks ascending) counted when its ranks differ.
vtkIdType sharedPositions(std::vector<std::pair<std::array<double, 3>, int>>& positions)
{
  std::sort(positions.begin(), positions.end());
  vtkIdType shared = 0;
  for (std::size_t begin = 0, end = 0; begin < positions.size(); begin = end)
  {
    for (end = begin + 1; end < positions.size() && positions[end].first == positions[begin].first; ++end)
    {
    }
    shared += positions[end - 1].second != positions[begin].second ? 1 : 0;
  }
  return shared;
}

/// Without global point ids two ranks' copies of one point cannot be told from two
/// points that merely coincide (the Cornell box's walls meet in such points, each
/// averaged alone in serial), so each piece keeps its own points: said where that
/// differs from serial, the points at one position in several pieces.
vtkSmartPointer<vtkPoints> piecesOwnPoints(vtkObject* filter, const Received& got,
  const std::vector<vtkIdType>& rankPoints, std::vector<std::vector<vtkIdType>>& pointOfRank)
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  std::vector<std::pair<std::array<double, 3>, int>> positions; // (point, rank)
  for (int r = 0; r < static_cast<int>(got.pieces.size()); ++r)
  {
    pointOfRank[r].assign(rankPoints[r], -1);
    for (vtkIdType p = 0; p < rankPoints[r]; ++p)
    {
      double x[3];
      got.pieces[r]->GetPoint(p, x);
      pointOfRank[r][p] = points->InsertNextPoint(x);
      positions.push_back({ { x[0], x[1], x[2] }, r });
    }
  }
  const vtkIdType shared = sharedPositions(positions);
  if (shared > 0)
  {
    vtkWarningWithObjectMacro(filter, "The input has no global point ids: point data Radiosity "
                                      "at the "
        << shared
        << " positions that several ranks' pieces share averages each piece's own cells. Give "
           "the points global ids before distributing them for the serial values there.");
  }
  return points;
}

/// The whole scene's polygons in `got.order`, their point ids renumbered; an id outside
/// its piece stays out of range (-1), for sr::Scene::build to refuse as in serial. Where
/// each came from goes to `cellRank` and `cellLocalId`.
vtkSmartPointer<vtkCellArray> wholePolygons(const Received& got,
  const std::vector<vtkIdType>& rankPoints, const std::vector<std::vector<vtkIdType>>& pointOfRank,
  std::vector<int>& cellRank, std::vector<vtkIdType>& cellLocalId)
{
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  cellRank.resize(got.order.size());
  cellLocalId.resize(got.order.size());
  std::vector<vtkIdType> ids;
  for (std::size_t i = 0; i < got.order.size(); ++i)
  {
    const auto [r, k] = got.order[i];
    vtkIdType npts;
    const vtkIdType* pts;
    got.pieces[r]->GetPolys()->GetCellAtId(k, npts, pts);
    ids.resize(npts);
    for (vtkIdType v = 0; v < npts; ++v)
    {
      ids[v] = pts[v] >= 0 && pts[v] < rankPoints[r] ? pointOfRank[r][pts[v]] : -1;
    }
    polys->InsertNextCell(npts, ids.data());
    cellRank[i] = r;
    cellLocalId[i] = infoOf(got.pieces[r], FirstPoly) + k;
  }
  return polys;
}

/// The whole scene as the solve takes it: polygons only, the radiometry arrays (may be
/// null) under their own names.
vtkSmartPointer<vtkPolyData> wholeScene(
  vtkPoints* points, vtkCellArray* polys, vtkDataArray* emission, vtkDataArray* reflectance)
{
  auto whole = vtkSmartPointer<vtkPolyData>::New();
  whole->SetPoints(points);
  whole->SetPolys(polys);
  if (emission)
  {
    whole->GetCellData()->AddArray(emission);
  }
  if (reflectance)
  {
    whole->GetCellData()->AddArray(reflectance);
  }
  return whole;
}

/// The marker of a solve that failed (said on rank 0): every output stays empty.
void markFailed(vtkFieldData* fd)
{
  vtkNew<vtkIdTypeArray> failed;
  failed->SetName(FailedName);
  failed->SetNumberOfTuples(1);
  failed->SetValue(0, 1);
  fd->AddArray(failed);
}

/// Every rank: its own input with its own results, unpacked from `mine` (names "c_",
/// "p_", "f_" for cell, point and field data), its own field data before the solve's.
void writeOwnResults(vtkPolyData* mine, vtkPolyData* input, vtkPolyData* output)
{
  vtkFieldData* got = mine->GetFieldData();
  if (!got || got->GetAbstractArray(FailedName) || got->GetNumberOfArrays() == 0)
  {
    return; // the solve failed (said on rank 0): every output stays empty
  }
  output->ShallowCopy(input);
  vtkNew<vtkFieldData> fd;
  if (input->GetFieldData())
  {
    fd->ShallowCopy(input->GetFieldData());
  }
  for (int a = 0; a < got->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = got->GetAbstractArray(a);
    const std::string name = array->GetName();
    array->SetName(name.substr(2).c_str());
    switch (name[0])
    {
      case 'c':
        output->GetCellData()->AddArray(array);
        break;
      case 'p':
        output->GetPointData()->AddArray(array);
        break;
      default:
        fd->AddArray(array);
    }
  }
  output->SetFieldData(fd);
}

/// Rank 0's header for a distributed solve: whether there is a scene to solve, and the
/// memory budget every rank must use (the solver's choices depend on it, and differing
/// choices would leave ranks waiting). A form-factor file rank 0 cannot write stops
/// every rank here, before the solve (only rank 0 writes it; the others must not wait
/// for a rank that gave up).
void leadHeader(vtkObject* filter, vtkPolyData* whole, const char* formFactorFileName,
  double memoryBudgetMiB, double header[2])
{
  const std::string bad = formFactorFileName && *formFactorFileName
    ? sr::checkFormFactorFileName(formFactorFileName)
    : "";
  if (whole && !bad.empty())
  {
    vtkErrorWithObjectMacro(filter, "Cannot write FormFactorFileName: " << bad << ".");
    header[0] = 0;
  }
  header[1] = memoryBudgetMiB > 0 ? memoryBudgetMiB * 1048576.0
                                  : static_cast<double>(sr::defaultMemoryBudgetBytes());
}

/// This rank's part in the distributed solve: the lead on rank 0, its share of the
/// matrix rows, the sum over the ranks by AllReduce, rank 0's memory budget.
SolveRole roleOf(vtkMultiProcessController* controller, double memoryBudgetBytes)
{
  const int rank = controller->GetLocalProcessId();
  SolveRole role;
  role.lead = rank == 0;
  role.memoryBudgetBytes = static_cast<std::size_t>(memoryBudgetBytes);
  role.distribution.rank = rank;
  role.distribution.ranks = controller->GetNumberOfProcesses();
  role.distribution.sum = [controller](double* values, std::size_t count)
  {
    std::vector<double> mine(values, values + count);
    controller->AllReduce(mine.data(), values, static_cast<vtkIdType>(count),
      vtkCommunicator::SUM_OP);
  };
  return role;
}

} // namespace

//------------------------------------------------------------------------------
vtkMultiProcessController* distributedController()
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  return controller && controller->GetNumberOfProcesses() > 1 ? controller : nullptr;
}

//------------------------------------------------------------------------------
DistributedScene::DistributedScene(vtkMultiProcessController* controller)
  : Controller(controller)
{
}

//------------------------------------------------------------------------------
vtkPolyData* DistributedScene::gather(vtkObject* filter, vtkPolyData* input,
  vtkAbstractArray* emission, vtkAbstractArray* reflectance)
{
  vtkSmartPointer<vtkPolyData> piece = makePiece(filter, input, emission, reflectance);
  std::vector<vtkSmartPointer<vtkDataObject>> received;
  this->Controller->Gather(piece, received, 0);
  if (this->Controller->GetLocalProcessId() != 0)
  {
    return nullptr;
  }

  // Rank 0: the whole scene.
  const int ranks = this->Controller->GetNumberOfProcesses();
  this->RankCells.assign(ranks, 0);
  this->RankPoints.assign(ranks, 0);
  this->PointOfRank.assign(ranks, {});
  Received got;
  if (!readPieces(filter, received, ranks, got, this->RankCells, this->RankPoints))
  {
    return nullptr;
  }
  if (got.order.empty() && got.totalCells > 0)
  {
    // The serial message; without this the empty whole would be called "Empty input".
    vtkErrorWithObjectMacro(
      filter, "Input has no polygons (only vertices, lines or strips): patches are surfaces.");
    return nullptr;
  }
  putInSerialOrder(got);
  vtkSmartPointer<vtkPoints> points = got.anyPoints && got.allPointIds
    ? pointsById(got, this->RankPoints, this->PointOfRank)
    : piecesOwnPoints(filter, got, this->RankPoints, this->PointOfRank);
  vtkSmartPointer<vtkCellArray> polys =
    wholePolygons(got, this->RankPoints, this->PointOfRank, this->CellRank, this->CellLocalId);

  bool ok = true;
  auto wholeEmission = concatenate(filter, "Emission", got.pieces, 0, HasEmission, got.order, ok);
  auto wholeReflectance = ok
    ? concatenate(filter, "Reflectance", got.pieces, wholeEmission ? 1 : 0, HasReflectance, got.order, ok)
    : nullptr;
  if (!ok)
  {
    return nullptr;
  }
  this->Whole = wholeScene(points, polys, wholeEmission, wholeReflectance);
  this->WholeEmission = wholeEmission;
  this->WholeReflectance = wholeReflectance;
  return this->Whole;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPolyData> DistributedScene::resultOfRank(vtkPolyData* wholeResult, int r) const
{
  vtkNew<vtkPolyData> result;
  vtkFieldData* fd = result->GetFieldData();
  if (!wholeResult || !this->Whole)
  {
    markFailed(fd);
    return result.GetPointer();
  }
  vtkCellData* wholeCells = wholeResult->GetCellData();
  for (int a = 0; a < wholeCells->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* all = wholeCells->GetArray(a);
    // The scene's own arrays (emission, reflectance) are the input's business.
    if (!all || all == this->WholeEmission || all == this->WholeReflectance)
    {
      continue;
    }
    fd->AddArray(this->cellPart(all, r));
  }
  vtkPointData* wholePoints = wholeResult->GetPointData();
  for (int a = 0; a < wholePoints->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* all = wholePoints->GetArray(a);
    if (all)
    {
      fd->AddArray(this->pointPart(all, r));
    }
  }
  vtkFieldData* stats = wholeResult->GetFieldData();
  for (int a = 0; a < stats->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* all = stats->GetAbstractArray(a);
    auto part = vtk::TakeSmartPointer(all->NewInstance());
    part->DeepCopy(all);
    part->SetName((std::string("f_") + all->GetName()).c_str());
    fd->AddArray(part);
  }
  return result.GetPointer();
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkDataArray> DistributedScene::cellPart(vtkDataArray* all, int r) const
{
  auto part = vtk::TakeSmartPointer(all->NewInstance());
  part->SetName((std::string("c_") + all->GetName()).c_str());
  part->SetNumberOfComponents(all->GetNumberOfComponents());
  part->SetNumberOfTuples(this->RankCells[r]);
  part->Fill(0.0); // cells that are no polygon, as in serial
  for (std::size_t i = 0; i < this->CellRank.size(); ++i)
  {
    if (this->CellRank[i] == r)
    {
      part->SetTuple(this->CellLocalId[i], static_cast<vtkIdType>(i), all);
    }
  }
  return part;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkDataArray> DistributedScene::pointPart(vtkDataArray* all, int r) const
{
  auto part = vtk::TakeSmartPointer(all->NewInstance());
  part->SetName((std::string("p_") + all->GetName()).c_str());
  part->SetNumberOfComponents(all->GetNumberOfComponents());
  part->SetNumberOfTuples(this->RankPoints[r]);
  part->Fill(0.0);
  for (vtkIdType p = 0; p < this->RankPoints[r]; ++p)
  {
    if (this->PointOfRank[r][p] >= 0)
    {
      part->SetTuple(p, this->PointOfRank[r][p], all);
    }
  }
  return part;
}

//------------------------------------------------------------------------------
void DistributedScene::scatter(vtkPolyData* wholeResult, vtkPolyData* input, vtkPolyData* output)
{
  // What travels: a vtkPolyData with field data only (its arrays keep their own tuple
  // counts when marshalled), cell arrays as "c_NAME", point arrays "p_NAME", the solve's
  // field data "f_NAME".
  // The double arrays travel apart, as their bytes: the data object's marshalling writes
  // them as text to 11 digits, and a rank's piece is to be the serial one bit for bit.
  vtkSmartPointer<vtkPolyData> mine = vtkSmartPointer<vtkPolyData>::New();
  if (this->Controller->GetLocalProcessId() == 0)
  {
    const int ranks = this->Controller->GetNumberOfProcesses();
    for (int r = ranks - 1; r >= 0; --r) // rank 0's own last: it is kept, not sent
    {
      vtkSmartPointer<vtkPolyData> result = this->resultOfRank(wholeResult, r);
      if (r == 0)
      {
        mine = result;
        continue;
      }
      // Each with its place among the arrays, so that the rank gets them in serial order.
      std::vector<vtkSmartPointer<vtkDataArray>> exact;
      std::vector<int> places;
      vtkFieldData* fd = result->GetFieldData();
      for (int a = fd->GetNumberOfArrays(); a-- > 0;)
      {
        vtkDataArray* array = vtkDataArray::SafeDownCast(fd->GetAbstractArray(a));
        if (array && array->GetDataType() == VTK_DOUBLE)
        {
          exact.insert(exact.begin(), array);
          places.insert(places.begin(), a);
          fd->RemoveArray(a);
        }
      }
      this->Controller->Send(result, r, ResultTag);
      int count = static_cast<int>(exact.size());
      this->Controller->Send(&count, 1, r, ResultTag + 1);
      if (count > 0)
      {
        this->Controller->Send(places.data(), count, r, ResultTag + 1);
      }
      for (vtkDataArray* array : exact)
      {
        this->Controller->Send(array, r, ResultTag + 2);
      }
    }
  }
  else
  {
    waitSleeping(this->Controller, 0, ResultTag);
    this->Controller->Receive(mine, 0, ResultTag);
    int count = 0;
    this->Controller->Receive(&count, 1, 0, ResultTag + 1);
    std::vector<int> places(static_cast<std::size_t>(std::max(count, 0)));
    if (count > 0)
    {
      this->Controller->Receive(places.data(), count, 0, ResultTag + 1);
    }
    // The arrays put back in their places among the others.
    vtkFieldData* rest = mine->GetFieldData();
    vtkNew<vtkFieldData> ordered;
    const int total = rest->GetNumberOfArrays() + count;
    for (int a = 0, k = 0, other = 0; a < total; ++a)
    {
      if (k < count && places[static_cast<std::size_t>(k)] == a)
      {
        vtkNew<vtkDoubleArray> array;
        this->Controller->Receive(array, 0, ResultTag + 2);
        ordered->AddArray(array);
        ++k;
      }
      else if (other < rest->GetNumberOfArrays())
      {
        ordered->AddArray(rest->GetAbstractArray(other++));
      }
    }
    mine->SetFieldData(ordered);
  }
  writeOwnResults(mine, input, output);
}

//------------------------------------------------------------------------------
bool solveOnEveryRank(vtkObject* filter, vtkMultiProcessController* controller,
  vtkPolyData* whole, DistributedScene& distributed, const char* formFactorFileName,
  double memoryBudgetMiB, const SceneSolve& solve, vtkPolyData* wholeResult, vtkTable* history)
{
  const int rank = controller->GetLocalProcessId();
  double header[2] = { whole ? 1.0 : 0.0, 0.0 };
  if (rank == 0)
  {
    leadHeader(filter, whole, formFactorFileName, memoryBudgetMiB, header);
  }
  controller->Broadcast(header, 2, 0);
  if (header[0] == 0)
  {
    return false; // the gather failed (said on rank 0)
  }
  vtkSmartPointer<vtkPolyData> scene = whole;
  if (rank != 0)
  {
    scene = vtkSmartPointer<vtkPolyData>::New();
  }
  controller->Broadcast(scene, 0);
  vtkAbstractArray* emission =
    rank == 0 ? distributed.wholeEmission() : scene->GetCellData()->GetAbstractArray("Emission");
  vtkAbstractArray* reflectance = rank == 0
    ? distributed.wholeReflectance()
    : scene->GetCellData()->GetAbstractArray("Reflectance");
  const SolveRole role = roleOf(controller, header[1]);
  if (rank == 0)
  {
    return solve(scene, emission, reflectance, wholeResult, history, role);
  }
  // The other ranks repeat rank 0's checks and messages: keep them quiet.
  vtkNew<vtkPolyData> unused;
  vtkNew<vtkTable> unusedHistory;
  const int display = vtkObject::GetGlobalWarningDisplay();
  vtkObject::GlobalWarningDisplayOff();
  solve(scene, emission, reflectance, unused, unusedHistory, role);
  vtkObject::SetGlobalWarningDisplay(display);
  return false;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPolyData> gatherOnRankZero(
  vtkMultiProcessController* controller, vtkPolyData* input)
{
  vtkNew<vtkPolyData> piece;
  piece->ShallowCopy(input);
  std::vector<vtkSmartPointer<vtkDataObject>> received;
  controller->Gather(piece, received, 0);
  if (controller->GetLocalProcessId() != 0)
  {
    return nullptr;
  }
  std::vector<vtkPolyData*> withCells;
  int firstRank = -1;
  for (std::size_t r = 0; r < received.size(); ++r)
  {
    auto* p = vtkPolyData::SafeDownCast(received[r]);
    if (p && p->GetNumberOfCells() > 0)
    {
      withCells.push_back(p);
      firstRank = firstRank < 0 ? static_cast<int>(r) : firstRank;
    }
  }
  if (withCells.empty() || (withCells.size() == 1 && firstRank == 0))
  {
    // Everything is here already (or nothing is anywhere: the serial "Empty input").
    return input;
  }
  if (withCells.size() == 1)
  {
    return withCells[0];
  }
  // Appended in rank order: cell ids count rank 0's cells first, then rank 1's...
  vtkNew<vtkAppendPolyData> append;
  for (vtkPolyData* p : withCells)
  {
    append->AddInputData(p);
  }
  append->Update();
  return append->GetOutput();
}

} // namespace shaftradiosity
