/**
 * @class   vtkOccupancyGridFilter
 * @brief   voxelizes a polygon scene into an OpenVDB occupancy grid
 *
 * vtkOccupancyGridFilter marks the voxels a polygon surface occupies, with OpenVDB's
 * own mesh-to-volume machinery (tools::meshToVolume), optionally writes them as a
 * standard .vdb file, and outputs them as geometry ParaView draws at once.
 *
 * Grid: voxel size h = VoxelSize, or, when VoxelSize is 0, AutomaticVoxelFraction times
 * the diagonal of the polygons' bounding box. The voxel with index (i, j, k) has its
 * centre at world (i h, j h, k h): the .vdb's transform is the linear transform of
 * voxel size h, so index-to-world gives the scene's own coordinates.
 *
 * Occupied voxel (this exact definition is what ActiveVoxelCount counts):
 * - the distance from the voxel centre to the nearest polygon is at most half the
 *   voxel diagonal, h sqrt(3)/2 (so every voxel whose cube touches the surface is
 *   occupied; distances are OpenVDB's exact closest-triangle distances);
 * - with FillInterior on, also every voxel whose centre OpenVDB classifies as inside
 *   the surface (signed level set, tools::sdfInteriorMask). The sign comes from a flood
 *   fill of the outside, so every region the surface geometrically encloses is filled,
 *   whatever the polygons' orientation or connectivity. A non-closed surface: a region
 *   open to the outside through a gap of 2 voxels or more stays empty (only its shell
 *   is occupied); a gap below about 1.7 voxels (where the shells of its two rims meet)
 *   is bridged and the region filled (measured on a slit sphere, see the tests).
 *
 * File (when FileName is set): grid "occupancy" (openvdb::BoolGrid, occupied voxels
 * active and true, metadata voxel_size, fill_interior, occupied_when), plus grid
 * "shaft" with the shaft-restricted voxels when a shaft is set. Written to a
 * temporary file in the same folder and renamed on success: a failure leaves no
 * partial file behind and an existing file untouched. pyopenvdb and vdb_print read it.
 *
 * Shaft restriction: with ShaftEmitterId and ShaftReceiverId both set to input cell
 * ids (not -1), only occupied voxels whose centre lies in the shaft between the two
 * cells' bounding boxes are output. This is the box-only shaft (sr::formShaft of the two
 * boxes, no tolerance, no reference planes; sr::shaftContains), not the patch shaft the
 * solve and vtkShaftGeometryFilter form between two facing patches (sr::formPatchShaft,
 * which adds both patches' own planes): any cell, polygon or not, may name an end.
 *
 * Output: vtkPolyData. OutputType Cubes (default): the boundary of the union of the
 * output voxels' cubes, as quads (faces between two output voxels are left out: they
 * are never visible), with cell normals "Normals" (outward). OutputType Points: one
 * vertex per output voxel centre. Field
 * data: VoxelSize, ActiveVoxelCount (every occupied voxel), and with a shaft
 * ShaftVoxelCount (the voxels output).
 *
 * Bad input reports vtkErrorMacro and gives an empty output and no file: no points,
 * no polygons, non-finite points, negative VoxelSize, a grid estimated above MaxVoxels
 * voxels (surface: 6 A / h^2 for surface area A, the distance band OpenVDB fills;
 * FillInterior adds bounding-box volume / h^3), a FileName that cannot be written,
 * shaft ids out of range or only one of them set. An abort gives an empty output and
 * no file.
 *
 * @warning
 * OpenVDB works in single precision: far from the origin (coordinates above about
 * 1e6 h) voxel positions lose accuracy.
 *
 * @sa
 * vtkShaftRadiosityFilter vtkCornellBoxSource
 */
#ifndef vtkOccupancyGridFilter_h
#define vtkOccupancyGridFilter_h

