#!/usr/bin/python3
"""Lights a user's own mesh: reads it with VTK's reader for its format, gives it
emission and reflectance from a radiometry table (vtkAssignRadiometryFilter), solves,
writes the lit mesh (.vtp) and a picture (.png).

    ./run python Examples/light_mesh.py MESH TABLE [--key GroupIds] [--output out]

MESH: .obj (vtkOBJReader, groups give the cell array GroupIds), .stl (vtkSTLReader),
.ply (vtkPLYReader), .vtk (vtkGenericDataObjectReader, polygonal data) or .vtp
(vtkXMLPolyDataReader). TABLE: CSV rows "key, name, emission, reflectance"
(Filters/Engine/scene/RadiometryTable.h); --key names the cell array whose values are the
keys, and without it (or with --key "") the keys are cell ids, as STL and PLY files keep
no group ids. Example, the office of Examples/make_office.py:

    ./run python Examples/light_mesh.py Examples/Data/office.obj \\
        Examples/Data/office_radiometry.csv --key GroupIds
"""
import argparse
import os
import sys

import shaftradiosity
from vtkmodules.vtkCommonCore import VTK_STRING
from vtkmodules.vtkIOGeometry import vtkOBJReader, vtkSTLReader
from vtkmodules.vtkIOLegacy import vtkGenericDataObjectReader
from vtkmodules.vtkIOPLY import vtkPLYReader
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderer,
                                         vtkRenderWindow, vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL render window)

READERS = {
    ".obj": vtkOBJReader,
    ".stl": vtkSTLReader,
    ".ply": vtkPLYReader,
    ".vtk": vtkGenericDataObjectReader,
    ".vtp": vtkXMLPolyDataReader,
}


def reader_for(path):
    """VTK's reader for the file's extension, updated. Raises ValueError for others."""
    ext = os.path.splitext(path)[1].lower()
    if ext not in READERS:
        raise ValueError("%s: no reader for '%s' (known: %s)" % (path, ext, " ".join(READERS)))
    if not os.path.exists(path):
        raise ValueError("%s: no such file" % path)
    reader = READERS[ext]()
    reader.SetFileName(path)
    reader.Update()
    if reader.GetOutputDataObject(0) is None or not reader.GetOutputDataObject(0).IsA("vtkPolyData"):
        raise ValueError("%s: not polygonal data" % path)
    return reader


def light(mesh, table_file, key="", **options):
    """mesh (an algorithm: a reader) -> Assign Radiometry -> Shaft Radiosity; returns
    both filters, updated (the pipeline keeps the reader alive).
    options: Shaft Radiosity properties by name (ReceiverSamples=1, ...). Raises
    RuntimeError with the first error message when either filter reports one."""
    errors = []

    class Watch:
        """Keeps the first error message of a filter (with an observer VTK does not
        print it, so it is handed on in the exception)."""
        CallDataType = VTK_STRING

        def __init__(self, obj):
            obj.AddObserver("ErrorEvent", self)

        def __call__(self, obj, event, message=None):
            errors.append("%s: %s" % (obj.GetClassName(), str(message).strip()))

    watch = Watch
    assign = shaftradiosity.vtkAssignRadiometryFilter()
    assign.SetInputConnection(mesh.GetOutputPort())
    assign.SetTableFileName(table_file)
    assign.SetKeyArrayName(key)
    radiosity = shaftradiosity.vtkShaftRadiosityFilter()
    radiosity.SetInputConnection(assign.GetOutputPort())
    for name, value in options.items():
        getattr(radiosity, "Set" + name)(value)
    watch(assign)
    watch(radiosity)
    radiosity.Update()
    if errors or radiosity.GetOutput().GetNumberOfCells() == 0:
        # The first error is the cause; what follows from an empty output is not.
        raise RuntimeError(errors[0] if errors else "the solve gave no output")
    return assign, radiosity


def render(polydata, png, size=600, camera=None):
    """Saves a picture of the lit mesh coloured by RadiosityColor (no lighting of
    VTK's own). camera: (position, focal point, view up, view angle) or None to fit."""
    mapper = vtkPolyDataMapper()
    mapper.SetInputData(polydata)
    mapper.SetScalarModeToUsePointFieldData()
    mapper.SelectColorArray("RadiosityColor")
    mapper.SetColorModeToDirectScalars()
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().LightingOff()
    renderer = vtkRenderer()
    renderer.AddActor(actor)
    renderer.ResetCamera()
    if camera:
        c = renderer.GetActiveCamera()
        c.SetPosition(camera[0])
        c.SetFocalPoint(camera[1])
        c.SetViewUp(camera[2])
        c.SetViewAngle(camera[3])
        renderer.ResetCameraClippingRange()
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(size, size)
    window.AddRenderer(renderer)
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    writer = vtkPNGWriter()
    writer.SetFileName(png)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("mesh")
    parser.add_argument("table")
    parser.add_argument("--key", default="", help="cell array with the keys (default: cell ids)")
    parser.add_argument("--output", default="out")
    parser.add_argument("--size", type=int, default=600)
    parser.add_argument("--camera", type=float, nargs=10, metavar="X",
                        help="position (3), focal point (3), view up (3), view angle")
    args = parser.parse_args(argv)
    try:
        reader = reader_for(args.mesh)
        _, radiosity = light(reader, args.table, args.key)
    except (ValueError, RuntimeError) as e:
        print("error:", e, file=sys.stderr)
        return 1
    out = radiosity.GetOutput()
    os.makedirs(args.output, exist_ok=True)
    stem = os.path.join(args.output, os.path.splitext(os.path.basename(args.mesh))[0] + "_lit")
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(stem + ".vtp")
    writer.SetInputData(out)
    writer.Write()
    c = args.camera
    render(out, stem + ".png", args.size, (c[0:3], c[3:6], c[6:9], c[9]) if c else None)
    f = lambda name: out.GetFieldData().GetArray(name).GetValue(0)
    print("%s: %d cells, %d patches, solve %.1f s, exposure %.3g; wrote %s.vtp, %s.png"
          % (args.mesh, out.GetNumberOfCells(), f("Patches"), f("SolveSeconds"), f("Exposure"),
             stem, stem))
    return 0


if __name__ == "__main__":
    sys.exit(main())
