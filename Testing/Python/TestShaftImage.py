"""Regression image of one shaft and its candidate list (vtkShaftGeometryFilter): the
Cornell box (subdivisions 8), the shaft from the light's centre cell to a floor patch
in front of the short block, in its shadow. Drawn: the scene as a grey wireframe, the
shaft's hull translucent yellow with its edges, the two reference boxes in magenta and
the candidate triangles filled, coloured by their classification (orange overlapping,
green inside). Compared by srtesting.assert_matches_baseline with
Testing/Data/Baseline/shaft.png; the shaft to the neighbouring floor patch must fail."""
import os
import sys

import shaftradiosity
from vtkmodules.test import Testing
from vtkmodules.vtkCommonDataModel import vtkDataObject
from vtkmodules.vtkFiltersCore import vtkThreshold
from vtkmodules.vtkFiltersGeometry import vtkGeometryFilter
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderer
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL render window)

from srtesting import assert_differs_from_baseline, assert_matches_baseline, render_offscreen

CLASS_COLOURS = {1: (1.0, 0.5, 0.0), 2: (0.1, 0.7, 0.2)}  # overlapping, inside


def centre(pd, cell):
    b = pd.GetCell(cell).GetBounds()
    return ((b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2)


def shaft_of(receiver_near=(115.0, 35.0)):
    box = shaftradiosity.vtkCornellBoxSource()
    box.Update()
    scene = box.GetOutput()
    cells = range(scene.GetNumberOfCells())
    light = [c for c in cells if abs(centre(scene, c)[1] - 547.8) < 1e-6]
    emitter = min(light, key=lambda c: (centre(scene, c)[0] - 278) ** 2 + (centre(scene, c)[2] - 279.5) ** 2)
    floor = [c for c in cells if scene.GetCell(c).GetBounds()[3] < 1e-9]
    receiver = min(floor, key=lambda c: (centre(scene, c)[0] - receiver_near[0]) ** 2
                   + (centre(scene, c)[2] - receiver_near[1]) ** 2)
    shaft = shaftradiosity.vtkShaftGeometryFilter()
    shaft.SetInputConnection(box.GetOutputPort())
    shaft.SetEmitterId(emitter)
    shaft.SetReceiverId(receiver)
    shaft.Update()
    return scene, shaft


def threshold(data, array, value):
    part = vtkThreshold()
    part.SetInputData(data)
    part.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_CELLS, array)
    part.SetLowerThreshold(value)
    part.SetUpperThreshold(value)
    surface = vtkGeometryFilter()
    surface.SetInputConnection(part.GetOutputPort())
    surface.Update()
    return surface.GetOutput()


def actor(data, colour, wireframe=False, opacity=1.0, width=1.0):
    mapper = vtkPolyDataMapper()
    mapper.SetInputData(data)
    mapper.ScalarVisibilityOff()
    a = vtkActor()
    a.SetMapper(mapper)
    p = a.GetProperty()
    p.SetColor(*colour)
    p.SetOpacity(opacity)
    p.SetLineWidth(width)
    if wireframe:
        p.SetRepresentationToWireframe()
    return a


def render(scene, shaft, width=480, height=400):
    renderer = vtkRenderer()
    renderer.SetBackground(1, 1, 1)
    renderer.AddActor(actor(scene, (0.6, 0.6, 0.6), wireframe=True))
    walk = shaft.GetOutput(1)
    candidates = threshold(walk, "IsCandidate", 1)
    for cls, colour in CLASS_COLOURS.items():
        renderer.AddActor(actor(threshold(candidates, "Classification", cls), colour))
    renderer.AddActor(actor(threshold(walk, "ItemType", 0), (0.85, 0.1, 0.75), wireframe=True, width=3))
    hull = shaft.GetOutput(0)
    renderer.AddActor(actor(hull, (1.0, 0.85, 0.1), opacity=0.3))
    renderer.AddActor(actor(hull, (0.75, 0.55, 0.0), wireframe=True, width=2))
    camera = renderer.GetActiveCamera()
    camera.SetFocalPoint(278, 274, 280)
    camera.SetPosition(278 - 700, 274 + 330, 280 - 900)
    camera.SetViewUp(0, 1, 0)
    renderer.ResetCamera()
    camera.Zoom(1.1)
    return render_offscreen(renderer, width, height)


def field(data, name):
    return data.GetFieldData().GetArray(name).GetValue(0)


class TestShaftImage(Testing.vtkTest):
    def testShaftImage(self):
        scene, shaft = shaft_of()
        candidates = field(shaft.GetOutput(0), "CandidateCount")
        print("shaft: %d planes, %d candidates, %d items visited" % (
            field(shaft.GetOutput(0), "PlaneCount"), candidates,
            field(shaft.GetOutput(0), "ItemsVisited")))
        self.assertGreater(candidates, 0)  # the short block is in the way
        assert_matches_baseline(self, render(scene, shaft), "shaft")

    def testOtherReceiverFails(self):
        # The floor patch one cell (about 69 mm) further along x.
        scene, shaft = shaft_of(receiver_near=(115.0 + 69.0, 35.0))
        assert_differs_from_baseline(self, render(scene, shaft), "shaft", "other_receiver")


if __name__ == "__main__":
    sys.argv[1:1] = ["-T", os.environ.get("SHAFTRADIOSITY_TEST_OUTPUT", os.getcwd())]
    Testing.main([(TestShaftImage, "test")])
