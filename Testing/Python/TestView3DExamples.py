"""View3D's example problems as a user runs them: our own .vs3 files of the same
geometries (Testing/Data/View3D: unit_cube, squares_with_blocker, and l_room and
l_room_blast, Pinney & Bean's test 4 room in F 3 and F 3a), read by vtkView3DReader and
written by vtkShaftRadiosityFilter's FormFactorFileName, against references that share no
code with the engine (viewfactor_references.py: closed forms, and quadrature to rounding
where a pair is partly hidden).

At TargetError 1e-7 the solver reports every row's error (the row table's row_sum_error,
the sum of its factors' error estimates) below 1e-5 (3.3e-6 at most; at 1e-6 the room's
rows reach 1.3e-5), so 1e-5 is the tolerance the solver's own estimates justify for
every factor; the true errors are at most 5e-8 here. Beside that: each row's true error (the sum over the row of |F - F_ref|)
within its reported error, an enclosure's rows summing to 1 within it, reciprocity to
float rounding, and the combined floor and ceiling rows (cmb) the area-weighted sums of
their parts, as View3D combines them."""
import csv
import os
import unittest

import numpy as np
import scipy.io

import shaftradiosity
import viewfactor_references as ref
from srtesting import SOURCE_DIR, ErrorCounter, temporary_folder

DATA = os.path.join(SOURCE_DIR, "Testing", "Data", "View3D")
TARGET_ERROR = 1e-7
TOLERANCE = 1e-5


def read(name, drop_combine=False):
    reader = shaftradiosity.vtkView3DReader()
    reader.SetFileName(os.path.join(DATA, name))
    errors = ErrorCounter(reader)
    reader.Update()
    assert errors.count == 0, errors.messages
    mesh = reader.GetOutput()
    if drop_combine:
        mesh.GetCellData().RemoveArray("Combine")
    return mesh


def export(test, mesh, folder, name):
    """The view factors the filter writes for `mesh`: (F, areas, reported row errors)."""
    path = os.path.join(folder, name + ".mtx")
    lit = shaftradiosity.vtkShaftRadiosityFilter()
    lit.SetInputData(mesh)
    lit.SetTargetError(TARGET_ERROR)
    lit.SetFormFactorFileName(path)
    errors = ErrorCounter(lit)
    lit.Update()
    test.assertEqual(errors.count, 0, errors.messages)
    test.assertEqual(lit.GetModeUsed(), lit.MODE_VIEW_FACTORS)
    with open(path + ".rows.csv") as f:
        rows = list(csv.DictReader(f))
    F = scipy.io.mmread(path).toarray()
    area = np.array([float(r["area"]) for r in rows])
    reported = np.array([float(r["row_sum_error"]) for r in rows])
    return F, area, reported


class TestView3DExamples(unittest.TestCase):
    def check(self, F, area, reported, want, want_area, enclosure):
        n = len(want)
        self.assertEqual(F.shape, (n, n))
        np.testing.assert_allclose(area, want_area, rtol=1e-12)
        # What the solver claims: every row's error within the tolerance.
        self.assertTrue((reported >= 0).all() and reported.max() < TOLERANCE, reported)
        true = abs(F - want)
        self.assertLess(true.max(), TOLERANCE, "worst factor off by %.3g" % true.max())
        # And the claim holds: each row's true error within its reported error.
        row_error = true.sum(axis=1)
        self.assertTrue((row_error <= reported).all(),
                        "true row errors %s, reported %s" % (row_error, reported))
        if enclosure:
            self.assertTrue((abs(F.sum(axis=1) - 1) <= reported).all(), F.sum(axis=1) - 1)
        af = area[:, None] * F
        self.assertLess(abs(af - af.T).max(), 1e-7 * af.max())
        return true.max()

    def test_references_are_sound(self):
        """The references' own checks: the closed forms against plain quadrature and the
        published cube values, the room's quadrature at two orders, its rows against 1."""
        worst = ref.self_check()
        self.assertLess(worst.pop("published cube"), 5e-10)  # 9 published digits
        for what, value in worst.items():
            self.assertLess(value, 1e-12, what)

    def test_unit_cube(self):
        F, area = ref.unit_cube()
        # The references reproduce the published values (View3D's manual, Hottel's
        # equation for the opposite face and the enclosure's rule for the others).
        self.assertAlmostEqual(F[0, 3], 0.199824896, delta=5e-10)
        self.assertAlmostEqual(F[0, 1], 0.200043776, delta=5e-10)
        with temporary_folder("v3d-cube-") as folder:
            got = export(self, read("unit_cube.vs3"), folder, "cube")
        self.check(*got, F, area, enclosure=True)

    def test_squares_with_blocker(self):
        F, area = ref.square_obstruction()
        with temporary_folder("v3d-squares-") as folder:
            got = export(self, read("squares_with_blocker.vs3"), folder, "squares")
        self.check(*got, F, area, enclosure=False)

    def test_l_room(self):
        F, area = ref.pinney_bean()
        with temporary_folder("v3d-l-room-") as folder:
            got = export(self, read("l_room.vs3"), folder, "room")
        self.check(*got, F, area, enclosure=True)

    def test_l_room_blast_format_is_the_same_room(self):
        """F 3a gives the polygons of F 3, corner for corner: the same factors, bit for bit."""
        with temporary_folder("v3d-l-room-blast-") as folder:
            vertex = export(self, read("l_room.vs3"), folder, "vertex")
            blast = export(self, read("l_room_blast.vs3"), folder, "blast")
        for a, b in zip(vertex, blast):
            np.testing.assert_array_equal(a, b)

    def test_combined_rows_are_area_weighted(self):
        """Without the Combine array the export has the file's 12 surfaces, each against
        the reference; with it, each combined row and column is View3D's sum of its
        parts, A_I F(I -> J) = sum of A_i F(i -> j) over the parts i of I and j of J."""
        F12, area12 = ref.pinney_bean(combined=False)
        with temporary_folder("v3d-l-room-parts-") as folder:
            parts = export(self, read("l_room.vs3", drop_combine=True), folder, "parts")
            whole = export(self, read("l_room.vs3"), folder, "whole")
        self.check(*parts, F12, area12, enclosure=True)
        surface = [ref.PINNEY_BEAN_COMBINED[k] for k in range(1, 13)]
        F8, area8 = ref.combine(surface, parts[1], parts[0], 8)
        np.testing.assert_allclose(area8, whole[1], rtol=1e-12)
        np.testing.assert_allclose(whole[0], F8, rtol=0, atol=1e-7)
        # The combined rows' reported errors: the parts' A e, added, over the area.
        ae = np.zeros(8)
        for k, s in enumerate(surface):
            ae[s - 1] += parts[1][k] * parts[2][k]
        np.testing.assert_allclose(whole[2], ae / area8, rtol=1e-6)


if __name__ == "__main__":
    unittest.main()
