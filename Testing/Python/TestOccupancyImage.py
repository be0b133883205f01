"""Regression image of an occupancy grid (vtkOccupancyGridFilter, Cubes output): a small
scene of a floor slab, a sphere resting on it and a cone beside it, voxelized at 0.05
with FillInterior (closed surfaces filled), the voxel cubes' boundary coloured by height
and lit by the renderer's headlight (the cubes carry outward Normals). Compared by
srtesting.assert_matches_baseline with Testing/Data/Baseline/occupancy.png; a voxel size
10% larger must fail."""
import os
import sys

import shaftradiosity
from vtkmodules.test import Testing
from vtkmodules.vtkFiltersCore import vtkAppendPolyData, vtkElevationFilter, vtkTriangleFilter
from vtkmodules.vtkFiltersSources import vtkConeSource, vtkCubeSource, vtkSphereSource
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderer
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL render window)

from srtesting import assert_differs_from_baseline, assert_matches_baseline, render_offscreen


def small_scene():
    slab = vtkCubeSource()
    slab.SetBounds(-0.6, 0.6, -0.6, 0.6, 0.0, 0.1)
    sphere = vtkSphereSource()
    sphere.SetCenter(-0.2, 0.0, 0.4)
    sphere.SetRadius(0.3)
    sphere.SetThetaResolution(24)
    sphere.SetPhiResolution(16)
    cone = vtkConeSource()
    cone.SetCenter(0.35, 0.2, 0.35)
    cone.SetDirection(0, 0, 1)
    cone.SetHeight(0.5)
    cone.SetRadius(0.18)
    cone.SetResolution(24)
    append = vtkAppendPolyData()
    for s in (slab, sphere, cone):
        append.AddInputConnection(s.GetOutputPort())
    triangles = vtkTriangleFilter()
    triangles.SetInputConnection(append.GetOutputPort())
    triangles.Update()
    return triangles


def voxelize(source, voxel_size):
    grid = shaftradiosity.vtkOccupancyGridFilter()
    grid.SetInputConnection(source.GetOutputPort())
    grid.SetVoxelSize(voxel_size)
    grid.FillInteriorOn()
    grid.SetOutputTypeToCubes()
    grid.Update()
    return grid


def render(grid, width=480, height=400):
    height_colour = vtkElevationFilter()
    height_colour.SetInputConnection(grid.GetOutputPort())
    height_colour.SetLowPoint(0, 0, 0)
    height_colour.SetHighPoint(0, 0, 0.75)
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(height_colour.GetOutputPort())
    mapper.SetScalarRange(0, 1)
    a = vtkActor()
    a.SetMapper(mapper)
    a.GetProperty().SetAmbient(0.25)
    a.GetProperty().SetDiffuse(0.75)
    renderer = vtkRenderer()
    renderer.AddActor(a)
    renderer.SetBackground(1, 1, 1)
    camera = renderer.GetActiveCamera()
    camera.SetPosition(1.3, -1.9, 1.5)
    camera.SetFocalPoint(0, 0, 0.2)
    camera.SetViewUp(0, 0, 1)
    camera.SetViewAngle(35)
    return render_offscreen(renderer, width, height)


class TestOccupancyImage(Testing.vtkTest):
    def testOccupancyImage(self):
        grid = voxelize(small_scene(), 0.05)
        voxels = grid.GetOutput().GetFieldData().GetArray("ActiveVoxelCount").GetValue(0)
        print("%d occupied voxels, %d boundary quads" % (voxels, grid.GetOutput().GetNumberOfCells()))
        # The slab alone is 25 x 25 x 3 voxels; the filled sphere about 4/3 pi (0.3 + r)^3 / h^3.
        self.assertGreater(voxels, 25 * 25 * 3)
        assert_matches_baseline(self, render(grid), "occupancy")

    def testLargerVoxelsFail(self):
        grid = voxelize(small_scene(), 0.055)
        assert_differs_from_baseline(self, render(grid), "occupancy", "larger_voxels")


if __name__ == "__main__":
    sys.argv[1:1] = ["-T", os.environ.get("SHAFTRADIOSITY_TEST_OUTPUT", os.getcwd())]
    Testing.main([(TestOccupancyImage, "test")])
