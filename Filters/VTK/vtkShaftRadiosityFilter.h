/**
 * @class   vtkShaftRadiosityFilter
 * @brief   lights a polygon mesh by radiosity with shaft-culled ray-cast visibility
 *
 * vtkShaftRadiosityFilter solves the radiosity equation on the polygons of its input
 * (one patch per polygon) and writes the result as cell and point data. Visibility
 * between patches is found with shafts (Haines & Wallace, "Shaft Culling for
 * Efficient Ray-Cast Radiosity", 1991): each pair's candidate list is the only geometry
 * that can hide one from the other. With the default VisibilityEstimator Exact those
 * candidates are cut out of the emitter exactly and unblocked pairs get the double
 * contour integral, so every factor converges to the true one and carries an error
 * estimate; Sampled casts shadow rays instead. The algorithm lives in the engine
 * (Filters/Engine, sr::solveRadiosity); this class only converts data. The allowed
 * value of every option is in the engine's OptionLimits.h, which the setters clamp to.
 *
 * Input: vtkPolyData. Polygons (and triangles, quads) are patches; vertices, lines and
 * triangle strips are ignored (strips with a warning). Cell data, chosen with
 * SetInputArrayToProcess: index 0 the emission (default name "Emission"), index 1 the
 * reflectance (default name "Reflectance"), each with 1 (grey) or 3 (RGB) components;
 * a 1-component array is broadcast when the other has 3. Emission must be >= 0 and
 * somewhere > 0; reflectance must lie in [0, 1). Without a reflectance array every
 * patch gets DefaultReflectance. Degenerate cells (fewer than 3 points, zero area) are
 * skipped and counted in the field data SkippedCells.
 *
 * Output port 0: the input geometry (shallow copy) with
 * - cell data "Radiosity" and "Irradiance" (per patch, as many components as the
 *   emission; 0 on skipped cells),
 * - cell data "RadiosityError" (estimated absolute error of "Radiosity": form-factor
 *   errors and solver residual carried through the transport) and "FormFactorRowSum"
 *   (sum of the patch's form factors; 1 in a closed scene; -1 where not computed),
 * - point data "Radiosity" (area-weighted average over the patches using the point),
 * - point and cell data "RadiosityColor": the radiosity as display colours (unsigned
 *   char RGB, round(255 * clamp(Exposure * B, 0, 1)^(1/2.2)), the point array the active
 *   scalars) and field data Exposure, the exposure used (see SetExposure),
 * - field data ErrorEstimate (worst relative patch error estimated), PowerErrorEstimate
 *   (the same, area-weighted over the scene), ClosureError
 *   (worst excess of a row sum over 1), ErrorEstimateIsUniformBound, RowSumsProvenClosed
 *   (1 where the scene was proven closed: the error estimates then use the rows' known
 *   signed errors), SolverUsed,
 *   RaysCast, ShaftsBuilt, ShaftsEmpty, ShaftsOnlyTouched (shafts whose candidates only
 *   touch them: no ray cast), ShaftsFullyBlocked (shafts closed by one convex blocker:
 *   factor 0, no ray cast, no point integrated), MeanCandidates, BackFacingPairs, ContourPairs,
 *   PointEvaluations, ElementsDark (quadrature elements one blocker closes: 0 without
 *   a point), PairsAtDepthLimit (pairs stopped by the depth limit above their error
 *   target), CrowdedPairs (pairs of more than 48 blocker polygons, cut exactly by the
 *   union of their shadows), PairsShortOfTarget (pairs that stopped short of their
 *   error target; a warning names them when PowerErrorEstimate misses TargetError),
 *   ShortOfTargetErrorShare (their share of the pairs' summed form-factor error, 0 to 1),
 *   Iterations, Residual (unshot power / emitted
 *   power where the solve stopped), ErrorBound (bound on the power still missing from
 *   the answer relative to the emitted power, Residual / (1 - max reflectance): the
 *   solver's part alone, form-factor errors are in ErrorEstimate), SolveSeconds,
 *   VisibilitySeconds, SkippedCells (of which SkippedTooFewPoints and SkippedZeroArea),
 *   Patches, Triangles.
 * Output port 1: a vtkTable, the convergence history (Step, Seconds, Residual,
 * RaysCast).
 *
 * Bad input (empty, no polygons, non-finite points, arrays out of range or with wrong
 * component counts, nothing emitting) reports vtkErrorMacro and gives empty outputs.
 * An abort also gives empty outputs, never half-written ones.
 *
 * @warning
 * The solve is threaded with vtkSMPTools; the filter selects the STDThread backend
 * (ParaView's VTK defaults to Sequential) unless VTK_SMP_BACKEND_IN_USE is set, and
 * initializes it with NumberOfThreads. Results do not depend on the thread count.
 *
 * @warning
 * Under MPI (the global controller has several ranks: pvbatch, pvserver) every rank
 * must execute the filter, as ParaView does: rank 0 gathers all pieces, every rank
 * gets the whole scene and computes its share of the stored matrix's rows, and rank 0
 * sends each rank the arrays of its own cells and points, so each
 * rank outputs its own piece lit as in serial (see README "MPI"). The field data
 * describe the whole solve; the history (port 1) is on rank 0 only.
 *
 * @sa
 * vtkCornellBoxSource vtkSMPTools
 */
