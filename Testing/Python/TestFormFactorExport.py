"""The view-factor export of vtkShaftRadiosityFilter (FormFactorFileName), read back
independently: the Matrix Market file with scipy.io.mmread, the View3D text file by
plain parsing of its documented layout. Checked against closed forms (a 1 x 1 x 2 room,
one patch per face: perpendicular rectangles sharing an edge and parallel opposed
rectangles, Howell's catalogue as in /work/shared/reference/analytic.md, computed here
from the formulas), for reciprocity A_i F_ij = A_j F_ji, and for row sums against the
solve's own FormFactorRowSum cell data and ClosureError field data; the patch -> cell
map of the .mtx header against the output's cells; bad paths refused before the solve."""
import os
import subprocess
import sys
import textwrap
import unittest

import numpy
import scipy.io
import shaftradiosity
from vtkmodules.vtkCommonCore import vtkIdList

from srtesting import (ErrorCounter, cube, parallel_rectangles, perpendicular_rectangles,
                       polydata, temporary_folder)

# A child that writes the View3D file of room(3) (54 patches: about 30 KB) under a file
# size limit (SIGXFSZ ignored, so that write() fails with EFBIG as on a full disk).
CHILD = textwrap.dedent('''
    import resource, signal, sys
    sys.path.insert(0, sys.argv[3])
    import TestFormFactorExport as t
    path, limit = sys.argv[1], int(sys.argv[2])
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
    if limit > 0:
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))
    f, errors = t.solve(t.room(3)[0], path)
    print("errors", errors.count, "cells", f.GetOutput().GetNumberOfCells())
''')


# --- Reading the files back ---------------------------------------------------------------
def read_view3d(path):
    """View3D's text format 0 (savevf.c SaveF0): header line, areas, n rows, emissivities."""
    with open(path) as f:
        header = f.readline()
        numbers = f.read().split()
    program, version, fmt, encl, didemit, n = header.split()
    n = int(n)
    values = [float(x) for x in numbers]
    assert len(values) == n + n * n + n, (len(values), n)
    area = numpy.array(values[:n])
    F = numpy.array(values[n:n + n * n]).reshape(n, n)
    emissivity = numpy.array(values[n + n * n:])
    return dict(header=header, program=program, format=int(fmt), encl=int(encl),
                didemit=int(didemit), area=area, F=F, emissivity=emissivity)


def read_matrix_market(path):
    """scipy reads the matrix; the "% patch k cell area emissivity" comment lines the rest."""
    F = scipy.io.mmread(path).toarray()
    patches = []
    with open(path) as f:
        for line in f:
            if line.startswith("% patch "):
                k, cell, area, emissivity = line.split()[2:6]
                patches.append((int(k), int(cell), float(area), float(emissivity)))
            elif not line.startswith("%"):
                break
    return F, patches


# --- Scenes -------------------------------------------------------------------------------
def room(n, height=2.0, reflectance_of_face=lambda f: 0.5, extra=None):
    """The 1 x 1 x height room, n x n quads per face facing in, the top face (z = height)
    emitting; `extra`: (points, polys) appended (outward boxes)."""
    points, polys, faces = cube(n, inward=True)
    points = [(x, y, z * height) for (x, y, z) in points]
    emission = [(1.0,) if f == 1 else (0.0,) for f in faces]
    reflectance = [(reflectance_of_face(f),) for f in faces]
    if extra:
        base = len(points)
        points += extra[0]
        polys += [[base + i for i in p] for p in extra[1]]
        emission += [(0.0,)] * len(extra[1])
        reflectance += [(0.5,)] * len(extra[1])
    return polydata(points, polys, emission=emission, reflectance=reflectance), faces


def solve(pd, path=None, **options):
    f = shaftradiosity.vtkShaftRadiosityFilter()
    f.SetInputData(pd)
    if path:
        f.SetFormFactorFileName(path)
    for name, value in options.items():
        getattr(f, "Set" + name)(value)
    errors = ErrorCounter(f)
    f.Update()
    return f, errors


def field(out, name):
    return out.GetFieldData().GetArray(name).GetTuple1(0)


