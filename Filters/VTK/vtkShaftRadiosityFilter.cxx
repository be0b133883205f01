#include "vtkShaftRadiosityFilter.h"

#include "vtkShaftRadiosityColor.h"
#include "vtkShaftRadiosityDistributed.h"
#include "vtkShaftRadiosityExecutor.h"
#include "vtkShaftRadiosityFieldData.h"
#include "vtkShaftRadiositySceneInput.h"
#include "vtkShaftRadiosityThermal.h"

#include "vtkCellData.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"

#include "Inputs.h"
#include "Output.h"
#include "Radiosity.h"

#include <algorithm>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkShaftRadiosityFilter);

// The filter's option constants are the engine's enum values (toOptions casts one to the
// other): a value changed on one side only stops the build here. The Plugin XML's
// enumerations are held to the engine's by Limits.PluginXmlMatchesEngine.
#define SR_SAME_VALUE(vtkConstant, engineValue)                                                \
  static_assert(vtkShaftRadiosityFilter::vtkConstant == static_cast<int>(engineValue),          \
    #vtkConstant " must equal " #engineValue)
SR_SAME_VALUE(VISIBILITY_NONE, sr::VisibilityMode::None);
SR_SAME_VALUE(VISIBILITY_ALL_OBJECTS, sr::VisibilityMode::AllObjects);
SR_SAME_VALUE(VISIBILITY_HIERARCHY, sr::VisibilityMode::Hierarchy);
SR_SAME_VALUE(VISIBILITY_SHAFT, sr::VisibilityMode::Shaft);
SR_SAME_VALUE(VISIBILITY_EMBREE, sr::VisibilityMode::Embree);
SR_SAME_VALUE(SOLVER_PROGRESSIVE_REFINEMENT, sr::SolverKind::ProgressiveRefinement);
SR_SAME_VALUE(SOLVER_GATHERING, sr::SolverKind::Gathering);
SR_SAME_VALUE(SOLVER_AUTOMATIC, sr::SolverKind::Automatic);
SR_SAME_VALUE(SOLVER_HIERARCHICAL, sr::SolverKind::Hierarchical);
SR_SAME_VALUE(ESTIMATOR_EXACT, sr::VisibilityEstimator::Exact);
SR_SAME_VALUE(ESTIMATOR_SAMPLED, sr::VisibilityEstimator::Sampled);
SR_SAME_VALUE(KERNEL_POINT_TO_POLYGON, sr::FormFactorKernel::PointToPolygon);
SR_SAME_VALUE(KERNEL_DISK, sr::FormFactorKernel::Disk);
SR_SAME_VALUE(MODE_AUTOMATIC, sr::RadiosityMode::Automatic);
SR_SAME_VALUE(MODE_RADIOMETRIC, sr::RadiosityMode::Radiometric);
SR_SAME_VALUE(MODE_THERMAL, sr::RadiosityMode::Thermal);
SR_SAME_VALUE(MODE_VIEW_FACTORS, sr::RadiosityMode::ViewFactors);
SR_SAME_VALUE(FORM_FACTOR_FORMAT_AUTOMATIC, sr::FormFactorFormat::Automatic);
SR_SAME_VALUE(FORM_FACTOR_FORMAT_VIEW3D, sr::FormFactorFormat::View3DText);
SR_SAME_VALUE(FORM_FACTOR_FORMAT_MATRIX_MARKET, sr::FormFactorFormat::MatrixMarket);
#undef SR_SAME_VALUE

namespace
{

using shaftradiosity::addFieldValue;

vtkSmartPointer<vtkDoubleArray> makeCellArray(
  const char* name, int channels, vtkIdType cells)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(channels);
  a->SetNumberOfTuples(cells);
  a->Fill(0.0);
  return a;
}

/// The filter's properties as the engine's options.
sr::RadiosityOptions toOptions(vtkShaftRadiosityFilter* self)
{
  sr::RadiosityOptions options;
  options.visibility = static_cast<sr::VisibilityMode>(self->GetVisibilityMode());
  options.solver = static_cast<sr::SolverKind>(self->GetSolver());
  options.kernel = static_cast<sr::FormFactorKernel>(self->GetFormFactorKernel());
  options.estimator = static_cast<sr::VisibilityEstimator>(self->GetVisibilityEstimator());
  options.targetError = self->GetTargetError();
  options.maxSubdivision = self->GetMaxSubdivision();
  options.closureCorrection = self->GetClosureCorrection();
  options.emitterSamples = self->GetEmitterSamples();
  options.receiverSamples = self->GetReceiverSamples();
  options.tolerance = self->GetConvergenceTolerance();
  options.maxIterations = self->GetMaxIterations();
  const double budget = self->GetMemoryBudget();
  options.memoryBudgetBytes = budget > 0 // NaN and 0: automatic
    ? std::max<std::size_t>(1, static_cast<std::size_t>(budget * 1048576.0))
    : 0;
  options.keepFormFactors = self->GetFormFactorFileName() && *self->GetFormFactorFileName();
  return options;
}

/// A View3D model's surfaces, for the export: per exported patch, its cell's Combine
/// where that is non-zero, else its SurfaceId (cell arrays of the View3D reader). Empty
/// when the input lacks either array or every patch is a surface of its own.
std::vector<std::int64_t> view3DSurfaces(vtkPolyData* input, const sr::FormFactorPatches& patches)
{
  vtkDataArray* id = vtkDataArray::SafeDownCast(input->GetCellData()->GetAbstractArray("SurfaceId"));
  vtkDataArray* cmb = vtkDataArray::SafeDownCast(input->GetCellData()->GetAbstractArray("Combine"));
  if (!id || !cmb || id->GetNumberOfTuples() < input->GetNumberOfCells() ||
    cmb->GetNumberOfTuples() < input->GetNumberOfCells())
  {
    return {};
  }
  std::vector<std::int64_t> group;
  for (const std::int64_t cell : patches.cell)
  {
    const auto combined = static_cast<std::int64_t>(cmb->GetComponent(cell, 0));
    group.push_back(combined != 0 ? combined : static_cast<std::int64_t>(id->GetComponent(cell, 0)));
  }
  std::vector<std::int64_t> sorted = group;
  std::sort(sorted.begin(), sorted.end());
  const bool merges = std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end();
  return merges ? group : std::vector<std::int64_t>();
}

/// FormFactorFileName, when set: the matrix the solve kept, written by the engine, over
/// the patches but the obstructions and, for a View3D model, over its surfaces
/// (view3DSurfaces). False (with an error) when it was not kept or cannot be written.
bool exportFormFactors(vtkShaftRadiosityFilter* self, vtkPolyData* input, const sr::Scene& built,
  vtkIdType firstPoly, const sr::RadiosityResult& result)
{
  const char* fileName = self->GetFormFactorFileName();
  if (!fileName || !*fileName)
  {
    return true;
  }
  if (result.areaFormFactors.n == 0)
  {
    // solveRadiosity keeps it whenever asked and refuses the solve where it cannot.
    vtkErrorWithObjectMacro(self, "FormFactorFileName " << fileName
        << ": the solve kept no form-factor matrix.");
    return false;
  }
  std::string error;
  // A proven enclosure's rows sum to 1 within their errors; a matrix read from a file
  // keeps no error of its own (its rows are what another run made them).
  const char* matrixFile = self->GetFormFactorInputFileName();
  const bool fromFile = matrixFile && *matrixFile;
  sr::FormFactorPatches patches = sr::formFactorPatches(built, firstPoly);
  const std::size_t n = built.patches().size();
  for (const int patch : patches.patch)
  {
    const auto p = static_cast<std::size_t>(patch);
    patches.rowSumError.push_back(p < result.rowSumError.size() ? result.rowSumError[p] : -1.0);
  }
  const std::vector<std::int64_t> surfaces = view3DSurfaces(input, patches);
  sr::SparseMatrix reduced;
  if (patches.patch.size() != n || !surfaces.empty())
  {
    reduced = patches.patch.size() == n ? result.areaFormFactors
                                        : sr::exportedSubmatrix(patches, result.areaFormFactors);
  }
  if (!surfaces.empty())
  {
    sr::groupPatches(surfaces, patches, reduced);
  }
  const sr::SparseMatrix& matrix = reduced.n == 0 ? result.areaFormFactors : reduced;
  if (!sr::writeFormFactors(fileName, static_cast<sr::FormFactorFormat>(self->GetFormFactorFormat()),
        patches, matrix, /*enclosure=*/result.closureCorrected || (result.provenClosed && !fromFile), error) ||
    !sr::writeRowTable(std::string(fileName) + ".rows.csv", patches, matrix, error))
  {
    vtkErrorWithObjectMacro(self, << error);
    return false;
  }
  return true;
}

/// The solve's errors and warnings as VTK messages; false when there is nothing to
/// write (failed or aborted).
bool reportSolve(vtkShaftRadiosityFilter* self, const sr::RadiosityResult& result)
{
  if (result.aborted || self->GetAbortExecute())
  {
    return false;
  }
  if (!result.ok)
  {
    vtkErrorWithObjectMacro(self, "Radiosity solve failed: " << result.error);
    return false;
  }
  for (const std::string& w : result.warnings)
  {
    vtkWarningWithObjectMacro(self, << w);
  }
  if (result.residual > self->GetConvergenceTolerance())
  {
    // A usable answer, but not as converged as asked: say so, and by how much.
    vtkWarningWithObjectMacro(self, "Stopped after " << result.iterations
        << " iterations at a residual of " << result.residual << ", above the tolerance "
        << self->GetConvergenceTolerance() << "; raise MaxIterations for a closer answer.");
  }
  return true;
}

/// The per-patch results as cell data of every input cell (0 on cells that are no
/// patch), and the point data "Radiosity": the area-weighted average over the patches
/// using the point.
void writeArrays(const sr::SceneInput& scene, const sr::Scene& built, vtkIdType firstPoly,
  const sr::RadiosityResult& result, vtkPolyData* input, vtkPolyData* output)
{
  const vtkIdType numPoints = input->GetNumberOfPoints();
  const vtkIdType numCells = input->GetNumberOfCells();
  const auto numPolys = static_cast<vtkIdType>(scene.polygons.size());
  const int channels = scene.channels;
  auto cellRadiosity = makeCellArray("Radiosity", channels, numCells);
  auto cellIrradiance = makeCellArray("Irradiance", channels, numCells);
  auto cellError = makeCellArray("RadiosityError", channels, numCells);
  auto cellRowSum = makeCellArray("FormFactorRowSum", 1, numCells);
  auto cellRowSumError = makeCellArray("FormFactorRowSumError", 1, numCells);
  auto pointRadiosity = makeCellArray("Radiosity", channels, numPoints);
  std::vector<double> pointWeight(numPoints, 0.0);
  const std::vector<int>& patchOfCell = built.patchOfCell();
  const std::vector<sr::Patch>& patches = built.patches();
  for (vtkIdType k = 0; k < numPolys; ++k)
  {
    const int patch = patchOfCell[k];
    if (patch < 0)
    {
      continue;
    }
    const double* b = &result.radiosity[static_cast<std::size_t>(patch) * channels];
    const double* h = &result.irradiance[static_cast<std::size_t>(patch) * channels];
    const double area = patches[patch].area;
    for (int c = 0; c < channels; ++c)
    {
      cellRadiosity->SetTypedComponent(firstPoly + k, c, b[c]);
      cellIrradiance->SetTypedComponent(firstPoly + k, c, h[c]);
      cellError->SetTypedComponent(
        firstPoly + k, c, result.radiosityError[static_cast<std::size_t>(patch) * channels + c]);
    }
    cellRowSum->SetTypedComponent(firstPoly + k, 0, result.rowSum[patch]);
    cellRowSumError->SetTypedComponent(firstPoly + k, 0,
      static_cast<std::size_t>(patch) < result.rowSumError.size() ? result.rowSumError[patch] : -1.0);
    for (const std::int64_t pid : scene.polygons[k])
    {
      pointWeight[pid] += area;
      for (int c = 0; c < channels; ++c)
      {
        pointRadiosity->SetTypedComponent(
          pid, c, pointRadiosity->GetTypedComponent(pid, c) + area * b[c]);
      }
    }
  }
  for (vtkIdType i = 0; i < numPoints; ++i)
  {
    if (pointWeight[i] > 0)
    {
      for (int c = 0; c < channels; ++c)
      {
        pointRadiosity->SetTypedComponent(
          i, c, pointRadiosity->GetTypedComponent(i, c) / pointWeight[i]);
      }
    }
  }
  output->ShallowCopy(input);
  output->GetCellData()->AddArray(cellRadiosity);
  output->GetCellData()->AddArray(cellIrradiance);
  output->GetCellData()->AddArray(cellError);
  output->GetCellData()->AddArray(cellRowSum);
  output->GetCellData()->AddArray(cellRowSumError);
  output->GetPointData()->AddArray(pointRadiosity);
}

/// The hierarchical solve's links and shafts, as field data "Hierarchy..." (only when
/// that solver ran): what a user needs to see where its time and its error went.
void writeHierarchyFieldData(const sr::HierarchyStats& h, vtkFieldData* fd)
{
  addFieldValue<vtkIdTypeArray>(fd, "HierarchyLinks", h.links);
  addFieldValue<vtkIdTypeArray>(fd, "HierarchyLeafLinks", h.leafLinks);
  addFieldValue<vtkIdTypeArray>(fd, "HierarchyClusterLinks", h.clusterLinks);
  addFieldValue<vtkIdTypeArray>(fd, "HierarchyRefinements", h.refinements);
  addFieldValue<vtkIdTypeArray>(fd, "HierarchyPairIntegrals", h.leafPairIntegrations);
  addFieldValue<vtkIdTypeArray>(fd, "HierarchyLinksFacingAway", h.facingAway);
  addFieldValue<vtkIdTypeArray>(fd, "HierarchyShaftsEmpty", h.shaftsEmpty);
  addFieldValue<vtkIdTypeArray>(fd, "HierarchyShaftsBlocked", h.shaftsBlocked);
  addFieldValue<vtkIdTypeArray>(fd, "HierarchyShaftsPartial", h.shaftsPartial);
  addFieldValue<vtkIdTypeArray>(fd, "HierarchyShaftsProvenBlocked", h.shaftsProvenBlocked);
  addFieldValue<vtkIdTypeArray>(fd, "HierarchyShaftsProvenBySolid", h.shaftsProvenBySolid);
  addFieldValue<vtkIdTypeArray>(fd, "HierarchyShadowRays", h.shadowRays);
  addFieldValue<vtkIdTypeArray>(fd, "HierarchyGeometrySplits", h.geometrySplits);
  addFieldValue<vtkIntArray>(fd, "HierarchyPasses", h.passes);
  addFieldValue<vtkIntArray>(fd, "HierarchyStoppedByBudget", h.stoppedByBudget ? 1 : 0);
  addFieldValue<vtkIntArray>(fd, "HierarchyTargetMet", h.targetMet ? 1 : 0);
  addFieldValue<vtkDoubleArray>(fd, "HierarchyLinkMiB", double(h.linkBytes) / 1048576.0);
  auto byLevel = shaftradiosity::namedArray<vtkIdTypeArray>("HierarchyLinksByLevel");
  for (const std::int64_t n : h.linksByLevel)
  {
    byLevel->InsertNextValue(static_cast<vtkIdType>(n));
  }
  fd->AddArray(byLevel);
}

/// Cell data "Cluster": each patch's cluster at depth `level` of the hierarchical
/// solve's tree, -1 on cells that are no patch.
void writeClusters(const sr::Scene& built, vtkIdType firstPoly, int level, vtkPolyData* output)
{
  sr::ClusterTree tree;
  tree.build(built);
  const std::vector<int> cluster = tree.clustersAtLevel(level);
  auto a = shaftradiosity::namedArray<vtkIntArray>("Cluster");
  a->SetNumberOfTuples(output->GetNumberOfCells());
  a->Fill(-1);
  const std::vector<int>& patchOfCell = built.patchOfCell();
  for (std::size_t k = 0; k < patchOfCell.size(); ++k)
  {
    if (patchOfCell[k] >= 0)
    {
      a->SetValue(firstPoly + static_cast<vtkIdType>(k), cluster[patchOfCell[k]]);
    }
  }
  output->GetCellData()->AddArray(a);
}

/// The input's field data, then the solve's statistics and error estimates.
void writeFieldData(const sr::Scene& built, const sr::RadiosityResult& result,
  double tolerance, vtkPolyData* input, vtkPolyData* output)
{
  vtkNew<vtkFieldData> fd;
  if (vtkFieldData* inFd = input->GetFieldData())
  {
    fd->ShallowCopy(inFd);
  }
  const sr::VisibilityStats& v = result.visibility;
  addFieldValue<vtkIdTypeArray>(fd, "RaysCast", v.raysCast);
  addFieldValue<vtkIdTypeArray>(fd, "ShaftsBuilt", v.shaftsBuilt);
  addFieldValue<vtkIdTypeArray>(fd, "ShaftsEmpty", v.shaftsEmpty);
  addFieldValue<vtkIdTypeArray>(fd, "ShaftsOnlyTouched", v.shaftsOnlyTouched);
  addFieldValue<vtkIdTypeArray>(fd, "ShaftsFullyBlocked", v.shaftsFullyBlocked);
  addFieldValue<vtkIdTypeArray>(fd, "PairsClosedByRecentBlocker", v.pairsClosedByRecentBlocker);
  addFieldValue<vtkIdTypeArray>(fd, "PairsAnsweredByShadowCache", v.pairsAnsweredByShadowCache);
  addFieldValue<vtkDoubleArray>(fd, "MeanCandidates", v.meanCandidates());
  addFieldValue<vtkIdTypeArray>(fd, "BackFacingPairs", v.backFacingPairs);
  if (result.solverUsed == sr::SolverKind::Gathering)
  {
    // The stored matrix keeps only its non-zero entries: what it took, as the
    // hierarchical solver's links are reported.
    addFieldValue<vtkDoubleArray>(fd, "StoredMatrixMiB", double(result.matrixBytes) / 1048576.0);
  }
  addFieldValue<vtkIntArray>(fd, "Iterations", result.iterations);
  // 0 when MaxIterations stopped the solver above ConvergenceTolerance: a partial answer,
  // consistent (B = E + rho H for what was gathered) but not as close as asked.
  addFieldValue<vtkIntArray>(fd, "Converged", result.residual <= tolerance ? 1 : 0);
  addFieldValue<vtkDoubleArray>(fd, "Residual", result.residual);
  addFieldValue<vtkDoubleArray>(fd, "ErrorBound", result.errorBound);
  addFieldValue<vtkDoubleArray>(fd, "ErrorEstimate", result.errorEstimate);
  addFieldValue<vtkDoubleArray>(fd, "PowerErrorEstimate", result.powerErrorEstimate);
  addFieldValue<vtkDoubleArray>(fd, "ClosureError", result.closureError);
  addFieldValue<vtkIntArray>(fd, "ErrorEstimateIsUniformBound", result.errorEstimateIsUniformBound ? 1 : 0);
  addFieldValue<vtkIntArray>(fd, "RowSumsProvenClosed", result.provenClosed ? 1 : 0);
  addFieldValue<vtkIntArray>(fd, "SolverUsed", static_cast<int>(result.solverUsed));
  if (result.solverUsed == sr::SolverKind::Hierarchical)
  {
    writeHierarchyFieldData(result.hierarchy, fd);
  }
  addFieldValue<vtkIdTypeArray>(fd, "ContourPairs", v.contourPairs);
  addFieldValue<vtkIdTypeArray>(fd, "PointEvaluations", v.pointEvaluations);
  addFieldValue<vtkIdTypeArray>(fd, "ElementsDark", v.elementsDark);
  addFieldValue<vtkIdTypeArray>(fd, "ElementsLit", v.elementsLit);
  addFieldValue<vtkIdTypeArray>(fd, "PairsAtDepthLimit", v.pairsAtDepthLimit);
  addFieldValue<vtkIdTypeArray>(fd, "PairsShortOnCells", v.pairsShortOnCells);
  addFieldValue<vtkIdTypeArray>(fd, "PairsInHiddenBlocks", v.pairsInHiddenBlocks);
  addFieldValue<vtkIdTypeArray>(fd, "CrowdedPairs", v.crowdedPairs);
  addFieldValue<vtkIdTypeArray>(fd, "PairsShortOfTarget", v.pairsShortOfTarget());
  addFieldValue<vtkDoubleArray>(fd, "ShortOfTargetErrorShare", v.shortOfTargetShare());
  addFieldValue<vtkDoubleArray>(fd, "SolveSeconds", result.solveSeconds);
  addFieldValue<vtkDoubleArray>(fd, "VisibilitySeconds", v.seconds);
  vtkIdType tooFewPoints = 0;
  for (const sr::SkippedCell& skipped : built.skipped())
  {
    tooFewPoints += skipped.reason == sr::SkipReason::TooFewPoints ? 1 : 0;
  }
  const auto numSkipped = static_cast<vtkIdType>(built.skipped().size());
  addFieldValue<vtkIdTypeArray>(fd, "SkippedCells", numSkipped);
  addFieldValue<vtkIdTypeArray>(fd, "SkippedTooFewPoints", tooFewPoints);
  addFieldValue<vtkIdTypeArray>(fd, "SkippedZeroArea", numSkipped - tooFewPoints);
  addFieldValue<vtkIdTypeArray>(fd, "Patches", static_cast<vtkIdType>(built.patches().size()));
  addFieldValue<vtkIdTypeArray>(fd, "Triangles", static_cast<vtkIdType>(built.triangles().size()));
  output->SetFieldData(fd);
}

/// Output port 1: the convergence history, one row per step.
void writeHistory(const sr::RadiosityResult& result, vtkTable* history)
{
  vtkNew<vtkIntArray> step;
  step->SetName("Step");
  vtkNew<vtkDoubleArray> seconds;
  seconds->SetName("Seconds");
  vtkNew<vtkDoubleArray> residual;
  residual->SetName("Residual");
  vtkNew<vtkIdTypeArray> rays;
  rays->SetName("RaysCast");
  const vtkIdType steps = static_cast<vtkIdType>(result.history.size());
  step->SetNumberOfTuples(steps);
  seconds->SetNumberOfTuples(steps);
  residual->SetNumberOfTuples(steps);
  rays->SetNumberOfTuples(steps);
  for (vtkIdType i = 0; i < steps; ++i)
  {
    const sr::ConvergenceStep& s = result.history[i];
    step->SetValue(i, s.step);
    seconds->SetValue(i, s.seconds);
    residual->SetValue(i, s.residual);
    rays->SetValue(i, static_cast<vtkIdType>(s.raysCast));
  }
  history->AddColumn(step);
  history->AddColumn(seconds);
  history->AddColumn(residual);
  history->AddColumn(rays);
}

using shaftradiosity::SolveRole;

/// Points, polygons, radiometry and obstructions of `input` into `scene` and `built`,
/// checked (said through `self`).
bool convertScene(vtkShaftRadiosityFilter* self, vtkPolyData* input, vtkAbstractArray* emission,
  vtkAbstractArray* reflectance, sr::SceneInput& scene, vtkIdType& firstPoly, sr::Scene& built)
{
  return shaftradiosity::toSceneInput(self, input, scene, firstPoly) &&
    shaftradiosity::setRadiometry(
      self, emission, reflectance, self->GetDefaultReflectance(), firstPoly, scene) &&
    shaftradiosity::readObstructions(
      self, input, firstPoly, static_cast<vtkIdType>(scene.polygons.size()), scene.obstruction) &&
    shaftradiosity::buildScene(self, scene, built);
}

/// FormFactorFileName can be written, or an error (by the lead only: under MPI rank 0
/// has checked it for every rank).
bool checkFileBeforeSolve(vtkShaftRadiosityFilter* self)
{
  const char* fileName = self->GetFormFactorFileName();
  const std::string bad = fileName && *fileName ? sr::checkFormFactorFileName(fileName) : "";
  if (!bad.empty())
  {
    vtkErrorWithObjectMacro(self, "Cannot write FormFactorFileName: " << bad << ".");
    return false;
  }
  return true;
}

/// The engine's options for this solve: the filter's, the thermal mode's sky and kept
/// view factors, and the rank's share under MPI.
sr::RadiosityOptions solveOptions(vtkShaftRadiosityFilter* self, sr::RadiosityMode mode,
  const SolveRole& role, std::shared_ptr<const sr::KeptMatrix>* factors)
{
  sr::RadiosityOptions options = toOptions(self);
  if (mode == sr::RadiosityMode::Thermal)
  {
    options.skyRadiosity = sr::blackbodyExitance(self->GetSkyTemperature());
    options.keepMatrix = factors != nullptr;
    options.reuseMatrix = factors ? *factors : nullptr;
  }
  options.distribution = role.distribution;
  if (role.memoryBudgetBytes > 0)
  {
    options.memoryBudgetBytes = role.memoryBudgetBytes;
  }
  return options;
}

/// FormFactorInputFileName, when set: its matrix as the solve's start (options.reuseMatrix),
/// checked against the mesh; false (said) when it cannot be read or is not this mesh's.
bool readInputFactors(vtkShaftRadiosityFilter* self, vtkPolyData* input, const sr::Scene& built,
  vtkIdType firstPoly, sr::RadiosityOptions& options)
{
  const char* fileName = self->GetFormFactorInputFileName();
  if (!fileName || !*fileName)
  {
    return true;
  }
  const sr::FormFactorPatches patches = sr::formFactorPatches(built, firstPoly);
  if (!view3DSurfaces(input, patches).empty())
  {
    vtkErrorWithObjectMacro(self, "FormFactorInputFileName " << fileName
        << ": this mesh's factors are written over its View3D surfaces (SurfaceId, Combine), "
           "which cannot be split back into patches.");
    return false;
  }
  std::string error;
  options.reuseMatrix = sr::readFormFactors(
    fileName, built, patches, sr::keptMatrixFingerprint(built, options), error);
  options.matrixFromFile = true;
  if (!options.reuseMatrix)
  {
    vtkErrorWithObjectMacro(self, "FormFactorInputFileName: " << error << ".");
    return false;
  }
  return true;
}

/// The serial solve of `input` (the filter's input, or under MPI the whole scene on
/// rank 0) into `output` and `history`, with its display colours; false (said, outputs
/// empty) on bad input, a failed or aborted solve. When `kept` is given, the solve is
/// kept there for a later change of Exposure alone (serial runs only: under MPI each
/// rank's output is its own piece, not the scene solved here).
bool solveScene(vtkShaftRadiosityFilter* self, vtkPolyData* input, vtkAbstractArray* emission,
  vtkAbstractArray* reflectance, vtkPolyData* output, vtkTable* history,
  std::shared_ptr<shaftradiosity::ColoredSolve>* kept, const SolveRole& role = SolveRole(),
  std::shared_ptr<const sr::KeptMatrix>* factors = nullptr)
{
  // Convert: points, polygons and radiometry, checked; a form-factor file that cannot be
  // written is refused before the solve, not after.
  sr::SceneInput scene;
  vtkIdType firstPoly = 0;
  sr::Scene built;
  if (!convertScene(self, input, emission, reflectance, scene, firstPoly, built) ||
    (role.lead && !checkFileBeforeSolve(self)))
  {
    return false;
  }

  // Run the engine.
  const vtkShaftRadiosityExecutor executor(self->GetNumberOfThreads());
  const auto mode = static_cast<sr::RadiosityMode>(self->GetModeUsed());
  sr::RadiosityOptions options = solveOptions(self, mode, role, factors);
  if (!readInputFactors(self, input, built, firstPoly, options))
  {
    return false;
  }
  const sr::RadiosityResult result = sr::solveRadiosity(built, options, executor,
    [self](double progress)
    {
      self->UpdateProgress(progress);
      return !self->CheckAbort();
    });
  if (factors)
  {
    *factors = result.keptMatrix; // null when another solver ran
  }
  if (!reportSolve(self, result) || (role.lead && !exportFormFactors(self, input, built, firstPoly, result)))
  {
    return false; // outputs stay empty
  }

  // Write arrays, field data and the convergence history.
  writeArrays(scene, built, firstPoly, result, input, output);
  writeFieldData(built, result, self->GetConvergenceTolerance(), input, output);
  shaftradiosity::addFieldValue<vtkIntArray>(output->GetFieldData(), "FormFactorsReused", result.matrixReused ? 1 : 0);
  writeHistory(result, history);
  if (self->GetClusterLevel() >= 0)
  {
    writeClusters(built, firstPoly, self->GetClusterLevel(), output);
  }
  if (mode == sr::RadiosityMode::Thermal || mode == sr::RadiosityMode::ViewFactors)
  {
    shaftradiosity::writeHeatBalance(
      built, firstPoly, result, mode, self->GetLengthScale(), options.skyRadiosity, output);
  }
  // The display colours (and the exposure they were made with) for a first look.
  const std::shared_ptr<shaftradiosity::ColoredSolve> solve = shaftradiosity::keepSolve(
    built, result.radiosity, input, self->GetMTime(), output, history);
  shaftradiosity::addRadiosityColor(solve->emits, solve->radiosity, self->GetExposure(), output);
  if (kept)
  {
    *kept = solve;
  }
  return true;
}

/// Under MPI each rank holds a piece, but visibility needs the whole scene: rank 0
/// gathers it and broadcasts it, all ranks share the matrix rows of the solve
/// (solveOnEveryRank), and rank 0 sends every rank the results of its own cells and
/// points. Collective: every rank passes here, empty piece or not, so "Empty input" and
/// "No emitter" are judged on the whole scene. The history (port 1) is rank 0's alone,
/// so ParaView shows it once.
void solveDistributed(vtkShaftRadiosityFilter* self, vtkMultiProcessController* controller,
  vtkPolyData* input, vtkAbstractArray* emission, vtkAbstractArray* reflectance,
  vtkPolyData* output, vtkTable* history)
{
  shaftradiosity::DistributedScene distributed(controller);
  vtkPolyData* whole = distributed.gather(self, input, emission, reflectance);
  vtkNew<vtkPolyData> wholeResult;
  const shaftradiosity::SceneSolve solve = [self](vtkPolyData* scene, vtkAbstractArray* e,
                                             vtkAbstractArray* r, vtkPolyData* out, vtkTable* h,
                                             const SolveRole& role)
  { return solveScene(self, scene, e, r, out, h, nullptr, role); };
  const bool solved = shaftradiosity::solveOnEveryRank(self, controller, whole, distributed,
    self->GetFormFactorFileName(), self->GetMemoryBudget(), solve, wholeResult, history);
  distributed.scatter(solved ? wholeResult.GetPointer() : nullptr, input, output);
  // Colour by the scattered display colours, as a serial run does.
  if (output->GetPointData()->GetArray("RadiosityColor"))
  {
    output->GetPointData()->SetActiveScalars("RadiosityColor");
  }
}

} // namespace

