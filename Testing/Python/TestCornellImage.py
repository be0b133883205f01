"""Regression image: the Cornell box as the demo renders it (Examples/cornell_box.py),
compared by VTK's image comparison with Testing/Data/Baseline/cornell.png.
Needs a display (./run test runs ctest inside one Xvfb)."""
import os
import sys

from vtkmodules.test import Testing
from vtkmodules.vtkImagingCore import vtkImageDifference
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter

ROOT = os.environ.get("SHAFTRADIOSITY_SOURCE_DIR",
                      os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "Examples"))
import cornell_box  # noqa: E402


def strict_difference(window, baseline, per_pixel=3):
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    grab.Update()
    reader = vtkPNGReader()
    reader.SetFileName(baseline)
    reader.Update()
    diff = vtkImageDifference()
    diff.SetInputConnection(grab.GetOutputPort())
    diff.SetImageConnection(reader.GetOutputPort())
    diff.SetThreshold(per_pixel)
    diff.AllowShiftOff()
    diff.AveragingOff()
    diff.Update()
    return diff.GetThresholdedError()


class TestCornellImage(Testing.vtkTest):
    def testCornellImage(self):
        radiosity = cornell_box.light_cornell_box(8)
        out = radiosity.GetOutput()
        self.assertGreater(out.GetNumberOfCells(), 0)
        window = cornell_box.render(out, 400, 400)
        baseline = os.path.join(ROOT, "Testing", "Data", "Baseline", "cornell.png")
        Testing.compareImage(window, baseline, threshold=10)
        # compareImage forgives every pixel that is off by less than 105 (summed over
        # the channels): made for differing GPUs, it passes even a render without shadows.
        # Mesa under Xvfb renders the same bytes every time, so this test also asks that
        # no pixel be off by more than 3 levels: one emitter sample instead of four, or a
        # tolerance of 0.05 instead of 1e-4, fails it (checked by hand when it was written).
        self.assertLess(strict_difference(window, baseline), 1.0)


if __name__ == "__main__":
    # Testing.main reads the folder for a missing baseline's new image from -T.
    sys.argv[1:1] = ["-T", os.environ.get("SHAFTRADIOSITY_TEST_OUTPUT", os.getcwd())]
    Testing.main([(TestCornellImage, "test")])
