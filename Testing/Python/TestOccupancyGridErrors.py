"""vtkOccupancyGridFilter on bad input: each case raises an error event, gives an empty
output, does not crash and leaves no file (nor temporary) behind. An abort gives an
empty output and no file either, and a failed run leaves an earlier file untouched."""
import math
import os
import shutil
import tempfile
import unittest

import pyopenvdb
import shaftradiosity
from vtkmodules.vtkCommonCore import vtkCommand, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersSources import vtkCubeSource, vtkLineSource


def cube():
    c = vtkCubeSource()
    c.Update()
    return c.GetOutput()


class ErrorCounter:
    def __init__(self, obj):
        self.count = 0
        obj.AddObserver(vtkCommand.ErrorEvent, self)

    def __call__(self, obj, event):
        self.count += 1


class TestOccupancyGridErrors(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.mkdtemp(prefix="occupancy_errors",
                                       dir=os.environ.get("SHAFTRADIOSITY_TEST_OUTPUT"))
        self.path = os.path.join(self.folder, "out.vdb")

    def tearDown(self):
        shutil.rmtree(self.folder, ignore_errors=True)

    def make(self, data, **props):
        f = shaftradiosity.vtkOccupancyGridFilter()
        f.SetInputData(data)
        f.SetOutputTypeToPoints()
        f.SetFileName(self.path)
        if "VoxelSize" not in props:
            f.SetVoxelSize(1.0 / 20)
        for name, value in props.items():
            getattr(f, "Set" + name)(value)
        return f

    def expect_error(self, data, why, **props):
        f = self.make(data, **props)
        errors = ErrorCounter(f)
        f.Update()
        out = f.GetOutput()
        self.assertGreaterEqual(errors.count, 1, why)
        self.assertEqual(out.GetNumberOfPoints(), 0, why)
        self.assertEqual(out.GetNumberOfCells(), 0, why)
        self.assertIsNone(out.GetFieldData().GetArray("ActiveVoxelCount"), why)
        return f

    def assertNoFiles(self, why):
        self.assertEqual(os.listdir(self.folder), [], why)

    def test_bad_inputs(self):
        lines = vtkLineSource()
        lines.Update()
        nan = cube()
        points = vtkPoints()
        points.DeepCopy(nan.GetPoints())
        points.SetPoint(3, math.nan, 0.0, 0.0)
        nan.SetPoints(points)
        cases = [
            ("empty scene", vtkPolyData(), {}),
            ("no polygons", lines.GetOutput(), {}),
            ("non-finite points", nan, {}),
            ("negative voxel size", cube(), {"VoxelSize": -0.1}),
            ("voxel size too small", cube(), {"VoxelSize": 1e-5}),
            ("above MaxVoxels", cube(), {"MaxVoxels": 1000}),
            ("filled interior too large", cube(), {"VoxelSize": 1e-3, "FillInterior": True}),
            ("emitter id out of range", cube(), {"ShaftEmitterId": 6, "ShaftReceiverId": 0}),
            ("receiver id out of range", cube(), {"ShaftEmitterId": 0, "ShaftReceiverId": 99}),
            ("only one shaft id", cube(), {"ShaftEmitterId": 2}),
            ("negative shaft id", cube(), {"ShaftEmitterId": -5, "ShaftReceiverId": 1}),
        ]
        for why, data, props in cases:
            with self.subTest(why):
                try:
                    self.expect_error(data, why, **props)
                    self.assertNoFiles(why)
                finally:  # keep one failing case from failing the next ones
                    for name in os.listdir(self.folder):
                        os.remove(os.path.join(self.folder, name))

    def test_unwritable_file_name(self):
        missing = os.path.join(self.folder, "no_such_folder", "out.vdb")
        f = self.make(cube())
        f.SetFileName(missing)
        errors = ErrorCounter(f)
        f.Update()
        self.assertGreaterEqual(errors.count, 1)
        self.assertEqual(f.GetOutput().GetNumberOfPoints(), 0)
        self.assertNoFiles("missing folder")

        os.mkdir(os.path.join(self.folder, "a_folder.vdb"))
        f.SetFileName(os.path.join(self.folder, "a_folder.vdb"))
        f.Update()
        self.assertGreaterEqual(errors.count, 2)
        self.assertEqual(f.GetOutput().GetNumberOfPoints(), 0)
        self.assertEqual(os.listdir(self.folder), ["a_folder.vdb"])
        self.assertEqual(os.listdir(os.path.join(self.folder, "a_folder.vdb")), [])

    def test_failure_keeps_earlier_file(self):
        good = self.make(cube())
        good.Update()
        self.assertEqual(good.GetOutput().GetNumberOfPoints(), 2402)
        self.expect_error(cube(), "negative voxel size", VoxelSize=-1.0)
        self.assertEqual(os.listdir(self.folder), ["out.vdb"])
        self.assertEqual(pyopenvdb.read(self.path, "occupancy").activeVoxelCount(), 2402)

    def test_abort(self):
        f = self.make(cube(), VoxelSize=1.0 / 100)
        seen = []

        def abort(obj, event):
            seen.append(obj.GetProgress())
            obj.SetAbortExecute(1)

        f.AddObserver(vtkCommand.ProgressEvent, abort)
        errors = ErrorCounter(f)
        f.Update()
        self.assertTrue(seen)
        self.assertEqual(f.GetOutput().GetNumberOfPoints(), 0)
        self.assertEqual(errors.count, 0)
        self.assertNoFiles("aborted")

    def test_progress(self):
        f = self.make(cube(), VoxelSize=1.0 / 50, FillInterior=True)
        seen = []
        f.AddObserver(vtkCommand.ProgressEvent, lambda obj, event: seen.append(obj.GetProgress()))
        f.Update()
        self.assertGreater(len(seen), 3)
        self.assertEqual(seen, sorted(seen))
        self.assertEqual(seen[-1], 1.0)
        self.assertGreater(f.GetOutput().GetNumberOfPoints(), 0)

    def test_no_error_when_fine(self):
        f = self.make(cube())
        errors = ErrorCounter(f)
        f.Update()
        self.assertEqual(errors.count, 0)
        self.assertEqual(f.GetOutput().GetNumberOfPoints(), 2402)
        self.assertEqual(os.listdir(self.folder), ["out.vdb"])


if __name__ == "__main__":
    unittest.main()