//------------------------------------------------------------------------------
vtkShaftRadiosityFilter::vtkShaftRadiosityFilter()
{
  this->SetNumberOfOutputPorts(2);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "Emission");
  this->SetInputArrayToProcess(
    1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "Reflectance");
  this->SetInputArrayToProcess(
    2, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "Temperature");
  this->SetInputArrayToProcess(
    3, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "Emissivity");
}

vtkShaftRadiosityFilter::~vtkShaftRadiosityFilter()
{
  this->SetFormFactorFileName(nullptr);
  this->SetFormFactorInputFileName(nullptr);
}

//------------------------------------------------------------------------------
void vtkShaftRadiosityFilter::SetEmissionArrayName(const char* name)
{
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, name);
}

void vtkShaftRadiosityFilter::SetReflectanceArrayName(const char* name)
{
  this->SetInputArrayToProcess(1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, name);
}

void vtkShaftRadiosityFilter::SetTemperatureArrayName(const char* name)
{
  this->SetInputArrayToProcess(2, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, name);
}

void vtkShaftRadiosityFilter::SetEmissivityArrayName(const char* name)
{
  this->SetInputArrayToProcess(3, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, name);
}

//------------------------------------------------------------------------------
void vtkShaftRadiosityFilter::SetReceiverSamples(int samples)
{
  // The quadrature rules the engine has (sr::limits::ReceiverSamplesAllowed).
  const int allowed = sr::limits::roundUpReceiverSamples(samples);
  if (this->ReceiverSamples != allowed)
  {
    this->ReceiverSamples = allowed;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkShaftRadiosityFilter::SetExposure(double exposure)
{
  exposure = exposure >= sr::limits::ExposureMin ? exposure : sr::limits::ExposureMin; // NaN too
  exposure = std::min(exposure, sr::limits::ExposureMax);
  if (exposure == this->Exposure)
  {
    return;
  }
  // Unmodified since the last solve but for this: the solve stays valid.
  const bool onlyColours = this->LastSolve && this->LastSolve->filterMTime == this->GetMTime();
  this->Exposure = exposure;
  this->Modified();
  if (onlyColours)
  {
    this->LastSolve->filterMTime = this->GetMTime();
  }
}

//------------------------------------------------------------------------------
const char* vtkShaftRadiosityFilter::GetVisibilityModeAsString()
{
  return sr::toString(static_cast<sr::VisibilityMode>(this->VisibilityMode));
}

const char* vtkShaftRadiosityFilter::GetSolverAsString()
{
  return sr::toString(static_cast<sr::SolverKind>(this->Solver));
}

const char* vtkShaftRadiosityFilter::GetFormFactorKernelAsString()
{
  return this->FormFactorKernel == KERNEL_DISK ? "Disk" : "PointToPolygon";
}

//------------------------------------------------------------------------------
int vtkShaftRadiosityFilter::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkTable");
    return 1;
  }
  return this->Superclass::FillOutputPortInformation(port, info);
}

