/**
 * @file    vtkShaftRadiosityDistributed.h
 * @brief   The filters under MPI (ParaView's pvbatch, pvserver): pieces gathered into
 *          one scene on rank 0 (private, not wrapped)
 *
 * Visibility needs the whole scene: a shadow on one rank's floor may be cast by a box
 * on another rank. So every rank sends its piece to rank 0, which puts the whole scene
 * together (and the filter broadcasts it, so that all ranks share the solve's matrix
 * rows), and sends each rank the results of its own cells and points back
 * (DistributedScene). The geometry filters (shaft, occupancy
 * grid) run on the gathered scene on rank 0 and leave the other ranks' outputs empty
 * (gatherOnRankZero).
 *
 * Every function here is collective: each rank of the controller must call it, in the
 * same order, or the ranks wait on each other forever. ParaView executes a filter on
 * every rank, so a RequestData that calls them unconditionally is safe.
 */
#ifndef vtkShaftRadiosityDistributed_h
#define vtkShaftRadiosityDistributed_h

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include "Radiosity.h" // sr::RadiosityOptions::Distribution

#include <cstddef>
#include <functional>
#include <vector>

class vtkAbstractArray;
class vtkDataArray;
class vtkMultiProcessController;
class vtkObject;
class vtkPolyData;
class vtkTable;

namespace shaftradiosity
{

/// The global controller when there is more than one rank, else nullptr (serial:
/// plain python3, pvpython, a single-rank pvbatch).
vtkMultiProcessController* distributedController();

/// One solve over all ranks' pieces: gather(), solveOnEveryRank(), then scatter(), on
/// every rank.
class DistributedScene
{
public:
  explicit DistributedScene(vtkMultiProcessController* controller);

  /**
   * Collective. Sends this rank's polygons, its emission and reflectance (the input
   * arrays to process, may be null) and its global cell and point ids, if it has them,
   * to rank 0. Returns, on rank 0, the whole scene: polygons only, ordered by global
   * cell id when every piece has them (so a partitioned scene comes back in its serial
   * order), else by RedistributeDataSet's vtkOriginalCellIds when they are unique, else
   * by rank, points shared by global point id when every piece has them
   * (else each piece's points stay its own), the arrays under their own names at
   * `wholeEmission` / `wholeReflectance`. Returns nullptr on every other rank, and on
   * rank 0 when a rank refused its piece (said there) or the pieces disagree (said
   * here).
   */
  vtkPolyData* gather(vtkObject* filter, vtkPolyData* input, vtkAbstractArray* emission,
    vtkAbstractArray* reflectance);
  vtkAbstractArray* wholeEmission() const { return this->WholeEmission; }
  vtkAbstractArray* wholeReflectance() const { return this->WholeReflectance; }

  /**
   * Collective. `wholeResult` (rank 0; nullptr when the solve failed): the whole scene
   * with the result arrays added to its cell and point data and the solve's field data.
   * Every rank gets the arrays of its own cells and points and writes `input` with them
   * (and its own field data followed by the solve's) into `output`; when the solve
   * failed every output stays empty.
   */
  void scatter(vtkPolyData* wholeResult, vtkPolyData* input, vtkPolyData* output);

private:
  /// Rank 0: what rank `r` gets back, packed for the trip (see scatter()).
  vtkSmartPointer<vtkPolyData> resultOfRank(vtkPolyData* wholeResult, int r) const;
  /// Rank `r`'s own cells' (points') tuples of the whole scene's array `all`.
  vtkSmartPointer<vtkDataArray> cellPart(vtkDataArray* all, int r) const;
  vtkSmartPointer<vtkDataArray> pointPart(vtkDataArray* all, int r) const;

  vtkMultiProcessController* Controller;
  vtkSmartPointer<vtkPolyData> Whole;
  vtkAbstractArray* WholeEmission = nullptr;
  vtkAbstractArray* WholeReflectance = nullptr;
  // Rank 0: where each whole-scene cell and point came from.
  std::vector<int> CellRank;                        // per whole cell
  std::vector<vtkIdType> CellLocalId;               // per whole cell: the rank's cell id
  std::vector<vtkIdType> RankCells, RankPoints;     // per rank: its input's counts
  std::vector<std::vector<vtkIdType>> PointOfRank;  // per rank, per local point: whole point or -1
};

/// Which part of a distributed solve this process plays (serial: the default).
struct SolveRole
{
  bool lead = true; ///< rank 0: writes the form-factor file (the others only compute)
  sr::RadiosityOptions::Distribution distribution;
  std::size_t memoryBudgetBytes = 0; ///< when set, instead of the filter's (rank 0's, for all)
};

/// The filter's serial solve of `scene` into `output` and `history`, playing `role`;
/// true when it wrote a result.
using SceneSolve = std::function<bool(vtkPolyData* scene, vtkAbstractArray* emission,
  vtkAbstractArray* reflectance, vtkPolyData* output, vtkTable* history, const SolveRole& role)>;

/**
 * Collective, after DistributedScene::gather. Rank 0 hands the gathered scene to every
 * rank, and all solve it together with `solve`, each computing its share of the stored
 * matrix's rows (RadiosityOptions::distribution, summed with AllReduce) under rank 0's
 * memory budget (`memoryBudgetMiB`, 0: automatic). Only rank 0 speaks, writes the
 * history and the form-factor file (`formFactorFileName`, checked before the solve),
 * and returns true with `wholeResult`; the others return false (scatter() takes the
 * result from rank 0).
 */
bool solveOnEveryRank(vtkObject* filter, vtkMultiProcessController* controller,
  vtkPolyData* whole, DistributedScene& distributed, const char* formFactorFileName,
  double memoryBudgetMiB, const SceneSolve& solve, vtkPolyData* wholeResult, vtkTable* history);

/**
 * Collective, for the geometry filters. Rank 0 gets every rank's piece in one vtkPolyData
 * (the input itself when only one rank has cells, else the pieces appended in rank
 * order); every other rank gets nullptr and should leave its outputs empty.
 */
vtkSmartPointer<vtkPolyData> gatherOnRankZero(
  vtkMultiProcessController* controller, vtkPolyData* input);

} // namespace shaftradiosity

#endif
