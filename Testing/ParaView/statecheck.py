"""What a screenshot of Examples/cornell_box.pvsm must show: the lit Cornell box, seen
through its open front. Used by TestStateFile.py (pvpython) and GuiLoadState.py (the
GUI)."""
import os

from vtkmodules.vtkIOImage import vtkPNGReader

STATE = os.path.join(os.environ.get("SHAFTRADIOSITY_SOURCE_DIR", os.path.join(
    os.path.dirname(os.path.abspath(__file__)), "..", "..")), "Examples", "cornell_box.pvsm")
PIPELINE = ["CornellBox", "ShaftRadiosity"]
# Examples/make_cornell_box_state.py's camera: the published one turned with the box.
CAMERA_POSITION = [278, 273, 1359.2]


def check_lit_screenshot(png, size):
    """Raises AssertionError unless png (size x size) shows the lit box: many distinct
    colours and no colour covering a fifth of the picture (a flat square of solid colour,
    the box seen from outside, has a handful), the red wall left, the green wall right,
    the light white, the back wall lit."""
    reader = vtkPNGReader()
    reader.SetFileName(png)
    reader.Update()
    image = reader.GetOutput()
    w, h, _ = image.GetDimensions()
    assert (w, h) == (size, size), (w, h)
    scalars = image.GetPointData().GetScalars()
    pixels = [tuple(int(v) for v in scalars.GetTuple(i)[:3]) for i in range(w * h)]

    def pixel(fx, fy):
        # VTK image rows run bottom-up; fy = 0 is the top of the picture.
        return pixels[int((1 - fy) * (h - 1)) * w + int(fx * (w - 1))]

    counts = {}
    for p in pixels:
        counts[p] = counts.get(p, 0) + 1
    distinct, commonest = len(counts), max(counts.values())
    left, right, light, back = (pixel(0.05, 0.5), pixel(0.95, 0.5), pixel(0.5, 0.14),
                                pixel(0.5, 0.3))
    print("distinct colours", distinct, "commonest colour's pixels", commonest,
          "left", left, "right", right, "light", light, "back", back)
    assert distinct > 1000, "only %d distinct colours" % distinct
    assert commonest < 0.2 * w * h, "one colour covers %d pixels" % commonest
    assert left[0] > 2 * left[1] and left[0] > 60, "left wall not red: %s" % (left,)
    # RadiosityColor's gamma 2.2 brings the channels closer: ExampleScreenshot.py's bounds.
    assert right[1] > 1.25 * right[0] and right[1] > 2 * right[2] and right[1] > 40, \
        "right wall not green: %s" % (right,)
    assert min(light) > 240, "light not white: %s" % (light,)
    assert sum(back) > 150, "back wall too dark: %s" % (back,)
