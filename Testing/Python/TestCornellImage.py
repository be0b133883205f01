"""Regression image: the Cornell box as the demo renders it (Examples/cornell_box.py),
compared by VTK's image comparison with Testing/Data/Baseline/cornell.png.
Needs a display (./run test runs ctest inside one Xvfb)."""
import os
import sys

from vtkmodules.test import Testing

ROOT = os.environ.get("SHAFTRADIOSITY_SOURCE_DIR",
                      os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "Examples"))
import cornell_box  # noqa: E402


class TestCornellImage(Testing.vtkTest):
    def testCornellImage(self):
        radiosity = cornell_box.light_cornell_box(8)
        out = radiosity.GetOutput()
        self.assertGreater(out.GetNumberOfCells(), 0)
        window = cornell_box.render(out, 400, 400)
        Testing.compareImage(
            window, os.path.join(ROOT, "Testing", "Data", "Baseline", "cornell.png"),
            threshold=10)


if __name__ == "__main__":
    # Testing.main reads the folder for a missing baseline's new image from -T.
    sys.argv[1:1] = ["-T", os.environ.get("SHAFTRADIOSITY_TEST_OUTPUT", os.getcwd())]
    Testing.main([(TestCornellImage, "test")])
