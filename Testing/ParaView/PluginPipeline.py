"""Loads the ShaftRadiosity plugin, runs Cornell Box -> Shaft Radiosity through the
server manager and checks the result. Used by pvpython, pvbatch and the GUI.

  PluginPipeline.py [--load PLUGIN.so] [--marker FILE]

--load calls LoadPlugin explicitly; without it the plugin must have been auto-loaded
through PV_PLUGIN_PATH. --marker writes FILE ("ok") only when every check passed.
"""
import os
import sys

from paraview.simple import *  # noqa: F401,F403
import paraview.simple as simple


def arg(name):
    return sys.argv[sys.argv.index(name) + 1] if name in sys.argv else None


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def main():
    plugin = arg("--load")
    marker = arg("--marker") or os.environ.get("SHAFTRADIOSITY_GUI_MARKER")
    if marker and os.path.exists(marker):
        os.remove(marker)
    if plugin:
        if not os.path.exists(plugin):
            fail("no plugin at " + plugin)
        simple.LoadPlugin(plugin, remote=False, ns=globals())

    for name in ("CornellBox", "ShaftRadiosity"):
        if not hasattr(simple, name) and name not in globals():
            fail("proxy %s not available: plugin not loaded" % name)
    make = lambda name: getattr(simple, name, None) or globals()[name]

    box = make("CornellBox")(Subdivisions=3)
    lit = make("ShaftRadiosity")(Input=box)
    # The array selections must default to the arrays of those names.
    chosen = [lit.GetProperty(p).GetElement(0) for p in ("Emission", "Reflectance")]
    if chosen != ["Emission", "Reflectance"]:
        fail("array defaults: Emission, Reflectance = %s" % chosen)
    lit.VisibilityMode = "Shaft"
    lit.EmitterSamples = 2
    lit.ReceiverSamples = 1
    lit.ConvergenceTolerance = 1e-3
    lit.UpdatePipeline()

    info = lit.GetDataInformation(0)
    cells = box.GetDataInformation(0).GetNumberOfCells()
    if info.GetNumberOfCells() != cells or cells == 0:
        fail("lit mesh has %d cells, source %d" % (info.GetNumberOfCells(), cells))
    radiosity = lit.CellData["Radiosity"]
    if radiosity is None or radiosity.GetNumberOfComponents() != 3:
        fail("no 3-component cell array Radiosity")
    lo, hi = radiosity.GetRange(-1)
    if not hi > 0:
        fail("radiosity is zero everywhere")
    if lit.PointData["Radiosity"] is None:
        fail("no point array Radiosity")
    if lit.FieldData["RaysCast"] is None:
        fail("no field data RaysCast")
    table = lit.GetDataInformation(1)
    if table.GetDataSetTypeAsString() != "vtkTable" or table.GetNumberOfRows() == 0:
        fail("second output is not a non-empty table: %s" % table.GetDataSetTypeAsString())

    print("ok: %d cells, radiosity magnitude up to %g, %d history rows"
          % (cells, hi, table.GetNumberOfRows()))
    if marker:
        with open(marker, "w") as f:
            f.write("ok\n")


main()
