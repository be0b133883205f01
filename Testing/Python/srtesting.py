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


# --- Closed forms (Howell; Incropera Table 13.2) -------------------------------------------
def parallel_rectangles(a, b, c):
    """F between directly opposed a x b rectangles at distance c."""
    X, Y = a / c, b / c
    return 2 / (math.pi * X * Y) * (
        math.log(math.sqrt((1 + X * X) * (1 + Y * Y) / (1 + X * X + Y * Y)))
        + X * math.sqrt(1 + Y * Y) * math.atan(X / math.sqrt(1 + Y * Y))
        + Y * math.sqrt(1 + X * X) * math.atan(Y / math.sqrt(1 + X * X))
        - X * math.atan(X) - Y * math.atan(Y))


def perpendicular_rectangles(l, w, h):
    """F from the l x w rectangle to the l x h one, sharing the edge of length l."""
    H, W = h / l, w / l
    S = H * H + W * W
    log_term = math.log((1 + W * W) * (1 + H * H) / (1 + S)
                        * (W * W * (1 + S) / ((1 + W * W) * S)) ** (W * W)
                        * (H * H * (1 + S) / ((1 + H * H) * S)) ** (H * H))
    return 1 / (math.pi * W) * (W * math.atan(1 / W) + H * math.atan(1 / H)
                                - math.sqrt(S) * math.atan(1 / math.sqrt(S)) + log_term / 4)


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


# --- Regression images ----------------------------------------------------------------------
# Every image test compares its render with Testing/Data/Baseline/<name>.png twice: VTK's
# own comparison (Testing.compareImage, made for differing GPUs: it forgives every pixel
# off by less than about 105 summed over the channels, so it passes even a render without
# shadows), then strictly: no pixel may be off by more than 3 levels in any channel. Mesa's
# llvmpipe under Xvfb renders the same bytes every time, so strict is safe here.
#
# Regenerating: SR_REGENERATE_BASELINES=1 makes every image test write its render over
# its baseline instead of comparing (and skip the checks that a perturbed render fails):
#     cd build && SR_REGENERATE_BASELINES=1 xvfb-run -a ctest -R Image
# Then LOOK at every changed PNG (git diff --stat Testing/Data/Baseline) before committing.
SOURCE_DIR = os.environ.get("SHAFTRADIOSITY_SOURCE_DIR",
                            os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
BASELINE_DIR = os.path.join(SOURCE_DIR, "Testing", "Data", "Baseline")
STRICT_LEVELS = 3


def regenerating_baselines():
    return os.environ.get("SR_REGENERATE_BASELINES", "") not in ("", "0")


def render_offscreen(renderer, width, height):
    """An off-screen window of width x height showing `renderer`, rendered once (the
    camera set by the caller; its clipping range is fitted here)."""
    from vtkmodules.vtkRenderingCore import vtkRenderWindow
    renderer.ResetCameraClippingRange()
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(width, height)
    window.AddRenderer(renderer)
    window.Render()
    return window


def grab_image(window):
    from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    grab.Update()
    return grab


def write_png(window, path):
    from vtkmodules.vtkIOImage import vtkPNGWriter
    grab = grab_image(window)  # kept: a port does not keep its algorithm alive
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()


def strict_difference(window, baseline, per_pixel=STRICT_LEVELS):
    """vtkImageDifference's thresholded error of the render against the PNG `baseline`:
    below 1 when no pixel is off by more than `per_pixel` levels (no shift, no averaging)."""
    from vtkmodules.vtkImagingCore import vtkImageDifference
    from vtkmodules.vtkIOImage import vtkPNGReader
    reader = vtkPNGReader()
    reader.SetFileName(baseline)
    reader.Update()
    grab = grab_image(window)
    diff = vtkImageDifference()
    diff.SetInputConnection(grab.GetOutputPort())
    diff.SetImageConnection(reader.GetOutputPort())
    diff.SetThreshold(per_pixel)
    diff.AllowShiftOff()
    diff.AveragingOff()
    diff.Update()
    return diff.GetThresholdedError()


def baseline_path(name):
    return os.path.join(BASELINE_DIR, name + ".png")


def keep_render(window, name):
    """The render as <test output>/<name>.png, to look at (and to copy by hand)."""
    folder = os.environ.get("SHAFTRADIOSITY_TEST_OUTPUT", os.getcwd())
    path = os.path.join(folder, name + ".png")
    write_png(window, path)
    return path


def assert_matches_baseline(test, window, name):
    """The render equals Testing/Data/Baseline/<name>.png within STRICT_LEVELS per pixel
    (or, with SR_REGENERATE_BASELINES=1, becomes that baseline)."""
    from vtkmodules.test import Testing
    baseline = baseline_path(name)
    kept = keep_render(window, name)
    if regenerating_baselines():
        write_png(window, baseline)
        print("regenerated", baseline)
        return
    test.assertTrue(os.path.exists(baseline), "no baseline %s (the render is %s; "
                    "SR_REGENERATE_BASELINES=1 makes it the baseline)" % (baseline, kept))
    Testing.compareImage(window, baseline, threshold=10)
    error = strict_difference(window, baseline)
    print("%s: strict difference %.3g (render %s)" % (name, error, kept))
    test.assertLess(error, 1.0, "render %s differs from %s" % (kept, baseline))


def assert_differs_from_baseline(test, window, name, label):
    """A deliberately broken render (`label` says how) fails the strict comparison with
    <name>.png: the comparison can fail."""
    if regenerating_baselines():
        test.skipTest("regenerating baselines")
    kept = keep_render(window, name + "_" + label)
    error = strict_difference(window, baseline_path(name))
    print("%s, %s: strict difference %.3g (render %s)" % (name, label, error, kept))
    test.assertGreaterEqual(error, 1.0, "the %s render %s passes as %s" % (label, kept, name))
