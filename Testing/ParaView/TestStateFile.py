"""Examples/cornell_box.pvsm loads in pvpython (LoadState, the plugin loaded first as a
user does), renders, and its screenshot shows the lit Cornell box: many distinct
colours, the red wall on the left, the green wall on the right, the light white, the
back wall lit; not a flat square of one colour. Also: the committed state holds the
pipeline Examples/make_cornell_box_state.py builds (Cornell Box -> Shaft Radiosity),
so the script and the file have not drifted apart."""
import os
import re
import shutil
import subprocess
import sys
import unittest
import time

import statecheck
from srtesting import SOURCE_DIR, temporary_folder

STATE = statecheck.STATE
SIZE = 400

SCRIPT = r"""
import sys
import paraview.simple as simple
simple.LoadPlugin(sys.argv[1], remote=False, ns=globals())
state, png, size = sys.argv[2], sys.argv[3], int(sys.argv[4])
simple.LoadState(state)
view = simple.GetActiveView() or simple.GetRenderViews()[0]
kinds = sorted(s.GetXMLName() for s in simple.GetSources().values())
print("sources", kinds)
if kinds != sorted(%r):
    print("FAIL sources"); sys.exit(1)
lit = simple.FindSource("Shaft Radiosity")
# Not simple.Render: paraview.simple resets the camera at a session's first Render(),
# which would throw away the state's camera (the GUI keeps it). SaveScreenshot renders
# with the view as loaded.
lit.UpdatePipeline()
cells = lit.GetDataInformation(0).GetNumberOfCells()
print("camera", list(view.CameraPosition), "cells", cells)
if cells == 0:
    print("FAIL no cells"); sys.exit(1)
if max(abs(a - b) for a, b in zip(view.CameraPosition, %r)) > 1e-6:
    print("FAIL camera not the state's"); sys.exit(1)
simple.SaveScreenshot(png, view, ImageResolution=[size, size])
print("OK")
""" % (statecheck.PIPELINE, statecheck.CAMERA_POSITION)


def pipeline(path):
    """(name, type) of every pipeline source a state file registers (its
    ProxyCollection "sources"; the representations' glyph sources are not in it)."""
    with open(path) as f:
        text = f.read()
    types = {i: t for t, i in re.findall(
        r'<Proxy group="(?:sources|filters)" type="(\w+)" id="(\d+)"', text)}
    block = re.search(r'<ProxyCollection name="sources">(.*?)</ProxyCollection>', text, re.S)
    items = re.findall(r'<Item id="(\d+)" name="([^"]+)"', block.group(1)) if block else []
    return sorted((name, types.get(i)) for i, name in items)


def run_plugin_script(test, folder, script, *args):
    """srtesting.run_plugin_script (pvpython on `script plugin args...`, exit 0 and OK
    printed), with up to two more tries when, and only when, pvpython died by a signal before
    printing OK: it has aborted creating its render window ("bad X server connection")
    while other Xvfb servers started and stopped on the same machine, as
    ExampleScreenshot.py says."""
    pvpython = shutil.which("pvpython")
    test.assertIsNotNone(pvpython, "pvpython not found")
    plugin = os.path.join(os.environ["SHAFTRADIOSITY_PLUGIN_DIR"], "ShaftRadiosity.so")
    path = os.path.join(folder, "script.py")
    with open(path, "w") as f:
        f.write(script)
    command = [pvpython, "--force-offscreen-rendering", path, plugin, *args]
    env = dict(os.environ, PV_PLUGIN_PATH="")
    run = subprocess.run(command, capture_output=True, text=True, env=env, timeout=240)
    # On a loaded machine a try a few seconds later can die the same way: up to two
    # more, a few seconds apart.
    for retry in range(2):
        if not (run.returncode < 0 and "OK" not in run.stdout):
            break
        print("pvpython died by signal %d; trying again" % -run.returncode, flush=True)
        time.sleep(3)
        run = subprocess.run(command, capture_output=True, text=True, env=env, timeout=240)
    sys.stdout.write(run.stdout[-2000:])
    sys.stderr.write(run.stderr[-2000:])
    test.assertEqual(run.returncode, 0)
    test.assertIn("OK", run.stdout)


class TestStateFile(unittest.TestCase):
    def test_state_renders_lit_box(self):
        with temporary_folder("state") as folder:
            png = os.path.join(folder, "state.png")
            run_plugin_script(self, folder, SCRIPT, STATE, png, str(SIZE))
            keep = os.environ.get("SHAFTRADIOSITY_TEST_OUTPUT")
            if keep:  # the screenshot stays for a look (Testing/Temporary/state.png)
                shutil.copy(png, os.path.join(keep, "state.png"))
            statecheck.check_lit_screenshot(png, SIZE)

    def test_state_matches_generator(self):
        with temporary_folder("state_gen") as folder:
            fresh = os.path.join(folder, "fresh.pvsm")
            script = ("import runpy, sys\nsys.argv = ['make_cornell_box_state.py', "
                      "'--output', %r]\n" % fresh +
                      "import paraview.simple as simple\n"
                      "simple.LoadPlugin(%r, remote=False)\n"
                      % os.path.join(os.environ["SHAFTRADIOSITY_PLUGIN_DIR"], "ShaftRadiosity.so") +
                      "runpy.run_path(%r, run_name='__main__')\nprint('OK')\n"
                      % os.path.join(SOURCE_DIR, "Examples", "make_cornell_box_state.py"))
            run_plugin_script(self, folder, script)
            self.assertEqual(pipeline(fresh), pipeline(STATE))
            self.assertEqual(pipeline(STATE), [("Cornell Box", "CornellBox"),
                                               ("Shaft Radiosity", "ShaftRadiosity")])


if __name__ == "__main__":
    unittest.main()
