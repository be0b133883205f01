"""Runs Examples/paraview_cornell_box.py in pvpython (plugin auto-loaded) and checks
its screenshot, taken with the default display and camera of a first Apply: the red
wall left, the green wall right, the light white, the room not black. Usage: ExampleScreenshot.py PVPYTHON OUTPUT_DIR"""
import os
import subprocess
import sys
import time

from vtkmodules.vtkIOImage import vtkPNGReader

pvpython, out = sys.argv[1], sys.argv[2]
root = os.environ["SHAFTRADIOSITY_SOURCE_DIR"]
png = os.path.join(out, "paraview_cornell.png")
if os.path.exists(png):
    os.remove(png)
command = [pvpython, "--force-offscreen-rendering",
           os.path.join(root, "Examples", "paraview_cornell_box.py"),
           "--output", out, "--size", "300"]
# pvpython has aborted at its first render with "bad X server connection" while other
# Xvfb servers started and stopped on the same machine (never when alone), and a try
# right after could die the same way: up to three more tries, a few seconds apart, when,
# and only when, it died by a signal before writing anything.
run = subprocess.run(command)
for retry in range(3):
    if not (run.returncode < 0 and not os.path.exists(png)):
        break
    print("pvpython died by signal %d; trying again" % -run.returncode, flush=True)
    time.sleep(3)
    run = subprocess.run(command)
if run.returncode != 0:
    raise SystemExit("pvpython failed with %d" % run.returncode)
reader = vtkPNGReader()
reader.SetFileName(png)
reader.Update()
image = reader.GetOutput()
w, h, _ = image.GetDimensions()
assert (w, h) == (300, 300), (w, h)


def pixel(fx, fy):
    # PNG rows run bottom-up in VTK images; fy = 0 is the top of the picture.
    s = image.GetPointData().GetScalars()
    t = s.GetTuple(int((1 - fy) * (h - 1)) * w + int(fx * (w - 1)))
    return t[:3]


# ParaView's default camera fits the whole box in: its open side fills the middle.
left, right, light, back = pixel(0.21, 0.5), pixel(0.79, 0.5), pixel(0.5, 0.223), pixel(0.5, 0.33)
print("left wall", left, "right wall", right, "light", light, "back wall", back)
assert left[0] > 2 * left[1] and left[0] > 60, "left wall not red: %s" % (left,)
# (gamma 2.2 brings the channels closer: green is 1.4 times red there)
assert right[1] > 1.25 * right[0] and right[1] > 2 * right[2] and right[1] > 40, \
    "right wall not green: %s" % (right,)
assert min(light) > 240, "light not white: %s" % (light,)
assert sum(back) > 150, "back wall too dark: %s" % (back,)
print("ok")
