#include "vtkShaftGeometryFilter.h"

#include "vtkShaftRadiosityFieldData.h"
#include "vtkShaftRadiosityDistributed.h"
#include "vtkShaftRadiositySceneInput.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include "Inputs.h"
#include "ShaftInspection.h"

#include <set>
#include <vector>

vtkStandardNewMacro(vtkShaftGeometryFilter);

namespace
{

using shaftradiosity::addFieldTuple;
using shaftradiosity::addFieldValue;
using shaftradiosity::namedArray;

void addBoxField(vtkFieldData* fd, const char* name, const sr::Box& b)
{
  const double v[6] = { b.lo.x, b.hi.x, b.lo.y, b.hi.y, b.lo.z, b.hi.z };
  addFieldTuple(fd, name, v, 6);
}

/// Output port 1 under construction: polygons with one tuple per cell of each array.
struct WalkGeometry
{
  WalkGeometry() { points->SetDataTypeToDouble(); } // the engine works in double: so do its pictures
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  vtkSmartPointer<vtkIntArray> classification = namedArray<vtkIntArray>("Classification");
  vtkSmartPointer<vtkIntArray> depth = namedArray<vtkIntArray>("Depth");
  vtkSmartPointer<vtkIntArray> isCandidate = namedArray<vtkIntArray>("IsCandidate");
  vtkSmartPointer<vtkIntArray> itemType = namedArray<vtkIntArray>("ItemType");
  vtkSmartPointer<vtkIntArray> itemId = namedArray<vtkIntArray>("ItemId");
  vtkSmartPointer<vtkIdTypeArray> inputCell = namedArray<vtkIdTypeArray>("InputCellId");

  void tag(int cls, int dep, int cand, int type, int id, vtkIdType cell)
  {
    classification->InsertNextValue(cls);
    depth->InsertNextValue(dep);
    isCandidate->InsertNextValue(cand);
    itemType->InsertNextValue(type);
    itemId->InsertNextValue(id);
    inputCell->InsertNextValue(cell);
  }

  // Six outward quads (Box::corner numbering); flat boxes keep their zero-area quads so
  // every box has the same six cells.
  void addBox(const sr::Box& b, int cls, int dep, int cand, int type, int id)
  {
    static const vtkIdType quads[6][4] = { { 0, 4, 6, 2 }, { 1, 3, 7, 5 }, { 0, 1, 5, 4 },
      { 2, 6, 7, 3 }, { 0, 2, 3, 1 }, { 4, 5, 7, 6 } };
    const vtkIdType base = points->GetNumberOfPoints();
    for (int c = 0; c < 8; ++c)
    {
      const sr::Vec3 p = b.corner(c);
      points->InsertNextPoint(p.x, p.y, p.z);
    }
    for (const auto& q : quads)
    {
      const vtkIdType ids[4] = { base + q[0], base + q[1], base + q[2], base + q[3] };
      polys->InsertNextCell(4, ids);
      tag(cls, dep, cand, type, id, -1);
    }
  }

  void addTriangle(const sr::Scene& scene, int tri, int cls, int dep, int cand, vtkIdType cell)
  {
    vtkIdType ids[3];
    for (int c = 0; c < 3; ++c)
    {
      const sr::Vec3 p = scene.vertex(tri, c);
      ids[c] = points->InsertNextPoint(p.x, p.y, p.z);
    }
    polys->InsertNextCell(3, ids);
    tag(cls, dep, cand, 2, tri, cell);
  }

