"""The plugin's "Occupancy Grid (OpenVDB)" proxy (paraview.simple.OccupancyGridOpenVDB)
runs in pvpython: every documented property exists with its default, it writes a .vdb
and reports the field data."""
import os
import textwrap
import unittest

from srtesting import run_plugin_script, temporary_folder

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
        with temporary_folder("occupancy_pv") as folder:
            out_file = os.path.join(folder, "box.vdb")
            run_plugin_script(self, folder, SCRIPT, out_file)
            self.assertTrue(os.path.exists(out_file))
            import pyopenvdb
            self.assertEqual(pyopenvdb.read(out_file, "occupancy").activeVoxelCount(), 2402)


if __name__ == "__main__":
    unittest.main()
