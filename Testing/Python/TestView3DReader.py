"""vtkView3DReader: a View3D input file (.vs3) becomes one polygon per surface in the
file's vertex order, with its emissivity, number, name, obstruction flag, base and cmb,
and the title and control values as field data; the output lights through
vtkAssignRadiometryFilter and vtkShaftRadiosityFilter (parallel plates against their
closed form); a bad file, a missing one and no file name give one error event naming
what is wrong (the line, for bad content) and an empty output."""
import os
import unittest

import shaftradiosity

from srtesting import SOURCE_DIR, ErrorCounter, temporary_folder

DATA = os.path.join(SOURCE_DIR, "Testing", "Data", "View3D")


def read(path):
    reader = shaftradiosity.vtkView3DReader()
    reader.SetFileName(path)
    errors = ErrorCounter(reader)
    status = reader.GetExecutive().Update()
    return reader, reader.GetOutput(), errors, status


def cell_values(out, name):
    a = out.GetCellData().GetAbstractArray(name)
    return [a.GetValue(i) for i in range(a.GetNumberOfValues())]


def normal(out, cell):
    """The area vector of a cell (Newell), in its point order."""
    ids = out.GetCell(cell).GetPointIds()
    p = [out.GetPoint(ids.GetId(k)) for k in range(ids.GetNumberOfIds())]
    n = [0.0, 0.0, 0.0]
    for k in range(len(p)):
        a, b = p[k], p[(k + 1) % len(p)]
        n[0] += (a[1] - b[1]) * (a[2] + b[2])
        n[1] += (a[2] - b[2]) * (a[0] + b[0])
        n[2] += (a[0] - b[0]) * (a[1] + b[1])
    return n


