"""The plugin's "Radiosity Shaft" proxy (paraview.simple.RadiosityShaft) runs in
pvpython: its properties exist with their defaults, single ids and the repeatable
cell-list properties reach the filter, and both output ports ("Shaft", "Candidate
Walk") carry their arrays."""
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
    make = lambda name: getattr(simple, name, None) or globals()[name]
    def fail(message):
        print("FAIL", message); sys.exit(1)
    box = make("CornellBox")()
    shaft = make("RadiosityShaft")(Input=box)
    defaults = dict(EmitterId=0, ReceiverId=1, UseCellLists=0, OutputVisitedItems=1)
    for name, value in defaults.items():
        got = shaft.GetPropertyValue(name)
        if got != value:
            fail("default %s = %r, expected %r" % (name, got, value))
    if list(shaft.EmitterCellIds) or list(shaft.ReceiverCellIds):
        fail("cell lists not empty by default")
    # The light (cells 320..328) against the floor patch under the short block.
    shaft.EmitterId = 324
    shaft.ReceiverId = 21
    shaft.UpdatePipeline()
    single = shaft.GetDataInformation(0)
    count = shaft.FieldData["CandidateCount"].GetRange(0)[0]
    print("single: shaft cells", single.GetNumberOfCells(), "candidates", count)
    if single.GetNumberOfCells() < 6 or count <= 0:
        fail("single-id shaft")
    walk_info = shaft.GetDataInformation(1)
    arrays = [walk_info.GetCellDataInformation().GetArrayInformation(i).GetName()
              for i in range(walk_info.GetCellDataInformation().GetNumberOfArrays())]
    for name in ("Classification", "Depth", "IsCandidate"):
        if name not in arrays:
            fail("port 1 lacks %s (has %s)" % (name, arrays))
    shaft.UseCellLists = 1
    shaft.EmitterCellIds = list(range(320, 329))
    shaft.ReceiverCellIds = [21]
    shaft.UpdatePipeline()
    lists = shaft.FieldData["CandidateCount"].GetRange(0)[0]
    print("lists: candidates", lists)
    if lists <= 0 or lists == count:
        fail("cell lists did not reach the filter (%r vs %r)" % (lists, count))
    names = [shaft.SMProxy.GetOutputPortName(i) for i in range(2)]
    if names != ["Shaft", "Candidate Walk"]:
        fail("output port names %s" % names)
    print("OK")
""")


class TestShaftGeometryParaView(unittest.TestCase):
    def test_proxy(self):
        pvpython = shutil.which("pvpython")
        plugin_dir = os.environ.get("SHAFTRADIOSITY_PLUGIN_DIR")
        self.assertIsNotNone(pvpython, "pvpython not found")
        self.assertIsNotNone(plugin_dir, "SHAFTRADIOSITY_PLUGIN_DIR not set (run through ctest)")
        plugin = os.path.join(plugin_dir, "ShaftRadiosity.so")
        folder = tempfile.mkdtemp(prefix="shaft_pv",
                                  dir=os.environ.get("SHAFTRADIOSITY_TEST_OUTPUT"))
        try:
            script = os.path.join(folder, "script.py")
            with open(script, "w") as f:
                f.write(SCRIPT)
            env = dict(os.environ, PV_PLUGIN_PATH="")
            run = subprocess.run([pvpython, "--force-offscreen-rendering", script, plugin],
                                 capture_output=True, text=True, env=env, timeout=240)
            sys.stdout.write(run.stdout[-2000:])
            sys.stderr.write(run.stderr[-2000:])
            self.assertEqual(run.returncode, 0)
            self.assertIn("OK", run.stdout)
        finally:
            shutil.rmtree(folder, ignore_errors=True)


if __name__ == "__main__":
    unittest.main()