class TestFormFactorExport(unittest.TestCase):
    def test_closed_forms_check_themselves(self):
        # The formulas above against the tabulated values (analytic.md).
        self.assertAlmostEqual(parallel_rectangles(1, 1, 1), 0.1998249, places=6)
        self.assertAlmostEqual(parallel_rectangles(1, 1.5, 0.5), 0.4756, places=4)
        self.assertAlmostEqual(perpendicular_rectangles(1, 1, 1), 0.2000438, places=6)
        self.assertAlmostEqual(perpendicular_rectangles(1, 2, 1), 0.116426, places=6)
        self.assertAlmostEqual(perpendicular_rectangles(1, 1, 2), 0.232853, places=6)

    def test_room_against_closed_forms(self):
        # One patch per face of the 1 x 1 x 2 room: faces 0/1 the 1 x 1 floor and top,
        # 2..5 the 1 x 2 sides (cube's order: -z, +z, -x, +x, -y, +y).
        rho = lambda f: 0.1 + 0.1 * f
        pd, faces = room(1, reflectance_of_face=rho)
        self.assertEqual(faces, [0, 1, 2, 3, 4, 5])
        square_side = perpendicular_rectangles(1, 1, 2)   # floor -> side
        side_square = perpendicular_rectangles(1, 2, 1)   # side -> floor
        side_side = perpendicular_rectangles(2, 1, 1)     # side -> adjacent side
        expected = numpy.zeros((6, 6))
        for i in range(6):
            for j in range(6):
                if i == j:
                    continue
                square_i, square_j = i < 2, j < 2
                if square_i and square_j:
                    expected[i, j] = parallel_rectangles(1, 1, 2)
                elif square_i:
                    expected[i, j] = square_side
                elif square_j:
                    expected[i, j] = side_square
                elif {i, j} in ({2, 3}, {4, 5}):
                    expected[i, j] = parallel_rectangles(1, 2, 1)
                else:
                    expected[i, j] = side_side
        with temporary_folder("formfactors") as folder:
            mtx = os.path.join(folder, "room.mtx")
            vf = os.path.join(folder, "room.txt")
            for path in (mtx, vf):
                f, errors = solve(pd, path)
                self.assertEqual(errors.count, 0, errors.messages)
            self.assertEqual(sorted(os.listdir(folder)),  # no temporary
                             ["room.mtx", "room.mtx.rows.csv", "room.txt", "room.txt.rows.csv"])
            F, patches = read_matrix_market(mtx)
            v3 = read_view3d(vf)
        print("worst |F - closed form|: %.2e" % abs(F - expected).max())
        self.assertLess(abs(F - expected).max(), 1e-6)
        # The two files hold the same numbers (9 digits each).
        self.assertLess(abs(v3["F"] - F).max(), 1e-8)
        areas = numpy.array([p[2] for p in patches])
        numpy.testing.assert_allclose(areas, [1, 1, 2, 2, 2, 2], rtol=1e-12)
        numpy.testing.assert_allclose(v3["area"], areas, rtol=1e-8)
        # emissivity = 1 - reflectance
        emissivity = [1 - rho(face) for face in faces]
        numpy.testing.assert_allclose([p[3] for p in patches], emissivity, rtol=1e-8)
        numpy.testing.assert_allclose(v3["emissivity"], emissivity, rtol=1e-8)
        # View3D's header: 30 characters padded, format 0, not emissivity-scaled, an
        # enclosure (ClosureCorrection off, but the room is proven closed).
        self.assertEqual(len(v3["header"]), 31)
        self.assertEqual((v3["program"], v3["format"], v3["didemit"], v3["encl"]),
                         ("ShaftRadiosity", 0, 0, 1))

    def test_reciprocity_and_row_sums(self):
        # A subdivided room with a floating box (blocked pairs); a line cell first and
        # a zero-area polygon so that patch k, polygon k and cell k all differ.
        box_points, box_polys, _ = cube(1, inward=False, size=0.4)
        box_points = [(x + 0.3, y + 0.3, z + 0.6) for (x, y, z) in box_points]
        pd, faces = room(3, extra=(box_points, box_polys))
        points = [pd.GetPoint(i) for i in range(pd.GetNumberOfPoints())]
        polys = []
        ids = pd.GetPolys()
        ids.InitTraversal()
        cell = vtkIdList()
        while ids.GetNextCell(cell):
            polys.append([cell.GetId(k) for k in range(cell.GetNumberOfIds())])
        n_polys = len(polys)
        points += [(5, 5, 5), (6, 5, 5), (7, 5, 5)]
        polys.insert(4, [len(points) - 3, len(points) - 2, len(points) - 1])  # zero area
        emission = [tuple(pd.GetCellData().GetArray("Emission").GetTuple(i)) for i in range(n_polys)]
        reflectance = [tuple(pd.GetCellData().GetArray("Reflectance").GetTuple(i)) for i in range(n_polys)]
        emission.insert(4, (0.0,))
        reflectance.insert(4, (0.5,))
        scene = polydata(points, polys, lines=[[0, 1]], emission=[(0.0,)] + emission,
                         reflectance=[(0.5,)] + reflectance)
        with temporary_folder("formfactors") as folder:
            mtx = os.path.join(folder, "scene.mtx")
            vf = os.path.join(folder, "scene.vf")
            f, errors = solve(scene, mtx)
            self.assertEqual(errors.count, 0, errors.messages)
            out = f.GetOutput()
            g, errors = solve(scene, vf)
            self.assertEqual(errors.count, 0, errors.messages)
            F, patches = read_matrix_market(mtx)
            v3 = read_view3d(vf)
        n = len(patches)
        self.assertEqual(n, field(out, "Patches"))
        self.assertEqual(n, n_polys)  # the zero-area polygon is no patch
        self.assertEqual(field(out, "SkippedZeroArea"), 1)
        self.assertEqual(F.shape, (n, n))
        self.assertLess(abs(v3["F"] - F).max(), 1e-8)
        area = numpy.array([p[2] for p in patches])
        AF = area[:, None] * F
        asymmetry = abs(AF - AF.T).max()
        print("%d patches, max A F %.3g, worst |A_i F_ij - A_j F_ji| %.2e" % (n, AF.max(), asymmetry))
        self.assertLess(asymmetry, 1e-7 * AF.max())
        # Row sums: the solve's FormFactorRowSum of the patch's cell, and ClosureError.
        row_sums = F.sum(axis=1)
        row_sum_cells = out.GetCellData().GetArray("FormFactorRowSum")
        cells = [p[1] for p in patches]
        self.assertEqual(cells, [1, 2, 3, 4] + list(range(6, n + 2)))  # the line is cell 0
        for k, c in enumerate(cells):
            self.assertAlmostEqual(row_sums[k], row_sum_cells.GetTuple1(c), delta=1e-7)
        self.assertEqual(row_sum_cells.GetTuple1(5), 0.0)  # the zero-area polygon
        closure = max(0.0, row_sums.max() - 1)
        print("row sums in [%.7f, %.7f]; ClosureError %.3g" % (
            row_sums.min(), row_sums.max(), field(out, "ClosureError")))
        self.assertAlmostEqual(closure, field(out, "ClosureError"), delta=1e-7)
        # A closed room: every row sums to 1 within the solve's own error estimate.
        self.assertLess(abs(row_sums - 1).max(), 1e-3)

    def test_progressive_refinement_exports_the_same_matrix(self):
        pd, _ = room(2)
        with temporary_folder("formfactors") as folder:
            a, b = os.path.join(folder, "g.mtx"), os.path.join(folder, "p.mtx")
            solve(pd, a, Solver=1)
            f, errors = solve(pd, b, Solver=0)
            self.assertEqual(errors.count, 0, errors.messages)
            self.assertEqual(field(f.GetOutput(), "SolverUsed"), 0)
            Fg, _ = read_matrix_market(a)
            Fp, _ = read_matrix_market(b)
        self.assertLess(abs(Fg - Fp).max(), 1e-6 * Fg.max())

    def test_enclosure_flag_says_whether_closure_was_corrected(self):
        # ClosureCorrection scales the gathering solver's stored matrix: its export says
        # encl 1. Progressive refinement cannot apply it: encl 0, and a warning says so.
        from srtesting import WarningCounter
        pd, _ = room(2)
        with temporary_folder("enclosure") as folder:
            flags = {}
            for solver in (1, 0):
                path = os.path.join(folder, "s%d.txt" % solver)
                f = shaftradiosity.vtkShaftRadiosityFilter()
                f.SetInputData(pd)
                f.SetFormFactorFileName(path)
                f.SetSolver(solver)
                f.SetClosureCorrection(True)
                warnings = WarningCounter(f)
                f.Update()
                said = [m for m in warnings.messages if "ClosureCorrection" in m]
                flags[solver] = (read_view3d(path)["encl"], len(said))
        self.assertEqual(flags[1], (1, 0))
        self.assertEqual(flags[0], (0, 1))

    def test_enclosure_flag_says_whether_the_scene_is_proven_closed(self):
        # Without ClosureCorrection, encl is 1 where the solve proved the scene closed
        # (every row sums to 1 within its error) and 0 where it is not: the same room
        # with one wall missing, and with a box resting on its floor (whose bottom face
        # sees the floor's back, not a front).
        closed, faces = room(2)
        box_points, box_polys, _ = cube(1, inward=False, size=0.4)
        resting = room(2, extra=([(x + 0.3, y + 0.3, z) for (x, y, z) in box_points], box_polys))[0]
        points = [closed.GetPoint(i) for i in range(closed.GetNumberOfPoints())]
        polys = []
        for c in range(closed.GetNumberOfCells()):
            ids = vtkIdList()
            closed.GetCellPoints(c, ids)
            polys.append([ids.GetId(k) for k in range(ids.GetNumberOfIds())])
        kept = [c for c in range(len(polys)) if faces[c] != 4]  # the -y wall dropped
        emission = [(1.0,) if faces[c] == 1 else (0.0,) for c in kept]
        open_room = polydata(points, [polys[c] for c in kept], emission=emission,
                             reflectance=[(0.5,)] * len(kept))
        with temporary_folder("proven") as folder:
            seen = {}
            for name, pd in (("closed", closed), ("open", open_room), ("resting", resting)):
                path = os.path.join(folder, name + ".txt")
                f, errors = solve(pd, path)
                self.assertEqual(errors.count, 0, errors.messages)
                seen[name] = (read_view3d(path)["encl"], field(f.GetOutput(), "RowSumsProvenClosed"))
            # The closed room's matrix read back from a file: its rows are what the file
            # says, with no error of their own, so the export claims no enclosure.
            written = os.path.join(folder, "closed.mtx")
            solve(closed, written)
            again = os.path.join(folder, "again.txt")
            f, errors = solve(closed, again, FormFactorInputFileName=written)
            self.assertEqual(errors.count, 0, errors.messages)
            self.assertEqual(field(f.GetOutput(), "FormFactorsReused"), 1)
            seen["from a file"] = (read_view3d(again)["encl"], field(f.GetOutput(), "RowSumsProvenClosed"))
        self.assertEqual(seen, {"closed": (1, 1), "open": (0, 0), "resting": (0, 0),
                                "from a file": (0, 1)})

    def test_failed_write_leaves_earlier_file_and_empty_outputs(self):
        with temporary_folder("formfactors") as folder:
            path = os.path.join(folder, "room.txt")
            solve(room(1)[0], path)
            with open(path) as f:
                before = f.read()
            script = os.path.join(folder, "child.py")
            with open(script, "w") as f:
                f.write(CHILD)
            here = os.path.dirname(os.path.abspath(__file__))
            for limit in (4096, 0):
                run = subprocess.run([sys.executable, script, path, str(limit), here],
                                     capture_output=True, text=True, timeout=240)
                self.assertEqual(run.returncode, 0, run.stderr)
                self.assertEqual(sorted(os.listdir(folder)), ["child.py", "room.txt", "room.txt.rows.csv"])
                with open(path) as f:
                    after = f.read()
                if limit:
                    self.assertIn("errors 1 cells 0", run.stdout, run.stdout + run.stderr)
                    self.assertEqual(after, before, "the earlier file was changed")
                else:
                    # Without the limit the same child writes: the failure was the limit's.
                    self.assertIn("errors 0 cells 54", run.stdout, run.stdout + run.stderr)
                    self.assertEqual(read_view3d(path)["F"].shape, (54, 54))

    def test_matrix_past_the_memory_budget_is_an_error(self):
        # 384 patches: the per-patch state (about 1.2 MiB) fits 1.3 MiB, the gathering
        # matrix does not (its build stops at the budget: progressive instead), nor the
        # export's entries for the pairs facing each other: refused before the
        # progressive solve, with empty outputs.
        pd, _ = room(8)
        with temporary_folder("formfactors") as folder:
            path = os.path.join(folder, "room.mtx")
            f = shaftradiosity.vtkShaftRadiosityFilter()
            f.SetInputData(pd)
            f.SetFormFactorFileName(path)
            f.SetMemoryBudget(1.3)
            f.SetNumberOfThreads(1)
            errors = ErrorCounter(f)
            f.Update()
            self.assertEqual(errors.count, 1)
            self.assertIn("form-factor export needs the whole matrix", errors.messages[0])
            self.assertEqual(f.GetOutput().GetNumberOfCells(), 0)
            # Refused before the solve: no field data, no convergence history.
            self.assertEqual(f.GetOutputDataObject(1).GetNumberOfRows(), 0)
            self.assertEqual(os.listdir(folder), [])

    def test_bad_paths_are_refused_before_the_solve(self):
        pd, _ = room(1)
        with temporary_folder("formfactors") as folder:
            for path in (os.path.join(folder, "missing", "f.mtx"), folder):
                f, errors = solve(pd, path)
                self.assertEqual(errors.count, 1, path)
                self.assertIn("FormFactorFileName", errors.messages[0])
                self.assertEqual(f.GetOutput().GetNumberOfCells(), 0)
                self.assertEqual(f.GetOutputDataObject(1).GetNumberOfRows(), 0)
            self.assertEqual(os.listdir(folder), [])
            # The same filter writes once the path is good: the error was the path's.
            good = os.path.join(folder, "f.mtx")
            f.SetFormFactorFileName(good)
            f.Update()
            self.assertEqual(errors.count, 1)
            self.assertGreater(f.GetOutput().GetNumberOfCells(), 0)
            self.assertTrue(os.path.exists(good))


if __name__ == "__main__":
    unittest.main()
