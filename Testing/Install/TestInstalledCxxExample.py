"""Builds Examples/Cxx against the installed CMake package, as a user would, in a fresh
build folder, runs it and checks the .vtp it writes.

  TestInstalledCxxExample.py CMAKE GENERATOR CXX PREFIX BUILD_DIR SOURCE_DIR WORK_DIR

PYTHONPATH points at the installed package only (for the expected cell count).
"""
import os
import shutil
import subprocess
import sys

from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

import installcheck

cmake, generator, cxx, prefix, build, source, work = sys.argv[1:8]
example_build = os.path.join(work, "example-build")
if os.path.exists(example_build):
    shutil.rmtree(example_build)
# The user's commands (README "Installing"): only CMAKE_PREFIX_PATH says where to look;
# the package registry is off so that nothing but the prefix can answer.
subprocess.run([cmake, "-S", os.path.join(source, "Examples", "Cxx"), "-B", example_build,
                "-G", generator, "-DCMAKE_CXX_COMPILER=" + cxx,
                "-DCMAKE_BUILD_TYPE=Release", "-DCMAKE_PREFIX_PATH=" + prefix,
                "-DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF"], check=True)
subprocess.run([cmake, "--build", example_build], check=True)

# The package found was the installed one.
with open(os.path.join(example_build, "CMakeCache.txt")) as cache:
    found = [line.split("=", 1)[1].strip() for line in cache
             if line.startswith("ShaftRadiosity_DIR:")]
if not found or not os.path.realpath(found[0]).startswith(os.path.realpath(prefix) + "/"):
    raise SystemExit("FAIL: ShaftRadiosity_DIR is %s, not inside %s" % (found, prefix))

program = os.path.join(example_build, "cornell_box")
# The program's libShaftRadiosityFilters.so is the installed one.
# (The prefix lies inside the build folder's Testing/Temporary: what counts is whether a
# library resolves outside the prefix into the build tree.)
ldd = subprocess.run(["ldd", program], check=True, capture_output=True, text=True).stdout
resolved = {line.split("=>")[0].strip(): os.path.realpath(line.split("=>")[1].split("(")[0].strip())
            for line in ldd.splitlines() if "=>" in line and "/" in line}
inside = lambda path, folder: path.startswith(os.path.realpath(folder) + "/")
if not inside(resolved.get("libShaftRadiosityFilters.so", ""), prefix):
    raise SystemExit("FAIL: cornell_box links %s, not the installed library"
                     % resolved.get("libShaftRadiosityFilters.so"))
from_build = [p for p in resolved.values() if inside(p, build) and not inside(p, prefix)]
if from_build:
    raise SystemExit("FAIL: cornell_box reaches into the build tree: %s" % from_build)

vtp = os.path.join(work, "example_cornell_box.vtp")
if os.path.exists(vtp):
    os.remove(vtp)
subdivisions = 4
run = subprocess.run([program, vtp, str(subdivisions)], check=True, capture_output=True,
                     text=True)
print(run.stdout, end="")

import shaftradiosity  # the installed package (PYTHONPATH): the box's own cell count

box = shaftradiosity.vtkCornellBoxSource()
box.SetSubdivisions(subdivisions)
box.Update()
reader = vtkXMLPolyDataReader()
reader.SetFileName(vtp)
reader.Update()
emitter, wall = installcheck.check_lit_cornell_box(reader.GetOutput(),
                                                   box.GetOutput().GetNumberOfCells())
print("ok: %d cells, dimmest emitter %g > brightest wall %g"
      % (reader.GetOutput().GetNumberOfCells(), emitter, wall))
