"""The thermal and view-factor modes through the filter: a closed cube of gray walls
against the enclosure method on closed-form view factors, plates under a sky, a
geometry-only model's view factors written and read back, and bad thermal input."""
import os
import unittest

import numpy
import scipy.io

import shaftradiosity
from vtkmodules.vtkCommonCore import vtkDoubleArray

from srtesting import (ErrorCounter, cube, parallel_rectangles, perpendicular_rectangles,
                       polydata, temporary_folder)

SIGMA = 5.670374419e-8


def cell_values(name, values):
    a = vtkDoubleArray()
    a.SetName(name)
    for v in values:
        a.InsertNextValue(v)
    return a


def get(f, name):
    return f.GetOutput().GetFieldData().GetArray(name).GetTuple1(0)


def cells(f, name):
    a = f.GetOutput().GetCellData().GetArray(name)
    return numpy.array([a.GetTuple1(i) for i in range(a.GetNumberOfTuples())])


def thermal_filter(mesh, **properties):
    f = shaftradiosity.vtkShaftRadiosityFilter()
    f.SetInputData(mesh)
    f.SetSolverToGathering()
    f.SetTargetError(1e-5)
    for name, value in properties.items():
        getattr(f, "Set" + name)(value)
    return f


class Thermal(unittest.TestCase):
    def cube_mesh(self, kelvin=None, eps=None):
        points, polys, faces = cube(n=1)
        mesh = polydata(points, polys)
        if kelvin is not None:
            mesh.GetCellData().AddArray(cell_values("Temperature", kelvin))
            mesh.GetCellData().AddArray(cell_values("Emissivity", eps))
        return mesh, faces

    def cube_factors(self):
        # Faces in pairs across each axis: (0, 1), (2, 3), (4, 5).
        F = numpy.full((6, 6), perpendicular_rectangles(1, 1, 1))
        for i in range(6):
            F[i, i] = 0
            F[i, i ^ 1] = parallel_rectangles(1, 1, 1)
        return F

    def test_closed_cube_against_the_enclosure_method(self):
        kelvin = [300, 420, 350, 800, 290, 500]
        eps = [0.9, 0.3, 0.75, 0.5, 0.95, 0.2]
        mesh, _ = self.cube_mesh(kelvin, eps)
        f = thermal_filter(mesh)
        errors = ErrorCounter(f)
        f.Update()
        self.assertEqual(errors.count, 0, errors.messages)
        self.assertEqual(f.GetModeUsed(), f.MODE_THERMAL)
        F = self.cube_factors()
        E = numpy.array([e * SIGMA * t ** 4 for t, e in zip(kelvin, eps)])
        rho = 1 - numpy.array(eps)
        B = numpy.linalg.solve(numpy.eye(6) - rho[:, None] * F, E)
        q = B - F @ B
        scale = SIGMA * 800 ** 4
        numpy.testing.assert_allclose(cells(f, "NetHeatFlux"), q, rtol=0, atol=1e-4 * scale)
        numpy.testing.assert_allclose(cells(f, "Radiosity"), B, rtol=0, atol=1e-4 * scale)
        self.assertAlmostEqual(get(f, "TotalEmittedPower"), E.sum(), delta=1e-9 * E.sum())
        # Closed: the fluxes sum to zero within the rows' closure and the residual.
        self.assertLessEqual(abs(get(f, "NetHeatFlow")),
                             get(f, "ClosurePower") + get(f, "ResidualPower") + 1e-12 * E.sum())
        numpy.testing.assert_allclose(cells(f, "SkyViewFactor"), 0, atol=1e-5)

    def test_length_scale_scales_the_powers(self):
        mesh, _ = self.cube_mesh([300, 420, 350, 800, 290, 500], [0.9, 0.3, 0.75, 0.5, 0.95, 0.2])
        metres = thermal_filter(mesh)
        centimetres = thermal_filter(mesh, LengthScale=0.01)
        metres.Update()
        centimetres.Update()
        self.assertAlmostEqual(get(centimetres, "TotalEmittedPower"),
                               1e-4 * get(metres, "TotalEmittedPower"), delta=1e-12 * get(metres, "TotalEmittedPower"))
        numpy.testing.assert_array_equal(cells(centimetres, "NetHeatFlux"), cells(metres, "NetHeatFlux"))

    def test_plates_under_a_sky(self):
        # Two 2 x 1 plates 0.7 apart, the rest of each hemisphere a sky at 250 K.
        points = [(0, 0, 0), (2, 0, 0), (2, 1, 0), (0, 1, 0), (0, 0, 0.7), (0, 1, 0.7), (2, 1, 0.7), (2, 0, 0.7)]
        mesh = polydata(points, [[0, 1, 2, 3], [4, 5, 6, 7]])
        mesh.GetCellData().AddArray(cell_values("Temperature", [600, 310]))
        mesh.GetCellData().AddArray(cell_values("Emissivity", [0.8, 0.4]))
        f = thermal_filter(mesh, SkyTemperature=250.0)
        errors = ErrorCounter(f)
        f.Update()
        self.assertEqual(errors.count, 0, errors.messages)
        p = parallel_rectangles(2, 1, 0.7)
        S = SIGMA * 250 ** 4
        F = numpy.array([[0, p], [p, 0]])
        E = numpy.array([0.8 * SIGMA * 600 ** 4, 0.4 * SIGMA * 310 ** 4])
        rho = numpy.array([0.2, 0.6])
        B = numpy.linalg.solve(numpy.eye(2) - rho[:, None] * F, E + rho * (1 - p) * S)
        q = B - (F @ B + (1 - p) * S)
        numpy.testing.assert_allclose(cells(f, "NetHeatFlux"), q, rtol=0, atol=1e-4 * SIGMA * 600 ** 4)
        numpy.testing.assert_allclose(cells(f, "SkyViewFactor"), 1 - p, atol=1e-6)
        # A sky needs every row sum first: progressive refinement refuses it.
        f.SetSolverToProgressiveRefinement()
        errors = ErrorCounter(f)
        f.Update()
        self.assertEqual(f.GetOutput().GetNumberOfCells(), 0)
        self.assertTrue(any("Gathering" in m for m in errors.messages), errors.messages)

    def test_view_factors_of_a_geometry_only_model(self):
        mesh, _ = self.cube_mesh()
        with temporary_folder("view-factors-") as folder:
            path = os.path.join(folder, "cube.mtx")
            f = thermal_filter(mesh, FormFactorFileName=path)
            errors = ErrorCounter(f)
            f.Update()
            self.assertEqual(errors.count, 0, errors.messages)
            self.assertEqual(f.GetModeUsed(), f.MODE_VIEW_FACTORS)
            numpy.testing.assert_allclose(scipy.io.mmread(path).toarray(), self.cube_factors(), atol=1e-6)
        # Every patch emits 1 and reflects nothing: its irradiance is its row sum.
        numpy.testing.assert_allclose(cells(f, "Irradiance"), cells(f, "FormFactorRowSum"), atol=1e-12)
        # Without a file to write, a model with no radiometry is still refused.
        bare = thermal_filter(mesh)
        errors = ErrorCounter(bare)
        bare.Update()
        self.assertGreater(errors.count, 0)
        self.assertEqual(bare.GetOutput().GetNumberOfCells(), 0)

    def test_new_temperatures_reuse_the_view_factors(self):
        # A temperature change alone re-solves from the kept view factors: the same answer
        # as a fresh filter, no pair integrated again.
        mesh, _ = self.cube_mesh([300, 420, 350, 800, 290, 500], [0.9, 0.3, 0.75, 0.5, 0.95, 0.2])
        f = thermal_filter(mesh)
        f.Update()
        self.assertEqual(get(f, "FormFactorsReused"), 0)
        mesh.GetCellData().GetArray("Temperature").SetValue(3, 1100.0)
        mesh.Modified()
        f.Update()
        self.assertEqual(get(f, "FormFactorsReused"), 1)
        self.assertEqual(get(f, "ContourPairs"), 0)
        fresh = thermal_filter(mesh)
        fresh.Update()
        self.assertEqual(get(fresh, "FormFactorsReused"), 0)
        numpy.testing.assert_array_equal(cells(f, "NetHeatFlux"), cells(fresh, "NetHeatFlux"))
        # Moved geometry computes them again.
        mesh.GetPoints().SetPoint(0, (0.0, 0.0, -0.1))
        mesh.Modified()
        f.Update()
        self.assertEqual(get(f, "FormFactorsReused"), 0)

    def test_view_factors_read_back_from_their_file(self):
        # Written once, read back in a later solve with new temperatures: no pair
        # integrated, the answer of a fresh solve to the file's float precision; a file
        # of another mesh is refused, naming what differs.
        kelvin = [300, 420, 350, 800, 290, 500]
        eps = [0.9, 0.3, 0.75, 0.5, 0.95, 0.2]
        mesh, _ = self.cube_mesh(kelvin, eps)
        with temporary_folder("factors-back-") as folder:
            path = os.path.join(folder, "cube.mtx")
            first = thermal_filter(mesh, FormFactorFileName=path)
            first.Update()
            warmer, _ = self.cube_mesh([300, 420, 350, 1100, 290, 500], eps)
            fresh = thermal_filter(warmer)
            fresh.Update()
            again = thermal_filter(warmer, FormFactorInputFileName=path)
            errors = ErrorCounter(again)
            again.Update()
            self.assertEqual(errors.count, 0, errors.messages)
            self.assertEqual(get(again, "FormFactorsReused"), 1)
            self.assertEqual(get(again, "ContourPairs"), 0)
            scale = SIGMA * 1100 ** 4
            numpy.testing.assert_allclose(cells(again, "NetHeatFlux"), cells(fresh, "NetHeatFlux"),
                                          rtol=0, atol=1e-6 * scale)
            other, _ = self.cube_mesh(kelvin, eps)
            other.GetPoints().SetPoint(0, (0.0, 0.0, -0.5))
            wrong = thermal_filter(other, FormFactorInputFileName=path)
            errors = ErrorCounter(wrong)
            wrong.Update()
            self.assertEqual(wrong.GetOutput().GetNumberOfCells(), 0)
            self.assertTrue(any("another mesh" in m for m in errors.messages), errors.messages)

    def test_bad_thermal_input_is_named(self):
        mesh, _ = self.cube_mesh([300] * 6, [0.5, 0.5, 0.0, 0.5, 0.5, 0.5])
        f = thermal_filter(mesh)
        errors = ErrorCounter(f)
        f.Update()
        self.assertEqual(f.GetOutput().GetNumberOfCells(), 0)
        self.assertTrue(any("emissivity of cell 2" in m for m in errors.messages), errors.messages)
        mesh, _ = self.cube_mesh()
        f = thermal_filter(mesh, Mode=2)
        errors = ErrorCounter(f)
        f.Update()
        self.assertEqual(f.GetOutput().GetNumberOfCells(), 0)
        self.assertTrue(any("Temperature" in m for m in errors.messages), errors.messages)


if __name__ == "__main__":
    unittest.main()