//------------------------------------------------------------------------------
int vtkShaftRadiosityFilter::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkTable* history = vtkTable::GetData(outputVector, 1);
  if (!input || !output || !history)
  {
    vtkErrorMacro("Missing input or output data object.");
    return 0;
  }
  // Every early return below leaves both outputs empty.
  output->Initialize();
  history->Initialize();
  if (shaftradiosity::recolorLastSolve(
        this->LastSolve.get(), input, this->GetMTime(), this->Exposure, output, history))
  {
    return 1; // only Exposure changed since the last solve
  }
  this->LastSolve.reset();

  vtkAbstractArray* emission = this->GetInputAbstractArrayToProcess(0, inputVector);
  vtkAbstractArray* reflectance = this->GetInputAbstractArrayToProcess(1, inputVector);
  // Thermal and view-factor inputs become radiometry on a shallow copy of the input.
  const sr::RadiosityMode mode = shaftradiosity::modeToUse(static_cast<sr::RadiosityMode>(this->Mode),
    emission, this->GetInputAbstractArrayToProcess(2, inputVector),
    this->GetInputAbstractArrayToProcess(3, inputVector),
    this->FormFactorFileName && *this->FormFactorFileName);
  this->ModeUsed = static_cast<int>(mode);
  vtkSmartPointer<vtkPolyData> derived;
  if (mode == sr::RadiosityMode::Thermal || mode == sr::RadiosityMode::ViewFactors)
  {
    derived = shaftradiosity::withDerivedRadiometry(this, input, mode,
      this->GetInputAbstractArrayToProcess(2, inputVector),
      this->GetInputAbstractArrayToProcess(3, inputVector));
    if (!derived)
    {
      return 1; // said; outputs empty
    }
    input = derived;
    emission = input->GetCellData()->GetAbstractArray(shaftradiosity::derivedEmissionName(mode));
    reflectance = input->GetCellData()->GetAbstractArray(shaftradiosity::derivedReflectanceName(mode));
  }
  if (vtkMultiProcessController* controller = shaftradiosity::distributedController())
  {
    solveDistributed(this, controller, input, emission, reflectance, output, history);
    return 1;
  }
  if (mode != sr::RadiosityMode::Thermal)
  {
    this->KeptFactors.reset();
  }
  solveScene(this, input, emission, reflectance, output, history, &this->LastSolve, SolveRole(),
    mode == sr::RadiosityMode::Thermal ? &this->KeptFactors : nullptr);
  return 1;
}

