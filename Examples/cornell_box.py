#!/usr/bin/python3
"""Lights the Cornell box by shaft-culled radiosity and shows it.

    ./run demo                     (or: ./run python Examples/cornell_box.py [options])

vtkCornellBoxSource -> vtkShaftRadiosityFilter -> out/cornell.vtp (vtkXMLPolyDataWriter)
and out/cornell.png (rendered offscreen, radiosity tone-mapped to RGB), then prints a
summary of what the solve did. The functions here are also used by the regression
image test (Testing/Python/TestCornellImage.py).
"""
import argparse
import os
import sys

import shaftradiosity
from vtkmodules.vtkCommonCore import vtkUnsignedCharArray
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
from vtkmodules.vtkRenderingCore import (
    vtkActor,
    vtkPolyDataMapper,
    vtkRenderer,
    vtkRenderWindow,
    vtkWindowToImageFilter,
)
from vtkmodules.vtkIOImage import vtkPNGWriter
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL render window)
import vtkmodules.vtkInteractionStyle  # noqa: F401

GAMMA = 2.2


def light_cornell_box(subdivisions=8, **options):
    """Returns the updated vtkShaftRadiosityFilter over the Cornell box.
    options: filter properties by name, e.g. VisibilityMode=3, EmitterSamples=4."""
    source = shaftradiosity.vtkCornellBoxSource()
    source.SetSubdivisions(subdivisions)
    radiosity = shaftradiosity.vtkShaftRadiosityFilter()
    radiosity.SetInputConnection(source.GetOutputPort())
    for name, value in options.items():
        getattr(radiosity, "Set" + name)(value)
    radiosity.Update()
    return radiosity


def exposure_of(polydata):
    """The largest radiosity component of any non-emitting cell: that maps to white,
    emitters saturate."""
    cd = polydata.GetCellData()
    b = cd.GetArray("Radiosity")
    e = cd.GetArray("Emission")
    exposure = 0.0
    for i in range(b.GetNumberOfTuples()):
        if e is not None and max(e.GetTuple(i)) > 0:
            continue
        exposure = max(exposure, max(b.GetTuple(i)))
    return exposure if exposure > 0 else 1.0


def tone_map(polydata, exposure=None, association="point"):
    """Adds an unsigned char RGB array "RadiosityRGB" to the point (or cell) data:
    clamp(B / exposure) ^ (1 / 2.2) * 255. Returns the array."""
    if exposure is None:
        exposure = exposure_of(polydata)
    data = polydata.GetPointData() if association == "point" else polydata.GetCellData()
    b = data.GetArray("Radiosity")
    rgb = vtkUnsignedCharArray()
    rgb.SetName("RadiosityRGB")
    rgb.SetNumberOfComponents(3)
    rgb.SetNumberOfTuples(b.GetNumberOfTuples())
    nc = b.GetNumberOfComponents()
    for i in range(b.GetNumberOfTuples()):
        t = b.GetTuple(i)
        rgb.SetTuple3(i, *[
            round(255 * min(1.0, max(0.0, t[c if nc == 3 else 0] / exposure)) ** (1 / GAMMA))
            for c in range(3)])
    data.AddArray(rgb)
    return rgb


def render(polydata, width=512, height=512, association="point"):
    """Renders the lit box as the classic photograph shows it (camera in the open
    front, red wall left). Returns the render window (offscreen)."""
    tone_map(polydata, association=association)
    mapper = vtkPolyDataMapper()
    mapper.SetInputData(polydata)
    mapper.SetColorModeToDirectScalars()
    if association == "point":
        mapper.SetScalarModeToUsePointFieldData()
    else:
        mapper.SetScalarModeToUseCellFieldData()
    mapper.SelectColorArray("RadiosityRGB")
    mapper.ScalarVisibilityOn()
    actor = vtkActor()
    actor.SetMapper(mapper)
    # The radiosity is the lighting: show the colours as they are.
    actor.GetProperty().SetAmbient(1.0)
    actor.GetProperty().SetDiffuse(0.0)
    actor.GetProperty().SetSpecular(0.0)
    actor.GetProperty().LightingOff()

    renderer = vtkRenderer()
    renderer.AddActor(actor)
    renderer.SetBackground(0, 0, 0)
    camera = renderer.GetActiveCamera()
    camera.SetPosition(278, 273, -800)
    camera.SetFocalPoint(278, 273, 280)
    camera.SetViewUp(0, 1, 0)
    camera.SetViewAngle(39.3)
    renderer.ResetCameraClippingRange()

    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(width, height)
    window.AddRenderer(renderer)
    window.Render()
    return window


