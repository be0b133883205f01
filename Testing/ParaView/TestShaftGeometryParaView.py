"""The plugin's "Radiosity Shaft" proxy (paraview.simple.RadiosityShaft) runs in
pvpython: its properties exist with their defaults, single ids and the repeatable
cell-list properties reach the filter, and both output ports ("Shaft", "Candidate
Walk") carry their arrays."""
import textwrap
import unittest

from srtesting import run_plugin_script, temporary_folder

SCRIPT = textwrap.dedent(r"""
    import sys
    import paraview.simple as simple
    simple.LoadPlugin(sys.argv[1], remote=False, ns=globals())
    make = lambda name: getattr(simple, name, None) or globals()[name]
    def fail(message):
        print("FAIL", message); sys.exit(1)
    box = make("CornellBox")()
    shaft = make("RadiosityShaft")(Input=box)
    # Proxy names as the other proxies': no "Filter" suffix.
    names = (box.GetXMLName(), shaft.GetXMLName())
    if names != ("CornellBox", "ShaftGeometry"):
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
        with temporary_folder("shaft_pv") as folder:
            run_plugin_script(self, folder, SCRIPT)


if __name__ == "__main__":
    unittest.main()
