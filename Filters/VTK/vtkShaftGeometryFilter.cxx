#include "vtkShaftGeometryFilter.h"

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
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include "Bvh.h"
#include "CandidateList.h"
#include "Scene.h"
#include "Shaft.h"
#include "ShaftPolyhedron.h"

#include <algorithm>
#include <set>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkShaftGeometryFilter);

namespace
{

// True when each patch has a vertex in front of the other's plane: the pair can exchange
// energy, and the solve forms a shaft between them.
bool facing(const sr::Scene& scene, int a, int b)
{
  auto someInFront = [&](const sr::Patch& plane, const sr::Patch& other) {
    for (int t = other.firstTriangle; t < other.firstTriangle + other.triangleCount; ++t)
    {
      for (int c = 0; c < 3; ++c)
      {
        if (sr::dot(plane.normal, scene.vertex(t, c) - plane.centroid) > scene.selfHitOffset())
        {
          return true;
        }
      }
    }
    return false;
  };
  const sr::Patch& pa = scene.patches()[a];
  const sr::Patch& pb = scene.patches()[b];
  return someInFront(pa, pb) && someInFront(pb, pa);
}

template <typename ArrayT>
vtkSmartPointer<ArrayT> namedArray(const char* name, int components = 1)
{
  auto a = vtkSmartPointer<ArrayT>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  return a;
}

template <typename ArrayT, typename T>
void addField(vtkFieldData* fd, const char* name, T value)
{
  vtkNew<ArrayT> a;
  a->SetName(name);
  a->SetNumberOfTuples(1);
  a->SetValue(0, value);
  fd->AddArray(a);
}

void addBoxField(vtkFieldData* fd, const char* name, const sr::Box& b)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(6);
  const double v[6] = { b.lo.x, b.hi.x, b.lo.y, b.hi.y, b.lo.z, b.hi.z };
  a->InsertNextTuple(v);
  fd->AddArray(a);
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

/// Cell-list mode: the engine excludes only two patches from the candidate list, so the
/// other patches of the reference items are taken off here. A node left closed that
/// holds a reference triangle is opened (its whole subtree is inside the shaft) down to
/// the subtrees free of reference triangles, and the walk record says so.
class ReferenceExclusion
{
public:
  ReferenceExclusion(const sr::Bvh& bvh, const sr::Scene& scene, const std::set<int>& patches)
    : Bvh(bvh), Scene(scene), Patches(patches)
  {
  }

  bool isReferenceTriangle(int tri) const
  {
    return this->Patches.count(this->Scene.triangles()[tri].patch) > 0;
  }

  bool holdsReference(int node) const
  {
    const sr::BvhNode& n = this->Bvh.nodes()[node];
    if (n.isLeaf())
    {
      for (int k = n.first; k < n.first + n.count; ++k)
      {
        if (this->isReferenceTriangle(this->Bvh.triangleOrder()[k]))
        {
          return true;
        }
      }
      return false;
    }
    return this->holdsReference(n.first) || this->holdsReference(n.first + 1);
  }

  /// Filters `list` in place and appends what it did to `visited`.
  void apply(sr::CandidateList& list, std::vector<sr::VisitedItem>& visited,
    const std::vector<int>& nodeDepth) const
  {
    for (sr::VisitedItem& v : visited)
    {
      if (v.item.kind == sr::Candidate::Object && this->isReferenceTriangle(v.item.index))
      {
        v.reference = true;
      }
    }
    sr::CandidateList out;
    for (const sr::Candidate& c : list)
    {
      if (c.kind == sr::Candidate::Object)
      {
        if (!this->isReferenceTriangle(c.index))
        {
          out.push_back(c);
        }
      }
      else if (this->holdsReference(c.index))
      {
        this->open(c.index, nodeDepth[c.index], out, visited);
      }
      else
      {
        out.push_back(c);
      }
    }
    list.swap(out);
  }

private:
  // `node` is inside the shaft (its parent was) and holds a reference triangle.
  void open(int node, int depth, sr::CandidateList& out, std::vector<sr::VisitedItem>& visited) const
  {
    const sr::BvhNode& n = this->Bvh.nodes()[node];
    if (n.isLeaf())
    {
      for (int k = n.first; k < n.first + n.count; ++k)
      {
        const int tri = this->Bvh.triangleOrder()[k];
        const bool ref = this->isReferenceTriangle(tri);
        visited.push_back({ { sr::Candidate::Object, tri }, sr::Overlap::Inside, ref, depth + 1 });
        if (!ref)
        {
          out.push_back({ sr::Candidate::Object, tri });
        }
      }
      return;
    }
    for (int child : { n.first, n.first + 1 })
    {
      visited.push_back({ { sr::Candidate::Node, child }, sr::Overlap::Inside, false, depth + 1 });
      if (this->holdsReference(child))
      {
        this->open(child, depth + 1, out, visited);
      }
      else
      {
        out.push_back({ sr::Candidate::Node, child });
      }
    }
  }