#include "OptionLimits.h"                // sr::limits::MemoryBudget* (engine)
#include "ShaftRadiosityFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class SHAFTRADIOSITYFILTERS_EXPORT vtkOccupancyGridFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkOccupancyGridFilter* New();
  vtkTypeMacro(vtkOccupancyGridFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// What the output holds.
  enum OutputTypes
  {
    CUBES = 0, ///< the boundary faces of the union of voxel cubes (quads)
    POINTS = 1 ///< one vertex per voxel centre
  };

  ///@{
  /**
   * Edge length of a voxel, in world units. 0 (default) = automatic:
   * AutomaticVoxelFraction times the bounding-box diagonal. Negative is an error.
   */
  vtkSetMacro(VoxelSize, double);
  vtkGetMacro(VoxelSize, double);
  ///@}

  ///@{
  /**
   * Voxel size as a fraction of the bounding-box diagonal when VoxelSize is 0.
   * Default 0.01.
   */
  vtkSetClampMacro(AutomaticVoxelFraction, double, 1e-6, 1.0);
  vtkGetMacro(AutomaticVoxelFraction, double);
  ///@}

  ///@{
  /**
   * Also occupy every voxel whose centre lies inside the surface (see the class
   * description for non-closed input). Default off: the surface shell only.
   */
  vtkSetMacro(FillInterior, bool);
  vtkGetMacro(FillInterior, bool);
  vtkBooleanMacro(FillInterior, bool);
  ///@}

  ///@{
  /**
   * Refuse (error, empty output) when the estimated voxel count exceeds this.
   * Default 2e8 (a few GiB of working memory at most).
   */
  vtkSetClampMacro(MaxVoxels, vtkIdType, 1, VTK_ID_MAX);
  vtkGetMacro(MaxVoxels, vtkIdType);
  ///@}

  ///@{
  /**
   * Memory the grid and its output may use, in MiB; 0 (the default) = a quarter of
   * physical memory. Refuse (error, empty output) when the estimated voxel count times
   * 64 bytes (the OpenVDB grid, its restricted copy and the output polydata, estimated)
   * is above it.
   */
  vtkSetClampMacro(MemoryBudget, double, sr::limits::MemoryBudgetMin, sr::limits::MemoryBudgetMax);
  vtkGetMacro(MemoryBudget, double);
  ///@}

  ///@{
  /**
   * The .vdb file to write (grid "occupancy"); empty or null (default) = none.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * Input cell ids of the shaft's emitter and receiver. When both are >= 0 only voxels
   * inside the shaft between the two cells' bounding boxes are output. Default -1 (off).
   */
  vtkSetMacro(ShaftEmitterId, vtkIdType);
  vtkGetMacro(ShaftEmitterId, vtkIdType);
  vtkSetMacro(ShaftReceiverId, vtkIdType);
  vtkGetMacro(ShaftReceiverId, vtkIdType);
  ///@}

  ///@{
  /**
   * Cubes (default) or Points; see OutputTypes.
   */
  vtkSetClampMacro(OutputType, int, CUBES, POINTS);
  vtkGetMacro(OutputType, int);
  void SetOutputTypeToCubes() { this->SetOutputType(CUBES); }
  void SetOutputTypeToPoints() { this->SetOutputType(POINTS); }
  ///@}

protected:
  vtkOccupancyGridFilter();
  ~vtkOccupancyGridFilter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  double VoxelSize = 0.0;
  double AutomaticVoxelFraction = 0.01;
  bool FillInterior = false;
  vtkIdType MaxVoxels = 200000000;
  double MemoryBudget = 0.0;
  char* FileName = nullptr;
  vtkIdType ShaftEmitterId = -1;
  vtkIdType ShaftReceiverId = -1;
  int OutputType = CUBES;

private:
  vtkOccupancyGridFilter(const vtkOccupancyGridFilter&) = delete;
  void operator=(const vtkOccupancyGridFilter&) = delete;
};

#endif
