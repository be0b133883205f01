"""Examples/occupancy_grid.py runs as documented (renders: needs the display ./run test
provides) and leaves a readable .vdb and a non-blank PNG."""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import pyopenvdb
from vtkmodules.vtkIOImage import vtkPNGReader

SOURCE = os.environ.get("SHAFTRADIOSITY_SOURCE_DIR",
                        os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))


class TestOccupancyGridExample(unittest.TestCase):
    def test_example(self):
        folder = tempfile.mkdtemp(prefix="occupancy_example",
                                  dir=os.environ.get("SHAFTRADIOSITY_TEST_OUTPUT"))
        try:
            script = os.path.join(SOURCE, "Examples", "occupancy_grid.py")
            run = subprocess.run([sys.executable, script, "--output", folder, "--voxel-size", "12"],
                                 capture_output=True, text=True, timeout=240)
            sys.stdout.write(run.stdout)
            sys.stderr.write(run.stderr[-3000:])
            self.assertEqual(run.returncode, 0)
            self.assertEqual(sorted(os.listdir(folder)), ["cornell_occupancy.vdb", "occupancy.png"])
            vdb = os.path.join(folder, "cornell_occupancy.vdb")
            names = [g.name for g in pyopenvdb.readAllGridMetadata(vdb)]
            self.assertEqual(names, ["occupancy", "shaft"])
            occupancy = pyopenvdb.read(vdb, "occupancy").activeVoxelCount()
            shaft = pyopenvdb.read(vdb, "shaft").activeVoxelCount()
            self.assertIn("occupied voxels   %d" % occupancy, run.stdout)
            self.assertTrue(0 < shaft < occupancy)

            reader = vtkPNGReader()
            reader.SetFileName(os.path.join(folder, "occupancy.png"))
            reader.Update()
            image = reader.GetOutput()
            self.assertEqual(image.GetDimensions()[:2], (1200, 600))
            scalars = image.GetPointData().GetScalars()
            lo, hi = scalars.GetRange(0)
            self.assertGreater(hi - lo, 100)  # not blank
        finally:
            shutil.rmtree(folder, ignore_errors=True)


if __name__ == "__main__":
    unittest.main()