def field(polydata, name):
    a = polydata.GetFieldData().GetArray(name)
    return a.GetTuple1(0) if a is not None else float("nan")


def summary(radiosity):
    out = radiosity.GetOutput()
    f = lambda name: field(out, name)
    lines = [
        "Cornell box, shaft-culled radiosity",
        "  visibility mode     %s, %s solver, %d emitter / %d receiver samples" % (
            radiosity.GetVisibilityModeAsString(), radiosity.GetSolverAsString(),
            radiosity.GetEmitterSamples(), radiosity.GetReceiverSamples()),
        "  cells               %d polygons -> %d patches, %d triangles" % (
            out.GetNumberOfPolys(), f("Patches"), f("Triangles")),
        "  skipped cells       %d (%d with fewer than 3 points, %d of zero area)" % (
            f("SkippedCells"), f("SkippedTooFewPoints"), f("SkippedZeroArea")),
        "  rays cast           %d" % f("RaysCast"),
        "  shafts              %d built, %d empty (visible without rays), %.1f candidates each" % (
            f("ShaftsBuilt"), f("ShaftsEmpty"), f("MeanCandidates")),
        "  back-facing pairs   %d skipped" % f("BackFacingPairs"),
        "  iterations          %d, residual %.3g (tolerance %.3g), power still missing <= %.3g" % (
            f("Iterations"), f("Residual"), radiosity.GetConvergenceTolerance(), f("ErrorBound")),
        "  estimated error     %.3g of the scene's radiosity (area-weighted), %.3g on the worst patch" % (
            f("PowerErrorEstimate"), f("ErrorEstimate")),
        "  form factors        %d pairs by contour integral, %d receiver points; "
        "no row sum above 1 by more than %.3g" % (
            f("ContourPairs"), f("PointEvaluations"), f("ClosureError")),
        "  time                %.2f s solve; visibility %.2f s (summed over threads)" % (
            f("SolveSeconds"), f("VisibilitySeconds")),
    ]
    return "\n".join(lines)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", default="out", help="folder for cornell.vtp/.png")
    parser.add_argument("--subdivisions", type=int, default=8)
    parser.add_argument("--visibility", default="Shaft",
                        choices=["None", "AllObjects", "Hierarchy", "Shaft"])
    parser.add_argument("--size", type=int, default=512, help="image width and height")
    args = parser.parse_args(argv)

    os.makedirs(args.output, exist_ok=True)
    radiosity = light_cornell_box(args.subdivisions)
    getattr(radiosity, "SetVisibilityModeTo" + args.visibility)()
    radiosity.Update()
    out = radiosity.GetOutput()
    if out.GetNumberOfCells() == 0:
        print("the radiosity filter produced nothing (see the errors above)")
        return 1

    vtp = os.path.join(args.output, "cornell.vtp")
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(vtp)
    writer.SetInputData(out)
    writer.Write()

    window = render(out, args.size, args.size)
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    png = os.path.join(args.output, "cornell.png")
    image = vtkPNGWriter()
    image.SetFileName(png)
    image.SetInputConnection(grab.GetOutputPort())
    image.Write()

    print(summary(radiosity))
    print("  wrote               %s, %s" % (vtp, png))
    return 0


if __name__ == "__main__":
    sys.exit(main())