class TestView3DReader(unittest.TestCase):
    def read_box(self):
        reader, out, errors, status = read(os.path.join(DATA, "box_with_plate.vs3"))
        self.assertEqual(errors.count, 0, errors.messages)
        self.assertEqual(status, 1)
        return reader, out

    def test_geometry(self):
        _, out = self.read_box()
        self.assertEqual(out.GetNumberOfPoints(), 12)
        self.assertEqual(out.GetNumberOfCells(), 7)
        self.assertEqual(out.GetNumberOfPolys(), 7)
        vertex = out.GetPointData().GetArray("VertexId")
        self.assertEqual([vertex.GetValue(i) for i in range(12)], list(range(1, 13)))
        # The ceiling, S 2: vertices 5 8 7 6 in the file's order.
        ids = out.GetCell(1).GetPointIds()
        self.assertEqual([vertex.GetValue(ids.GetId(k)) for k in range(4)], [5, 8, 7, 6])
        self.assertEqual(out.GetPoint(ids.GetId(1)), (0.0, 1.0, 1.0))
        # Every wall faces into the box (View3D's active side), the plate faces down.
        for cell in range(6):
            n = normal(out, cell)
            centre = [sum(out.GetPoint(out.GetCell(cell).GetPointId(k))[c] for k in range(4)) / 4
                      for c in range(3)]
            inward = sum(n[c] * (0.5 - centre[c]) for c in range(3))
            self.assertGreater(inward, 0, "surface %d faces out" % (cell + 1))
        self.assertLess(normal(out, 6)[2], 0)

    def test_arrays(self):
        _, out = self.read_box()
        self.assertEqual(cell_values(out, "SurfaceId"), [1, 2, 3, 4, 5, 6, 7])
        self.assertEqual(cell_values(out, "SurfaceName"),
                         ["floor", "ceiling", "wall_y0", "wall_y1", "wall_x0", "wall_x1", "plate"])
        self.assertEqual(cell_values(out, "Obstruction"), [0] * 6 + [1])
        self.assertEqual(cell_values(out, "Emissivity"), [0.9, 0.85, 0.8, 0.8, 0.7, 0.7, 0.0])
        self.assertEqual(cell_values(out, "Base"), [0] * 7)
        self.assertEqual(cell_values(out, "Combine"), [0] * 7)
        cd = out.GetCellData()
        self.assertEqual(cd.GetArray("Emissivity").GetDataTypeAsString(), "double")
        for name in ("SurfaceId", "Obstruction", "Base", "Combine"):
            self.assertEqual(cd.GetArray(name).GetDataTypeAsString(), "int", name)
        self.assertEqual(cd.GetAbstractArray("SurfaceName").GetClassName(), "vtkStringArray")

    def test_field_data(self):
        _, out = self.read_box()
        fd = out.GetFieldData()
        self.assertEqual(fd.GetAbstractArray("Title").GetValue(0), "unit box with a floating plate")
        self.assertEqual(fd.GetArray("ConvergenceEps").GetValue(0), 1e-5)
        self.assertEqual(fd.GetArray("Enclosure").GetValue(0), 1)
        control = fd.GetAbstractArray("ControlValues")
        self.assertEqual([control.GetValue(i) for i in range(control.GetNumberOfValues())],
                         ["encl=1", "eps=1.0e-5", "maxU=8", "list=1"])

    def test_base_and_combine(self):
        with temporary_folder("view3d") as folder:
            path = os.path.join(folder, "window.vs3")
            with open(path, "w") as f:
                f.write("T wall with a window\n"
                        "V 1 0 0 0\nV 2 3 0 0\nV 3 3 0 2\nV 4 0 0 2\n"
                        "V 5 1 0 1\nV 6 2 0 1\nV 7 2 0 1.5\n"
                        "S 1 1 2 3 4 0 0 0.9 wall\n"
                        "S 2 5 6 7 0 1 0 0.1 window\n"
                        "S 3 4 3 2 0 0 1 0.9 wall-part\n")
            _, out, errors, status = read(path)
        self.assertEqual(errors.count, 0, errors.messages)
        self.assertEqual(cell_values(out, "Base"), [0, 1, 0])
        self.assertEqual(cell_values(out, "Combine"), [0, 0, 1])
        self.assertEqual(out.GetCell(1).GetNumberOfPoints(), 3)
        fd = out.GetFieldData()
        self.assertEqual(fd.GetArray("ConvergenceEps").GetValue(0), 1e-4)  # View3D's default
        self.assertEqual(fd.GetArray("Enclosure").GetValue(0), 0)

    def test_lights_through_assign_radiometry(self):
        reader, _ = self.read_box()
        assign = shaftradiosity.vtkAssignRadiometryFilter()
        assign.SetInputConnection(reader.GetOutputPort())
        assign.SetKeyArrayName("SurfaceId")
        assign.SetTable("2, ceiling, 10, 0.15\n7, plate, 0, 0.5\n*, rest, 0, 0.25\n")
        lit = shaftradiosity.vtkShaftRadiosityFilter()
        lit.SetInputConnection(assign.GetOutputPort())
        errors = ErrorCounter(lit)
        lit.Update()
        self.assertEqual(errors.count, 0, errors.messages)
        radiosity = lit.GetOutput().GetCellData().GetArray("Radiosity")
        self.assertEqual(radiosity.GetNumberOfTuples(), 7)
        self.assertGreater(radiosity.GetTuple3(0)[0], 0)  # the floor is lit
        self.assertIsNotNone(lit.GetOutput().GetCellData().GetAbstractArray("SurfaceName"))

    def test_parallel_plates_view_factor(self):
        _, out, errors, _ = read(os.path.join(DATA, "parallel_plates.vs3"))
        self.assertEqual(errors.count, 0, errors.messages)
        emission = shaftradiosity.vtkAssignRadiometryFilter()
        emission.SetInputData(out)
        emission.SetKeyArrayName("SurfaceId")
        emission.SetTable("1, lower, 1, 0.1\n2, upper, 0, 0.1\n")
        lit = shaftradiosity.vtkShaftRadiosityFilter()
        lit.SetInputConnection(emission.GetOutputPort())
        lit.SetTargetError(1e-5)
        errors = ErrorCounter(lit)
        lit.Update()
        self.assertEqual(errors.count, 0, errors.messages)
        sums = lit.GetOutput().GetCellData().GetArray("FormFactorRowSum")
        # Parallel coaxial unit squares at distance 1: F = 0.199825 (closed form).
        for cell in range(2):
            self.assertAlmostEqual(sums.GetValue(cell), 0.199825, delta=1e-4)

    def test_view_factors_without_emission(self):
        """A View3D input as it is: no radiometry, a form-factor file asked for; the
        filter runs in its view-factor mode and writes the factors."""
        reader, _, _, _ = read(os.path.join(DATA, "parallel_plates.vs3"))
        with temporary_folder("view3d-factors-") as folder:
            path = os.path.join(folder, "plates.mtx")
            lit = shaftradiosity.vtkShaftRadiosityFilter()
            lit.SetInputConnection(reader.GetOutputPort())
            lit.SetTargetError(1e-5)
            lit.SetFormFactorFileName(path)
            errors = ErrorCounter(lit)
            lit.Update()
            self.assertEqual(errors.count, 0, errors.messages)
            self.assertEqual(lit.GetModeUsed(), lit.MODE_VIEW_FACTORS)
            with open(path) as f:
                entries = [line.split() for line in f if not line.startswith("%")][1:]
            self.assertEqual(len(entries), 2)
            for row, column, value in entries:
                self.assertAlmostEqual(float(value), 0.199825, delta=1e-5)
            # The row sums and sky remainders, which the matrix file has no place for.
            import csv
            with open(path + ".rows.csv") as f:
                rows = list(csv.DictReader(f))
            self.assertEqual([r["row"] for r in rows], ["1", "2"])
            for r in rows:
                self.assertAlmostEqual(float(r["row_sum"]), 0.199825, delta=1e-5)
                self.assertAlmostEqual(float(r["sky"]), 1 - 0.199825, delta=1e-5)
                self.assertAlmostEqual(float(r["area"]), 1.0, delta=1e-12)
                self.assertAlmostEqual(float(r["emissivity"]), 1.0, delta=1e-12)
        sums = lit.GetOutput().GetCellData().GetArray("FormFactorRowSum")
        sky = lit.GetOutput().GetCellData().GetArray("SkyViewFactor")
        for cell in range(2):
            self.assertAlmostEqual(sums.GetValue(cell), 0.199825, delta=1e-5)
            self.assertAlmostEqual(sky.GetValue(cell), 1 - 0.199825, delta=1e-5)

    def test_obstructions_block_but_take_no_part(self):
        """The box's plate is an obstruction: the export has the six walls only, the
        floor's factor to the ceiling is the one the plate leaves as a patch would, and
        the floor's row sum misses what the plate hides (its factor as a patch)."""
        import scipy.io
        reader, out, _, _ = read(os.path.join(DATA, "box_with_plate.vs3"))

        def factors(mesh, folder, name):
            path = os.path.join(folder, name)
            lit = shaftradiosity.vtkShaftRadiosityFilter()
            lit.SetInputData(mesh)
            lit.SetSolverToGathering()
            lit.SetFormFactorFileName(path)
            errors = ErrorCounter(lit)
            lit.Update()
            self.assertEqual(errors.count, 0, errors.messages)
            return scipy.io.mmread(path).toarray()

        with temporary_folder("view3d-obstruction-") as folder:
            blocked = factors(out, folder, "blocked.mtx")
            as_patch = shaftradiosity.vtkView3DReader()
            as_patch.SetFileName(os.path.join(DATA, "box_with_plate.vs3"))
            as_patch.Update()
            mesh = as_patch.GetOutput()
            mesh.GetCellData().RemoveArray("Obstruction")
            patch = factors(mesh, folder, "patch.mtx")
        self.assertEqual(blocked.shape, (6, 6))
        self.assertEqual(patch.shape, (7, 7))
        floor, ceiling, plate = 0, 1, 6
        self.assertAlmostEqual(blocked[floor, ceiling], patch[floor, ceiling], delta=1e-7)
        self.assertGreater(patch[floor, plate], 0.1)
        self.assertAlmostEqual(blocked[floor].sum() + patch[floor, plate], 1.0, delta=1e-4)

    def test_combined_surfaces_are_one_row(self):
        """Surface 7 is combined with surface 1 (cmb): the export is over View3D's six
        surfaces, and the combined floor's factors are the cube's closed forms."""
        import scipy.io
        _, out, errors, _ = read(os.path.join(DATA, "cube_split_floor.vs3"))
        self.assertEqual(errors.count, 0, errors.messages)
        self.assertEqual(out.GetNumberOfCells(), 7)
        with temporary_folder("view3d-combine-") as folder:
            path = os.path.join(folder, "cube.mtx")
            lit = shaftradiosity.vtkShaftRadiosityFilter()
            lit.SetInputData(out)
            lit.SetSolverToGathering()
            lit.SetTargetError(1e-5)
            lit.SetFormFactorFileName(path)
            errors = ErrorCounter(lit)
            lit.Update()
            self.assertEqual(errors.count, 0, errors.messages)
            F = scipy.io.mmread(path).toarray()
        self.assertEqual(F.shape, (6, 6))
        opposite, adjacent = 0.1998244, 0.2000438
        # Rows in the order the surfaces first appear: floor, ceiling, y0, y1, x0, x1.
        pairs = {0: 1, 1: 0, 2: 3, 3: 2, 4: 5, 5: 4}
        for i in range(6):
            for j in range(6):
                want = 0.0 if i == j else opposite if pairs[i] == j else adjacent
                self.assertAlmostEqual(F[i, j], want, delta=2e-5, msg="F[%d, %d]" % (i, j))

    def test_bad_file_names_its_line(self):
        path = os.path.join(DATA, "undefined_vertex.vs3")
        _, out, errors, status = read(path)
        self.assertEqual(errors.count, 1, errors.messages)
        message = errors.messages[0]
        self.assertIn(path, message)
        self.assertIn("line 8: surface 2: vertex 5 is not defined", message)
        self.assertEqual(status, 0)
        self.assertEqual(out.GetNumberOfCells(), 0)
        self.assertEqual(out.GetNumberOfPoints(), 0)

    def test_bad_contents(self):
        cases = {
            "emissivity": ("V 1 0 0 0\nV 2 1 0 0\nV 3 0 1 0\nS 1 1 2 3 0 0 0 1.5 a\n", "line 4:"),
            "unknown": ("T ok\nG 1 2 3\n", "line 2: unknown line type 'G'"),
            "degenerate": ("V 1 0 0 0\nV 2 1 0 0\nV 3 2 0 0\nS 1 1 2 3 0 0 0 0.5 a\n",
                           "line 4: surface 1 has zero area"),
            "empty": ("", "the input is empty"),
        }
        with temporary_folder("view3d_bad") as folder:
            for name, (text, message) in cases.items():
                with self.subTest(case=name):
                    path = os.path.join(folder, name + ".vs3")
                    with open(path, "w") as f:
                        f.write(text)
                    _, out, errors, status = read(path)
                    self.assertEqual(errors.count, 1, errors.messages)
                    self.assertIn(message, errors.messages[0])
                    self.assertEqual((status, out.GetNumberOfCells()), (0, 0))

    def test_missing_file_and_no_name(self):
        _, out, errors, status = read("/nonexistent/room.vs3")
        self.assertEqual(errors.count, 1, errors.messages)
        self.assertIn("Cannot open the View3D file '/nonexistent/room.vs3'", errors.messages[0])
        self.assertEqual((status, out.GetNumberOfCells()), (0, 0))
        _, out, errors, status = read("")
        self.assertEqual(errors.count, 1, errors.messages)
        self.assertIn("No FileName", errors.messages[0])
        _, out, errors, status = read(DATA)
        self.assertEqual(errors.count, 1, errors.messages)
        self.assertIn("is a folder, not a View3D file", errors.messages[0])
        self.assertEqual((status, out.GetNumberOfCells()), (0, 0))

    def test_good_file_after_bad_one(self):
        """The same reader recovers: the output of a good file after an error."""
        reader, out, errors, _ = read(os.path.join(DATA, "undefined_vertex.vs3"))
        reader.SetFileName(os.path.join(DATA, "parallel_plates.vs3"))
        self.assertEqual(reader.GetExecutive().Update(), 1)
        self.assertEqual(reader.GetOutput().GetNumberOfCells(), 2)
        self.assertEqual(errors.count, 1)
        self.assertIn("FileName: ", str(reader))


if __name__ == "__main__":
    unittest.main()
