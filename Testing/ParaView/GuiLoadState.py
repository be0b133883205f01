"""Run in the paraview GUI (RunGuiScript.py, plugin through PV_PLUGIN_PATH): File > Load
State of Examples/cornell_box.pvsm, a screenshot of its view, statecheck's checks;
the marker file is written only when all pass."""
import os
import sys

sys.path.insert(0, os.path.join(os.environ["SHAFTRADIOSITY_SOURCE_DIR"], "Testing", "ParaView"))
import paraview.simple as simple  # noqa: E402
import statecheck  # noqa: E402

marker = os.environ["SHAFTRADIOSITY_GUI_MARKER"]
png = os.path.join(os.environ["SHAFTRADIOSITY_TEST_OUTPUT"], "gui_state.png")
simple.LoadState(statecheck.STATE)
kinds = sorted(s.GetXMLName() for s in simple.GetSources().values())
assert kinds == sorted(statecheck.PIPELINE), kinds
view = simple.GetActiveView()
print("camera", list(view.CameraPosition))
assert max(abs(a - b) for a, b in zip(view.CameraPosition, statecheck.CAMERA_POSITION)) < 1e-6, \
    "camera not the state's"
simple.SaveScreenshot(png, view, ImageResolution=[400, 400])
statecheck.check_lit_screenshot(png, 400)
with open(marker, "w") as f:
    f.write("ok\n")
