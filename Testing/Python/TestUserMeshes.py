"""The user's own meshes: the office of Examples/make_office.py written as OBJ, then
converted by VTK's writers to STL, PLY, legacy VTK and VTP, read back by the readers of
Examples/light_mesh.py, given radiometry by a table (group ids where the format keeps
them, cell-id ranges where not), lit, and checked: the round trip keeps the cells, the
lights are the brightest patches, the arrays are there, B = E + rho H holds on every
patch, every format gives the same light, and the example script writes its picture."""
import os
import subprocess
import sys
import tempfile
import unittest

ROOT = os.environ["SHAFTRADIOSITY_SOURCE_DIR"]
sys.path.insert(0, os.path.join(ROOT, "Examples"))

import light_mesh  # noqa: E402
import make_office  # noqa: E402
from vtkmodules.vtkIOGeometry import vtkSTLWriter  # noqa: E402
from vtkmodules.vtkIOLegacy import vtkPolyDataWriter  # noqa: E402
from vtkmodules.vtkIOPLY import vtkPLYWriter  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter  # noqa: E402

FAST = dict(ReceiverSamples=1, TargetError=0.01)
LIGHTS = ("window", "lamp")


class UserMeshes(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="usermeshes")
        cls.mesh = make_office.office(1.0)  # coarse: a quick solve
        cls.obj = make_office.write(cls.mesh, cls.dir)
        cls.cells = sum(len(f) for _, f in cls.mesh.groups)
        cls.group_of_cell = [k for k, (_, faces) in enumerate(cls.mesh.groups) for _ in faces]
        source = light_mesh.reader_for(cls.obj).GetOutput()
        cls.files = {"obj": cls.obj}
        for ext, writer in (("stl", vtkSTLWriter), ("ply", vtkPLYWriter),
                            ("vtk", vtkPolyDataWriter), ("vtp", vtkXMLPolyDataWriter)):
            path = os.path.join(cls.dir, "office." + ext)
            w = writer()
            w.SetFileName(path)
            w.SetInputData(source)
            if ext == "stl":
                w.SetFileTypeToBinary()
            assert w.Write() == 1, path
            cls.files[ext] = path
        cls.results = {}
        for ext, path in cls.files.items():
            keep_groups = ext in ("obj", "vtk", "vtp")  # STL and PLY keep no cell arrays
            table = "office_radiometry.csv" if keep_groups else "office_cells.csv"
            _, lit = light_mesh.light(light_mesh.reader_for(path),
                                      os.path.join(cls.dir, table),
                                      "GroupIds" if keep_groups else "", **FAST)
            cls.results[ext] = lit.GetOutput()

    def test_round_trip_keeps_cells(self):
        for ext, out in self.results.items():
            with self.subTest(format=ext):
                self.assertEqual(out.GetNumberOfCells(), self.cells)
                self.assertEqual(out.GetNumberOfPolys(), self.cells)

    def test_arrays_present(self):
        for ext, out in self.results.items():
            with self.subTest(format=ext):
                cd, pd = out.GetCellData(), out.GetPointData()
                for name in ("Emission", "Reflectance", "Radiosity", "Irradiance", "RadiosityColor"):
                    self.assertIsNotNone(cd.GetArray(name), name)
                self.assertIsNotNone(pd.GetArray("RadiosityColor"))
                self.assertEqual(pd.GetScalars().GetName(), "RadiosityColor")
                self.assertGreater(out.GetFieldData().GetArray("Exposure").GetValue(0), 0)

    def test_lights_are_brightest(self):
        names = [name for name, _ in self.mesh.groups]
        for ext, out in self.results.items():
            with self.subTest(format=ext):
                b = out.GetCellData().GetArray("Radiosity")
                lit = [max(b.GetTuple3(i)) for i in range(self.cells)
                       if names[self.group_of_cell[i]] in LIGHTS]
                dark = [max(b.GetTuple3(i)) for i in range(self.cells)
                        if names[self.group_of_cell[i]] not in LIGHTS]
                self.assertGreater(min(lit), max(dark))
                # Only faces that lie on another (box bottoms on the floor) stay black.
                self.assertGreater(sum(1 for v in dark if v > 0), 0.9 * len(dark))

    def test_radiosity_is_emission_plus_reflected(self):
        for ext, out in self.results.items():
            with self.subTest(format=ext):
                cd = out.GetCellData()
                E, R, B, H = (cd.GetArray(n) for n in ("Emission", "Reflectance", "Radiosity", "Irradiance"))
                for i in range(self.cells):
                    for c in range(3):
                        expected = E.GetComponent(i, c) + R.GetComponent(i, c) * H.GetComponent(i, c)
                        self.assertAlmostEqual(B.GetComponent(i, c), expected,
                                               delta=1e-9 * max(1.0, abs(expected)))

    def test_every_format_gives_the_same_light(self):
        ref = self.results["obj"].GetCellData().GetArray("Radiosity")
        for ext, out in self.results.items():
            # VTK and VTP keep the OBJ reader's points and cells as they are: the same
            # answer to rounding. The STL and PLY readers merge and renumber points, so
            # the same triangles start at another corner and the adaptive integration
            # splits them differently: the same answer to within its target error.
            rel = 1e-12 if ext in ("obj", "vtk", "vtp") else 2 * FAST["TargetError"]
            with self.subTest(format=ext):
                b = out.GetCellData().GetArray("Radiosity")
                for i in range(self.cells):
                    for c in range(3):
                        self.assertAlmostEqual(b.GetComponent(i, c), ref.GetComponent(i, c),
                                               delta=rel * abs(ref.GetComponent(i, c)) + 1e-12)

    def test_example_script_writes_picture(self):
        # Examples/light_mesh.py as a user runs it, once per format.
        script = os.path.join(ROOT, "Examples", "light_mesh.py")
        for ext, path in self.files.items():
            with self.subTest(format=ext):
                out = os.path.join(self.dir, "out_" + ext)
                keep_groups = ext in ("obj", "vtk", "vtp")
                table = os.path.join(self.dir, "office_radiometry.csv" if keep_groups else "office_cells.csv")
                run = subprocess.run([sys.executable, script, path, table, "--key",
                                      "GroupIds" if keep_groups else "", "--output", out,
                                      "--size", "120"], capture_output=True, text=True)
                self.assertEqual(run.returncode, 0, run.stderr)
                self.assertIn("%d cells" % self.cells, run.stdout)
                for f in ("office_lit.vtp", "office_lit.png"):
                    self.assertGreater(os.path.getsize(os.path.join(out, f)), 1000, f)
        # An unknown format is refused with a message, no traceback.
        bad = subprocess.run([sys.executable, script,
                              os.path.join(self.dir, "office.xyz"), "t.csv"],
                             capture_output=True, text=True)
        self.assertEqual(bad.returncode, 1)
        self.assertIn("no reader for '.xyz'", bad.stderr)
        # A table naming a group the mesh lacks: the filter's message, exit 1.
        wrong = os.path.join(self.dir, "wrong.csv")
        with open(wrong, "w") as f:
            f.write("*, rest, 0, 0.5\n42, ghost, 1, 0.5\n")
        bad = subprocess.run([sys.executable, script, self.files["obj"], wrong, "--key", "GroupIds"],
                             capture_output=True, text=True)
        self.assertEqual(bad.returncode, 1)
        self.assertIn("'ghost'): no cell has this key", bad.stderr)


if __name__ == "__main__":
    unittest.main()
