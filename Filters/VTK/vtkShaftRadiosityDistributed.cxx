#include "vtkShaftRadiosityDistributed.h"

#include "vtkShaftRadiositySceneInput.h"

#include "vtkAbstractArray.h"
#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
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
  // This rank's piece: its polygons and what the solve reads of them. Nothing here
  // returns early: every rank must reach the Gather below.
  const vtkIdType numPolys = input->GetPolys() ? input->GetPolys()->GetNumberOfCells() : 0;
  const vtkIdType firstPoly = input->GetNumberOfVerts() + input->GetNumberOfLines();
  bool refused = false;
  vtkNew<vtkPolyData> piece;
  vtkNew<vtkPoints> noPoints;
  piece->SetPoints(input->GetPoints() ? input->GetPoints() : noPoints.GetPointer());
  if (numPolys > 0)
  {
    piece->SetPolys(input->GetPolys());
    if (input->GetNumberOfStrips() > 0)
    {
      vtkWarningWithObjectMacro(filter, "Ignoring " << input->GetNumberOfStrips()
                                                    << " triangle strips; run vtkTriangleFilter "
                                                       "first to include them.");
    }
    // Arrays that cannot give radiometry are refused where they are, with the serial
    // run's message; the other checks need the whole scene and are made on rank 0.
    const vtkIdType cellsRead = firstPoly + numPolys;
    refused = (emission && !checkRadiometryArray(filter, "Emission", emission, cellsRead)) ||
      (reflectance && !checkRadiometryArray(filter, "Reflectance", reflectance, cellsRead));
    if (!refused)
    {
      // Array 0: emission, array 1: reflectance, when present (gather() reads them by index).
      if (emission)
      {
        piece->GetCellData()->AddArray(polygonValues(emission, firstPoly, numPolys));
      }
      if (reflectance)
      {
        piece->GetCellData()->AddArray(polygonValues(reflectance, firstPoly, numPolys));
      }
    }
  }
  auto cellIds = globalIds(input->GetCellData()->GetGlobalIds(), firstPoly, numPolys, GlobalCellIdName);
  if (numPolys > 0 && cellIds)
  {
    piece->GetCellData()->AddArray(cellIds);
  }
  // Without global ids: RedistributeDataSet's vtkOriginalCellIds (the cell's index in
  // the data it redistributed) order the cells as serial did when that data was on one
  // rank (a reader's, a source's), the usual case; rank 0 checks they are unique.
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
  info->SetValue(HasCellIds, cellIds ? 1 : 0);
  info->SetValue(HasPointIds, pointIds ? 1 : 0);
  info->SetValue(HasOriginalIds, originalIds ? 1 : 0);
  piece->GetFieldData()->AddArray(info);

  std::vector<vtkSmartPointer<vtkDataObject>> received;
  this->Controller->Gather(piece, received, 0);
  if (this->Controller->GetLocalProcessId() != 0)
  {
    return nullptr;
  }

  // Rank 0: the whole scene.
  const int ranks = this->Controller->GetNumberOfProcesses();
  std::vector<vtkPolyData*> pieces(ranks, nullptr);
  this->RankCells.assign(ranks, 0);
  this->RankPoints.assign(ranks, 0);
  this->PointOfRank.assign(ranks, {});
  vtkIdType totalCells = 0;
  bool allCellIds = true;
  bool allOriginalIds = true;
  bool allPointIds = true;
  bool anyPoints = false;
  std::vector<std::pair<int, vtkIdType>> order; // (rank, polygon of its piece)
  for (int r = 0; r < ranks && r < static_cast<int>(received.size()); ++r)
  {
    pieces[r] = vtkPolyData::SafeDownCast(received[r]);
    if (!pieces[r])
    {
      continue;
    }
    if (infoOf(pieces[r], Refused))
    {
      if (r != 0) // rank 0 has said why already
      {
        vtkErrorWithObjectMacro(filter, "Rank " << r << " refused its piece (see its message); "
                                                "no rank outputs a result.");
      }
      return nullptr;
    }
    this->RankCells[r] = infoOf(pieces[r], NumCells);
    this->RankPoints[r] = infoOf(pieces[r], NumPoints);
    totalCells += this->RankCells[r];
    const vtkIdType polys = infoOf(pieces[r], NumPolys);
    for (vtkIdType k = 0; k < polys; ++k)
    {
      order.emplace_back(r, k);
    }
    allCellIds = allCellIds && (polys == 0 || infoOf(pieces[r], HasCellIds));
    allOriginalIds = allOriginalIds && (polys == 0 || infoOf(pieces[r], HasOriginalIds));
    if (this->RankPoints[r] > 0)
    {
      anyPoints = true;
      allPointIds = allPointIds && infoOf(pieces[r], HasPointIds);
    }
  }
  if (order.empty() && totalCells > 0)
  {
    // The serial message; without this the empty whole would be called "Empty input".
    vtkErrorWithObjectMacro(
      filter, "Input has no polygons (only vertices, lines or strips): patches are surfaces.");
    return nullptr;
  }

  // The serial order: by global cell id (RedistributeDataSet adds them, numbered in the
  // order of the data it distributed), else rank by rank. The solve is not invariant to
  // the patch order to 1e-9 (equal-area pairs are integrated from the lower index, the
  // hierarchy splits ties by index), so this is what makes pieces equal serial.
  const char* orderName = allCellIds ? GlobalCellIdName : allOriginalIds ? OriginalCellIdName : nullptr;
  if (orderName && !order.empty())
  {
    auto id = [&](const std::pair<int, vtkIdType>& e)
    {
      return vtkIdTypeArray::SafeDownCast(
        pieces[e.first]->GetCellData()->GetAbstractArray(orderName))->GetValue(e.second);
    };
    auto sorted = order;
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
      order.swap(sorted);
    }
  }

  // Points: shared by global point id (a point on a piece boundary is one point again,
  // so its area-weighted average covers the cells of every rank, as in serial), else
  // each piece's own.
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  if (anyPoints && allPointIds)
  {
    std::vector<std::pair<vtkIdType, std::pair<int, vtkIdType>>> byId; // gpid, (rank, point)
    for (int r = 0; r < ranks; ++r)
    {
      if (!pieces[r] || this->RankPoints[r] == 0)
      {
        continue;
      }
      auto* ids = vtkIdTypeArray::SafeDownCast(
        pieces[r]->GetPointData()->GetAbstractArray(GlobalPointIdName));
      for (vtkIdType p = 0; p < this->RankPoints[r]; ++p)
      {
        byId.push_back({ ids->GetValue(p), { r, p } });
      }
      this->PointOfRank[r].assign(this->RankPoints[r], -1);
    }
    std::stable_sort(byId.begin(), byId.end(),
      [](const auto& a, const auto& b) { return a.first < b.first; });
    for (std::size_t i = 0; i < byId.size(); ++i)
    {
      const auto& [r, p] = byId[i].second;
      if (i == 0 || byId[i].first != byId[i - 1].first)
      {
        points->InsertNextPoint(pieces[r]->GetPoint(p));
      }
      this->PointOfRank[r][p] = points->GetNumberOfPoints() - 1;
    }
  }
  else
  {
    // Without global point ids two ranks' copies of one point cannot be told from two
    // points that merely coincide (the Cornell box's walls meet in such points, each
    // averaged alone in serial), so each piece keeps its own: say where that differs
    // from serial, the points at one position in several pieces.
    std::vector<std::pair<std::array<double, 3>, int>> positions; // (point, rank)
    for (int r = 0; r < ranks; ++r)
    {
      this->PointOfRank[r].assign(this->RankPoints[r], -1);
      for (vtkIdType p = 0; p < this->RankPoints[r]; ++p)
      {
        double x[3];
        pieces[r]->GetPoint(p, x);
        this->PointOfRank[r][p] = points->InsertNextPoint(x);
        positions.push_back({ { x[0], x[1], x[2] }, r });
      }
    }
    std::sort(positions.begin(), positions.end());
    vtkIdType shared = 0;
    for (std::size_t begin = 0, end = 0; begin < positions.size(); begin = end)
    {
      // One run of equal positions, its ranks ascending: shared when they differ.
      for (end = begin + 1; end < positions.size() && positions[end].first == positions[begin].first; ++end)
      {
      }
      shared += positions[end - 1].second != positions[begin].second ? 1 : 0;
    }
    if (shared > 0)
    {
      vtkWarningWithObjectMacro(filter, "The input has no global point ids: point data Radiosity "
                                        "at the "
          << shared
          << " positions that several ranks' pieces share averages each piece's own cells. Give "
             "the points global ids before distributing them for the serial values there.");
    }
  }

  // Polygons in that order, their point ids renumbered; an id outside its piece stays
  // out of range (-1), for sr::Scene::build to refuse as in serial.
  vtkNew<vtkCellArray> polys;
  this->CellRank.resize(order.size());
  this->CellLocalId.resize(order.size());
  std::vector<vtkIdType> ids;
  for (std::size_t i = 0; i < order.size(); ++i)
  {
    const auto [r, k] = order[i];
    vtkIdType npts;
    const vtkIdType* pts;
    pieces[r]->GetPolys()->GetCellAtId(k, npts, pts);
    ids.resize(npts);
    for (vtkIdType v = 0; v < npts; ++v)
    {
      ids[v] = pts[v] >= 0 && pts[v] < this->RankPoints[r] ? this->PointOfRank[r][pts[v]] : -1;
    }
    polys->InsertNextCell(npts, ids.data());
    this->CellRank[i] = r;
    this->CellLocalId[i] = infoOf(pieces[r], FirstPoly) + k;
  }

  bool ok = true;
  auto wholeEmission = concatenate(filter, "Emission", pieces, 0, HasEmission, order, ok);
  auto wholeReflectance = ok
    ? concatenate(filter, "Reflectance", pieces, wholeEmission ? 1 : 0, HasReflectance, order, ok)
    : nullptr;
  if (!ok)
  {
    return nullptr;
  }
  this->Whole = vtkSmartPointer<vtkPolyData>::New();
  this->Whole->SetPoints(points);
  this->Whole->SetPolys(polys);
  if (wholeEmission)
  {
    this->Whole->GetCellData()->AddArray(wholeEmission);
  }
  if (wholeReflectance)
  {
    this->Whole->GetCellData()->AddArray(wholeReflectance);
  }
  this->WholeEmission = wholeEmission;
  this->WholeReflectance = wholeReflectance;
  return this->Whole;
}

