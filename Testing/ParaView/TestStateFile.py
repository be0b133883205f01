"""Examples/cornell_box.pvsm loads in pvpython (LoadState, the plugin loaded first as a
user does), renders, and its screenshot shows the lit Cornell box: many distinct
colours, the red wall on the left, the green wall on the right, the light white, the
back wall lit; not a flat square of one colour. Also: the committed state holds the
pipeline Examples/make_cornell_box_state.py builds (Cornell Box -> Shaft Radiosity ->
Light), so the script and the file have not drifted apart."""
import os
import re
import unittest

from srtesting import SOURCE_DIR, run_plugin_script, temporary_folder

STATE = os.path.join(SOURCE_DIR, "Examples", "cornell_box.pvsm")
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
if kinds != ["Calculator", "CornellBox", "ShaftRadiosity"]:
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
simple.SaveScreenshot(png, view, ImageResolution=[size, size])
print("OK")
"""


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


class TestStateFile(unittest.TestCase):
    def test_state_renders_lit_box(self):
        from vtkmodules.vtkIOImage import vtkPNGReader
        with temporary_folder("state") as folder:
            png = os.path.join(folder, "state.png")
            run_plugin_script(self, folder, SCRIPT, STATE, png, str(SIZE))
            keep = os.environ.get("SHAFTRADIOSITY_TEST_OUTPUT")
            reader = vtkPNGReader()
            reader.SetFileName(png)
            reader.Update()
            image = reader.GetOutput()
            w, h, _ = image.GetDimensions()
            self.assertEqual((w, h), (SIZE, SIZE))
            scalars = image.GetPointData().GetScalars()
            pixels = [tuple(int(v) for v in scalars.GetTuple(i)[:3])
                      for i in range(w * h)]
            if keep:  # the screenshot stays for a look (Testing/Temporary/state.png)
                import shutil
                shutil.copy(png, os.path.join(keep, "state.png"))

        def pixel(fx, fy):
            # VTK image rows run bottom-up; fy = 0 is the top of the picture.
            return pixels[int((1 - fy) * (h - 1)) * w + int(fx * (w - 1))]

        distinct = len(set(pixels))
        commonest = max(pixels.count(p) for p in set(pixels[::97]))
        left, right, light, back = (pixel(0.05, 0.5), pixel(0.95, 0.5),
                                    pixel(0.5, 0.14), pixel(0.5, 0.3))
        print("distinct colours", distinct, "commonest colour's pixels", commonest,
              "left", left, "right", right, "light", light, "back", back)
        # A flat square (the box seen from outside, one solid colour) has a handful of
        # colours; the lit box has smooth gradients on every wall.
        self.assertGreater(distinct, 1000)
        self.assertLess(commonest, 0.2 * w * h)
        self.assertTrue(left[0] > 2 * left[1] and left[0] > 60, "left wall not red")
        self.assertTrue(right[1] > 1.5 * right[0] and right[1] > 40, "right wall not green")
        self.assertGreater(min(light), 240, "light not white")
        self.assertGreater(sum(back), 150, "back wall too dark")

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
                                               ("Light", "Calculator"),
                                               ("Shaft Radiosity", "ShaftRadiosity")])


if __name__ == "__main__":
    unittest.main()
