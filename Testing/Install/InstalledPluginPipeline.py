"""pvpython with PV_PLUGIN_PATH into the install prefix: the plugin is auto-loaded from
there, Cornell Box -> Shaft Radiosity runs, and the plugin and module libraries in
this process are the installed ones.

  pvpython InstalledPluginPipeline.py PREFIX BUILD_DIR
"""
import sys

from paraview import servermanager
import paraview.simple as simple

import installcheck

prefix, build = sys.argv[1:3]
for name in ("CornellBox", "ShaftRadiosity"):
    if not hasattr(simple, name):
        installcheck.fail("proxy %s not available: the plugin was not auto-loaded" % name)
box = simple.CornellBox(Subdivisions=3)
lit = simple.ShaftRadiosity(Input=box)
lit.UpdatePipeline()
emitter, wall = installcheck.check_lit_cornell_box(
    servermanager.Fetch(lit), box.GetDataInformation(0).GetNumberOfCells())
installcheck.check_loaded_from(prefix, build,
                               ["ShaftRadiosity.so", "libShaftRadiosityFilters.so"])
print("ok: plugin from the install; dimmest emitter %g > brightest wall %g" % (emitter, wall))