#ifndef vtkShaftRadiosityFilter_h
#define vtkShaftRadiosityFilter_h

#include "OptionLimits.h"                // sr::limits, the allowed values (engine)
#include "ShaftRadiosityFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory> // for LastSolve

namespace shaftradiosity
{
struct ColoredSolve;
}
namespace sr
{
struct KeptMatrix;
}

class SHAFTRADIOSITYFILTERS_EXPORT vtkShaftRadiosityFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkShaftRadiosityFilter* New();
  vtkTypeMacro(vtkShaftRadiosityFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// How visibility between two patches is found (values match sr::VisibilityMode).
  enum VisibilityModes
  {
    VISIBILITY_NONE = 0,        ///< no occlusion: every pair fully visible
    VISIBILITY_ALL_OBJECTS = 1, ///< every ray tests every triangle (naive reference)
    VISIBILITY_HIERARCHY = 2,   ///< every ray traverses the hierarchy from its root
    VISIBILITY_SHAFT = 3,       ///< shaft culling with candidate lists (default)
    VISIBILITY_EMBREE = 4       ///< shadow rays by Intel Embree 3 (where the build has it)
  };

  /// Values match sr::SolverKind.
  enum Solvers
  {
    SOLVER_PROGRESSIVE_REFINEMENT = 0, ///< shoot the patch with most unshot power first
    SOLVER_GATHERING = 1,              ///< conjugate gradients on the stored matrix
    SOLVER_AUTOMATIC = 2,              ///< gathering where the matrix fits, else progressive
    SOLVER_HIERARCHICAL = 3            ///< links between clusters of patches (never automatic)
  };

  /// What the input's arrays mean. Values match sr::RadiosityMode.
  enum Modes
  {
    MODE_AUTOMATIC = 0,   ///< Thermal with Temperature and Emissivity and no Emission;
                          ///< ViewFactors with none of them and a FormFactorFileName
    MODE_RADIOMETRIC = 1, ///< Emission and Reflectance, in any units
    MODE_THERMAL = 2,     ///< Temperature (K) and Emissivity: W/m^2 and NetHeatFlux out
    MODE_VIEW_FACTORS = 3 ///< no radiometry: the view factors alone
  };

  /// Values match sr::FormFactorKernel.
  enum FormFactorKernels
  {
    KERNEL_POINT_TO_POLYGON = 0, ///< exact point-to-polygon factor of the visible part
    KERNEL_DISK = 1              ///< Wallace et al. 1989 disk approximation
  };

  ///@{
  /**
   * Shorthands for SetInputArrayToProcess on cell data: the emission is input array 0
   * (default "Emission"), the reflectance input array 1 (default "Reflectance"). A
   * name the input lacks means: no emission (an error) or DefaultReflectance.
   */
  void SetEmissionArrayName(const char* name);
  void SetReflectanceArrayName(const char* name);
  ///@}

  ///@{
  /**
   * What the input's cell arrays mean. Default MODE_AUTOMATIC. Radiometric reads
   * Emission and Reflectance. Thermal reads Temperature (K, input array 2, default
   * "Temperature") and Emissivity (gray and diffuse, in (0, 1], input array 3, default
   * "Emissivity"): each patch emits eps sigma T^4 and reflects 1 - eps, so Radiosity and
   * Irradiance are in W/m^2, and the output gains cell data NetHeatFlux (W/m^2 leaving
   * the patch, radiosity less irradiation) and SkyViewFactor (1 less the row sum), and
   * field data TotalEmittedPower, NetHeatFlow (W: zero in a closed enclosure up to
   * ClosurePower and ResidualPower, reported beside it) with areas in LengthScale metres.
   * ViewFactors needs no radiometry: every patch emits 1 and reflects nothing, so
   * Irradiance is each patch's row sum; with FormFactorFileName it writes the view
   * factors of a geometry-only model (a View3D input, say). GetModeUsed() says which
   * mode the last solve ran in. In Thermal mode (serial runs, Gathering) the view
   * factors are kept: a new solve of the same geometry and transport options with other
   * temperatures or emissivities starts from them (field data FormFactorsReused 1)
   * instead of integrating every pair again.
   */
  vtkSetClampMacro(Mode, int, MODE_AUTOMATIC, MODE_VIEW_FACTORS);
  vtkGetMacro(Mode, int);
  void SetModeToAutomatic() { this->SetMode(MODE_AUTOMATIC); }
  void SetModeToRadiometric() { this->SetMode(MODE_RADIOMETRIC); }
  void SetModeToThermal() { this->SetMode(MODE_THERMAL); }
  void SetModeToViewFactors() { this->SetMode(MODE_VIEW_FACTORS); }
  vtkGetMacro(ModeUsed, int);
  void SetTemperatureArrayName(const char* name);
  void SetEmissivityArrayName(const char* name);
  ///@}

  ///@{
  /**
   * The hierarchy made visible: at 0 or more, the output gains cell data "Cluster", each
   * patch's cluster of the hierarchical solve's tree at that depth (0: the root, one
   * cluster; deeper, more and smaller ones), numbered from 0 in the tree's leaf order
   * (-1 on cells that are no patch). Default -1: none. The tree depends on the geometry
   * alone, so it can be drawn whatever the solver.
   */
  vtkSetClampMacro(ClusterLevel, int, -1, 64);
  vtkGetMacro(ClusterLevel, int);
  ///@}

  ///@{
  /**
   * Thermal mode: metres per mesh unit, for the powers in field data (W). Default 1.
   */
  vtkSetClampMacro(LengthScale, double, 1e-300, 1e300);
  vtkGetMacro(LengthScale, double);
  ///@}

  ///@{
  /**
   * Thermal mode: the temperature (K) of what a patch sees past every other patch, the
   * sky of an open scene, received over SkyViewFactor of its hemisphere. Default 0 (a
   * black, cold sky). Above 0 it needs the Gathering solver (Automatic picks it where
   * the matrix fits MemoryBudget; otherwise the solve is refused with a message).
   */
  vtkSetClampMacro(SkyTemperature, double, 0.0, 1e6);
  vtkGetMacro(SkyTemperature, double);
  ///@}

  ///@{
  /**
   * How visibility between patches is determined. Default VISIBILITY_SHAFT.
   */
  vtkSetClampMacro(VisibilityMode, int, VISIBILITY_NONE, VISIBILITY_EMBREE);
  vtkGetMacro(VisibilityMode, int);
  void SetVisibilityModeToNone() { this->SetVisibilityMode(VISIBILITY_NONE); }
  void SetVisibilityModeToAllObjects() { this->SetVisibilityMode(VISIBILITY_ALL_OBJECTS); }
  void SetVisibilityModeToHierarchy() { this->SetVisibilityMode(VISIBILITY_HIERARCHY); }
  void SetVisibilityModeToShaft() { this->SetVisibilityMode(VISIBILITY_SHAFT); }
  /// Embree answers the shadow rays (float32; see README, "Against Embree"). A build
  /// without Embree reports an error when the filter runs.
  void SetVisibilityModeToEmbree() { this->SetVisibilityMode(VISIBILITY_EMBREE); }
  const char* GetVisibilityModeAsString();
  ///@}

  ///@{
  /**
   * Shadow-ray targets per emitter patch, in [1, 1024] (sr::limits). Default 4.
   */
  vtkSetClampMacro(EmitterSamples, int, sr::limits::EmitterSamplesMin, sr::limits::EmitterSamplesMax);
  vtkGetMacro(EmitterSamples, int);
  ///@}

  ///@{
  /**
   * Quadrature points per receiver triangle: 1, 3, 6 or 7 (other values are rounded
   * up to the next allowed one, 7 at most). Default 3.
   */
  virtual void SetReceiverSamples(int samples);
  vtkGetMacro(ReceiverSamples, int);
  int GetReceiverSamplesMinValue() { return sr::limits::ReceiverSamplesMin; }
  int GetReceiverSamplesMaxValue() { return sr::limits::ReceiverSamplesMax; }
  ///@}

  ///@{
  /**
   * The linear solver. Default SOLVER_AUTOMATIC: gathering where its stored matrix fits
   * the memory budget, else progressive refinement.
   */
  vtkSetClampMacro(Solver, int, SOLVER_PROGRESSIVE_REFINEMENT, SOLVER_HIERARCHICAL);
  vtkGetMacro(Solver, int);
  void SetSolverToProgressiveRefinement() { this->SetSolver(SOLVER_PROGRESSIVE_REFINEMENT); }
  void SetSolverToGathering() { this->SetSolver(SOLVER_GATHERING); }
  void SetSolverToAutomatic() { this->SetSolver(SOLVER_AUTOMATIC); }
  void SetSolverToHierarchical() { this->SetSolver(SOLVER_HIERARCHICAL); }
  const char* GetSolverAsString();
  ///@}

  enum VisibilityEstimators
  {
    ESTIMATOR_EXACT = 0,  ///< blockers cut out of the emitter exactly (default)
    ESTIMATOR_SAMPLED = 1 ///< shadow rays to emitter cells, each weighted by its own factor
  };

  ///@{
  /**
   * How the visible part of an emitter is found from a receiver point. Default
   * ESTIMATOR_EXACT; ESTIMATOR_SAMPLED casts EmitterSamples shadow rays.
   */
  vtkSetClampMacro(VisibilityEstimator, int, ESTIMATOR_EXACT, ESTIMATOR_SAMPLED);
  vtkGetMacro(VisibilityEstimator, int);
  void SetVisibilityEstimatorToExact() { this->SetVisibilityEstimator(ESTIMATOR_EXACT); }
  void SetVisibilityEstimatorToSampled() { this->SetVisibilityEstimator(ESTIMATOR_SAMPLED); }
  ///@}

  ///@{
  /**
   * Relative radiosity error aimed at (default 1e-3): each blocked pair's integral is
   * subdivided until its estimated error is below this times (1 - max reflectance).
   * Clamped to [1e-9, 0.5] (sr::limits).
   */
  vtkSetClampMacro(TargetError, double, sr::limits::TargetErrorMin, sr::limits::TargetErrorMax);
  vtkGetMacro(TargetError, double);
  ///@}

  ///@{
  /**
   * Depth limit of each pair's adaptive subdivision (4^depth triangles per receiver
   * triangle), in [0, 12] (sr::limits); 0, the default, lets the engine choose from
   * TargetError and the reflectance. A pair that stops at the limit above its error
   * target is counted in the field data PairsAtDepthLimit and PairsShortOfTarget.
   */
  vtkSetClampMacro(MaxSubdivision, int, sr::limits::MaxSubdivisionMin, sr::limits::MaxSubdivisionMax);
  vtkGetMacro(MaxSubdivision, int);
  ///@}

  ///@{
  /**
   * For closed scenes only (off by default): scale the stored form-factor matrix,
   * symmetrically so that reciprocity stays, until every row sums to 1. What it moves
   * is added to RadiosityError. Ignored by progressive refinement.
   */
  vtkSetMacro(ClosureCorrection, bool);
  vtkGetMacro(ClosureCorrection, bool);
  vtkBooleanMacro(ClosureCorrection, bool);
  ///@}

  ///@{
  /**
   * Stop when unshot power / total power falls below this, in [1e-12, 0.5]
   * (sr::limits). Default 1e-4.
   */
  vtkSetClampMacro(ConvergenceTolerance, double, sr::limits::ConvergenceToleranceMin,
    sr::limits::ConvergenceToleranceMax);
  vtkGetMacro(ConvergenceTolerance, double);
  ///@}

  ///@{
  /**
   * Most shots (progressive refinement) or sweeps (gathering); 0 = automatic.
   * Default 0.
   */
  vtkSetClampMacro(MaxIterations, int, sr::limits::MaxIterationsMin, VTK_INT_MAX);
  vtkGetMacro(MaxIterations, int);
  ///@}

  ///@{
  /**
   * The form-factor kernel. Default KERNEL_POINT_TO_POLYGON.
   */
  vtkSetClampMacro(FormFactorKernel, int, KERNEL_POINT_TO_POLYGON, KERNEL_DISK);
  vtkGetMacro(FormFactorKernel, int);
  void SetFormFactorKernelToPointToPolygon()
  {
    this->SetFormFactorKernel(KERNEL_POINT_TO_POLYGON);
  }
  void SetFormFactorKernelToDisk() { this->SetFormFactorKernel(KERNEL_DISK); }
  const char* GetFormFactorKernelAsString();
  ///@}

  ///@{
  /**
   * Reflectance of every patch when the input has no reflectance array, in [0, 0.999].
   * Default 0.5.
   */
  vtkSetClampMacro(DefaultReflectance, double, sr::limits::DefaultReflectanceMin,
    sr::limits::DefaultReflectanceMax);
  vtkGetMacro(DefaultReflectance, double);
  ///@}

  ///@{
  /**
   * Exposure of the output colour array RadiosityColor: the factor on the radiosity
   * before it is clamped to white. 0 (the default) = automatic: the brightest channel
   * of the brightest non-emitting patch maps to white (sr::automaticExposure). In
   * [0, 1e12] (sr::limits). It changes only the colours: after a change of Exposure
   * alone, the next update re-colours the last solve instead of solving again.
   */
  virtual void SetExposure(double exposure);
  vtkGetMacro(Exposure, double);
  double GetExposureMinValue() { return sr::limits::ExposureMin; }
  double GetExposureMaxValue() { return sr::limits::ExposureMax; }
  ///@}

  ///@{
  /**
   * Threads for vtkSMPTools; 0 = all cores. Default 0.
   */
  vtkSetClampMacro(NumberOfThreads, int, sr::limits::NumberOfThreadsMin, VTK_INT_MAX);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /**
   * Memory the solve may use, in MiB; 0 (the default) = a quarter of physical memory
   * (or of the process's address-space limit, when lower). The gathering solver's
   * stored matrix and the progressive solver's row cache get what the per-patch state
   * leaves (Automatic then solves progressively); a scene whose per-patch state alone
   * exceeds the budget is refused with an error and empty outputs.
   */
  vtkSetClampMacro(MemoryBudget, double, sr::limits::MemoryBudgetMin, sr::limits::MemoryBudgetMax);
  vtkGetMacro(MemoryBudget, double);
  ///@}

  /// Values match sr::FormFactorFormat.
  enum FormFactorFormats
  {
    FORM_FACTOR_FORMAT_AUTOMATIC = 0,    ///< ".mtx": Matrix Market, anything else View3D
    FORM_FACTOR_FORMAT_VIEW3D = 1,       ///< View3D's text output format (format 0)
    FORM_FACTOR_FORMAT_MATRIX_MARKET = 2 ///< sparse coordinate real general
  };

  ///@{
  /**
   * Export of the view-factor matrix among patches for thermal tools: F(i -> j) for
   * every pair of patches, with each patch's area and emissivity (1 - reflectance, the
   * mean over the channels when RGB). Empty (the default) = no export. Patch k (row and
   * column k, 1-based) is the k-th polygon of non-zero area in cell order; the Matrix
   * Market file lists each patch's output cell id. The matrix is the one the solve used
   * (ClosureCorrection included); progressive refinement computes the rows it did not
   * shoot, and then the n^2 floats must fit MemoryBudget (checked before the solve). A
   * folder that does not exist, or a write that fails, is an error with empty outputs,
   * and leaves no partial file (written to a temporary, then renamed).
   */
  vtkSetStringMacro(FormFactorFileName);
  vtkGetStringMacro(FormFactorFileName);
  ///@}

  ///@{
  /**
   * A view-factor file this filter wrote (Matrix Market, `.mtx`) to solve from instead of
   * integrating every pair: computed once, its temperatures or emissions changed later.
   * It must be this mesh's, patch by patch (cell ids and areas; obstructions left out as
   * written), or the solve is refused; the Gathering solver solves it. Its factors' own
   * errors are unknown (the file keeps none): ErrorEstimate then counts their rounding
   * and the residual only, and a warning says so. Empty (the default): none.
   */
  vtkSetStringMacro(FormFactorInputFileName);
  vtkGetStringMacro(FormFactorInputFileName);
  vtkSetClampMacro(FormFactorFormat, int, FORM_FACTOR_FORMAT_AUTOMATIC, FORM_FACTOR_FORMAT_MATRIX_MARKET);
  vtkGetMacro(FormFactorFormat, int);
  void SetFormFactorFormatToAutomatic() { this->SetFormFactorFormat(FORM_FACTOR_FORMAT_AUTOMATIC); }
  void SetFormFactorFormatToView3D() { this->SetFormFactorFormat(FORM_FACTOR_FORMAT_VIEW3D); }
  void SetFormFactorFormatToMatrixMarket() { this->SetFormFactorFormat(FORM_FACTOR_FORMAT_MATRIX_MARKET); }
  ///@}

protected:
  vtkShaftRadiosityFilter();
  ~vtkShaftRadiosityFilter() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int VisibilityMode = VISIBILITY_SHAFT;
  int EmitterSamples = 4;
  int ReceiverSamples = 3;
  int Solver = SOLVER_AUTOMATIC;
  int VisibilityEstimator = ESTIMATOR_EXACT;
  double TargetError = 1e-3;
  int MaxSubdivision = 0;
  bool ClosureCorrection = false;
  double ConvergenceTolerance = 1e-4;
  int MaxIterations = 0;
  int FormFactorKernel = KERNEL_POINT_TO_POLYGON;
  double DefaultReflectance = 0.5;
  double Exposure = 0.0;
  /// The last solve, kept so that a change of Exposure alone only re-colours it
  /// (shared_ptr: its deleter comes with it, so this header needs no complete type).
  std::shared_ptr<shaftradiosity::ColoredSolve> LastSolve;
  int NumberOfThreads = 0;
  double MemoryBudget = 0.0;
  char* FormFactorFileName = nullptr;
  char* FormFactorInputFileName = nullptr;
  int FormFactorFormat = FORM_FACTOR_FORMAT_AUTOMATIC;
  int Mode = MODE_AUTOMATIC;
  /// Thermal mode, serial runs: the last gathering solve's view factors, which a solve of
  /// the same geometry with new temperatures or emissivities starts from.
  std::shared_ptr<const sr::KeptMatrix> KeptFactors;
  int ModeUsed = MODE_RADIOMETRIC;
  double LengthScale = 1.0;
  int ClusterLevel = -1;
  double SkyTemperature = 0.0;

private:
  vtkShaftRadiosityFilter(const vtkShaftRadiosityFilter&) = delete;
  void operator=(const vtkShaftRadiosityFilter&) = delete;
};

#endif
