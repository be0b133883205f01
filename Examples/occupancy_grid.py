#!/usr/bin/python3
"""Voxelizes the Cornell box into an OpenVDB occupancy grid and shows it.

    ./run python Examples/occupancy_grid.py [--voxel-size MM] [--output DIR]

vtkCornellBoxSource -> vtkOccupancyGridFilter (FillInterior: the two blocks are filled,
the room is open at the front so it is not) -> out/cornell_occupancy.vdb, a standard
OpenVDB file (BoolGrid "occupancy", plus grid "shaft"), and out/occupancy.png: left the
occupied voxels coloured by height, right only the voxels inside the shaft between the
ceiling light and the floor patch nearest (x, z) = (60, 60) mm, at the front
next to the short block, over the box in wireframe (the block's corner lies in the
shaft: a candidate occluder), with the shaft's edges (vtkShaftGeometryFilter) in yellow.
Inspect the file with `vdb_print -l out/cornell_occupancy.vdb` or pyopenvdb.
"""
import argparse
import os

import shaftradiosity
from vtkmodules.vtkCommonCore import vtkLookupTable
from vtkmodules.vtkFiltersCore import vtkElevationFilter
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (
    vtkActor,
    vtkLightKit,
    vtkPolyDataMapper,
    vtkRenderer,
    vtkRenderWindow,
    vtkTextActor,
    vtkWindowToImageFilter,
)
import vtkmodules.vtkInteractionStyle  # noqa: F401
import vtkmodules.vtkRenderingFreeType  # noqa: F401  (text)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL render window)

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def light_and_floor_cells(box, near=(60.0, 0.0, 60.0)):
    """The central emitting cell (ceiling light) and the floor cell nearest `near`."""
    emission = box.GetCellData().GetArray("Emission")
    lights, floor = [], []
    for i in range(box.GetNumberOfCells()):
        b = box.GetCell(i).GetBounds()
        centre = [(b[2 * a] + b[2 * a + 1]) / 2 for a in range(3)]
        if max(emission.GetTuple(i)) > 0:
            lights.append((i, centre))
        elif b[3] < 1e-6:  # every point at y = 0: the floor
            floor.append((i, centre))
    mid = [sum(c[a] for _, c in lights) / len(lights) for a in range(3)]
    dist = lambda c, p: sum((c[a] - p[a]) ** 2 for a in range(3))
    light = min(lights, key=lambda item: dist(item[1], mid))[0]
    target = min(floor, key=lambda item: dist(item[1], near))[0]
    return light, target


def voxelize(box_port, voxel_size, file_name=None, shaft=None):
    grid = shaftradiosity.vtkOccupancyGridFilter()
    grid.SetInputConnection(box_port)
    grid.SetVoxelSize(voxel_size)
    grid.FillInteriorOn()
    if file_name:
        grid.SetFileName(file_name)
    if shaft:
        grid.SetShaftEmitterId(shaft[0])
        grid.SetShaftReceiverId(shaft[1])
    grid.Update()
    return grid


def count(polydata, name):
    a = polydata.GetFieldData().GetArray(name)
    return int(a.GetValue(0)) if a is not None else None


def cornell_camera(renderer):
    camera = renderer.GetActiveCamera()
    camera.SetPosition(278, 273, -800)
    camera.SetFocalPoint(278, 273, 280)
    camera.SetViewUp(0, 1, 0)
    camera.SetViewAngle(39.3)
    renderer.ResetCameraClippingRange()


def label(renderer, text):
    actor = vtkTextActor()
    actor.SetInput(text)
    actor.GetTextProperty().SetFontSize(18)
    actor.GetTextProperty().SetColor(1, 1, 1)
    actor.SetPosition(10, 10)
    renderer.AddViewProp(actor)


def shaft_outline(box_port, emitter, receiver):
    """The shaft polyhedron (vtkShaftGeometryFilter), for context; None without it."""
    if not hasattr(shaftradiosity, "vtkShaftGeometryFilter"):
        return None
    shaft = shaftradiosity.vtkShaftGeometryFilter()
    shaft.SetInputConnection(box_port)
    shaft.SetEmitterId(emitter)
    shaft.SetReceiverId(receiver)
    shaft.Update()
    out = shaft.GetOutput(0)
    return out if out.GetNumberOfCells() > 0 else None


