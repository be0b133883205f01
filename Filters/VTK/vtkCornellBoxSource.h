/**
 * @class   vtkCornellBoxSource
 * @brief   the engine's built-in scenes (Cornell box, cluttered room) as vtkPolyData
 *
 * vtkCornellBoxSource produces the polygons of one of the engine's built-in scenes,
 * ready for vtkShaftRadiosityFilter: quads with cell data "Emission" and "Reflectance"
 * (3 components, RGB).
 * - SCENE_CORNELL_BOX (default): the Cornell box (Cornell Program of Computer Graphics
 *   data, millimetres) with its two blocks; every wall meshed into about
 *   Subdivisions x Subdivisions quads.
 * - SCENE_CLUTTERED_ROOM: a closed room with a ceiling light and Boxes small boxes at
 *   pseudo-random positions from Seed (the benchmark scene).
 *
 * Every surface has its own points: no point is shared across a crease.
 *
 * @sa
 * vtkShaftRadiosityFilter
 */
#ifndef vtkCornellBoxSource_h
#define vtkCornellBoxSource_h

#include "ShaftRadiosityFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class SHAFTRADIOSITYFILTERS_EXPORT vtkCornellBoxSource : public vtkPolyDataAlgorithm
{
public:
  static vtkCornellBoxSource* New();
  vtkTypeMacro(vtkCornellBoxSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Scenes
  {
    SCENE_CORNELL_BOX = 0,
    SCENE_CLUTTERED_ROOM = 1
  };

  /// Which way the Cornell box's open side faces.
  enum OpenSides
  {
    OPEN_SIDE_MINUS_Z = 0, ///< the published data: a camera at z = -800 looks in along +z
    OPEN_SIDE_PLUS_Z = 1   ///< turned half a turn about the vertical axis through its centre
  };

  ///@{
  /**
   * Which scene to produce. Default SCENE_CORNELL_BOX.
   */
  vtkSetClampMacro(Scene, int, SCENE_CORNELL_BOX, SCENE_CLUTTERED_ROOM);
  vtkGetMacro(Scene, int);
  void SetSceneToCornellBox() { this->SetScene(SCENE_CORNELL_BOX); }
  void SetSceneToClutteredRoom() { this->SetScene(SCENE_CLUTTERED_ROOM); }
  ///@}

  ///@{
  /**
   * Quads along each edge of a wall (about). Default 8.
   */
  vtkSetClampMacro(Subdivisions, int, 1, 1024);
  vtkGetMacro(Subdivisions, int);
  ///@}

  ///@{
  /**
   * Number of small boxes in the cluttered room. Default 200.
   */
  vtkSetClampMacro(Boxes, int, 0, 1000000);
  vtkGetMacro(Boxes, int);
  ///@}

  ///@{
  /**
   * Seed of the cluttered room's box positions. Default 1.
   */
  vtkSetClampMacro(Seed, int, 0, VTK_INT_MAX);
  vtkGetMacro(Seed, int);
  ///@}

  ///@{
  /**
   * Which way the Cornell box's open side faces (the cluttered room is closed and is
   * never turned). Default OPEN_SIDE_MINUS_Z, the published coordinates. ParaView's
   * Cornell Box defaults to OPEN_SIDE_PLUS_Z: ParaView's default camera looks along -z,
   * so it then looks in through the open side, the red wall on the left, as in the
   * photograph. The turn is a rotation (x, z -> x0 + x1 - x, z0 + z1 - z over the
   * bounding box): the same box, every patch facing the same way into it.
   */
  vtkSetClampMacro(OpenSide, int, OPEN_SIDE_MINUS_Z, OPEN_SIDE_PLUS_Z);
  vtkGetMacro(OpenSide, int);
  ///@}

protected:
  vtkCornellBoxSource();
  ~vtkCornellBoxSource() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Scene = SCENE_CORNELL_BOX;
  int Subdivisions = 8;
  int Boxes = 200;
  int Seed = 1;
  int OpenSide = OPEN_SIDE_MINUS_Z;

private:
  vtkCornellBoxSource(const vtkCornellBoxSource&) = delete;
  void operator=(const vtkCornellBoxSource&) = delete;
};

#endif
