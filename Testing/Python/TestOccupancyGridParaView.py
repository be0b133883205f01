"""The plugin's "Occupancy Grid (OpenVDB)" proxy (paraview.simple.OccupancyGridOpenVDB)
runs in pvpython: every documented property exists with its default, it writes a .vdb
and reports the field data."""
import os
import shutil
import subprocess
import sys
import tempfile
import textwrap
import unittest

SCRIPT = textwrap.dedent(r"""
    import sys
    import paraview.simple as simple
    simple.LoadPlugin(sys.argv[1], remote=False, ns=globals())
    out_file = sys.argv[2]
    make = getattr(simple, "OccupancyGridOpenVDB", None) or globals()["OccupancyGridOpenVDB"]
    cube = simple.Box()
    grid = make(Input=cube)
    defaults = dict(VoxelSize=0.0, AutomaticVoxelFraction=0.01, FillInterior=0,
                    OutputType="Cubes", ShaftEmitterId=-1, ShaftReceiverId=-1,
                    MaxVoxels=200000000)
    for name, value in defaults.items():
        got = grid.GetPropertyValue(name)
        if got != value:
            print("FAIL default %s = %r, expected %r" % (name, got, value)); sys.exit(1)
    grid.VoxelSize = 0.05
    grid.OutputType = "Points"
    grid.FileName = out_file
    grid.UpdatePipeline()
    info = grid.GetDataInformation(0)
    count = grid.FieldData["ActiveVoxelCount"].GetRange(0)[0]
    print("points", info.GetNumberOfPoints(), "count", count)
    if info.GetNumberOfPoints() != 2402 or count != 2402:
        sys.exit(1)
    print("OK")
""")


class TestOccupancyGridParaView(unittest.TestCase):
    def test_proxy(self):
        pvpython = shutil.which("pvpython")
        plugin_dir = os.environ.get("SHAFTRADIOSITY_PLUGIN_DIR")
        self.assertIsNotNone(pvpython, "pvpython not found")
        self.assertIsNotNone(plugin_dir, "SHAFTRADIOSITY_PLUGIN_DIR not set (run through ctest)")
        plugin = os.path.join(plugin_dir, "ShaftRadiosity.so")
        folder = tempfile.mkdtemp(prefix="occupancy_pv",
                                  dir=os.environ.get("SHAFTRADIOSITY_TEST_OUTPUT"))
        try:
            script = os.path.join(folder, "script.py")
            with open(script, "w") as f:
                f.write(SCRIPT)
            out_file = os.path.join(folder, "box.vdb")
            env = dict(os.environ, PV_PLUGIN_PATH="")
            run = subprocess.run([pvpython, "--force-offscreen-rendering", script, plugin, out_file],
                                 capture_output=True, text=True, env=env, timeout=240)
            sys.stdout.write(run.stdout[-2000:])
            sys.stderr.write(run.stderr[-2000:])
            self.assertEqual(run.returncode, 0)
            self.assertIn("OK", run.stdout)
            self.assertTrue(os.path.exists(out_file))
            import pyopenvdb
            self.assertEqual(pyopenvdb.read(out_file, "occupancy").activeVoxelCount(), 2402)
        finally:
            shutil.rmtree(folder, ignore_errors=True)


if __name__ == "__main__":
    unittest.main()
