"""Bad input: an error event, empty outputs, no crash; degenerate cells are skipped."""
import unittest

import shaftradiosity
from vtkmodules.vtkCommonDataModel import vtkPolyData

from srtesting import ErrorCounter, cube, polydata

QUAD = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)]
FACING = [(0, 0, 1), (0, 1, 1), (1, 1, 1), (1, 0, 1)]  # faces -z, towards QUAD


def two_quads(emission, reflectance, points=None):
    pts = list(points or (QUAD + FACING))
    return polydata(pts, polys=[[0, 1, 2, 3], [4, 5, 6, 7]],
                    emission=emission, reflectance=reflectance)


class TestBadInput(unittest.TestCase):
    def run_filter(self, data):
        f = shaftradiosity.vtkShaftRadiosityFilter()
        f.SetInputData(data)
        errors = ErrorCounter(f)
        f.Update()
        return f, errors

    def assert_rejected(self, data, what):
        f, errors = self.run_filter(data)
        self.assertGreaterEqual(errors.count, 1, what + ": no error event")
        self.assertEqual(f.GetOutput(0).GetNumberOfCells(), 0, what + ": output not empty")
        self.assertEqual(f.GetOutput(0).GetNumberOfPoints(), 0, what + ": output not empty")
        self.assertEqual(f.GetOutputDataObject(1).GetNumberOfRows(), 0, what + ": table not empty")
        return errors.messages

    def test_good_input_passes(self):
        # The reference the bad cases differ from: it must work.
        f, errors = self.run_filter(two_quads([(1,), (0,)], [(0.5,), (0.5,)]))
        self.assertEqual(errors.count, 0, errors.messages)
        self.assertEqual(f.GetOutput().GetNumberOfCells(), 2)

    def test_empty_input(self):
        self.assert_rejected(vtkPolyData(), "empty input")

    def test_no_polygons(self):
        data = polydata(QUAD, lines=[[0, 1], [1, 2]], emission=[(1,), (1,)],
                        reflectance=[(0.5,), (0.5,)])
        self.assert_rejected(data, "only lines")

    def test_nan_point(self):
        pts = QUAD + FACING
        pts[5] = (0, float("nan"), 1)
        self.assert_rejected(two_quads([(1,), (0,)], [(0.5,), (0.5,)], pts), "NaN point")

    def test_inf_point(self):
        pts = QUAD + FACING
        pts[2] = (float("inf"), 1, 0)
        self.assert_rejected(two_quads([(1,), (0,)], [(0.5,), (0.5,)], pts), "inf point")

    def test_reflectance_too_large(self):
        self.assert_rejected(two_quads([(1,), (0,)], [(0.5,), (1.2,)]), "reflectance 1.2")

    def test_reflectance_one(self):
        self.assert_rejected(two_quads([(1,), (0,)], [(1.0,), (0.5,)]), "reflectance 1")

    def test_negative_emission(self):
        self.assert_rejected(two_quads([(1,), (-0.1,)], [(0.5,), (0.5,)]), "negative emission")

    def test_two_component_emission(self):
        self.assert_rejected(two_quads([(1, 1), (0, 0)], [(0.5,), (0.5,)]), "2 components")

    def test_two_component_reflectance(self):
        self.assert_rejected(two_quads([(1,), (0,)], [(0.5, 0.5), (0.5, 0.5)]),
                             "2-component reflectance")

    def test_nothing_emits(self):
        self.assert_rejected(two_quads([(0,), (0,)], [(0.5,), (0.5,)]), "zero emission")

    def test_no_emission_array(self):
        self.assert_rejected(two_quads(None, [(0.5,), (0.5,)]), "no emission array")

    def test_grey_reflectance_broadcast_to_rgb(self):
        f, errors = self.run_filter(two_quads([(1, 2, 3), (0, 0, 0)], [(0.5,), (0.5,)]))
        self.assertEqual(errors.count, 0, errors.messages)
        self.assertEqual(
            f.GetOutput().GetCellData().GetArray("Radiosity").GetNumberOfComponents(), 3)

    def test_degenerate_cells_skipped(self):
        points, polys, _ = cube(2)
        n = len(points)
        points = points + [(0.2, 0.2, 0.2), (0.4, 0.4, 0.4), (0.6, 0.6, 0.6)]
        polys = polys + [[n, n + 1, n + 2],  # collinear: zero area
                         [0, 1]]             # two points
        cells = len(polys)
        data = polydata(points, polys=polys, emission=[(1,)] * cells,
                        reflectance=[(0.5,)] * cells)
        f, errors = self.run_filter(data)
        self.assertEqual(errors.count, 0, errors.messages)
        out = f.GetOutput()
        self.assertEqual(out.GetNumberOfCells(), cells)
        fd = out.GetFieldData()
        self.assertEqual(fd.GetArray("SkippedCells").GetValue(0), 2)
        self.assertEqual(fd.GetArray("SkippedZeroArea").GetValue(0), 1)
        self.assertEqual(fd.GetArray("SkippedTooFewPoints").GetValue(0), 1)
        b = out.GetCellData().GetArray("Radiosity")
        self.assertEqual(b.GetValue(cells - 1), 0.0)
        self.assertEqual(b.GetValue(cells - 2), 0.0)
        self.assertGreater(b.GetValue(0), 0.0)


if __name__ == "__main__":
    unittest.main()
