"""Inspecting a shaft: the shaft from the Cornell box's ceiling light to a floor patch in
the short block's shadow, and the candidate-list walk that used it.

    ./run python Examples/shaft_geometry.py [--output DIR]   # writes out/shaft.png

The scene is drawn as a grey wireframe, the shaft as a translucent yellow hull, and the
items of the walk coloured by their classification against the shaft: blue outside
(dropped), orange overlapping (opened, or kept as candidates), green inside (kept
closed), magenta the reference items. Hierarchy nodes are drawn as box outlines,
triangles filled; only the top five levels of nodes are outlined, or they would hide
everything.
"""
import os
import sys

import shaftradiosity
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkLookupTable
from vtkmodules.vtkCommonDataModel import vtkDataObject
from vtkmodules.vtkFiltersCore import vtkThreshold
from vtkmodules.vtkFiltersGeometry import vtkGeometryFilter
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingAnnotation import vtkScalarBarActor
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderer,
                                         vtkRenderWindow, vtkTextActor, vtkWindowToImageFilter)
import vtkmodules.vtkRenderingFreeType  # noqa: F401  (text)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (a real render window)

# Output folder: --output DIR, default out/ at the top of the repository.
out_dir = os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "out")
if "--output" in sys.argv[1:-1]:
    out_dir = sys.argv[sys.argv.index("--output") + 1]
out_dir = os.path.normpath(out_dir)
os.makedirs(out_dir, exist_ok=True)

# --- The scene and the two reference items ------------------------------------------------
box = shaftradiosity.vtkCornellBoxSource()
box.Update()
scene = box.GetOutput()


def centre(cell):
    b = scene.GetCell(cell).GetBounds()
    return ((b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2)


cells = range(scene.GetNumberOfCells())
light = [c for c in cells if abs(centre(c)[1] - 547.8) < 1e-6]          # 3 x 3 quads
floor = [c for c in cells if scene.GetCell(c).GetBounds()[3] < 1e-9]     # y = 0
# The floor patch in front of the short block, in its shadow from the light.
receiver = min(floor, key=lambda c: (centre(c)[0] - 115) ** 2 + (centre(c)[2] - 35) ** 2)

shaft = shaftradiosity.vtkShaftGeometryFilter()
shaft.SetInputConnection(box.GetOutputPort())
shaft.UseCellListsOn()             # the whole light is one reference item
for c in light:
    shaft.AddEmitterCellId(c)
shaft.AddReceiverCellId(receiver)
shaft.Update()
fd = shaft.GetOutput(0).GetFieldData()
planes = int(fd.GetArray("PlaneCount").GetValue(0))
candidates = int(fd.GetArray("CandidateCount").GetValue(0))
visited = int(fd.GetArray("ItemsVisited").GetValue(0))
print("light (%d cells) -> floor cell %d: %d planes, %d candidates, %d items visited"
      % (len(light), receiver, planes, candidates, visited))

# --- Drawing ------------------------------------------------------------------------------
renderer = vtkRenderer()
renderer.SetBackground(1, 1, 1)

scene_mapper = vtkPolyDataMapper()
scene_mapper.SetInputConnection(box.GetOutputPort())
scene_mapper.ScalarVisibilityOff()
scene_actor = vtkActor()
scene_actor.SetMapper(scene_mapper)
scene_actor.GetProperty().SetRepresentationToWireframe()
scene_actor.GetProperty().SetColor(0.55, 0.55, 0.55)
scene_actor.GetProperty().SetOpacity(0.25)
renderer.AddActor(scene_actor)

shaft_mapper = vtkPolyDataMapper()
shaft_mapper.SetInputConnection(shaft.GetOutputPort(0))
shaft_mapper.ScalarVisibilityOff()
shaft_actor = vtkActor()
shaft_actor.SetMapper(shaft_mapper)
shaft_actor.GetProperty().SetColor(1.0, 0.85, 0.1)
shaft_actor.GetProperty().SetOpacity(0.3)
shaft_actor.GetProperty().EdgeVisibilityOn()
shaft_actor.GetProperty().SetEdgeColor(0.75, 0.55, 0.0)
shaft_actor.GetProperty().SetLineWidth(2)
renderer.AddActor(shaft_actor)

lut = vtkLookupTable()
lut.SetNumberOfTableValues(4)
lut.SetTableRange(0, 3)
for value, name, rgb in ((0, "outside", (0.2, 0.4, 0.9)), (1, "overlapping", (1.0, 0.5, 0.0)),
                         (2, "inside", (0.1, 0.7, 0.2)), (3, "reference", (0.85, 0.1, 0.75))):
    lut.SetTableValue(value, rgb[0], rgb[1], rgb[2], 1.0)
    lut.SetAnnotation(value, name)
lut.IndexedLookupOn()
lut.Build()


def walk_part(item_type, max_depth=None):
    """The walk's cells of one item type (1 nodes, 2 triangles), down to max_depth."""
    part = vtkThreshold()
    part.SetInputConnection(shaft.GetOutputPort(1))
    part.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_CELLS, "ItemType")
    part.SetLowerThreshold(item_type)
    part.SetUpperThreshold(item_type)
    part.Update()
    surface = vtkGeometryFilter()
    surface.SetInputConnection(part.GetOutputPort())
    surface.Update()
    data = surface.GetOutput()
    if max_depth is not None:
        depth = vtk_to_numpy(data.GetCellData().GetArray("Depth"))
        show = numpy_to_vtk((depth <= max_depth).astype("int32"))
        show.SetName("Show")
        data.GetCellData().AddArray(show)
        keep = vtkThreshold()
        keep.SetInputData(data)
        keep.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_CELLS, "Show")
        keep.SetLowerThreshold(1)
        keep.SetUpperThreshold(1)
        again = vtkGeometryFilter()
        again.SetInputConnection(keep.GetOutputPort())
        again.Update()
        data = again.GetOutput()
    return data


