"""White furnace: a closed cube, uniform emission E and reflectance rho, has radiosity
E / (1 - rho) everywhere (the light has nowhere to go). Through the filter, every
solver and visibility mode, within 0.5% on every cell."""
import unittest

import shaftradiosity

from srtesting import ErrorCounter, cube, polydata

E, RHO = 2.0, 0.6
EXPECTED = E / (1 - RHO)


def furnace(n=3, channels=1):
    points, polys, _ = cube(n)
    e = [(E,) * channels] * len(polys)
    r = [(RHO,) * channels] * len(polys)
    return polydata(points, polys=polys, emission=e, reflectance=r)


class TestWhiteFurnace(unittest.TestCase):
    def check(self, data, **options):
        f = shaftradiosity.vtkShaftRadiosityFilter()
        f.SetInputData(data)
        f.SetConvergenceTolerance(1e-6)
        for name, value in options.items():
            getattr(f, "Set" + name)(value)
        errors = ErrorCounter(f)
        f.Update()
        self.assertEqual(errors.count, 0, errors.messages)
        out = f.GetOutput()
        for data_set in (out.GetCellData(), out.GetPointData()):
            b = data_set.GetArray("Radiosity")
            self.assertIsNotNone(b)
            for i in range(b.GetNumberOfValues()):
                self.assertAlmostEqual(b.GetValue(i), EXPECTED, delta=0.005 * EXPECTED,
                                       msg="value %d with %s" % (i, options))
        return out

    def test_progressive_shaft(self):
        self.check(furnace())

    def test_gathering(self):
        self.check(furnace(), Solver=1)

    def test_visibility_modes(self):
        for mode in (0, 1, 2):
            self.check(furnace(2), VisibilityMode=mode)

    def test_rgb(self):
        out = self.check(furnace(2, channels=3))
        self.assertEqual(out.GetCellData().GetArray("Radiosity").GetNumberOfComponents(), 3)

    def test_default_reflectance(self):
        points, polys, _ = cube(2)
        data = polydata(points, polys=polys, emission=[(E,)] * len(polys))
        self.check(data, DefaultReflectance=RHO)

    def test_threads_do_not_change_the_answer(self):
        a = self.check(furnace(2), NumberOfThreads=1).GetCellData().GetArray("Radiosity")
        b = self.check(furnace(2), NumberOfThreads=2).GetCellData().GetArray("Radiosity")
        for i in range(a.GetNumberOfValues()):
            self.assertEqual(a.GetValue(i), b.GetValue(i))


if __name__ == "__main__":
    unittest.main()
