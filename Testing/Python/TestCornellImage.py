"""Regression image: the Cornell box as the demo renders it (Examples/cornell_box.py),
compared with Testing/Data/Baseline/cornell.png by srtesting.assert_matches_baseline
(VTK's comparison, then no pixel off by more than 3 levels). A render without shadows
(one shadow ray per emitter cell, EmitterSamples 1, instead of the exact visibility)
must fail the same comparison. Needs a display (./run test runs
ctest inside one Xvfb); SR_REGENERATE_BASELINES=1 rewrites the baseline instead."""
import os
import sys

from vtkmodules.test import Testing

from srtesting import SOURCE_DIR, assert_differs_from_baseline, assert_matches_baseline

sys.path.insert(0, os.path.join(SOURCE_DIR, "Examples"))
import cornell_box  # noqa: E402


class TestCornellImage(Testing.vtkTest):
    def testCornellImage(self):
        radiosity = cornell_box.light_cornell_box(8)
        out = radiosity.GetOutput()
        self.assertGreater(out.GetNumberOfCells(), 0)
        assert_matches_baseline(self, cornell_box.render(out, 400, 400), "cornell")

    def testOneShadowRayFails(self):
        # The same box lit with one shadow ray per emitter cell (Sampled, EmitterSamples
        # 1): hard-edged, biased shadows. VisibilityMode None (no shadows at all) differs
        # too, but is too slow to run every time.
        radiosity = cornell_box.light_cornell_box(8, VisibilityEstimator=1, EmitterSamples=1)
        out = radiosity.GetOutput()
        self.assertGreater(out.GetNumberOfCells(), 0)
        assert_differs_from_baseline(self, cornell_box.render(out, 400, 400), "cornell",
                                     "one_shadow_ray")


if __name__ == "__main__":
    # Testing.main reads the folder for a missing baseline's new image from -T.
    sys.argv[1:1] = ["-T", os.environ.get("SHAFTRADIOSITY_TEST_OUTPUT", os.getcwd())]
    Testing.main([(TestCornellImage, "test")])