def render(box, occupancy, shaft_voxels, png, outline=None, width=1200, height=600):
    # Left: every occupied voxel, coloured by height.
    height_colours = vtkElevationFilter()
    height_colours.SetInputData(occupancy)
    height_colours.SetLowPoint(0, 0, 0)
    height_colours.SetHighPoint(0, 548.8, 0)
    lut = vtkLookupTable()
    lut.SetHueRange(0.66, 0.0)
    lut.Build()
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(height_colours.GetOutputPort())
    mapper.SetLookupTable(lut)
    voxels = vtkActor()
    voxels.SetMapper(mapper)
    voxels.GetProperty().SetAmbient(0.15)
    left = vtkRenderer()
    left.SetViewport(0, 0, 0.5, 1)
    left.AddActor(voxels)
    label(left, "occupancy: %d voxels" % count(occupancy, "ActiveVoxelCount"))

    # Right: the shaft's voxels over the box in wireframe.
    wire_mapper = vtkPolyDataMapper()
    wire_mapper.SetInputData(box)
    wire_mapper.ScalarVisibilityOff()
    wire = vtkActor()
    wire.SetMapper(wire_mapper)
    wire.GetProperty().SetRepresentationToWireframe()
    wire.GetProperty().SetColor(0.6, 0.6, 0.6)
    wire.GetProperty().LightingOff()
    shaft_mapper = vtkPolyDataMapper()
    shaft_mapper.SetInputData(shaft_voxels)
    shaft_mapper.ScalarVisibilityOff()
    shaft = vtkActor()
    shaft.SetMapper(shaft_mapper)
    shaft.GetProperty().SetColor(1.0, 0.55, 0.1)
    shaft.GetProperty().SetAmbient(0.2)
    right = vtkRenderer()
    right.SetViewport(0.5, 0, 1, 1)
    right.AddActor(wire)
    right.AddActor(shaft)
    if outline is not None:
        outline_mapper = vtkPolyDataMapper()
        outline_mapper.SetInputData(outline)
        outline_mapper.ScalarVisibilityOff()
        edges = vtkActor()
        edges.SetMapper(outline_mapper)
        edges.GetProperty().SetRepresentationToWireframe()
        edges.GetProperty().SetColor(1.0, 0.85, 0.3)
        edges.GetProperty().SetLineWidth(2)
        edges.GetProperty().LightingOff()
        right.AddActor(edges)
    label(right, "shaft light -> floor: %d voxels" % count(shaft_voxels, "ShaftVoxelCount"))

    for renderer in (left, right):
        renderer.SetBackground(0.08, 0.08, 0.1)
        cornell_camera(renderer)
        # The default headlight is directional along the view: every voxel face not
        # facing the camera would be black. A light kit shades all six directions.
        lights = vtkLightKit()
        lights.AddLightsToRenderer(renderer)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(width, height)
    window.AddRenderer(left)
    window.AddRenderer(right)
    window.Render()
    shot = vtkWindowToImageFilter()
    shot.SetInput(window)
    shot.ReadFrontBufferOff()
    writer = vtkPNGWriter()
    writer.SetFileName(png)
    writer.SetInputConnection(shot.GetOutputPort())
    writer.Write()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--voxel-size", type=float, default=8.0, help="millimetres (default 8)")
    parser.add_argument("--output", default=os.path.join(ROOT, "out"), help="output folder")
    args = parser.parse_args()
    os.makedirs(args.output, exist_ok=True)
    vdb = os.path.join(args.output, "cornell_occupancy.vdb")
    png = os.path.join(args.output, "occupancy.png")

    source = shaftradiosity.vtkCornellBoxSource()
    source.Update()
    box = source.GetOutput()
    light, floor = light_and_floor_cells(box)

    # One run writes the file (grids "occupancy" and "shaft") and gives the shaft's
    # voxels; a second run without the shaft gives every voxel for the left view.
    shaft_run = voxelize(source.GetOutputPort(), args.voxel_size, vdb, (light, floor))
    everything = voxelize(source.GetOutputPort(), args.voxel_size)
    occupancy, shaft_voxels = everything.GetOutput(), shaft_run.GetOutput()
    if occupancy.GetNumberOfPoints() == 0 or shaft_voxels.GetNumberOfPoints() == 0:
        raise SystemExit("voxelization failed (see the error above)")
    render(box, occupancy, shaft_voxels, png,
           outline=shaft_outline(source.GetOutputPort(), light, floor))

    print("voxel size        %.3g mm" % args.voxel_size)
    print("occupied voxels   %d" % count(occupancy, "ActiveVoxelCount"))
    print("shaft %3d -> %3d   %d voxels" % (light, floor, count(shaft_voxels, "ShaftVoxelCount")))
    print("wrote %s" % vdb)
    print("wrote %s" % png)
    try:
        import pyopenvdb
        grid = pyopenvdb.read(vdb, "occupancy")
        print("pyopenvdb reads   %d active voxels, voxel size %g" %
              (grid.activeVoxelCount(), grid.transform.voxelSize()[0]))
    except ImportError:
        pass


if __name__ == "__main__":
    main()
