"""A .vdb write that fails part way leaves the earlier file intact and no
temporary behind: the file size limit (RLIMIT_FSIZE, set in a child process, SIGXFSZ
ignored so that write() fails with EFBIG as on a full disk), and a read-only folder
(skipped as root, whom permissions do not stop)."""
import os
import shutil
import subprocess
import sys
import tempfile
import textwrap
import unittest

import pyopenvdb
import shaftradiosity
from vtkmodules.vtkFiltersSources import vtkCubeSource

CHILD = textwrap.dedent('''
    import resource, signal, sys
    import shaftradiosity
    from vtkmodules.vtkCommonCore import vtkCommand
    from vtkmodules.vtkFiltersSources import vtkCubeSource
    path, limit = sys.argv[1], int(sys.argv[2])
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
    if limit > 0:
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))
    cube = vtkCubeSource()
    f = shaftradiosity.vtkOccupancyGridFilter()
    f.SetInputConnection(cube.GetOutputPort())
    f.SetOutputTypeToPoints()
    f.SetVoxelSize(1.0 / 60)
    f.SetFileName(path)
    errors = []
    f.AddObserver(vtkCommand.ErrorEvent, lambda o, e: errors.append(e))
    f.Update()
    print("errors", len(errors), "points", f.GetOutput().GetNumberOfPoints())
''')


def write_good(path):
    cube = vtkCubeSource()
    f = shaftradiosity.vtkOccupancyGridFilter()
    f.SetInputConnection(cube.GetOutputPort())
    f.SetOutputTypeToPoints()
    f.SetVoxelSize(1.0 / 20)
    f.SetFileName(path)
    f.Update()
    return f.GetOutput().GetNumberOfPoints()


class TestOccupancyGridWriteFailure(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.mkdtemp(prefix="occupancy_write",
                                       dir=os.environ.get("SHAFTRADIOSITY_TEST_OUTPUT"))
        self.path = os.path.join(self.folder, "grid.vdb")
        self.assertEqual(write_good(self.path), 2402)
        with open(self.path, "rb") as f:
            self.before = f.read()

    def tearDown(self):
        os.chmod(self.folder, 0o755)
        shutil.rmtree(self.folder, ignore_errors=True)

    def child(self, limit):
        script = os.path.join(os.path.dirname(self.folder), os.path.basename(self.folder) + ".py")
        with open(script, "w") as f:
            f.write(CHILD)
        try:
            return subprocess.run([sys.executable, script, self.path, str(limit)],
                                  capture_output=True, text=True, timeout=240)
        finally:
            os.remove(script)

    def assertEarlierFileIntact(self):
        self.assertEqual(os.listdir(self.folder), ["grid.vdb"], "a temporary was left")
        with open(self.path, "rb") as f:
            self.assertEqual(f.read(), self.before)
        self.assertEqual(pyopenvdb.read(self.path, "occupancy").activeVoxelCount(), 2402)

    def test_file_size_limit(self):
        run = self.child(4096)  # the new grid needs tens of KiB
        self.assertEqual(run.returncode, 0, run.stderr)
        self.assertIn("errors 1 points 0", run.stdout, run.stdout + run.stderr)
        self.assertEarlierFileIntact()

    def test_without_limit_the_child_writes(self):
        # The same child without the limit replaces the file: the test above fails for
        # the limit, not for something else.
        run = self.child(0)
        self.assertEqual(run.returncode, 0, run.stderr)
        self.assertIn("errors 0", run.stdout, run.stdout + run.stderr)
        self.assertNotEqual(open(self.path, "rb").read(), self.before)

    @unittest.skipIf(os.geteuid() == 0, "root writes into read-only folders")
    def test_read_only_folder(self):
        os.chmod(self.folder, 0o555)
        run = self.child(0)
        os.chmod(self.folder, 0o755)
        self.assertEqual(run.returncode, 0, run.stderr)
        self.assertIn("errors 1 points 0", run.stdout, run.stdout + run.stderr)
        self.assertEarlierFileIntact()


if __name__ == "__main__":
    unittest.main()
