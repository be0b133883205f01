"""vtkOccupancyGridFilter's .vdb file, read back by two readers that share none of the
filter's code: pyopenvdb (from /usr/bin/python3) and the vdb_print tool (parsed).

Scene: the axis-aligned unit cube centred at the origin at h = 1/20 (2402 occupied
voxels, see TestOccupancyGridCounts), so voxel (10, 3, -4) is known to be occupied and
to sit at world (0.5, 0.15, -0.2).
"""
import os
import re
import shutil
import subprocess
import tempfile
import unittest

import pyopenvdb
import shaftradiosity
from vtkmodules.vtkFiltersSources import vtkCubeSource

H = 1.0 / 20


def run_filter(file_name, **props):
    cube = vtkCubeSource()
    f = shaftradiosity.vtkOccupancyGridFilter()
    f.SetInputConnection(cube.GetOutputPort())
    f.SetVoxelSize(H)
    f.SetOutputTypeToPoints()
    f.SetFileName(file_name)
    for name, value in props.items():
        getattr(f, "Set" + name)(value)
    f.Update()
    return f.GetOutput()


class TestOccupancyGridFile(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.mkdtemp(prefix="occupancy",
                                       dir=os.environ.get("SHAFTRADIOSITY_TEST_OUTPUT"))

    def tearDown(self):
        shutil.rmtree(self.folder, ignore_errors=True)

    def test_pyopenvdb_reads_it(self):
        path = os.path.join(self.folder, "cube.vdb")
        out = run_filter(path)
        count = out.GetFieldData().GetArray("ActiveVoxelCount").GetValue(0)
        self.assertEqual(count, 2402)
        self.assertEqual(os.listdir(self.folder), ["cube.vdb"])  # no temporary left

        grids = pyopenvdb.readAllGridMetadata(path)
        self.assertEqual([g.name for g in grids], ["occupancy"])
        grid = pyopenvdb.read(path, "occupancy")
        self.assertIsInstance(grid, pyopenvdb.BoolGrid)
        self.assertEqual(grid.activeVoxelCount(), count)
        self.assertEqual(grid.transform.voxelSize(), (H, H, H))
        for a, b in zip(grid.transform.indexToWorld((10, 3, -4)), (0.5, 0.15, -0.2)):
            self.assertAlmostEqual(a, b, places=12)
        acc = grid.getConstAccessor()
        self.assertTrue(acc.isValueOn((10, 3, -4)))
        self.assertTrue(acc.getValue((10, 3, -4)))
        self.assertFalse(acc.isValueOn((0, 0, 0)))  # cube centre: not on the shell
        self.assertEqual(grid.evalActiveVoxelBoundingBox(), ((-10, -10, -10), (10, 10, 10)))
        self.assertAlmostEqual(grid["voxel_size"], H)
        # The filter's output points and the file's active voxels are the same set.
        for i in range(out.GetNumberOfPoints()):
            p = out.GetPoint(i)
            ijk = tuple(int(round(c / H)) for c in p)
            self.assertTrue(acc.isValueOn(ijk), ijk)

    def test_vdb_print_reads_it(self):
        tool = shutil.which("vdb_print")
        self.assertIsNotNone(tool, "vdb_print (Debian libopenvdb-tools) not on PATH")
        path = os.path.join(self.folder, "cube.vdb")
        run_filter(path)
        text = subprocess.run([tool, path, "-l", "-m"], check=True, capture_output=True,
                              text=True).stdout
        self.assertIn("Name: occupancy", text)
        active = re.search(r"Number of active voxels:\s*([\d,]+)", text)
        self.assertIsNotNone(active, text)
        self.assertEqual(int(active.group(1).replace(",", "")), 2402)
        size = re.search(r"Transform:\s*\n\s*voxel size:\s*([0-9.eE+-]+)", text)
        self.assertIsNotNone(size, text)
        self.assertAlmostEqual(float(size.group(1)), H)
        self.assertRegex(text, r"Bounding box of active voxels: \[-10, -10, -10\] -> \[10, 10, 10\]")

    def test_overwrite_and_shaft_grid(self):
        path = os.path.join(self.folder, "cube.vdb")
        run_filter(path)
        # Shaft between two opposite faces (cells 0 and 1 of vtkCubeSource: -x and +x):
        # the file then also holds grid "shaft" with the restricted voxels.
        out = run_filter(path, ShaftEmitterId=0, ShaftReceiverId=1)
        shaft_count = out.GetFieldData().GetArray("ShaftVoxelCount").GetValue(0)
        self.assertEqual(sorted(os.listdir(self.folder)), ["cube.vdb"])
        names = [g.name for g in pyopenvdb.readAllGridMetadata(path)]
        self.assertEqual(names, ["occupancy", "shaft"])
        self.assertEqual(pyopenvdb.read(path, "occupancy").activeVoxelCount(), 2402)
        self.assertEqual(pyopenvdb.read(path, "shaft").activeVoxelCount(), shaft_count)
        self.assertEqual(out.GetNumberOfPoints(), shaft_count)


if __name__ == "__main__":
    unittest.main()