  void moveTo(vtkPolyData* out)
  {
    out->SetPoints(points);
    out->SetPolys(polys);
    vtkCellData* cd = out->GetCellData();
    cd->AddArray(classification);
    cd->AddArray(depth);
    cd->AddArray(isCandidate);
    cd->AddArray(itemType);
    cd->AddArray(itemId);
    cd->AddArray(inputCell);
    cd->SetActiveScalars("Classification");
  }
};

int classificationOf(const sr::VisitedItem& v)
{
  if (v.reference)
  {
    return vtkShaftGeometryFilter::CLASSIFICATION_REFERENCE;
  }
  switch (v.classification)
  {
    case sr::Overlap::Outside:
      return vtkShaftGeometryFilter::CLASSIFICATION_OUTSIDE;
    case sr::Overlap::Inside:
      return vtkShaftGeometryFilter::CLASSIFICATION_INSIDE;
    default:
      return vtkShaftGeometryFilter::CLASSIFICATION_OVERLAPPING;
  }
}

// --- Convert: input cell ids -> reference items (sets of patches) ---------------------

/// Input cell ids -> patch ids, with a message for the first id that names none.
bool patchesOf(vtkShaftGeometryFilter* self, vtkPolyData* input, const sr::Scene& scene,
  vtkIdType firstPoly, vtkIdType numPolys, const std::vector<vtkIdType>& cells, const char* role,
  sr::ReferencePatches& patches)
{
  if (cells.empty())
  {
    vtkErrorWithObjectMacro(self, "The " << role << " cell list is empty.");
    return false;
  }
  for (vtkIdType cell : cells)
  {
    const vtkIdType k = cell - firstPoly;
    if (cell < 0 || cell >= input->GetNumberOfCells())
    {
      vtkErrorWithObjectMacro(self, "The " << role << " id " << cell
                                           << " is out of range: the input has "
                                           << input->GetNumberOfCells() << " cells.");
      return false;
    }
    if (k < 0 || k >= numPolys)
    {
      vtkErrorWithObjectMacro(self, "The " << role << " id " << cell
                                           << " is not a polygon (vertices, lines and strips "
                                              "are not patches).");
      return false;
    }
    const int patch = scene.patchOfCell()[k];
    if (patch < 0)
    {
      vtkErrorWithObjectMacro(self, "The " << role << " cell " << cell
                                           << " is degenerate (fewer than 3 points or zero "
                                              "area) and was skipped: it has no shaft.");
      return false;
    }
    patches.insert(patch);
  }
  return true;
}

std::vector<vtkIdType> idsOf(vtkIdList* list)
{
  std::vector<vtkIdType> ids;
  for (vtkIdType i = 0; i < list->GetNumberOfIds(); ++i)
  {
    ids.push_back(list->GetId(i));
  }
  return ids;
}

/// `item` grown to every patch of the clusters at depth `level` that hold one of its
/// patches (the hierarchical solve's tree).
void growToClusters(const sr::ClusterTree& tree, int level, sr::ReferencePatches& item)
{
  const std::vector<int> cluster = tree.clustersAtLevel(level);
  std::set<int> wanted;
  for (const int p : item)
  {
    wanted.insert(cluster[p]);
  }
  for (std::size_t p = 0; p < cluster.size(); ++p)
  {
    if (wanted.count(cluster[p]))
    {
      item.insert(static_cast<int>(p));
    }
  }
}

/// The emitter and receiver items: EmitterId/ReceiverId, or the cell lists.
bool chooseReferenceItems(vtkShaftGeometryFilter* self, vtkPolyData* input,
  const sr::Scene& scene, vtkIdType firstPoly, vtkIdType numPolys, sr::ReferencePatches& emitter,
  sr::ReferencePatches& receiver)
{
  const bool lists = self->GetUseCellLists();
  const std::vector<vtkIdType> emitterCells =
    lists ? idsOf(self->GetEmitterCellIds()) : std::vector<vtkIdType>{ self->GetEmitterId() };
  const std::vector<vtkIdType> receiverCells =
    lists ? idsOf(self->GetReceiverCellIds()) : std::vector<vtkIdType>{ self->GetReceiverId() };
  if (!patchesOf(self, input, scene, firstPoly, numPolys, emitterCells, "emitter", emitter) ||
    !patchesOf(self, input, scene, firstPoly, numPolys, receiverCells, "receiver", receiver))
  {
    return false;
  }
  if (self->GetClusterLevel() >= 0)
  {
    sr::ClusterTree tree;
    tree.build(scene);
    growToClusters(tree, self->GetClusterLevel(), emitter);
    growToClusters(tree, self->GetClusterLevel(), receiver);
  }
  for (int p : emitter)
  {
    if (receiver.count(p))
    {
      vtkErrorWithObjectMacro(self, "Cell " << firstPoly + scene.patches()[p].inputCell
                                            << " is both emitter and receiver: a shaft needs "
                                               "two distinct reference items"
                                            << (self->GetClusterLevel() >= 0
                                                 ? " (at this ClusterLevel both lie in one "
                                                   "cluster: choose a deeper level)."
                                                 : "."));
      return false;
    }
  }
  return true;
}

// --- Write: the shaft polyhedron (port 0) and the walk (port 1) -----------------------

/// Field data both outputs carry.
void addWalkFields(vtkFieldData* fd, const sr::ShaftInspection& in)
{
  addFieldValue<vtkIdTypeArray>(fd, "CandidateCount", static_cast<vtkIdType>(in.candidates.size()));
  addFieldValue<vtkIdTypeArray>(fd, "ItemsVisited", static_cast<vtkIdType>(in.visited.size()));
  addFieldValue<vtkIntArray>(fd, "ShaftEmpty", in.candidates.empty() ? 1 : 0);
  addFieldValue<vtkIntArray>(
    fd, "ReferencePlanes", in.shaft.planeCount - in.shaft.joiningPlaneCount);
}

void writeShaft(const sr::Shaft& shaft, vtkFieldData* common, vtkPolyData* out)
{
  const sr::ShaftPolyhedron poly = sr::shaftPolyhedron(shaft);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const sr::Vec3& v : poly.vertices)
  {
    points->InsertNextPoint(v.x, v.y, v.z);
  }
  vtkNew<vtkCellArray> faces;
  auto part = namedArray<vtkIntArray>("Part");
  auto partIndex = namedArray<vtkIntArray>("PartIndex");
  for (const sr::ShaftPolyhedronFace& f : poly.faces)
  {
    faces->InsertNextCell(static_cast<vtkIdType>(f.loop.size()));
    for (int v : f.loop)
    {
      faces->InsertCellPoint(v);
    }
    part->InsertNextValue(f.source == sr::ShaftPolyhedronFace::Plane ? 1 : 0);
    partIndex->InsertNextValue(f.index);
  }
  out->SetPoints(points);
  out->SetPolys(faces);
  out->GetCellData()->AddArray(part);
  out->GetCellData()->AddArray(partIndex);

