"""The plugin's "Shaft Geometry" proxy (paraview.simple.ShaftGeometry, class
vtkShaftGeometryFilter) runs in pvpython: its properties exist with their defaults,
single ids and the repeatable cell-list properties reach the filter, and both output
ports ("Shaft", "Candidate Walk") carry their arrays. Its former label, "Radiosity
Shaft", still works: paraview.simple.RadiosityShaft makes the same filter (with a
deprecation warning), a .pvsm state saved under the old label loads into ShaftGeometry,
and a Python state calling RadiosityShaft runs."""
import os
import textwrap
import unittest

from srtesting import run_plugin_script, temporary_folder

HERE = os.path.dirname(os.path.abspath(__file__))

PRELUDE = textwrap.dedent(r"""
    import sys
    import paraview.simple as simple
    simple.LoadPlugin(sys.argv[1], remote=False)
    def fail(message):
        print("FAIL", message); sys.exit(1)
    def candidates(shaft):
        shaft.UpdatePipeline()
        return shaft.FieldData["CandidateCount"].GetRange(0)[0]
""")

SCRIPT = PRELUDE + textwrap.dedent(r"""
    box = simple.CornellBox()
    shaft = simple.ShaftGeometry(Input=box)
    # One name: class, proxy and label (the simple function comes from the label).
    names = (box.GetXMLName(), shaft.GetXMLName(), shaft.GetXMLLabel(),
             shaft.SMProxy.GetVTKClassName())
    if names != ("CornellBox", "ShaftGeometry", "Shaft Geometry", "vtkShaftGeometryFilter"):
        fail("proxy names %r" % (names,))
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
    count = candidates(shaft)
    single = shaft.GetDataInformation(0)
    print("single: shaft cells", single.GetNumberOfCells(), "candidates", count)
    if single.GetNumberOfCells() < 6 or count <= 0:
        fail("single-id shaft")
    walk_info = shaft.GetDataInformation(1)
    arrays = [walk_info.GetCellDataInformation().GetArrayInformation(i).GetName()
              for i in range(walk_info.GetCellDataInformation().GetNumberOfArrays())]
    for name in ("Classification", "Depth", "IsCandidate"):
        if name not in arrays:
            fail("port 1 lacks %s (has %s)" % (name, arrays))
    # The former label's function: the same filter, the same properties, the same shaft.
    old = simple.RadiosityShaft(Input=box, EmitterId=324, ReceiverId=21)
    if old.SMProxy.GetVTKClassName() != "vtkShaftGeometryFilter":
        fail("RadiosityShaft makes %s" % old.SMProxy.GetVTKClassName())
    if sorted(old.ListProperties()) != sorted(shaft.ListProperties()):
        fail("properties %r against %r" % (old.ListProperties(), shaft.ListProperties()))
    if candidates(old) != count:
        fail("RadiosityShaft lists %r candidates, ShaftGeometry %r" % (candidates(old), count))
    simple.Delete(old)
    shaft.UseCellLists = 1
    shaft.EmitterCellIds = list(range(320, 329))
    shaft.ReceiverCellIds = [21]
    lists = candidates(shaft)
    print("lists: candidates", lists)
    if lists <= 0 or lists == count:
        fail("cell lists did not reach the filter (%r vs %r)" % (lists, count))
    names = [shaft.SMProxy.GetOutputPortName(i) for i in range(2)]
    if names != ["Shaft", "Candidate Walk"]:
        fail("output port names %s" % names)
    print("OK")
""")

# A state of the former label: the sources it registers, and the shaft against one made
# under the new name with the same ids. argv[2]: the state, argv[3]: "pvsm" or "py".
OLD_STATE = PRELUDE + textwrap.dedent(r"""
    state, kind = sys.argv[2], sys.argv[3]
    if kind == "pvsm":
        simple.LoadState(state)
    else:
        with open(state) as f:
            exec(compile(f.read(), state, "exec"), {"__name__": "__main__"})
    sources = sorted((name, proxy.GetXMLName()) for (name, _), proxy in simple.GetSources().items())
    print("sources", sources)
    expected = "ShaftGeometry" if kind == "pvsm" else "RadiosityShaft"
    if sources != [("CornellBox1", "CornellBox"), ("RadiosityShaft1", expected)]:
        fail("sources %r" % (sources,))
    loaded = simple.FindSource("RadiosityShaft1")
    if (loaded.EmitterId, loaded.ReceiverId) != (324, 21):
        fail("ids %r" % ((loaded.EmitterId, loaded.ReceiverId),))
    fresh = simple.ShaftGeometry(Input=simple.FindSource("CornellBox1"), EmitterId=324,
                                 ReceiverId=21)
    if candidates(loaded) <= 0 or candidates(loaded) != candidates(fresh):
        fail("candidates %r against %r" % (candidates(loaded), candidates(fresh)))
    print("OK")
""")


class TestShaftGeometryParaView(unittest.TestCase):
    def test_proxy(self):
        with temporary_folder("shaft_pv") as folder:
            run_plugin_script(self, folder, SCRIPT)

    def test_old_pvsm_state_loads(self):
        with temporary_folder("shaft_pvsm") as folder:
            run_plugin_script(self, folder, OLD_STATE,
                              os.path.join(HERE, "RadiosityShaftState.pvsm"), "pvsm")

    def test_old_python_state_runs(self):
        with temporary_folder("shaft_pystate") as folder:
            run_plugin_script(self, folder, OLD_STATE,
                              os.path.join(HERE, "RadiosityShaftState.py"), "py")


if __name__ == "__main__":
    unittest.main()
