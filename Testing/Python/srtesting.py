"""Helpers for the filter tests: small meshes built by hand, an error observer, and
running a script in pvpython with the plugin."""
import contextlib
import math
import os
import shutil
import subprocess
import sys
import tempfile

from vtkmodules.vtkCommonCore import VTK_STRING, vtkCommand, vtkDoubleArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData


class ErrorCounter:
    """Counts ErrorEvents of a VTK object (and keeps the messages)."""

    def __init__(self, obj):
        self.messages = []
        # VTK looks for CallDataType on the observer itself (the instance), not on
        # __call__: without it the message arrives as None.
        self.CallDataType = VTK_STRING
        obj.AddObserver(vtkCommand.ErrorEvent, self)

    def __call__(self, caller, event, calldata=None):
        self.messages.append(str(calldata))

    @property
    def count(self):
        return len(self.messages)


class WarningCounter(ErrorCounter):
    """Counts WarningEvents of a VTK object (and keeps the messages)."""

    def __init__(self, obj):
        self.messages = []
        self.CallDataType = VTK_STRING
        obj.AddObserver(vtkCommand.WarningEvent, self)


def cell_array(name, tuples):
    a = vtkDoubleArray()
    a.SetName(name)
    a.SetNumberOfComponents(len(tuples[0]))
    for t in tuples:
        a.InsertNextTuple(t)
    return a


def polydata(points, polys=(), lines=(), emission=None, reflectance=None):
    """points: [(x, y, z)], polys / lines: [[ids]], emission / reflectance: one tuple
    per cell (lines first, as VTK orders cells verts, lines, polys)."""
    pd = vtkPolyData()
    pts = vtkPoints()
    pts.SetDataTypeToDouble()
    for p in points:
        pts.InsertNextPoint(p)
    pd.SetPoints(pts)
    for kind, cells in (("lines", lines), ("polys", polys)):
        if not cells:
            continue
        ca = vtkCellArray()
        for c in cells:
            ca.InsertNextCell(len(c), c)
        pd.SetLines(ca) if kind == "lines" else pd.SetPolys(ca)
    if emission is not None:
        pd.GetCellData().AddArray(cell_array("Emission", emission))
    if reflectance is not None:
        pd.GetCellData().AddArray(cell_array("Reflectance", reflectance))
    return pd


def cube(n=2, inward=True, size=1.0):
    """The six faces of an axis-aligned cube, each split n x n, normals facing inward.
    Returns (points, polys, face_of_poly)."""
    points, polys, faces = [], [], []
    # (origin, u axis, v axis) with u x v pointing out of the cube.
    s = size
    sides = [
        ((0, 0, 0), (0, s, 0), (s, 0, 0)),  # z = 0, out = -z
        ((0, 0, s), (s, 0, 0), (0, s, 0)),  # z = s, out = +z
        ((0, 0, 0), (0, 0, s), (0, s, 0)),  # x = 0, out = -x
        ((s, 0, 0), (0, s, 0), (0, 0, s)),  # x = s, out = +x
        ((0, 0, 0), (s, 0, 0), (0, 0, s)),  # y = 0, out = -y
        ((0, s, 0), (0, 0, s), (s, 0, 0)),  # y = s, out = +y
    ]
    for f, (o, u, v) in enumerate(sides):
        base = len(points)
        for j in range(n + 1):
            for i in range(n + 1):
                points.append(tuple(o[k] + u[k] * i / n + v[k] * j / n for k in range(3)))
        for j in range(n):
            for i in range(n):
                a = base + j * (n + 1) + i
                quad = [a, a + 1, a + n + 2, a + n + 1]  # u x v winding: outward
                polys.append(quad[::-1] if inward else quad)
                faces.append(f)
    return points, polys, faces


def finite(x):
    return not (math.isnan(x) or math.isinf(x))


@contextlib.contextmanager
def temporary_folder(prefix):
    """A fresh folder under the tests' output folder, removed afterwards."""
    folder = tempfile.mkdtemp(prefix=prefix, dir=os.environ.get("SHAFTRADIOSITY_TEST_OUTPUT"))
    try:
        yield folder
    finally:
        shutil.rmtree(folder, ignore_errors=True)


def run_plugin_script(test, folder, script, *args):
    """Writes `script` into `folder` and runs it in pvpython as `script plugin args...`
    (plugin: the path of the built plugin, which the script loads itself); `test` then
    asserts that it exited 0 and printed OK."""
    pvpython = shutil.which("pvpython")
    plugin_dir = os.environ.get("SHAFTRADIOSITY_PLUGIN_DIR")
    test.assertIsNotNone(pvpython, "pvpython not found")
    test.assertIsNotNone(plugin_dir, "SHAFTRADIOSITY_PLUGIN_DIR not set (run through ctest)")
    plugin = os.path.join(plugin_dir, "ShaftRadiosity.so")
    path = os.path.join(folder, "script.py")
    with open(path, "w") as f:
        f.write(script)
    env = dict(os.environ, PV_PLUGIN_PATH="")
    run = subprocess.run([pvpython, "--force-offscreen-rendering", path, plugin, *args],
                         capture_output=True, text=True, env=env, timeout=240)
    sys.stdout.write(run.stdout[-2000:])
    sys.stderr.write(run.stderr[-2000:])
    test.assertEqual(run.returncode, 0)
    test.assertIn("OK", run.stdout)