  vtkNew<vtkFieldData> fd;
  fd->DeepCopy(common);
  addFieldValue<vtkIntArray>(fd, "PlaneCount", shaft.planeCount);
  auto planes = namedArray<vtkDoubleArray>("PlaneEquations", 4);
  auto slack = namedArray<vtkDoubleArray>("PlaneSlack"); // outside where n.p + d > slack
  for (int k = 0; k < shaft.planeCount; ++k)
  {
    const sr::ShaftPlane& p = shaft.planes[k];
    const double eq[4] = { p.normal.x, p.normal.y, p.normal.z, p.d };
    planes->InsertNextTuple(eq);
    slack->InsertNextValue(p.slack);
  }
  fd->AddArray(planes);
  fd->AddArray(slack);
  addFieldValue<vtkDoubleArray>(fd, "ShaftTolerance", shaft.tolerance);
  addBoxField(fd, "ExtentBox", shaft.extent);
  addBoxField(fd, "ReferenceBoxA", shaft.referenceA);
  addBoxField(fd, "ReferenceBoxB", shaft.referenceB);
  out->SetFieldData(fd);
}

void writeWalk(const sr::Scene& scene, const sr::ShaftInspection& in, vtkIdType firstPoly,
  bool allVisited, vtkFieldData* common, vtkPolyData* out)
{
  std::vector<char> nodeCandidate(in.bvh.nodes().size(), 0);
  std::vector<char> triCandidate(scene.triangles().size(), 0);
  for (const sr::Candidate& c : in.candidates)
  {
    (c.kind == sr::Candidate::Node ? nodeCandidate : triCandidate)[c.index] = 1;
  }
  WalkGeometry walk;
  walk.addBox(in.shaft.referenceA, vtkShaftGeometryFilter::CLASSIFICATION_REFERENCE, -1, 0, 0, 0);
  walk.addBox(in.shaft.referenceB, vtkShaftGeometryFilter::CLASSIFICATION_REFERENCE, -1, 0, 0, 1);
  for (const sr::VisitedItem& v : in.visited)
  {
    const bool isNode = v.item.kind == sr::Candidate::Node;
    const int cand = (isNode ? nodeCandidate : triCandidate)[v.item.index];
    if (!allVisited && !cand)
    {
      continue;
    }
    if (isNode)
    {
      walk.addBox(in.bvh.nodes()[v.item.index].box, classificationOf(v), v.depth, cand, 1,
        v.item.index);
    }
    else
    {
      const int patch = scene.triangles()[v.item.index].patch;
      walk.addTriangle(scene, v.item.index, classificationOf(v), v.depth, cand,
        firstPoly + scene.patches()[patch].inputCell);
    }
  }
  walk.moveTo(out);
  vtkNew<vtkFieldData> fd;
  fd->DeepCopy(common);
  out->SetFieldData(fd);
}

} // namespace