def classified_actor(data, wireframe):
    mapper = vtkPolyDataMapper()
    mapper.SetInputData(data)
    mapper.SetLookupTable(lut)
    mapper.SetScalarModeToUseCellFieldData()
    mapper.SelectColorArray("Classification")
    mapper.UseLookupTableScalarRangeOn()
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetAmbient(0.35)
    actor.GetProperty().SetDiffuse(0.7)
    if wireframe:
        actor.GetProperty().SetRepresentationToWireframe()
        actor.GetProperty().SetLineWidth(1.5)
    return actor


nodes = classified_actor(walk_part(1, max_depth=4), wireframe=True)
nodes.GetProperty().SetOpacity(0.45)
renderer.AddActor(nodes)
renderer.AddActor(classified_actor(walk_part(2), wireframe=False))
reference = vtkThreshold()
reference.SetInputConnection(shaft.GetOutputPort(1))
reference.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_CELLS, "ItemType")
reference.SetLowerThreshold(0)
reference.SetUpperThreshold(0)
reference_surface = vtkGeometryFilter()
reference_surface.SetInputConnection(reference.GetOutputPort())
reference_surface.Update()
reference_actor = classified_actor(reference_surface.GetOutput(), wireframe=True)
reference_actor.GetProperty().SetLineWidth(4)
renderer.AddActor(reference_actor)

legend = vtkScalarBarActor()
legend.SetLookupTable(lut)
legend.SetTitle("Classification")
legend.SetNumberOfLabels(4)
legend.SetOrientationToVertical()
legend.SetPosition(0.86, 0.3)
legend.SetWidth(0.12)
legend.SetHeight(0.45)
legend.GetTitleTextProperty().SetColor(0, 0, 0)
legend.GetAnnotationTextProperty().SetColor(0, 0, 0)
legend.GetLabelTextProperty().SetColor(0, 0, 0)
renderer.AddViewProp(legend)

title = vtkTextActor()
title.SetInput("Shaft: ceiling light -> floor patch %d behind the short block\n"
               "%d planes, %d candidates, %d items visited" % (receiver, planes, candidates, visited))
title.GetTextProperty().SetColor(0, 0, 0)
title.GetTextProperty().SetFontSize(18)
title.SetPosition(12, 745)
renderer.AddViewProp(title)

camera = renderer.GetActiveCamera()
camera.SetFocalPoint(278, 274, 280)
camera.SetPosition(278 - 700, 274 + 330, 280 - 900)
camera.SetViewUp(0, 1, 0)
renderer.ResetCamera()
camera.Zoom(1.08)
renderer.ResetCameraClippingRange()

window = vtkRenderWindow()
window.SetOffScreenRendering(1)
window.SetSize(1000, 800)
window.AddRenderer(renderer)
window.Render()
grab = vtkWindowToImageFilter()
grab.SetInput(window)
grab.Update()
png = vtkPNGWriter()
png.SetFileName(os.path.join(out_dir, "shaft.png"))
png.SetInputConnection(grab.GetOutputPort())
png.Write()
print("wrote", os.path.join(out_dir, "shaft.png"))