//------------------------------------------------------------------------------
void vtkShaftRadiosityFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "VisibilityMode: " << this->VisibilityMode << " ("
     << this->GetVisibilityModeAsString() << ")\n";
  os << indent << "VisibilityEstimator: " << this->VisibilityEstimator << "\n";
  os << indent << "TargetError: " << this->TargetError << "\n";
  os << indent << "MaxSubdivision: " << this->MaxSubdivision << "\n";
  os << indent << "ClosureCorrection: " << (this->ClosureCorrection ? "On" : "Off") << "\n";
  os << indent << "EmitterSamples: " << this->EmitterSamples << "\n";
  os << indent << "ReceiverSamples: " << this->ReceiverSamples << "\n";
  os << indent << "Solver: " << this->Solver << " (" << this->GetSolverAsString() << ")\n";
  os << indent << "ConvergenceTolerance: " << this->ConvergenceTolerance << "\n";
  os << indent << "MaxIterations: " << this->MaxIterations << "\n";
  os << indent << "FormFactorKernel: " << this->FormFactorKernel << " ("
     << this->GetFormFactorKernelAsString() << ")\n";
  os << indent << "DefaultReflectance: " << this->DefaultReflectance << "\n";
  os << indent << "Exposure: " << this->Exposure << (this->Exposure > 0 ? "\n" : " (automatic)\n");
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "MemoryBudget: " << this->MemoryBudget << " MiB\n";
  os << indent << "FormFactorFileName: "
     << (this->FormFactorFileName ? this->FormFactorFileName : "(none)") << "\n";
  os << indent << "FormFactorFormat: " << this->FormFactorFormat << "\n";
  os << indent << "FormFactorInputFileName: "
     << (this->FormFactorInputFileName ? this->FormFactorInputFileName : "(none)") << "\n";
  os << indent << "Mode: " << this->Mode << " (used: " << this->ModeUsed << ")\n";
  os << indent << "LengthScale: " << this->LengthScale << " m\n";
  os << indent << "ClusterLevel: " << this->ClusterLevel << "\n";
  os << indent << "SkyTemperature: " << this->SkyTemperature << " K\n";
}