//------------------------------------------------------------------------------
vtkShaftGeometryFilter::vtkShaftGeometryFilter()
{
  this->SetNumberOfOutputPorts(2);
}

vtkShaftGeometryFilter::~vtkShaftGeometryFilter() = default;

//------------------------------------------------------------------------------
void vtkShaftGeometryFilter::SetEmitterCellIds(vtkIdList* ids)
{
  this->EmitterCellIds->Reset();
  if (ids)
  {
    this->EmitterCellIds->DeepCopy(ids);
  }
  this->Modified();
}

void vtkShaftGeometryFilter::AddEmitterCellId(vtkIdType id)
{
  this->EmitterCellIds->InsertNextId(id);
  this->Modified();
}

void vtkShaftGeometryFilter::ClearEmitterCellIds()
{
  if (this->EmitterCellIds->GetNumberOfIds() > 0)
  {
    this->EmitterCellIds->Reset();
    this->Modified();
  }
}

void vtkShaftGeometryFilter::SetReceiverCellIds(vtkIdList* ids)
{
  this->ReceiverCellIds->Reset();
  if (ids)
  {
    this->ReceiverCellIds->DeepCopy(ids);
  }
  this->Modified();
}

void vtkShaftGeometryFilter::AddReceiverCellId(vtkIdType id)
{
  this->ReceiverCellIds->InsertNextId(id);
  this->Modified();
}

void vtkShaftGeometryFilter::ClearReceiverCellIds()
{
  if (this->ReceiverCellIds->GetNumberOfIds() > 0)
  {
    this->ReceiverCellIds->Reset();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkShaftGeometryFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "EmitterId: " << this->EmitterId << "\n";
  os << indent << "ReceiverId: " << this->ReceiverId << "\n";
  os << indent << "UseCellLists: " << (this->UseCellLists ? "On" : "Off") << "\n";
  os << indent << "ClusterLevel: " << this->ClusterLevel << "\n";
  auto printList = [&os](vtkIdList* ids) {
    for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
    {
      os << " " << ids->GetId(i);
    }
    os << "\n";
  };
  os << indent << "EmitterCellIds (" << this->EmitterCellIds->GetNumberOfIds() << "):";
  printList(this->EmitterCellIds);
  os << indent << "ReceiverCellIds (" << this->ReceiverCellIds->GetNumberOfIds() << "):";
  printList(this->ReceiverCellIds);
  os << indent << "OutputVisitedItems: " << (this->OutputVisitedItems ? "On" : "Off") << "\n";
}

//------------------------------------------------------------------------------
int vtkShaftGeometryFilter::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* shaftOut = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* walkOut = vtkPolyData::GetData(outputVector, 1);
  if (!input || !shaftOut || !walkOut)
  {
    vtkErrorMacro("Missing input or output data object.");
    return 0;
  }
  // Every early return below leaves both outputs empty.
  shaftOut->Initialize();
  walkOut->Initialize();
  // Under MPI: the shaft needs every rank's cells; rank 0 gathers them and draws the
  // shaft, the other ranks' outputs stay empty (cell ids count the pieces in rank order).
  vtkSmartPointer<vtkPolyData> gathered;
  if (vtkMultiProcessController* controller = shaftradiosity::distributedController())
  {
    gathered = shaftradiosity::gatherOnRankZero(controller, input);
    if (!gathered)
    {
      return 1;
    }
    input = gathered;
  }

  // Convert: the scene (geometry only: the shaft needs no radiometry) and the two
  // reference items.
  sr::SceneInput sceneInput;
  vtkIdType firstPoly = 0;
  sr::Scene scene;
  sr::ReferencePatches emitter, receiver;
  if (!shaftradiosity::toSceneInput(this, input, sceneInput, firstPoly) ||
    !shaftradiosity::buildScene(this, sceneInput, scene) ||
    !chooseReferenceItems(this, input, scene, firstPoly,
      static_cast<vtkIdType>(sceneInput.polygons.size()), emitter, receiver))
  {
    return 1;
  }

  // Run the engine: paper parts 1 and 2, form the shaft and build the candidate list.
  const sr::ShaftInspection inspection = sr::inspectShaft(scene, emitter, receiver);
  this->UpdateProgress(0.5);

  // Write both outputs.
  vtkNew<vtkFieldData> common;
  addWalkFields(common, inspection);
  writeShaft(inspection.shaft, common, shaftOut);
  writeWalk(scene, inspection, firstPoly, this->OutputVisitedItems, common, walkOut);
  return 1;
}
