/**
 * @class   vtkShaftGeometryFilter
 * @brief   shows the shaft between two patches and the candidate-list walk that used it
 *
 * vtkShaftGeometryFilter makes the shaft culling of vtkShaftRadiosityFilter visible.
 * For one emitter and one receiver of the input scene it forms the shaft (Haines &
 * Wallace, "Shaft Culling for Efficient Ray-Cast Radiosity", 1991) exactly as the
 * radiosity filter does, walks the same hierarchy to build the candidate list, and
 * outputs both as geometry. The algorithm lives in the engine (Filters/Engine:
 * sr::inspectShaft, which calls sr::formPatchShaft or sr::formShaft and
 * sr::buildCandidateList; sr::shaftPolyhedron); this class only converts data.
 *
 * Input: the scene vtkShaftRadiosityFilter takes, a vtkPolyData whose polygons are the
 * patches (radiometry arrays are not needed). The reference items are chosen by input
 * cell id:
 * - by default EmitterId and ReceiverId, one patch each;
 * - with UseCellLists on, EmitterCellIds and ReceiverCellIds, so that a whole object
 *   (a ceiling light of many quads, one block) is one reference item: its reference box
 *   is the bounds of all its cells, and none of its cells can be a candidate.
 *
 * Output port 0 ("Shaft"): the shaft as a closed convex polyhedron, the extent box
 * clipped by every plane of the plane set (sr::shaftPolyhedron). The shaft's tolerance
 * is not drawn: its tests accept points up to "ShaftTolerance" (or a plane's
 * "PlaneSlack") outside the faces shown. Cell data "Part" (0 = extent-box face, 1 =
 * plane of the plane set) and "PartIndex" (face 0..5 = -x, +x, -y, +y, -z, +z, or plane
 * index). Field data "PlaneCount", "PlaneEquations" (PlaneCount tuples nx ny nz d, unit
 * normals; the joining planes first, then the reference planes), "PlaneSlack" (per
 * plane: a point p is outside where n.p + d > slack; the tolerance for joining planes,
 * minus half of it for reference planes), "ShaftTolerance", "ExtentBox",
 * "ReferenceBoxA" and "ReferenceBoxB" (xmin xmax ymin ymax zmin zmax).
 *
 * Output port 1 ("Candidate Walk"): the two reference boxes and every hierarchy item
 * the candidate-list walk classified, bounding-volume nodes as boxes (six quads each)
 * and objects as their triangles. Cell data "Classification" (0 outside, 1 overlapping,
 * 2 inside, 3 reference), "Depth" (in the hierarchy, -1 for the reference boxes),
 * "IsCandidate" (1 on the final candidate list), "ItemType" (0 reference box, 1 node,
 * 2 triangle), "ItemId" (0/1 for reference boxes A/B, the node or triangle id) and
 * "InputCellId" (the triangle's input cell, -1 for boxes). With OutputVisitedItems off,
 * only the reference boxes and the candidates are written.
 *
 * Both outputs carry the field data "CandidateCount", "ItemsVisited", "ShaftEmpty"
 * (1 when the candidate list is empty: the two reference items see each other fully)
 * and "ReferencePlanes" (how many planes of the set are the patches' own planes: those
 * of the solve's shaft for one facing patch against one; 0 for the box shaft of cell
 * lists or of a pair that does not face).
 *
 * Bad input (an empty scene, no polygons, ids out of range or not naming polygons,
 * emitter equal to receiver, a degenerate reference cell, an empty cell list)
 * reports vtkErrorMacro and gives empty outputs.
 *
 * @sa
 * vtkShaftRadiosityFilter vtkCornellBoxSource
 */
#ifndef vtkShaftGeometryFilter_h
#define vtkShaftGeometryFilter_h

#include "ShaftRadiosityFiltersModule.h" // for export macro
#include "vtkNew.h"                      // for vtkNew
#include "vtkPolyDataAlgorithm.h"

class vtkIdList;

class SHAFTRADIOSITYFILTERS_EXPORT vtkShaftGeometryFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkShaftGeometryFilter* New();
  vtkTypeMacro(vtkShaftGeometryFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Values of the cell array "Classification" on output port 1.
  enum Classifications
  {
    CLASSIFICATION_OUTSIDE = 0,
    CLASSIFICATION_OVERLAPPING = 1,
    CLASSIFICATION_INSIDE = 2,
    CLASSIFICATION_REFERENCE = 3
  };

  ///@{
  /**
   * Input cell id of the emitter and of the receiver patch (used when UseCellLists is
   * off). Defaults 0 and 1.
   */
  vtkSetMacro(EmitterId, vtkIdType);
  vtkGetMacro(EmitterId, vtkIdType);
  vtkSetMacro(ReceiverId, vtkIdType);
  vtkGetMacro(ReceiverId, vtkIdType);
  ///@}

  ///@{
  /**
   * When on, the reference items are the cells of EmitterCellIds and ReceiverCellIds
   * instead of EmitterId and ReceiverId. Default off.
   */
  vtkSetMacro(UseCellLists, bool);
  vtkGetMacro(UseCellLists, bool);
  vtkBooleanMacro(UseCellLists, bool);
  ///@}

  ///@{
  /**
   * A link of the hierarchical solve: at 0 or more, each reference item grows to the
   * clusters of the hierarchical solve's tree at that depth that hold its cells (the
   * radiosity filter's ClusterLevel draws the same clusters), and the shaft is the one
   * between the clusters' boxes, as that solver forms it for their link. Two cells in one
   * cluster at that depth are an error: choose a deeper level. Default -1: the items as
   * given.
   */
  vtkSetClampMacro(ClusterLevel, int, -1, 64);
  vtkGetMacro(ClusterLevel, int);
  ///@}

  ///@{
  /**
   * The input cells making up the emitter (the receiver) in cell-list mode. The lists
   * are copied; AddEmitterCellId/ClearEmitterCellIds are what ParaView's repeatable
   * property calls.
   */
  void SetEmitterCellIds(vtkIdList* ids);
  vtkIdList* GetEmitterCellIds() { return this->EmitterCellIds; }
  void AddEmitterCellId(vtkIdType id);
  void ClearEmitterCellIds();
  void SetReceiverCellIds(vtkIdList* ids);
  vtkIdList* GetReceiverCellIds() { return this->ReceiverCellIds; }
  void AddReceiverCellId(vtkIdType id);
  void ClearReceiverCellIds();
  ///@}

  ///@{
  /**
   * When on (the default), output port 1 holds every item the candidate-list walk
   * classified; when off, only the reference boxes and the candidates.
   */
  vtkSetMacro(OutputVisitedItems, bool);
  vtkGetMacro(OutputVisitedItems, bool);
  vtkBooleanMacro(OutputVisitedItems, bool);
  ///@}

protected:
  vtkShaftGeometryFilter();
  ~vtkShaftGeometryFilter() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkIdType EmitterId = 0;
  vtkIdType ReceiverId = 1;
  bool UseCellLists = false;
  int ClusterLevel = -1;
  vtkNew<vtkIdList> EmitterCellIds;
  vtkNew<vtkIdList> ReceiverCellIds;
  bool OutputVisitedItems = true;

private:
  vtkShaftGeometryFilter(const vtkShaftGeometryFilter&) = delete;
  void operator=(const vtkShaftGeometryFilter&) = delete;
};

#endif
