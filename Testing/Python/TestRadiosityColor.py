"""The display colours of the radiosity filter: RadiosityColor (unsigned char RGB, point
and cell data, the point array the active scalars) is the radiosity times the exposure,
clamped, gamma 2.2; the automatic exposure puts the brightest non-emitting patch at
white and is reported in field data; the Cornell box's OpenSide turns the box without
changing its light."""
import unittest

import shaftradiosity

from srtesting import ErrorCounter


def lit_box(exposure=None, open_side=0, subdivisions=2):
    box = shaftradiosity.vtkCornellBoxSource()
    box.SetSubdivisions(subdivisions)
    box.SetOpenSide(open_side)
    f = shaftradiosity.vtkShaftRadiosityFilter()
    f.SetInputConnection(box.GetOutputPort())
    f.SetReceiverSamples(1)
    if exposure is not None:
        f.SetExposure(exposure)
    errors = ErrorCounter(f)
    f.Update()
    assert errors.count == 0, errors.messages
    return box.GetOutput(), f.GetOutput()


def expected_byte(b, exposure):
    v = min(max(exposure * b, 0.0), 1.0)
    return round(255 * v ** (1 / 2.2))


class TestRadiosityColor(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.box, cls.out = lit_box()

    def test_arrays(self):
        for data in (self.out.GetPointData(), self.out.GetCellData()):
            c = data.GetArray("RadiosityColor")
            self.assertIsNotNone(c)
            self.assertEqual(c.GetDataTypeAsString(), "unsigned char")
            self.assertEqual(c.GetNumberOfComponents(), 3)
            self.assertEqual(c.GetNumberOfTuples(), data.GetArray("Radiosity").GetNumberOfTuples())
        self.assertEqual(self.out.GetPointData().GetScalars().GetName(), "RadiosityColor")

    def test_automatic_exposure(self):
        cd = self.out.GetCellData()
        b, e = cd.GetArray("Radiosity"), cd.GetArray("Emission")
        brightest = max(max(b.GetTuple3(i)) for i in range(b.GetNumberOfTuples())
                        if max(e.GetTuple3(i)) == 0)
        exposure = self.out.GetFieldData().GetArray("Exposure").GetValue(0)
        self.assertAlmostEqual(exposure, 1 / brightest, delta=1e-12 * exposure)
        colour = cd.GetArray("RadiosityColor")
        whites = 0
        for i in range(b.GetNumberOfTuples()):
            for c in range(3):
                self.assertEqual(colour.GetComponent(i, c), expected_byte(b.GetComponent(i, c), exposure))
                whites += colour.GetComponent(i, c) == 255 and max(e.GetTuple3(i)) == 0
        self.assertGreaterEqual(whites, 1, "the brightest non-emitting patch is white")

    def test_manual_exposure(self):
        _, out = lit_box(exposure=2.0)
        self.assertEqual(out.GetFieldData().GetArray("Exposure").GetValue(0), 2.0)
        for data in (out.GetPointData(), out.GetCellData()):
            b, colour = data.GetArray("Radiosity"), data.GetArray("RadiosityColor")
            for i in range(b.GetNumberOfTuples()):
                for c in range(3):
                    self.assertEqual(colour.GetComponent(i, c), expected_byte(b.GetComponent(i, c), 2.0))

    def test_exposure_change_recolours_without_solving(self):
        box = shaftradiosity.vtkCornellBoxSource()
        box.SetSubdivisions(2)
        f = shaftradiosity.vtkShaftRadiosityFilter()
        f.SetInputConnection(box.GetOutputPort())
        f.SetReceiverSamples(1)
        f.Update()
        seconds = lambda: f.GetOutput().GetFieldData().GetArray("SolveSeconds").GetValue(0)
        first = seconds()
        f.SetExposure(3.0)
        f.Update()
        # The same solve (its own time is reported), re-coloured with the new exposure.
        self.assertEqual(seconds(), first)
        self.assertEqual(f.GetOutput().GetFieldData().GetArray("Exposure").GetValue(0), 3.0)
        self.assertGreater(f.GetOutputDataObject(1).GetNumberOfRows(), 0, "history kept")
        _, fresh = lit_box(exposure=3.0)
        for data, ref in ((f.GetOutput().GetCellData(), fresh.GetCellData()),
                          (f.GetOutput().GetPointData(), fresh.GetPointData())):
            a, b = data.GetArray("RadiosityColor"), ref.GetArray("RadiosityColor")
            for i in range(a.GetNumberOfTuples()):
                self.assertEqual(a.GetTuple3(i), b.GetTuple3(i))
        self.assertEqual(f.GetOutput().GetPointData().GetScalars().GetName(), "RadiosityColor")
        f.SetExposure(0.0)  # back to automatic, still no solve
        f.Update()
        self.assertEqual(seconds(), first)
        self.assertEqual(f.GetOutput().GetFieldData().GetArray("Exposure").GetValue(0),
                         self.out.GetFieldData().GetArray("Exposure").GetValue(0))
        # Anything else solves again: another property, or a changed input.
        f.SetTargetError(0.01)
        f.Update()
        second = seconds()
        self.assertNotEqual(second, first)
        box.SetSubdivisions(1)
        f.Update()
        self.assertNotEqual(seconds(), second)
        self.assertEqual(f.GetOutput().GetNumberOfCells(), box.GetOutput().GetNumberOfCells())

    def test_exposure_clamped(self):
        f = shaftradiosity.vtkShaftRadiosityFilter()
        f.SetExposure(-1)
        self.assertEqual(f.GetExposure(), 0.0)
        f.SetExposure(float("nan"))
        self.assertEqual(f.GetExposure(), 0.0)
        f.SetExposure(1e300)
        self.assertEqual(f.GetExposure(), f.GetExposureMaxValue())
        self.assertEqual(f.GetExposureMinValue(), 0.0)

    def test_open_side_turns_the_box_not_the_light(self):
        box, out = lit_box(open_side=1)
        self.assertEqual(box.GetNumberOfCells(), self.box.GetNumberOfCells())
        for k in range(6):
            self.assertAlmostEqual(box.GetBounds()[k], self.box.GetBounds()[k], delta=1e-9)
        # Every point (x, y, z) went to (x0 + x1 - x, y, z0 + z1 - z).
        x0, x1, _, _, z0, z1 = self.box.GetBounds()
        for i in range(0, box.GetNumberOfPoints(), 7):
            p, q = self.box.GetPoint(i), box.GetPoint(i)
            self.assertAlmostEqual(q[0], x0 + x1 - p[0], delta=1e-9)
            self.assertEqual(q[1], p[1])
            self.assertAlmostEqual(q[2], z0 + z1 - p[2], delta=1e-9)
        # A rotation: the same light on every patch (to the adaptive integration's error).
        b0, b1 = self.out.GetCellData().GetArray("Radiosity"), out.GetCellData().GetArray("Radiosity")
        for i in range(b0.GetNumberOfTuples()):
            for c in range(3):
                self.assertAlmostEqual(b1.GetComponent(i, c), b0.GetComponent(i, c),
                                       delta=1e-3 * b0.GetComponent(i, c) + 1e-12)
        # The cluttered room is closed: never turned.
        room = shaftradiosity.vtkCornellBoxSource()
        room.SetSceneToClutteredRoom()
        room.SetBoxes(3)
        room.Update()
        turned = shaftradiosity.vtkCornellBoxSource()
        turned.SetSceneToClutteredRoom()
        turned.SetBoxes(3)
        turned.SetOpenSide(1)
        turned.Update()
        self.assertEqual(room.GetOutput().GetPoint(5), turned.GetOutput().GetPoint(5))


if __name__ == "__main__":
    unittest.main()
