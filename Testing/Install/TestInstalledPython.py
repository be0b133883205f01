"""/usr/bin/python3 with PYTHONPATH at the installed site-packages imports
`shaftradiosity` from the install and lights the Cornell box.

  TestInstalledPython.py PREFIX BUILD_DIR
"""
import os
import sys

import installcheck

prefix, build = sys.argv[1:3]
import shaftradiosity

if not os.path.realpath(shaftradiosity.__file__).startswith(os.path.realpath(prefix) + "/"):
    installcheck.fail("shaftradiosity imported from %s" % shaftradiosity.__file__)

box = shaftradiosity.vtkCornellBoxSource()
box.SetSubdivisions(3)
box.Update()
lit = shaftradiosity.vtkShaftRadiosityFilter()
lit.SetInputConnection(box.GetOutputPort())
lit.Update()
emitter, wall = installcheck.check_lit_cornell_box(lit.GetOutput(),
                                                   box.GetOutput().GetNumberOfCells())
installcheck.check_loaded_from(prefix, build, ["libShaftRadiosityFilters.so"])
print("ok: %s; dimmest emitter %g > brightest wall %g"
      % (os.path.dirname(shaftradiosity.__file__), emitter, wall))
