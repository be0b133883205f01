"""Bad input: an error event, empty outputs, no crash; degenerate cells are skipped.
Every input array of every filter: too few tuples, wrong component counts, non-numeric
types; point ids out of range on all three filters."""
import unittest

import shaftradiosity
from vtkmodules.vtkCommonCore import (vtkDoubleArray, vtkIntArray, vtkStringArray,
                                      vtkUnsignedCharArray)
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData

from srtesting import ErrorCounter, WarningCounter, cube, polydata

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


    def assert_voxelizes(self, data):
        """The occupancy filter takes `data` without an error and outputs voxels."""
        o = shaftradiosity.vtkOccupancyGridFilter()
        o.SetInputData(data)
        o.SetVoxelSize(0.25)
        errors = ErrorCounter(o)
        o.Update()
        self.assertEqual(errors.count, 0, errors.messages)
        self.assertGreater(o.GetOutput().GetNumberOfPoints(), 0)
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

    # --- Arrays that do not fit the mesh ----------------------------------------------
    def cube_with(self, emission=None, reflectance=None):
        """The 24-cell cube with the given cell arrays (vtkAbstractArray or None)."""
        points, polys, _ = cube(2)
        data = polydata(points, polys=polys)
        for name, array in (("Emission", emission), ("Reflectance", reflectance)):
            if array is not None:
                array.SetName(name)
                data.GetCellData().AddArray(array)
        return data

    @staticmethod
    def doubles(tuples, components=1, value=0.5):
        a = vtkDoubleArray()
        a.SetNumberOfComponents(components)
        a.SetNumberOfTuples(tuples)
        a.Fill(value)
        return a

    def test_short_emission_array(self):
        # 4 tuples on a mesh of more cells must not be read past.
        messages = self.assert_rejected(self.cube_with(self.doubles(4, value=1.0)),
                                        "4-tuple emission")
        self.assertTrue(any("4 tuples" in m for m in messages), messages)

    def test_empty_emission_array(self):
        self.assert_rejected(self.cube_with(self.doubles(0, value=1.0)), "0-tuple emission")

    def test_short_rgb_emission_array(self):
        self.assert_rejected(self.cube_with(self.doubles(23, 3, 1.0)), "23-tuple RGB emission")

    def test_short_reflectance_array(self):
        self.assert_rejected(self.cube_with(self.doubles(24, value=1.0), self.doubles(5)),
                             "5-tuple reflectance")

    def test_long_arrays_are_fine(self):
        # More tuples than cells reads nothing out of bounds: accepted.
        f, errors = self.run_filter(self.cube_with(self.doubles(30, value=1.0),
                                                   self.doubles(30)))
        self.assertEqual(errors.count, 0, errors.messages)
        self.assertEqual(f.GetOutput().GetNumberOfCells(), 24)

    def test_wrong_component_counts(self):
        for n in (2, 4, 9):
            with self.subTest(components=n):
                self.assert_rejected(self.cube_with(self.doubles(24, n, 1.0)),
                                     "%d-component emission" % n)
                self.assert_rejected(self.cube_with(self.doubles(24, value=1.0),
                                                    self.doubles(24, n)),
                                     "%d-component reflectance" % n)

    def test_string_arrays(self):
        text = vtkStringArray()
        text.SetNumberOfTuples(24)
        for i in range(24):
            text.SetValue(i, "1")
        messages = self.assert_rejected(self.cube_with(text), "string emission")
        self.assertTrue(any("not a numeric array" in m for m in messages), messages)
        text2 = vtkStringArray()
        text2.SetNumberOfTuples(24)
        self.assert_rejected(self.cube_with(self.doubles(24, value=1.0), text2),
                             "string reflectance")

    def test_integer_arrays_are_numbers(self):
        e = vtkIntArray()
        e.SetNumberOfTuples(24)
        e.Fill(1)
        r = vtkUnsignedCharArray()
        r.SetNumberOfTuples(24)
        r.Fill(0)
        f, errors = self.run_filter(self.cube_with(e, r))
        self.assertEqual(errors.count, 0, errors.messages)
        self.assertEqual(f.GetOutput().GetNumberOfCells(), 24)

    def test_nan_and_inf_values(self):
        for value in (float("nan"), float("inf"), -float("inf"), 1e308 * 10):
            with self.subTest(value=value):
                self.assert_rejected(self.cube_with(self.doubles(24, value=value)),
                                     "emission %r" % value)
                self.assert_rejected(self.cube_with(self.doubles(24, value=1.0),
                                                    self.doubles(24, value=value)),
                                     "reflectance %r" % value)

    # --- Point ids out of range: every filter -----------------------------------------
    @staticmethod
    def bad_point_id(point_id):
        data = two_quads([(1,), (0,)], [(0.5,), (0.5,)])
        polys = vtkCellArray()
        polys.InsertNextCell(4, [0, 1, 2, 3])
        polys.InsertNextCell(4, [4, 5, point_id, 7])
        data.SetPolys(polys)
        return data

    def test_point_id_out_of_range(self):
        for pid in (8, 1000000, -1):
            with self.subTest(point_id=pid):
                self.assert_rejected(self.bad_point_id(pid), "point id %d" % pid)

                g = shaftradiosity.vtkShaftGeometryFilter()
                g.SetInputData(self.bad_point_id(pid))
                g.SetEmitterId(0)
                g.SetReceiverId(1)
                errors = ErrorCounter(g)
                g.Update()
                self.assertGreaterEqual(errors.count, 1)
                self.assertEqual(g.GetOutput(0).GetNumberOfCells(), 0)
                self.assertEqual(g.GetOutput(1).GetNumberOfCells(), 0)

                o = shaftradiosity.vtkOccupancyGridFilter()
                o.SetInputData(self.bad_point_id(pid))
                o.SetVoxelSize(0.25)
                o.SetShaftEmitterId(0)
                o.SetShaftReceiverId(1)
                errors = ErrorCounter(o)
                o.Update()
                self.assertGreaterEqual(errors.count, 1)
                self.assertEqual(o.GetOutput().GetNumberOfPoints(), 0)

    def test_other_filters_ignore_radiometry(self):
        # The geometry and occupancy filters read no arrays: bad ones change nothing.
        data = self.cube_with(vtkStringArray(), self.doubles(3, 7))
        g = shaftradiosity.vtkShaftGeometryFilter()
        g.SetInputData(data)
        g.SetEmitterId(0)
        g.SetReceiverId(5)
        errors = ErrorCounter(g)
        g.Update()
        self.assertEqual(errors.count, 0, errors.messages)
        self.assert_voxelizes(data)

    # --- Memory budget ----------------------------------------------------------------
    def test_memory_budget_refuses(self):
        # A budget far below what the scene needs: a clear error, empty outputs, no
        # attempt to allocate.
        points, polys, _ = cube(4)
        data = polydata(points, polys=polys, emission=[(1,)] * len(polys),
                        reflectance=[(0.5,)] * len(polys))
        f = shaftradiosity.vtkShaftRadiosityFilter()
        f.SetMemoryBudget(0.01)  # MiB
        f.SetInputData(data)
        errors = ErrorCounter(f)
        f.Update()
        self.assertGreaterEqual(errors.count, 1)
        self.assertTrue(any("memory budget" in m for m in errors.messages), errors.messages)
        self.assertEqual(f.GetOutput(0).GetNumberOfCells(), 0)
        self.assertEqual(f.GetOutputDataObject(1).GetNumberOfRows(), 0)

    def test_memory_budget_gathering_falls_back(self):
        # 96 patches: the stored matrix needs 72 KiB; a 1.1 MiB budget leaves less than
        # that after the per-patch state, so Gathering falls back to progressive
        # refinement and says so; Automatic does the same silently.
        points, polys, _ = cube(4)
        data = polydata(points, polys=polys, emission=[(1,)] * len(polys),
                        reflectance=[(0.5,)] * len(polys))
        for solver, warned in (("Gathering", True), ("Automatic", False)):
            with self.subTest(solver=solver):
                f = shaftradiosity.vtkShaftRadiosityFilter()
                getattr(f, "SetSolverTo" + solver)()
                f.SetNumberOfThreads(1)
                f.SetMemoryBudget(1.05)
                f.SetInputData(data)
                errors = ErrorCounter(f)
                warnings = WarningCounter(f)
                f.Update()
                self.assertEqual(errors.count, 0, errors.messages)
                used = f.GetOutput().GetFieldData().GetArray("SolverUsed").GetValue(0)
                self.assertEqual(used, f.SOLVER_PROGRESSIVE_REFINEMENT)
                self.assertEqual(any("progressive refinement instead" in m
                                     for m in warnings.messages), warned, warnings.messages)
                f2 = shaftradiosity.vtkShaftRadiosityFilter()
                getattr(f2, "SetSolverTo" + solver)()
                f2.SetInputData(data)
                f2.Update()
                self.assertEqual(
                    f2.GetOutput().GetFieldData().GetArray("SolverUsed").GetValue(0),
                    f.SOLVER_GATHERING)

    def test_occupancy_memory_budget(self):
        points, polys, _ = cube(2)
        o = shaftradiosity.vtkOccupancyGridFilter()
        o.SetInputData(polydata(points, polys=polys))
        o.SetVoxelSize(0.01)  # about 60000 voxels: about 3.7 MiB
        o.SetMemoryBudget(1.0)
        errors = ErrorCounter(o)
        o.Update()
        self.assertTrue(any("memory budget" in m for m in errors.messages), errors.messages)
        self.assertEqual(o.GetOutput().GetNumberOfPoints(), 0)
        o.SetMemoryBudget(0)  # automatic: fits
        o.Update()
        self.assertEqual(errors.count, 1, errors.messages)
        self.assertGreater(o.GetOutput().GetNumberOfPoints(), 0)

    # --- The cases of Testing/Fuzz/regressions, as plain tests ------------------------
    def test_occupancy_short_strips(self):
        # Strips of 0, 1 and 2 points: vtkTriangleStrip::DecomposeStrip reads past them.
        points, polys, _ = cube(2)
        data = polydata(points, polys=polys)
        strips = vtkCellArray()
        for ids in ([], [0], [0, 1], [0, 1, 2, 3]):
            strips.InsertNextCell(len(ids), ids)
        data.SetStrips(strips)
        self.assert_voxelizes(data)

    def test_occupancy_long_sliver(self):
        # A zero-area triangle 1e6 voxels long: an estimate from the area alone says 0
        # voxels, and OpenVDB works for minutes; refused at once.
        data = polydata([(0, 0, 0), (1, 0, 0), (0.5, 0, 0)], polys=[[0, 1, 2]])
        o = shaftradiosity.vtkOccupancyGridFilter()
        o.SetInputData(data)
        o.SetVoxelSize(1e-6)
        o.SetMaxVoxels(1000000)
        errors = ErrorCounter(o)
        o.Update()
        self.assertGreaterEqual(errors.count, 1)
        self.assertEqual(o.GetOutput().GetNumberOfPoints(), 0)


if __name__ == "__main__":
    unittest.main()
