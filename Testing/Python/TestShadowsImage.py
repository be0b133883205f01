"""Regression image of a sharp and a soft shadow: a box standing on a floor (40 x 40
patches), a small warm emitter (0.05 wide) to its left (-x) and a large cool one (0.7
wide) behind it (+y), at the same height, with the same power. The small one casts a
sharp shadow to the right of the box (lit by the cool light alone: blue), the large one
a soft shadow with a wide penumbra in front of it (lit by the warm light: orange). The
floor's brightest patch maps to white. Built from VTK sources
with Emission / Reflectance cell arrays, lit by vtkShaftRadiosityFilter, rendered as
Examples/cornell_box.py renders (point radiosity tone-mapped, gamma 2.2, no lighting),
compared by srtesting.assert_matches_baseline with Testing/Data/Baseline/shadows.png.
Moving the small emitter by 0.1 must fail the same comparison."""
import os
import sys

import shaftradiosity
from vtkmodules.test import Testing
from vtkmodules.vtkCommonCore import vtkDoubleArray
from vtkmodules.vtkFiltersCore import vtkAppendPolyData
from vtkmodules.vtkFiltersSources import vtkCubeSource, vtkPlaneSource
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderer
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL render window)

from srtesting import SOURCE_DIR, assert_differs_from_baseline, assert_matches_baseline, render_offscreen

sys.path.insert(0, os.path.join(SOURCE_DIR, "Examples"))
import cornell_box  # noqa: E402  (tone_map)

HEIGHT = 1.2        # of both emitters
SMALL, LARGE = 0.05, 0.7
WARM, COOL = (1.0, 0.7, 0.4), (0.4, 0.7, 1.0)
FLOOR_CELLS = 1600


def emitter(x, y, size):
    """A square of side `size` centred above (x, y), facing down."""
    plane = vtkPlaneSource()
    plane.SetOrigin(x - size / 2, y - size / 2, HEIGHT)
    # Point1 along y, Point2 along x: (Point1 - Origin) x (Point2 - Origin) is -z.
    plane.SetPoint1(x - size / 2, y + size / 2, HEIGHT)
    plane.SetPoint2(x + size / 2, y - size / 2, HEIGHT)
    return plane


def scene(small_x=-0.55):
    floor = vtkPlaneSource()           # z = 0, facing up (+z)
    floor.SetOrigin(-1, -1, 0)
    floor.SetPoint1(1, -1, 0)
    floor.SetPoint2(-1, 1, 0)
    floor.SetResolution(40, 40)
    block = vtkCubeSource()            # outward quads, standing on the floor
    block.SetBounds(-0.15, 0.15, -0.15, 0.15, 0.0, 0.4)
    scale = (LARGE / SMALL) ** 2  # same power: E * area equal
    parts = [(floor, (0, 0, 0), 0.6), (block, (0, 0, 0), 0.6),
             (emitter(small_x, 0.0, SMALL), tuple(scale * c for c in WARM), 0.0),
             (emitter(0.0, 0.55, LARGE), COOL, 0.0)]
    append = vtkAppendPolyData()
    emission, reflectance = [], []
    for source, e, rho in parts:
        source.Update()
        cells = source.GetOutput().GetNumberOfCells()
        emission += [e] * cells
        reflectance += [rho] * cells
        append.AddInputConnection(source.GetOutputPort())
    append.Update()
    pd = append.GetOutput()
    for name, values in (("Emission", emission), ("Reflectance", reflectance)):
        a = vtkDoubleArray()
        a.SetName(name)
        a.SetNumberOfComponents(3 if name == "Emission" else 1)
        for v in values:
            a.InsertNextTuple(v if name == "Emission" else (v,))
        pd.GetCellData().AddArray(a)
    return pd


def light(pd, **options):
    f = shaftradiosity.vtkShaftRadiosityFilter()
    f.SetInputData(pd)
    for name, value in options.items():
        getattr(f, "Set" + name)(value)
    f.Update()
    return f.GetOutput()


def render(lit, width=480, height=360):
    # Exposure: the floor's brightest patch is white (the block's top, nearer the lights,
    # saturates); the floor's cells come first.
    b = lit.GetCellData().GetArray("Radiosity")
    cornell_box.tone_map(lit, exposure=max(max(b.GetTuple(i)) for i in range(FLOOR_CELLS)))
    mapper = vtkPolyDataMapper()
    mapper.SetInputData(lit)
    mapper.SetColorModeToDirectScalars()
    mapper.SetScalarModeToUsePointFieldData()
    mapper.SelectColorArray("RadiosityRGB")
    mapper.ScalarVisibilityOn()
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().LightingOff()  # the radiosity is the light
    renderer = vtkRenderer()
    renderer.AddActor(actor)
    renderer.SetBackground(0, 0, 0)
    camera = renderer.GetActiveCamera()
    camera.SetPosition(0.8, -2.0, 2.1)
    camera.SetFocalPoint(0.05, 0.0, 0.1)
    camera.SetViewUp(0, 0, 1)
    camera.SetViewAngle(40)
    return render_offscreen(renderer, width, height)


class TestShadowsImage(Testing.vtkTest):
    def testShadowsImage(self):
        lit = light(scene())
        self.assertEqual(lit.GetNumberOfCells(), 1600 + 6 + 2)
        fd = lit.GetFieldData()
        print("solve %.1f s, %d pairs by contour integral, %d receiver points" % (
            fd.GetArray("SolveSeconds").GetValue(0), fd.GetArray("ContourPairs").GetValue(0),
            fd.GetArray("PointEvaluations").GetValue(0)))
        assert_matches_baseline(self, render(lit), "shadows")

    def testMovedEmitterFails(self):
        lit = light(scene(small_x=-0.45))
        assert_differs_from_baseline(self, render(lit), "shadows", "emitter_moved")


if __name__ == "__main__":
    sys.argv[1:1] = ["-T", os.environ.get("SHAFTRADIOSITY_TEST_OUTPUT", os.getcwd())]
    Testing.main([(TestShadowsImage, "test")])