  const sr::Bvh& Bvh;
  const sr::Scene& Scene;
  const std::set<int>& Patches;
};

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

  // --- The scene and the two reference items -------------------------------------------
  // Geometry only: the shaft needs no radiometry.
  sr::SceneInput sceneInput;
  vtkIdType firstPoly = 0;
  sr::Scene scene;
  if (!shaftradiosity::toSceneInput(this, input, sceneInput, firstPoly) ||
    !shaftradiosity::buildScene(this, sceneInput, scene))
  {
    return 1;
  }

  const vtkIdType numPolys = static_cast<vtkIdType>(sceneInput.polygons.size());
  // Input cell ids -> patch ids, with a message for the first id that names none.
  auto patchesOf = [&](const std::vector<vtkIdType>& cells, const char* role,
                     std::set<int>& patches) -> bool {
    if (cells.empty())
    {
      vtkErrorMacro("The " << role << " cell list is empty.");
      return false;
    }
    for (vtkIdType cell : cells)
    {
      const vtkIdType k = cell - firstPoly;
      if (cell < 0 || cell >= input->GetNumberOfCells())
      {
        vtkErrorMacro("The " << role << " id " << cell << " is out of range: the input has "
                             << input->GetNumberOfCells() << " cells.");
        return false;
      }
      if (k < 0 || k >= numPolys)
      {
        vtkErrorMacro("The " << role << " id " << cell
                             << " is not a polygon (vertices, lines and strips are not "
                                "patches).");
        return false;
      }
      const int patch = scene.patchOfCell()[k];
      if (patch < 0)
      {
        vtkErrorMacro("The " << role << " cell " << cell
                             << " is degenerate (fewer than 3 points or zero area) and was "
                                "skipped: it has no shaft.");
        return false;
      }
      patches.insert(patch);
    }
    return true;
  };

  std::vector<vtkIdType> emitterCells, receiverCells;
  if (this->UseCellLists)
  {
    for (vtkIdType i = 0; i < this->EmitterCellIds->GetNumberOfIds(); ++i)
    {
      emitterCells.push_back(this->EmitterCellIds->GetId(i));
    }
    for (vtkIdType i = 0; i < this->ReceiverCellIds->GetNumberOfIds(); ++i)
    {
      receiverCells.push_back(this->ReceiverCellIds->GetId(i));
    }
  }
  else
  {
    emitterCells.push_back(this->EmitterId);
    receiverCells.push_back(this->ReceiverId);
  }
  std::set<int> emitterPatches, receiverPatches;
  if (!patchesOf(emitterCells, "emitter", emitterPatches) ||
    !patchesOf(receiverCells, "receiver", receiverPatches))
  {
    return 1;
  }
  for (int p : emitterPatches)
  {
    if (receiverPatches.count(p))
    {
      vtkErrorMacro("Cell " << firstPoly + scene.patches()[p].inputCell
                            << " is both emitter and receiver: a shaft needs two distinct "
                               "reference items.");
      return 1;
    }
  }

  // --- Part 1 and 2 of the paper: form the shaft, build the candidate list -------------
  sr::Box boxA, boxB;
  for (int p : emitterPatches)
  {
    boxA.expand(scene.patches()[p].box);
  }
  for (int p : receiverPatches)
  {
    boxB.expand(scene.patches()[p].box);
  }
  sr::Bvh bvh;
  bvh.build(scene);
  // One patch against one, facing each other: the very shaft the radiosity solve forms
  // (with both patches' own planes). A back-facing or coplanar pair builds no shaft in the
  // solve; it and lists of cells (not planar items) get the box shaft alone.
  const bool single = emitterPatches.size() == 1 && receiverPatches.size() == 1 &&
    facing(scene, *emitterPatches.begin(), *receiverPatches.begin());
  const sr::Shaft shaft = single
    ? sr::formPatchShaft(scene.patches()[*emitterPatches.begin()],
        scene.patches()[*receiverPatches.begin()], scene.selfHitOffset())
    : sr::formShaft(boxA, boxB, scene.selfHitOffset());
  sr::CandidateList candidates;
  std::vector<sr::VisitedItem> visited;
  sr::buildCandidateList(shaft, bvh, scene, *emitterPatches.begin(), *receiverPatches.begin(),
    candidates, &visited);
  if (emitterPatches.size() > 1 || receiverPatches.size() > 1)
  {
    std::vector<int> nodeDepth(bvh.nodes().size(), 0);
    for (const sr::VisitedItem& v : visited)
    {
      if (v.item.kind == sr::Candidate::Node)
      {
        nodeDepth[v.item.index] = v.depth;
      }
    }
    std::set<int> all = emitterPatches;
    all.insert(receiverPatches.begin(), receiverPatches.end());
    const ReferenceExclusion exclusion(bvh, scene, all);
    exclusion.apply(candidates, visited, nodeDepth);
  }
  this->UpdateProgress(0.5);

