"""The plugin's "View3D Reader" (proxy View3DReader, class vtkView3DReader) in
pvpython: File > Open's reader factory picks it for a .vs3 file (OpenDataFile), the
proxy also opens by name, and its output carries the surfaces' cell arrays and the
field data; a bad file gives an empty output without ending pvpython."""
import os
import textwrap
import unittest

from srtesting import SOURCE_DIR, run_plugin_script, temporary_folder

DATA = os.path.join(SOURCE_DIR, "Testing", "Data", "View3D")

SCRIPT = textwrap.dedent(r"""
    import sys
    import paraview.simple as simple
    from paraview import servermanager
    simple.LoadPlugin(sys.argv[1], remote=False)
    good, bad = sys.argv[2], sys.argv[3]
    def fail(message):
        print("FAIL", message); sys.exit(1)
    def arrays(info):
        count = info.GetNumberOfArrays()
        return sorted(info.GetArrayInformation(i).GetName() for i in range(count))

    factory = servermanager.vtkSMProxyManager.GetProxyManager().GetReaderFactory()
    session = servermanager.ActiveConnection.Session
    if not factory.CanReadFile(good, session) or factory.GetReaderName() != "View3DReader":
        fail("the reader factory does not offer View3DReader for .vs3 (%r)"
             % factory.GetReaderName())
    reader = simple.OpenDataFile(good)
    if reader is None or reader.GetXMLName() != "View3DReader":
        fail("OpenDataFile made %r" % (reader and reader.GetXMLName(),))
    if reader.SMProxy.GetVTKClassName() != "vtkView3DReader":
        fail("class %s" % reader.SMProxy.GetVTKClassName())
    reader.UpdatePipeline()
    info = reader.GetDataInformation()
    if (info.GetNumberOfCells(), info.GetNumberOfPoints()) != (7, 12):
        fail("cells, points %r" % ((info.GetNumberOfCells(), info.GetNumberOfPoints()),))
    cells = arrays(info.GetCellDataInformation())
    want = ["Base", "Combine", "Emissivity", "Obstruction", "SurfaceId", "SurfaceName"]
    if cells != want:
        fail("cell arrays %r" % cells)
    fields = arrays(info.GetFieldDataInformation())
    for name in ("ConvergenceEps", "ControlValues", "Enclosure", "Title"):
        if name not in fields:
            fail("field data lacks %s (has %r)" % (name, fields))
    ids = reader.CellData["SurfaceId"].GetRange(0)
    if ids != (1.0, 7.0):
        fail("SurfaceId range %r" % (ids,))
    if reader.CellData["Obstruction"].GetRange(0) != (0.0, 1.0):
        fail("Obstruction range %r" % (reader.CellData["Obstruction"].GetRange(0),))

    # By name, as a Python script or a state names it; then a bad file.
    again = simple.View3DReader(FileName=good)
    again.UpdatePipeline()
    if again.GetDataInformation().GetNumberOfCells() != 7:
        fail("View3DReader(FileName=...) read %d cells"
             % again.GetDataInformation().GetNumberOfCells())
    again.FileName = bad
    again.UpdatePipeline()
    if again.GetDataInformation().GetNumberOfCells() != 0:
        fail("a bad file gave %d cells" % again.GetDataInformation().GetNumberOfCells())
    print("OK")
""")


class TestView3DReaderParaView(unittest.TestCase):
    def test_reader_proxy(self):
        with temporary_folder("view3d_pv") as folder:
            run_plugin_script(self, folder, SCRIPT,
                              os.path.join(DATA, "box_with_plate.vs3"),
                              os.path.join(DATA, "undefined_vertex.vs3"))


if __name__ == "__main__":
    unittest.main()