//------------------------------------------------------------------------------
void DistributedScene::scatter(vtkPolyData* wholeResult, vtkPolyData* input, vtkPolyData* output)
{
  // What travels: a vtkPolyData with field data only (its arrays keep their own tuple
  // counts when marshalled), cell arrays as "c_NAME", point arrays "p_NAME", the solve's
  // field data "f_NAME".
  vtkSmartPointer<vtkPolyData> mine = vtkSmartPointer<vtkPolyData>::New();
  const int ranks = this->Controller->GetNumberOfProcesses();
  if (this->Controller->GetLocalProcessId() == 0)
  {
    for (int r = ranks - 1; r >= 0; --r) // rank 0's own last: it is kept, not sent
    {
      vtkNew<vtkPolyData> result;
      vtkFieldData* fd = result->GetFieldData();
      if (!wholeResult || !this->Whole)
      {
        vtkNew<vtkIdTypeArray> failed;
        failed->SetName(FailedName);
        failed->SetNumberOfTuples(1);
        failed->SetValue(0, 1);
        fd->AddArray(failed);
      }
      else
      {
        vtkCellData* wholeCells = wholeResult->GetCellData();
        for (int a = 0; a < wholeCells->GetNumberOfArrays(); ++a)
        {
          vtkDataArray* all = wholeCells->GetArray(a);
          // The scene's own arrays (emission, reflectance) are the input's business.
          if (!all || all == this->WholeEmission || all == this->WholeReflectance)
          {
            continue;
          }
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
          fd->AddArray(part);
        }
        vtkPointData* wholePoints = wholeResult->GetPointData();
        for (int a = 0; a < wholePoints->GetNumberOfArrays(); ++a)
        {
          vtkDataArray* all = wholePoints->GetArray(a);
          if (!all)
          {
            continue;
          }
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
          fd->AddArray(part);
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
      }
      if (r == 0)
      {
        mine = result.GetPointer();
      }
      else
      {
        this->Controller->Send(result, r, ResultTag);
      }
    }
  }
  else
  {
    waitSleeping(this->Controller, 0, ResultTag);
    this->Controller->Receive(mine, 0, ResultTag);
  }

  // Every rank: its own input with its own results.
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