  // --- Field data shared by both outputs ------------------------------------------------
  vtkNew<vtkFieldData> common;
  addField<vtkIdTypeArray>(common, "CandidateCount", static_cast<vtkIdType>(candidates.size()));
  addField<vtkIdTypeArray>(common, "ItemsVisited", static_cast<vtkIdType>(visited.size()));
  addField<vtkIntArray>(common, "ShaftEmpty", candidates.empty() ? 1 : 0);
  addField<vtkIntArray>(common, "ReferencePlanes", shaft.planeCount - shaft.joiningPlaneCount);

  // --- Output port 0: the shaft polyhedron ---------------------------------------------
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
    shaftOut->SetPoints(points);
    shaftOut->SetPolys(faces);
    shaftOut->GetCellData()->AddArray(part);
    shaftOut->GetCellData()->AddArray(partIndex);

    vtkNew<vtkFieldData> fd;
    fd->DeepCopy(common);
    addField<vtkIntArray>(fd, "PlaneCount", shaft.planeCount);
    vtkNew<vtkDoubleArray> planes;
    planes->SetName("PlaneEquations");
    planes->SetNumberOfComponents(4);
    for (int k = 0; k < shaft.planeCount; ++k)
    {
      const sr::ShaftPlane& p = shaft.planes[k];
      const double eq[4] = { p.normal.x, p.normal.y, p.normal.z, p.d };
      planes->InsertNextTuple(eq);
    }
    fd->AddArray(planes);
    vtkNew<vtkDoubleArray> slack;
    slack->SetName("PlaneSlack"); // a point is outside a plane when n.p + d > slack
    for (int k = 0; k < shaft.planeCount; ++k)
    {
      slack->InsertNextValue(shaft.planes[k].slack);
    }
    fd->AddArray(slack);
    addField<vtkDoubleArray>(fd, "ShaftTolerance", shaft.tolerance);
    addBoxField(fd, "ExtentBox", shaft.extent);
    addBoxField(fd, "ReferenceBoxA", shaft.referenceA);
    addBoxField(fd, "ReferenceBoxB", shaft.referenceB);
    shaftOut->SetFieldData(fd);
  }

  // --- Output port 1: the candidate-list walk ------------------------------------------
  {
    std::vector<char> nodeCandidate(bvh.nodes().size(), 0);
    std::vector<char> triCandidate(scene.triangles().size(), 0);
    for (const sr::Candidate& c : candidates)
    {
      (c.kind == sr::Candidate::Node ? nodeCandidate : triCandidate)[c.index] = 1;
    }
    WalkGeometry walk;
    walk.addBox(shaft.referenceA, CLASSIFICATION_REFERENCE, -1, 0, 0, 0);
    walk.addBox(shaft.referenceB, CLASSIFICATION_REFERENCE, -1, 0, 0, 1);
    for (const sr::VisitedItem& v : visited)
    {
      const bool isNode = v.item.kind == sr::Candidate::Node;
      const int cand = (isNode ? nodeCandidate : triCandidate)[v.item.index];
      if (!this->OutputVisitedItems && !cand)
      {
        continue;
      }
      if (isNode)
      {
        walk.addBox(bvh.nodes()[v.item.index].box, classificationOf(v), v.depth, cand, 1,
          v.item.index);
      }
      else
      {
        const int patch = scene.triangles()[v.item.index].patch;
        walk.addTriangle(scene, v.item.index, classificationOf(v), v.depth, cand,
          firstPoly + scene.patches()[patch].inputCell);
      }
    }
    walk.moveTo(walkOut);
    vtkNew<vtkFieldData> fd;
    fd->DeepCopy(common);
    walkOut->SetFieldData(fd);
  }
  return 1;
}
