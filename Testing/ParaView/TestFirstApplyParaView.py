"""paraview.simple, as a user types it: Show(ShaftRadiosity(Input=CornellBox())) gives the
lit representation (RadiosityColor as colours, no second shading) without another
step, the default camera looks in through the Cornell box's open side, the Exposure
property reaches the filter, and Assign Radiometry lights an OBJ file read by
ParaView's own reader."""
import os
import shutil
import subprocess
import sys
import textwrap
import unittest
import time

from srtesting import temporary_folder

SCRIPT = textwrap.dedent(r"""
    import sys
    import paraview.simple as simple
    simple.LoadPlugin(sys.argv[1], remote=False, ns=globals())
    make = lambda name: getattr(simple, name, None) or globals()[name]
    def fail(message):
        print("FAIL", message); sys.exit(1)
    box = make("CornellBox")(Subdivisions=2)
    lit = make("ShaftRadiosity")(Input=box, ReceiverSamples=1)
    view = simple.GetActiveViewOrCreate("RenderView")
    d = simple.Show(lit, view)
    simple.Render(view)
    got = (d.GetXMLName(), d.Representation, d.Ambient, d.Diffuse, d.MapScalars,
           list(d.ColorArrayName))
    want = ("ShaftRadiosityLitRepresentation", "Surface", 1.0, 0.0, 0,
            ["POINTS", "RadiosityColor"])
    if got != want:
        fail("display %r, expected %r" % (got, want))
    # The default camera looks along -z; the turned box's open side faces +z.
    bounds = box.GetDataInformation().GetBounds()
    if box.SMProxy.GetProperty("OpenSide").GetElement(0) != 1 or not view.CameraPosition[2] > bounds[5]:
        fail("camera %r does not look in from +z (box z up to %g, OpenSide %r)"
             % (view.CameraPosition, bounds[5], box.OpenSide))
    # The light is brightest and saturates; the exposure field says what was used.
    auto = lit.FieldData["Exposure"].GetRange()[0]
    lit.Exposure = 2 * auto
    lit.UpdatePipeline()
    if abs(lit.FieldData["Exposure"].GetRange()[0] - 2 * auto) > 1e-12 * auto:
        fail("Exposure property not used")
    # A user's mesh: ParaView's OBJ reader, Assign Radiometry, Shaft Radiosity.
    obj, table = sys.argv[2], sys.argv[3]
    mesh = simple.OpenDataFile(obj)
    assign = make("AssignRadiometry")(Input=mesh, KeyArray="GroupIds", TableFile=table)
    office = make("ShaftRadiosity")(Input=assign, ReceiverSamples=1, TargetError=0.05)
    office.UpdatePipeline()
    cells = mesh.GetDataInformation().GetNumberOfCells()
    if office.GetDataInformation().GetNumberOfCells() != cells or cells == 0:
        fail("office: %d cells lit of %d" % (office.GetDataInformation().GetNumberOfCells(), cells))
    if office.CellData["RadiosityColor"] is None:
        fail("office: no RadiosityColor")
    print("OK")
""")


def run_pvpython(folder, *args):
    """SCRIPT in pvpython with the built plugin. pvpython has aborted in its first
    render window's X connection (vtkXOpenGLRenderWindow::CreateAWindow, SIGABRT) while
    other Xvfb servers started and stopped on the same machine, as
    ExampleScreenshot.py records: one more try when, and only when, it died by a signal
    before any check spoke (a check that fails prints FAIL and exits 1); up to two more."""
    path = os.path.join(folder, "script.py")
    with open(path, "w") as f:
        f.write(SCRIPT)
    plugin = os.path.join(os.environ["SHAFTRADIOSITY_PLUGIN_DIR"], "ShaftRadiosity.so")
    command = [shutil.which("pvpython"), "--force-offscreen-rendering", path, plugin, *args]
    env = dict(os.environ, PV_PLUGIN_PATH="")
    run = subprocess.run(command, capture_output=True, text=True, env=env, timeout=240)
    # On a loaded machine a try a few seconds later can die the same way: up to two
    # more, a few seconds apart.
    for retry in range(2):
        if not (run.returncode < 0 and "FAIL" not in run.stdout and "OK" not in run.stdout):
            break
        print("pvpython died by signal %d before any check; trying again" % -run.returncode)
        time.sleep(3)
        run = subprocess.run(command, capture_output=True, text=True, env=env, timeout=240)
    sys.stdout.write(run.stdout[-2000:])
    sys.stderr.write(run.stderr[-2000:])
    return run


class TestFirstApplyParaView(unittest.TestCase):
    def test_first_apply(self):
        sys.path.insert(0, os.path.join(os.environ["SHAFTRADIOSITY_SOURCE_DIR"], "Examples"))
        import make_office
        with temporary_folder("firstapply") as folder:
            obj = make_office.write(make_office.office(1.0), folder)
            run = run_pvpython(folder, obj, os.path.join(folder, "office_radiometry.csv"))
        self.assertEqual(run.returncode, 0)
        self.assertIn("OK", run.stdout)


if __name__ == "__main__":
    unittest.main()
